// Colour-statistics transfer per region (Reinhard et al. 2001, in CIELAB): each texel moves as
// target_mean + (x - source_mean) * target_sd / source_sd per channel, so the weave and pattern of
// the scan survive and only the colour moves. Mirrors transferLab() in src/render/colourTransfer.ts.
#include <colourSpace>
#include <segmentation>

uniform vec3 regionSourceMeanLab[MAX_REGIONS];
uniform vec3 regionSourceSdLab[MAX_REGIONS];
uniform vec3 regionTargetMeanLab[MAX_REGIONS];
uniform vec3 regionTargetSdLab[MAX_REGIONS];

vec3 transferLab(vec3 lab, vec3 srcMean, vec3 srcSd, vec3 dstMean, vec3 dstSd) {
  return dstMean + (lab - srcMean) * dstSd / max(srcSd, vec3(1e-3));
}

// The atlas colour (linear, as captured) moved to region slot s's target statistics; linear out.
vec3 transferRegionColour(vec3 atlasLinear, int s) {
  vec3 lab = linearSrgbToLab(atlasLinear);
  lab = transferLab(lab, regionSourceMeanLab[s], regionSourceSdLab[s], regionTargetMeanLab[s], regionTargetSdLab[s]);
  return saturate(labToLinearSrgb(lab));
}
