// The 13 SVBRDF channels of a mockup, unpacked from its 4 maps (docs/object-format.md), and the
// fibre defaults used for texels outside every region (the scan itself measures only colour).
// Each map is a texture array, one layer per mockup, so 4 regions cost 4 samplers, not 16.
// Mirrored by decodeRoughnessTexel / toksvigAlpha in src/render/brdfReference.ts.
#include <segmentation>

uniform highp sampler2DArray mockupDiffuseMap;   // sRGB RGB (decoded by the GPU, SRGB8_ALPHA8; a linear map is sRGB-encoded when packed)
uniform highp sampler2DArray mockupNormalMap;    // linear XYZ, tangent space, 0.5 n + 0.5
uniform highp sampler2DArray mockupSpecularMap;  // RGB specular (sRGB-decoded when declared srgb), A = F0 (linear)
uniform highp sampler2DArray mockupRoughnessMap; // linear R = ax, G = ay, then B = rotation 0..1 (angle) or B, A = 0.5 + 0.5 (cos 2θ, sin 2θ) (doubled angle)

// Per region slot: mockup layer (-1 = none), UV repeat for physical size, rotation range in degrees
// (angle encoding only), rotation encoding (0 angle, 1 doubled angle).
uniform int regionMockupLayer[MAX_REGIONS];
uniform vec2 regionUvRepeat[MAX_REGIONS];
uniform vec2 regionRotationRangeDeg[MAX_REGIONS];
uniform int regionRotationEncoding[MAX_REGIONS];
// Issue 14: the region's RGB albedo relit for the key light (relightMatrix), identity by default.
uniform mat3 regionAlbedoMatrix[MAX_REGIONS];

uniform vec3 fibreSpecular;  // linear RGB
uniform float fibreF0;
uniform vec3 fibreRoughness; // ax, ay, rotation in radians

// 8-bit normals at mip level 0 are unit only to about 1/128; only a shortfall beyond that is
// read as the spread of normals a filtered texel averages (Toksvig).
#define NORMAL_LENGTH_SLACK 0.0078125

struct Surface {
  vec3 diffuse;       // rho_d, linear
  vec3 specular;      // rho_s, linear
  float f0;
  float ax;
  float ay;
  // The anisotropy axis as a doubled-angle vector (cos 2θ, sin 2θ): an axis at θ and θ + 180° is the
  // same axis, so blends (region edges, filtering) average axes, not angles.
  vec2 rotation2;
  vec3 normalTangent; // decoded, not normalised
};

vec2 doubledAngle(float rotationRad) {
  return vec2(cos(2.0 * rotationRad), sin(2.0 * rotationRad));
}

// The axis back from a (blended) doubled-angle vector, as (cos, sin) of its angle (rotationFromDoubled
// in brdfReference.ts), by the half-angle formulas instead of atan, cos and sin; a vector of (almost)
// zero length means no preferred axis, and any angle will do:
// theta = atan(v.y, v.x) / 2 lies in [-90, 90] degrees, so cos theta >= 0 and sin theta has the sign
// of v.y. sin theta = sin 2theta / (2 cos theta) where cos theta is large keeps small angles exact.
vec2 axisFromDoubled(vec2 v) {
  float l2 = dot(v, v);
  if (l2 < 1e-12) return vec2(1.0, 0.0);
  vec2 u = v * inversesqrt(l2);
  float c = sqrt(max(0.5 + 0.5 * u.x, 0.0));
  float s = c > 0.5 ? 0.5 * u.y / c : (u.y < 0.0 ? -1.0 : 1.0) * sqrt(max(0.5 - 0.5 * u.x, 0.0));
  return vec2(c, s);
}

// Toksvig 2005, "Mipmapping Normal Maps": a filtered normal of length r < 1 widens a Blinn-Phong
// lobe of exponent s to s' = s r / (r + s (1 - r)). Through the usual GGX equivalence
// s = 2 / alpha^2 - 2 this is alpha'^2 = 2 / (s' + 2), applied to each anisotropic alpha.
float toksvigAlpha(float alpha, float normalLength) {
  float r = clamp(normalLength + NORMAL_LENGTH_SLACK, 1e-4, 1.0);
  float a = max(alpha, MIN_ALPHA);
  float s = 2.0 / (a * a) - 2.0;
  float sf = s * r / (r + s * (1.0 - r));
  return sqrt(2.0 / (sf + 2.0));
}

Surface fibreSurface(vec3 diffuseLinear) {
  Surface s;
  s.diffuse = diffuseLinear;
  s.specular = fibreSpecular;
  s.f0 = fibreF0;
  s.ax = fibreRoughness.x;
  s.ay = fibreRoughness.y;
  s.rotation2 = doubledAngle(fibreRoughness.z);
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
  vec4 rough = textureGrad(mockupRoughnessMap, c, dx, dy);
  Surface s;
  s.diffuse = textureGrad(mockupDiffuseMap, c, dx, dy).rgb;
  s.specular = spec.rgb;
  s.f0 = spec.a;
  s.normalTangent = textureGrad(mockupNormalMap, c, dx, dy).xyz * 2.0 - 1.0;
  float ax = rough.r;
  float ay = rough.g;
  if (regionRotationEncoding[slot] == 1) {
    // Filtered texels whose axes disagree average to a shorter vector: the lobe there is as much
    // isotropic as the axes disagree (length 0: ax and ay both their mean).
    vec2 v = rough.ba * 2.0 - 1.0;
    float coherence = saturate(length(v));
    float mean = 0.5 * (ax + ay);
    ax = mix(mean, ax, coherence);
    ay = mix(mean, ay, coherence);
    s.rotation2 = v;
  } else {
    vec2 range = regionRotationRangeDeg[slot];
    s.rotation2 = doubledAngle(radians(range.x + rough.b * (range.y - range.x)));
  }
  float normalLength = length(s.normalTangent);
  s.ax = toksvigAlpha(ax, normalLength);
  s.ay = toksvigAlpha(ay, normalLength);
  return s;
}

void accumulateSurface(inout Surface acc, Surface s, float w) {
  acc.diffuse += s.diffuse * w;
  acc.specular += s.specular * w;
  acc.f0 += s.f0 * w;
  acc.ax += s.ax * w;
  acc.ay += s.ay * w;
  acc.rotation2 += s.rotation2 * w;
  acc.normalTangent += s.normalTangent * w;
}

Surface scaledSurface(Surface s, float w) {
  Surface r;
  r.diffuse = s.diffuse * w;
  r.specular = s.specular * w;
  r.f0 = s.f0 * w;
  r.ax = s.ax * w;
  r.ay = s.ay * w;
  r.rotation2 = s.rotation2 * w;
  r.normalTangent = s.normalTangent * w;
  return r;
}
