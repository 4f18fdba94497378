// The 13 SVBRDF channels of a mockup, unpacked from its 4 maps (docs/object-format.md), and the
// fibre defaults used for texels outside every region (the scan itself measures only colour).
// Each map is a texture array, one layer per mockup, so 4 regions cost 4 samplers, not 16.
#include <segmentation>

uniform highp sampler2DArray mockupDiffuseMap;   // sRGB RGB (decoded by the GPU, SRGB8_ALPHA8)
uniform highp sampler2DArray mockupNormalMap;    // linear XYZ, tangent space, 0.5 n + 0.5
uniform highp sampler2DArray mockupSpecularMap;  // RGB specular (sRGB-decoded when declared srgb), A = F0 (linear)
uniform highp sampler2DArray mockupRoughnessMap; // linear R = ax, G = ay, B = rotation 0..1

// Per region slot: mockup layer (-1 = none), UV repeat for physical size, rotation range in degrees.
uniform int regionMockupLayer[MAX_REGIONS];
uniform vec2 regionUvRepeat[MAX_REGIONS];
uniform vec2 regionRotationRangeDeg[MAX_REGIONS];

uniform vec3 fibreSpecular;  // linear RGB
uniform float fibreF0;
uniform vec3 fibreRoughness; // ax, ay, rotation in radians

struct Surface {
  vec3 diffuse;       // rho_d, linear
  vec3 specular;      // rho_s, linear
  float f0;
  float ax;
  float ay;
  float rotationRad;
  vec3 normalTangent; // decoded, not normalised
};

Surface fibreSurface(vec3 diffuseLinear) {
  Surface s;
  s.diffuse = diffuseLinear;
  s.specular = fibreSpecular;
  s.f0 = fibreF0;
  s.ax = fibreRoughness.x;
  s.ay = fibreRoughness.y;
  s.rotationRad = fibreRoughness.z;
  s.normalTangent = vec3(0.0, 0.0, 1.0);
  return s;
}

// uvDx, uvDy: derivatives of the atlas UV, taken outside any branch (textureGrad needs them).
Surface mockupSurface(vec2 uv, vec2 uvDx, vec2 uvDy, int slot) {
  vec2 repeat = regionUvRepeat[slot];
  vec3 c = vec3(uv * repeat, float(regionMockupLayer[slot]));
  vec2 dx = uvDx * repeat;
  vec2 dy = uvDy * repeat;
  vec4 spec = textureGrad(mockupSpecularMap, c, dx, dy);
  vec3 rough = textureGrad(mockupRoughnessMap, c, dx, dy).rgb;
  vec2 range = regionRotationRangeDeg[slot];
  Surface s;
  s.diffuse = textureGrad(mockupDiffuseMap, c, dx, dy).rgb;
  s.specular = spec.rgb;
  s.f0 = spec.a;
  s.ax = rough.r;
  s.ay = rough.g;
  s.rotationRad = radians(range.x + rough.b * (range.y - range.x));
  s.normalTangent = textureGrad(mockupNormalMap, c, dx, dy).xyz * 2.0 - 1.0;
  return s;
}

void accumulateSurface(inout Surface acc, Surface s, float w) {
  acc.diffuse += s.diffuse * w;
  acc.specular += s.specular * w;
  acc.f0 += s.f0 * w;
  acc.ax += s.ax * w;
  acc.ay += s.ay * w;
  acc.rotationRad += s.rotationRad * w;
  acc.normalTangent += s.normalTangent * w;
}

Surface scaledSurface(Surface s, float w) {
  Surface r;
  r.diffuse = s.diffuse * w;
  r.specular = s.specular * w;
  r.f0 = s.f0 * w;
  r.ax = s.ax * w;
  r.ay = s.ay * w;
  r.rotationRad = s.rotationRad * w;
  r.normalTangent = s.normalTangent * w;
  return r;
}
