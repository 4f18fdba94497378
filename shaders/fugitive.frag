// FugitiveMaterial fragment stage: the surface at this texel (scan, mockup or colour-transferred
// region, blended at region edges), the paper's BRDF under our own lights, then the output stage.
// Defines (set by FugitiveMaterial.ts, each flip recompiles once):
//   FUGITIVE_MODE 0 today (scan colour, fibre defaults) | 1 mockup | 2 colour transfer (spectral, reference)
//   RELIGHT_SCAN (today only): the scan's fugitive regions relit through their spectra (issue 14)
//   TONE_MAPPING 0 none | 1 Khronos PBR Neutral;  USE_TANGENT;  DIFFUSE_ONLY;  OVERLAY;  USE_ENVIRONMENT (ENVMAP_MAX_LOD)
//   MODEL_PBR (issue 15 item 5): a mesh with no fugitive texel, its inputs from its own glTF material (modelPbr.glsl)
//   DEBUG_OUTPUT 0 | 1 world position | 2 N | 3 T | 4 B (the UV frame before normal mapping) | 5 linear radiance
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler2DArray;

#ifndef FUGITIVE_MODE
#define FUGITIVE_MODE 0
#endif
#ifndef TONE_MAPPING
#define TONE_MAPPING 0
#endif
#ifndef DEBUG_OUTPUT
#define DEBUG_OUTPUT 0
#endif

#include <common>
#include <colourSpace>
#include <lobes>
#include <tangentFrame>
#include <lights>
#include <toneMapping>
#include <segmentation>
#include <svbrdf>
#include <colourTransfer>
#include <sheen>
#include <environment>
#include <modelPbr>

in vec3 vPositionWorld;
in vec3 vNormalWorld;
in vec2 vUv;
#ifdef MODEL_UV1
in vec2 vUv1;
#define MODEL_UV1_VARYING vUv1
#else
#define MODEL_UV1_VARYING vUv
#endif
#ifdef USE_TANGENT
in vec4 vTangentWorld;
#endif

uniform vec3 cameraPosition;
uniform sampler2D atlasMap;        // sRGB, decoded by the GPU
uniform mat3 atlasWhiteBalance;    // Bradford: capture illuminant white -> D65, in linear sRGB
uniform float exposure;
// Viewing adaptation (issue 14): identity = 'camera' (the light's cast shows), a CAT to D65 = 'eye'.
uniform mat3 viewAdaptation;
uniform vec3 regionOverlayColour[MAX_REGIONS]; // sRGB-encoded display colours

layout(location = 0) out highp vec4 fragColour;

// Per-light terms go inside the loop beside specularLobe (the sheen lobe is there), image-based
// light beside the ambient term; per-region surface channels are filled in regionSurface /
// mockupSurface and blended by accumulateSurface / scaledSurface (svbrdf.glsl).
// sheen: linear sheen colour and roughness (sheenAt), layered over each light's f and the ambient;
// its view-dependent terms once per fragment (sheenView), not per light.
vec3 shade(Surface s, ShadingFrame fr, vec3 p, vec3 o, vec4 sheen) {
  vec3 radiance = vec3(0.0);
  vec3 fd = diffuseLobe(s.diffuse);
  SheenView sv = sheenView(sheen, o, fr.n);
  for (int k = 0; k < MAX_LIGHTS; k++) {
    if (k >= lightCount) break;
    vec3 l;
    vec3 E = lightArrival(k, p, l);
    float NoL = dot(fr.n, l);
    if (NoL <= 0.0) continue;
    vec3 f = withSheen(fd + specularLobe(s.specular, s.f0, s.ax, s.ay, l, o, fr.n, fr.t, fr.b), sv, l, o, fr.n);
    radiance += f * E * NoL;
  }
  return radiance + ambientLight(s, fr, o, sv);
}

