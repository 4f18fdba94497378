// Issue 15 item 5: the model's own glTF metallic-roughness material, for a mesh whose UV footprint
// holds no fugitive texel (src/segmentation/uvFootprint.ts). Only its inputs differ: the light loop,
// ambient and environment, sheen layer, view adaptation, exposure and tone mapping are the ones every
// other mesh goes through (fugitive.frag), so both kinds of surface are lit by exactly the same lights.
// Defines (FugitiveMaterial.ts, feature modelPbr): MODEL_PBR, and per map present MODEL_MAP,
// MODEL_NORMALMAP, MODEL_MRMAP, MODEL_AOMAP, MODEL_SHEENCOLORMAP, MODEL_SHEENROUGHNESSMAP; MODEL_UV1
// when a map reads TEXCOORD_1.
// glTF 2.0 appendix B: base = baseColorTexture (sRGB) x baseColorFactor; without a base-colour texture
// the atlas stands for it (init bakes each material's base colour into the atlas and takes it off the
// material), white-balanced as the scan is. diffuse = base (1 - metallic); F0 = mix(0.04, base,
// metallic) per channel (the specular lobe's Schlick term is per channel under MODEL_PBR, rho_s = 1);
// alpha = roughness^2. Occlusion (R, with strength) darkens the ambient and environment terms only.
// Mirrored by modelPbrParams / shadePixel (occlusion) in src/render/brdfReference.ts.
#include <common>
#include <svbrdf>

#ifdef MODEL_PBR
uniform vec4 modelBaseColorFactor;   // linear RGBA
uniform vec4 modelPbrFactors;        // metallic, roughness, normal scale, occlusion strength
uniform float modelNormalYSign;      // -1 with a screen-derivative frame (glTF's green axis is -dp/dv there, as three.js flips normalScale.y), +1 with mesh tangents
uniform vec4 modelSheenFactor;       // linear sheen colour, sheen roughness (KHR_materials_sheen); colour 0: none
#ifdef MODEL_MAP
uniform sampler2D modelMap;          // sRGB, decoded by the GPU
uniform mat3 modelMapTransform;      // KHR_texture_transform (three.js Texture.matrix)
uniform int modelMapChannel;         // 0: TEXCOORD_0, 1: TEXCOORD_1
#endif
#ifdef MODEL_NORMALMAP
uniform sampler2D modelNormalMap;
uniform mat3 modelNormalMapTransform;
uniform int modelNormalMapChannel;
#endif
#ifdef MODEL_MRMAP
uniform sampler2D modelMetalRoughMap; // G roughness, B metalness (linear)
uniform mat3 modelMetalRoughMapTransform;
uniform int modelMetalRoughMapChannel;
#endif
#ifdef MODEL_AOMAP
uniform sampler2D modelAoMap;         // R occlusion (linear)
uniform mat3 modelAoMapTransform;
uniform int modelAoMapChannel;
#endif
#ifdef MODEL_SHEENCOLORMAP
uniform sampler2D modelSheenColorMap; // sRGB
uniform mat3 modelSheenColorMapTransform;
uniform int modelSheenColorMapChannel;
#endif
#ifdef MODEL_SHEENROUGHNESSMAP
uniform sampler2D modelSheenRoughnessMap; // A roughness (linear)
uniform mat3 modelSheenRoughnessMapTransform;
uniform int modelSheenRoughnessMapChannel;
#endif

vec2 modelUv(vec2 uv0, vec2 uv1, int channel, mat3 transform) {
  return (transform * vec3(channel == 1 ? uv1 : uv0, 1.0)).xy;
}

struct ModelPbr {
  Surface surface;
  float occlusion;
  vec4 sheen;
};

// base: the atlas's white-balanced linear colour at uv0 (used only without a base-colour texture).
ModelPbr modelSurface(vec2 uv0, vec2 uv1, vec3 atlasBalanced) {
  vec3 base = modelBaseColorFactor.rgb;
#ifdef MODEL_MAP
  base *= texture(modelMap, modelUv(uv0, uv1, modelMapChannel, modelMapTransform)).rgb;
#else
  base *= atlasBalanced;
#endif
  float metallic = modelPbrFactors.x;
  float roughness = modelPbrFactors.y;
#ifdef MODEL_MRMAP
  vec4 mr = texture(modelMetalRoughMap, modelUv(uv0, uv1, modelMetalRoughMapChannel, modelMetalRoughMapTransform));
  roughness *= mr.g;
  metallic *= mr.b;
#endif
  metallic = saturate(metallic);
  roughness = saturate(roughness);
  ModelPbr m;
  m.surface.diffuse = base * (1.0 - metallic);
  m.surface.specular = mix(vec3(0.04), base, metallic); // per-channel F0
  m.surface.f0 = 1.0;                                   // unused under MODEL_PBR
  m.surface.ax = max(roughness * roughness, MIN_ALPHA);
  m.surface.ay = m.surface.ax;
  m.surface.rotation2 = vec2(1.0, 0.0);
  m.surface.normalTangent = vec3(0.0, 0.0, 1.0);
#ifdef MODEL_NORMALMAP
  vec3 nt = texture(modelNormalMap, modelUv(uv0, uv1, modelNormalMapChannel, modelNormalMapTransform)).xyz * 2.0 - 1.0;
  m.surface.normalTangent = vec3(nt.xy * vec2(modelPbrFactors.z, modelPbrFactors.z * modelNormalYSign), nt.z);
#endif
  m.occlusion = 1.0;
#ifdef MODEL_AOMAP
  float ao = texture(modelAoMap, modelUv(uv0, uv1, modelAoMapChannel, modelAoMapTransform)).r;
  m.occlusion = 1.0 + modelPbrFactors.w * (ao - 1.0);
#endif
  m.sheen = modelSheenFactor;
#ifdef MODEL_SHEENCOLORMAP
  m.sheen.rgb *= texture(modelSheenColorMap, modelUv(uv0, uv1, modelSheenColorMapChannel, modelSheenColorMapTransform)).rgb;
#endif
#ifdef MODEL_SHEENROUGHNESSMAP
  m.sheen.a *= texture(modelSheenRoughnessMap, modelUv(uv0, uv1, modelSheenRoughnessMapChannel, modelSheenRoughnessMapTransform)).a;
#endif
  return m;
}
#endif
