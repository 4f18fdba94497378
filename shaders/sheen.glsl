// Cloth sheen lobe added to the paper's f = f_d + f_s (issue 18): Charlie distribution and visibility
// (Estevez and Kulla 2017) and the glTF KHR_materials_sheen albedo scaling of the base lobes.
// Mirrored by src/render/sheenReference.ts (which also makes the albedo table); one term per function.
#include <common>

// Sheen roughness below this makes the Charlie lobe a spike no 8-bit output resolves (three.js clamps the same).
#define MIN_SHEEN_ROUGHNESS 0.07

uniform vec4 fibreSheen;                 // linear RGB sheen colour, perceptual sheen roughness (outside every region)
uniform vec4 regionSheen[MAX_REGIONS];   // per region slot, same packing

float sheenAlpha(float roughness) {
  float r = clamp(roughness, MIN_SHEEN_ROUGHNESS, 1.0);
  return r * r;
}

// Estevez and Kulla 2017, "Production Friendly Microfacet Sheen BRDF": D = (2 + 1/a) sin^(1/a)(theta_h) / 2 pi.
float D_Charlie(float alpha, float NoH) {
  float invAlpha = 1.0 / alpha;
  float sin2h = max(1.0 - NoH * NoH, 0.0078125); // 2^-7: keeps pow() finite at NoH = 1
  return (2.0 + invAlpha) * pow(sin2h, invAlpha * 0.5) / (2.0 * PI);
}

// Their fitted exponent of Lambda, interpolated on (1 - alpha)^2.
float charlieL(float x, float alpha) {
  float q = (1.0 - alpha) * (1.0 - alpha);
  float a = mix(21.5473, 25.3245, q);
  float b = mix(3.82987, 3.32435, q);
  float c = mix(0.19823, 0.16801, q);
  float d = mix(-1.9776, -1.27393, q);
  float e = mix(-4.32054, -4.85967, q);
  return a / (1.0 + b * pow(x, c)) + d * x + e;
}

float Lambda_Charlie(float cosTheta, float alpha) {
  return cosTheta < 0.5 ? exp(charlieL(cosTheta, alpha)) : exp(2.0 * charlieL(0.5, alpha) - charlieL(1.0 - cosTheta, alpha));
}

// Visibility V = G / (4 NoV NoL), Smith with their Lambda (no terminator softening).
float V_Charlie(float NoV, float NoL, float alpha) {
  return 1.0 / ((1.0 + Lambda_Charlie(NoV, alpha) + Lambda_Charlie(NoL, alpha)) * (4.0 * max(NoV, MIN_COS) * max(NoL, MIN_COS)));
}

// The lobe's directional albedo, 16 cosines by 8 roughnesses, integrated on the CPU (sheenReference.ts)
// and injected as the define SHEEN_E_TABLE so both evaluations read the same numbers.
const float SHEEN_E[] = SHEEN_E_TABLE;

// Directional albedo E(mu): bilinear in SHEEN_E.
float E_Sheen(float NoV, float roughness) {
  float x = saturate(NoV) * 15.0;
  float y = (clamp(roughness, MIN_SHEEN_ROUGHNESS, 1.0) - MIN_SHEEN_ROUGHNESS) / (1.0 - MIN_SHEEN_ROUGHNESS) * 7.0;
  int i0 = min(int(x), 14);
  int j0 = min(int(y), 6);
  float fx = x - float(i0);
  float fy = y - float(j0);
  int o = i0 * 8 + j0;
  float a = mix(SHEEN_E[o], SHEEN_E[o + 8], fx);
  float b = mix(SHEEN_E[o + 1], SHEEN_E[o + 9], fx);
  return mix(a, b, fy);
}

float maxComponent(vec3 c) { return max(c.r, max(c.g, c.b)); }

// KHR_materials_sheen: the base lobes lose the energy the sheen layer reflects,
// scale = min(1 - max3(c) E(NoV), 1 - max3(c) E(NoL)).
float sheenAlbedoScaling(vec4 sheen, float NoV, float NoL) {
  float m = maxComponent(sheen.rgb);
  return max(0.0, min(1.0 - m * E_Sheen(NoV, sheen.a), 1.0 - m * E_Sheen(NoL, sheen.a)));
}

// f_sheen = c D V (linear RGB), 0 below the horizon of light or viewer.
vec3 sheenLobe(vec4 sheen, vec3 i, vec3 o, vec3 n) {
  float NoI = dot(n, i);
  float NoO = dot(n, o);
  if (NoI <= 0.0 || NoO <= 0.0) return vec3(0.0);
  float alpha = sheenAlpha(sheen.a);
  vec3 h = normalizeOr(i + o, n);
  return sheen.rgb * (D_Charlie(alpha, saturate(dot(n, h))) * V_Charlie(NoO, NoI, alpha));
}

// The sheen layer over a base BRDF value f for one light: f scaled by the albedo scaling, plus the sheen lobe.
// Without USE_SHEEN (an object with no sheen anywhere) the layer compiles away: today's shader exactly.
vec3 withSheen(vec3 f, vec4 sheen, vec3 i, vec3 o, vec3 n) {
#ifndef USE_SHEEN
  return f;
#endif
  if (maxComponent(sheen.rgb) <= 0.0) return f;
  return f * sheenAlbedoScaling(sheen, saturate(dot(n, o)), saturate(dot(n, i))) + sheenLobe(sheen, i, o, n);
}

// The surface's sheen: the fibre default outside the regions, region slots blended by their weights.
vec4 sheenAt(vec4 weights) {
#ifndef USE_SHEEN
  return vec4(0.0, 0.0, 0.0, 0.5);
#endif
  float wSum = weights.x + weights.y + weights.z + weights.w;
  vec4 s = fibreSheen * (1.0 - wSum);
  for (int k = 0; k < MAX_REGIONS; k++) s += regionSheen[k] * weights[k];
  return s;
}