#if FUGITIVE_MODE != 0
// The first region slot after `after` with weight at this texel, MAX_REGIONS when none is left.
int nextRegionSlot(vec4 weights, int after) {
  for (int k = 0; k < MAX_REGIONS; k++) {
    if (k > after && weights[k] > 0.0) return k;
  }
  return MAX_REGIONS;
}
#endif

#if FUGITIVE_MODE == 0 && defined(RELIGHT_SCAN)
// Issue 14, today's mode: the scan's D65-referred diffuse colour in a region with known spectra relit
// through them (regionAlbedoMatrix: D65-referred RGB -> albedo under the key light); the surface's
// other channels stay the scan's. One nearest label texel per fragment, not regionWeights' 2x2 (the
// relighting switches at the texel's edge, where the bilinear atlas sample already blends both sides):
// the fugitive region is most of a garment, so this runs on nearly every fragment.
vec3 relitScanDiffuse(vec3 diffuse, vec2 uv) {
  ivec2 size = textureSize(segmentationMap, 0);
  int label = labelAt(ivec2(clamp(uv, 0.0, 1.0) * vec2(size)), size);
  vec3 c = diffuse;
  for (int k = 0; k < MAX_REGIONS; k++) {
    if (label != 0 && label == regionLabel[k]) c = regionAlbedoMatrix[k] * diffuse;
  }
  return c;
}
#endif

#if FUGITIVE_MODE != 0
// Region slot k's surface: its mockup's channels (or the scan's), its colour moved (transfer
// modes), relit through its spectra.
Surface regionSurface(Surface scan, vec3 atlasLinear, vec2 uv, vec2 uvDx, vec2 uvDy, int k) {
  Surface r = scan;
  if (regionMockupLayer[k] >= 0) r = mockupSurface(uv, uvDx, uvDy, k);
#if FUGITIVE_MODE == 2
  // Spectral and reference modes change the colour only: the surface channels stay. The spectral
  // model's region restores each texel along its fading curve (issue 14), the others by statistics.
  vec3 x = regionTransferMatrix[k] * atlasLinear;
#ifdef FADE_CURVE
  // The spectral modes: the other slots' transfer matrix is their white balance (appearance.ts).
  r.diffuse = k == fadeCurveSlot ? restoreAlongCurve(x) : x;
#else
  r.diffuse = transferRegionColour(x, k);
#endif
#endif
  // RGB albedo relit through the region's known spectra (identity: the per-channel product).
  r.diffuse = regionAlbedoMatrix[k] * r.diffuse;
  return r;
}
#endif

// uvDx, uvDy: UV derivatives taken in uniform control flow, so mockup lookups inside the region
// branches still pick the right mip level.
Surface surfaceAt(vec2 uv, vec2 uvDx, vec2 uvDy, out vec4 weights) {
  vec3 atlasLinear = texture(atlasMap, uv).rgb;
  Surface s = fibreSurface(atlasWhiteBalance * atlasLinear);
  weights = vec4(0.0);
#if FUGITIVE_MODE == 0 && defined(RELIGHT_SCAN)
  s.diffuse = relitScanDiffuse(s.diffuse, uv);
#endif
#if FUGITIVE_MODE != 0 || defined(OVERLAY)
  weights = regionWeights(uv);
#endif
#if FUGITIVE_MODE != 0
  // Branch on the label texels (issue 16): the loop runs once per region slot among the 2x2 label
  // texels around the sample: never outside the fugitive regions, once inside one, twice or more
  // only where regions meet. So the texture-array lookups and the colour transfer cost only the
  // fugitive texels, and only their own region. Labels are coherent across a region, so the GPU's
  // threads in a warp (SwiftShader's pixels in a quad) take the same trip count. Measured on
  // SwiftShader (kimono, mockup mode): this loop costs about half of one `if` per slot with constant
  // indices, and less than the former loop over every slot with `continue` (README, Performance).
  int k = nextRegionSlot(weights, -1);
  if (k < MAX_REGIONS) {
    Surface acc = scaledSurface(s, 1.0 - (weights.x + weights.y + weights.z + weights.w));
    while (k < MAX_REGIONS) {
      accumulateSurface(acc, regionSurface(s, atlasLinear, uv, uvDx, uvDy, k), weights[k]);
      k = nextRegionSlot(weights, k);
    }
    s = acc;
  }
#endif
  return s;
}

