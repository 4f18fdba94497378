// Colour-statistics transfer per region (Reinhard et al. 2001, in CIELAB): each texel moves as
// target_mean + (x - source_mean) * target_sd / source_sd per channel, so the weave and pattern of
// the scan survive and only the colour moves. Mirrors transferLab() in src/render/colourTransfer.ts.
#include <colourSpace>
#include <segmentation>

uniform vec3 regionSourceMeanLab[MAX_REGIONS];
uniform vec3 regionSourceSdLab[MAX_REGIONS];
uniform vec3 regionTargetMeanLab[MAX_REGIONS];
uniform vec3 regionTargetSdLab[MAX_REGIONS];
// Issue 14: the atlas colour (as captured) is taken through this before the transfer: identity for
// the reference and keep-pattern modes (the statistics are of the captured atlas), the white
// balance and the region's relighting for the spectral modes (their statistics are of the relit scan,
// so "today" there is today's mode exactly).
uniform mat3 regionTransferMatrix[MAX_REGIONS];

vec3 transferLab(vec3 lab, vec3 srcMean, vec3 srcSd, vec3 dstMean, vec3 dstSd) {
  return dstMean + (lab - srcMean) * dstSd / max(srcSd, vec3(1e-3));
}

bool inUnitCube(vec3 c) {
  return all(greaterThanEqual(c, vec3(0.0))) && all(lessThanEqual(c, vec3(1.0)));
}

// A target more saturated than sRGB can show (a restored dye at full strength) keeps its lightness
// and hue and loses only chroma until it fits (bisection on the a*, b* scale), instead of being
// clipped per channel, which shifts its hue and shows a more saturated colour as a less colourful one.
vec3 labToLinearSrgbInGamut(vec3 lab) {
  lab.x = clamp(lab.x, 0.0, 100.0);
  vec3 rgb = labToLinearSrgb(lab);
  if (inUnitCube(rgb)) return rgb;
  float lo = 0.0;
  float hi = 1.0;
  for (int i = 0; i < 12; i++) {
    float mid = 0.5 * (lo + hi);
    if (inUnitCube(labToLinearSrgb(vec3(lab.x, lab.yz * mid)))) lo = mid; else hi = mid;
  }
  return saturate(labToLinearSrgb(vec3(lab.x, lab.yz * lo)));
}

// The atlas colour (linear, through regionTransferMatrix) moved to region slot s's target statistics; linear out.
// A scan colour already outside sRGB (a saturated dye relit to a light whose primaries cannot hold
// it: the demo dress's turquoise at 6600 K has red < 0) keeps its own excursion: the gamut-mapped
// change is added to it, so with no change (the spectral modes at today) the region is the original
// mode's colour exactly, not its gamut-mapped one (0.65 CIEDE2000 apart on the dress at 6600 K).
vec3 transferRegionColour(vec3 atlasLinear, int s) {
  vec3 lab = linearSrgbToLab(atlasLinear);
  vec3 moved = labToLinearSrgbInGamut(transferLab(lab, regionSourceMeanLab[s], regionSourceSdLab[s], regionTargetMeanLab[s], regionTargetSdLab[s]));
  if (!inUnitCube(atlasLinear)) moved += atlasLinear - labToLinearSrgbInGamut(lab);
  return moved;
}

// Issue 14: per-texel restoration along the region's fading curve (the spectral modes' slot
// fadeCurveSlot; -1: none). Each texel's own share of the object's light dose is read off the curve
// by its chromaticity (shading does not move it; tabulated over chromaticity), and the texel moves by the curve's change from that
// share to the share times the dose ratio at t, per channel. Mirrors src/render/fadeRestore.ts.
uniform int fadeCurveSlot;
uniform vec4 fadeCurve[FADE_CURVE_SAMPLES]; // rgb: linear albedo; w: share of today's object dose
// The curve's projection tabulated over chromaticity (fadeRestore.ts's shareTableOf, R32F, read by
// texelFetch and interpolated here as sampleShareTable does): window origin (r, g) and side.
uniform highp sampler2D fadeShareTable;
uniform vec3 fadeShareWindow;
uniform vec3 fadeCurveCalibration;
uniform float fadeCurveDoseRatio;
uniform float fadeCurveMeanShare;

// The curve's shares grow as the square of the index (setFadeCurve checks it): the segment holding a
// share is found without a search, then interpolated linearly in share as fadeRestore.ts's curveAtShare does.
vec3 fadeCurveAt(float share) {
  float last = fadeCurve[FADE_CURVE_SAMPLES - 1].w;
  int i = clamp(int(floor(float(FADE_CURVE_SAMPLES - 1) * sqrt(max(share, 0.0) / last))), 0, FADE_CURVE_SAMPLES - 2);
  float span = fadeCurve[i + 1].w - fadeCurve[i].w;
  float f = clamp(span > 0.0 ? (share - fadeCurve[i].w) / span : 0.0, 0.0, 1.0);
  return mix(fadeCurve[i].rgb, fadeCurve[i + 1].rgb, f);
}

float fadeShareOf(vec3 x) {
  vec3 y = x * fadeCurveCalibration;
  float sum = y.r + y.g + y.b;
  if (!(sum > 1e-4)) return fadeCurveMeanShare;
  vec2 p = y.rg / sum;
  int n = textureSize(fadeShareTable, 0).x;
  float size = float(n);
  vec2 c = clamp((p - fadeShareWindow.xy) / fadeShareWindow.z * size - 0.5, 0.0, size - 1.0);
  ivec2 i = min(ivec2(floor(c)), ivec2(n - 2));
  vec2 f = c - vec2(i);
  float s00 = texelFetch(fadeShareTable, i, 0).r;
  float s10 = texelFetch(fadeShareTable, i + ivec2(1, 0), 0).r;
  float s01 = texelFetch(fadeShareTable, i + ivec2(0, 1), 0).r;
  float s11 = texelFetch(fadeShareTable, i + ivec2(1, 1), 0).r;
  return mix(mix(s00, s10, f.x), mix(s01, s11, f.x), f.y);
}

// x: the atlas colour in the region's relit albedo space (regionTransferMatrix applied); linear out, in gamut.
vec3 restoreAlongCurve(vec3 x) {
  float share = fadeShareOf(x);
  vec3 from = fadeCurveAt(share);
  vec3 to = fadeCurveAt(share * fadeCurveDoseRatio);
  vec3 c = x * to / max(from, vec3(1e-4));
  return inUnitCube(c) ? c : labToLinearSrgbInGamut(linearSrgbToLab(c));
}
