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
vec3 transferRegionColour(vec3 atlasLinear, int s) {
  vec3 lab = linearSrgbToLab(atlasLinear);
  lab = transferLab(lab, regionSourceMeanLab[s], regionSourceSdLab[s], regionTargetMeanLab[s], regionTargetSdLab[s]);
  return labToLinearSrgbInGamut(lab);
}

// Issue 14: per-texel restoration along the region's fading curve (the spectral modes' slot
// fadeCurveSlot; -1: none). Each texel's own share of the object's light dose is read off the curve
// by its chromaticity (shading does not move it), and the texel moves by the curve's change from that
// share to the share times the dose ratio at t, per channel. Mirrors src/render/fadeRestore.ts.
uniform int fadeCurveSlot;
uniform vec4 fadeCurve[FADE_CURVE_SAMPLES]; // rgb: linear albedo; w: share of today's object dose
uniform vec3 fadeCurveCalibration;
uniform float fadeCurveDoseRatio;
uniform float fadeCurveMeanShare;

vec3 fadeCurveAt(float share) {
  int i = 0;
  for (int j = 0; j < FADE_CURVE_SAMPLES - 2; j++) {
    if (share > fadeCurve[j + 1].w) i = j + 1;
  }
  float span = fadeCurve[i + 1].w - fadeCurve[i].w;
  float f = clamp(span > 0.0 ? (share - fadeCurve[i].w) / span : 0.0, 0.0, 1.0);
  return mix(fadeCurve[i].rgb, fadeCurve[i + 1].rgb, f);
}

float fadeShareOf(vec3 x) {
  vec3 y = x * fadeCurveCalibration;
  float sum = y.r + y.g + y.b;
  if (!(sum > 1e-4)) return fadeCurveMeanShare;
  vec2 p = y.rg / sum;
  float best = 1e30;
  float share = fadeCurveMeanShare;
  vec3 c0 = fadeCurve[0].rgb;
  vec2 a = c0.rg / (c0.r + c0.g + c0.b);
  for (int i = 1; i < FADE_CURVE_SAMPLES; i++) {
    vec3 c = fadeCurve[i].rgb;
    vec2 b = c.rg / (c.r + c.g + c.b);
    vec2 d = b - a;
    float len2 = dot(d, d);
    float f = len2 > 0.0 ? clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    vec2 e = a + f * d - p;
    float dist = dot(e, e);
    if (dist < best) {
      best = dist;
      share = mix(fadeCurve[i - 1].w, fadeCurve[i].w, f);
    }
    a = b;
  }
  return share;
}

// x: the atlas colour in the region's relit albedo space (regionTransferMatrix applied); linear out, in gamut.
vec3 restoreAlongCurve(vec3 x) {
  float share = fadeShareOf(x);
  vec3 from = fadeCurveAt(share);
  vec3 to = fadeCurveAt(share * fadeCurveDoseRatio);
  vec3 c = x * to / max(from, vec3(1e-4));
  return inUnitCube(c) ? c : labToLinearSrgbInGamut(linearSrgbToLab(c));
}