void main() {
  vec3 N = normalizeOr(vNormalWorld, vec3(0.0, 0.0, 1.0));
  // Both branches build the front UV frame (dp/du, dp/dv, N) ...
#ifdef USE_TANGENT
  mat3 tbn = tangentFrame(N, vTangentWorld);
#elif defined(MODEL_PBR) && defined(MODEL_NORMALMAP)
  // The model's normal map has its own UV set and transform: its frame follows them.
  mat3 tbn = tangentFrame(gl_FrontFacing ? N : -N, vPositionWorld, modelUv(vUv, MODEL_UV1_VARYING, modelNormalMapChannel, modelNormalMapTransform));
  tbn[2] = N;
#else
  // ... Schüler's cotangent frame gives +dp/du, +dp/dv only with a normal facing the viewer (its
  // sign follows the screen's orientation against N), so a back face takes -N for it.
  mat3 tbn = tangentFrame(gl_FrontFacing ? N : -N, vPositionWorld, vUv);
  tbn[2] = N;
#endif
  // ... and one back-face convention for both (backFaceFrame in brdfReference.ts): the front frame
  // turned over whole, (T, B, N) -> (-T, -B, -N). The normal map then gives exactly the front
  // perturbed normal reversed (a bump seen from behind is a dent) and the anisotropy axis stays the
  // same thread line. Before, mesh tangents mirrored the axis (B = -N x T w) and the derivative frame
  // mirrored the normal map through the tangent plane.
  if (!gl_FrontFacing) tbn = -tbn;
  vec2 uvDx = dFdx(vUv);
  vec2 uvDy = dFdy(vUv);

#if DEBUG_OUTPUT == 1
  fragColour = vec4(vPositionWorld, 1.0);
#elif DEBUG_OUTPUT == 2
  fragColour = vec4(tbn[2], 1.0);
#elif DEBUG_OUTPUT == 3
  fragColour = vec4(tbn[0], 1.0);
#elif DEBUG_OUTPUT == 4
  fragColour = vec4(tbn[1], 1.0);
#else
  vec4 weights;
#ifdef MODEL_PBR
  // Nothing fugitive on this mesh: its own material, the same in every mode (nothing fades here).
  weights = vec4(0.0);
  ModelPbr own = modelSurface(vUv, MODEL_UV1_VARYING, atlasWhiteBalance * texture(atlasMap, vUv).rgb);
  Surface s = own.surface;
  surfaceOcclusion = own.occlusion;
  vec4 sheenHere = own.sheen;
#else
  Surface s = surfaceAt(vUv, uvDx, uvDy, weights);
  vec4 sheenHere = sheenAt(weights);
#endif
#ifdef DIFFUSE_ONLY
  vec3 colour = srgbEncode(saturate(s.diffuse));
#else
  ShadingFrame fr = shadingFrame(tbn, s.normalTangent, axisFromDoubled(s.rotation2));
  vec3 o = normalizeOr(cameraPosition - vPositionWorld, fr.n);
  vec3 radiance = viewAdaptation * shade(s, fr, vPositionWorld, o, sheenHere);
#if DEBUG_OUTPUT == 5
  fragColour = vec4(radiance, 1.0);
  return;
#endif
  vec3 colour = outputSrgb(radiance, exposure);
#endif
#ifdef OVERLAY
  for (int k = 0; k < MAX_REGIONS; k++) colour = mix(colour, regionOverlayColour[k], 0.5 * weights[k]);
#endif
  fragColour = vec4(colour, 1.0);
#endif
}
