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
