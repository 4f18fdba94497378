// Cloth sheen lobe added to the paper's f = f_d + f_s (issue 18): the Charlie distribution (Estevez
// and Kulla 2017) with the Neubelt and Pettineo 2013 visibility, and the base lobes scaled by the
// energy the sheen reflects towards the viewer (Filament's sheen scaling, 1 - max3(c) E(NoV)).
// Mirrored by src/render/sheenReference.ts (which also makes the albedo table); one term per function.
// Everything that depends only on the viewer is computed once per fragment (SheenView), so a light
// adds one pow (the distribution) and a few multiplies.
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

// Neubelt and Pettineo 2013, "Crafting a Next-Gen Material Pipeline for The Order: 1886": the cloth
// visibility V = 1 / (4 (NoL + NoV - NoL NoV)), clamped to 1 as Filament and three.js do.
float V_Neubelt(float NoV, float NoL) {
  return saturate(1.0 / (4.0 * max(NoL + NoV - NoL * NoV, 1e-4)));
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

// The sheen as seen from o: its colour and alpha, its albedo towards o and the scaling of the base lobes.
struct SheenView { vec3 colour; float alpha; float NoV; float Ev; float scale; };

// Filament's sheen scaling: the base lobes lose the energy the sheen layer reflects towards o,
// scale = 1 - max3(c) E(NoV); a white Lambertian base under a white sheen then reflects exactly what it receives.
SheenView sheenView(vec4 sheen, vec3 o, vec3 n) {
  SheenView v;
  v.colour = sheen.rgb;
  v.alpha = sheenAlpha(sheen.a);
  v.NoV = dot(n, o);
#ifdef USE_SHEEN
  v.Ev = E_Sheen(saturate(v.NoV), sheen.a);
  v.scale = max(0.0, 1.0 - maxComponent(sheen.rgb) * v.Ev);
#else
  v.Ev = 0.0;
  v.scale = 1.0;
#endif
  return v;
}

// f_sheen = c D V (linear RGB), 0 below the horizon of light or viewer.
vec3 sheenLobe(SheenView v, vec3 i, vec3 o, vec3 n) {
  float NoI = dot(n, i);
  if (NoI <= 0.0 || v.NoV <= 0.0) return vec3(0.0);
  vec3 h = normalizeOr(i + o, n);
  return v.colour * (D_Charlie(v.alpha, saturate(dot(n, h))) * V_Neubelt(v.NoV, NoI));
}

// The sheen layer over a base BRDF value f for one light: f scaled, plus the sheen lobe.
// Without USE_SHEEN (an object with no sheen anywhere) the layer compiles away: today's shader exactly.
vec3 withSheen(vec3 f, SheenView v, vec3 i, vec3 o, vec3 n) {
#ifndef USE_SHEEN
  return f;
#endif
  if (maxComponent(v.colour) <= 0.0) return f;
  return f * v.scale + sheenLobe(v, i, o, n);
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
