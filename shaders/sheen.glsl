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

// Their fitted exponent of Lambda, L(x) = a / (1 + b x^c) + d x + e, its five coefficients
// interpolated on (1 - alpha)^2: computed once per lobe evaluation, shared by both directions.
struct CharlieFit { float a; float b; float c; float d; float e; float l05; };

float charlieL(CharlieFit f, float x) {
  return f.a / (1.0 + f.b * pow(x, f.c)) + f.d * x + f.e;
}

CharlieFit charlieFit(float alpha) {
  float q = (1.0 - alpha) * (1.0 - alpha);
  CharlieFit f = CharlieFit(mix(21.5473, 25.3245, q), mix(3.82987, 3.32435, q), mix(0.19823, 0.16801, q), mix(-1.9776, -1.27393, q), mix(-4.32054, -4.85967, q), 0.0);
  f.l05 = charlieL(f, 0.5);
  return f;
}

// Lambda = exp(L(cos)) below 0.5, exp(2 L(0.5) - L(1 - cos)) above: one L either way (a select, not
// both sides evaluated, which SwiftShader's lanes would otherwise do).
float Lambda_Charlie(CharlieFit f, float cosTheta) {
  bool low = cosTheta < 0.5;
  float l = charlieL(f, low ? cosTheta : 1.0 - cosTheta);
  return exp(low ? l : 2.0 * f.l05 - l);
}

// Visibility V = G / (4 NoV NoL), Smith with their Lambda (no terminator softening).
float V_Charlie(float NoV, float NoL, float alpha) {
  CharlieFit f = charlieFit(alpha);
  return 1.0 / ((1.0 + Lambda_Charlie(f, NoV) + Lambda_Charlie(f, NoL)) * (4.0 * max(NoV, MIN_COS) * max(NoL, MIN_COS)));
}

// The lobe's directional albedo, 16 cosines by 8 roughnesses, integrated on the CPU (sheenReference.ts)
// and set as a uniform so both evaluations read the same numbers; entry o is [o >> 2][o & 3]. Not a
// `const float[128]`: indexed per fragment, SwiftShader copies a constant array at every call.
uniform vec4 sheenAlbedoTable[32];
float sheenE(int o) { return sheenAlbedoTable[o >> 2][o & 3]; }

// Directional albedo E(mu): bilinear in the table.
float E_Sheen(float NoV, float roughness) {
  float x = saturate(NoV) * 15.0;
  float y = (clamp(roughness, MIN_SHEEN_ROUGHNESS, 1.0) - MIN_SHEEN_ROUGHNESS) / (1.0 - MIN_SHEEN_ROUGHNESS) * 7.0;
  int i0 = min(int(x), 14);
  int j0 = min(int(y), 6);
  float fx = x - float(i0);
  float fy = y - float(j0);
  int o = i0 * 8 + j0;
  float a = mix(sheenE(o), sheenE(o + 8), fx);
  float b = mix(sheenE(o + 1), sheenE(o + 9), fx);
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
#if FUGITIVE_MODE == 0 && !defined(OVERLAY)
  return fibreSheen; // today's mode has no region weights (surfaceAt leaves them 0): the same value, no loop
#endif
  float wSum = weights.x + weights.y + weights.z + weights.w;
  vec4 s = fibreSheen * (1.0 - wSum);
  for (int k = 0; k < MAX_REGIONS; k++) s += regionSheen[k] * weights[k];
  return s;
}
