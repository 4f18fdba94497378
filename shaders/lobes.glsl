// The two lobes of f = f_d + f_s (paper eqs. 2-4), composed in one place.
#include <common>
#include <distribution>
#include <geometry>
#include <fresnel>
#include <diffuse>

// The chi+ terms of Heitz 2014 ("Understanding the Masking-Shadowing Function", eqs. 25, 43): D
// carries chi+(h.n) and each G1(w, h) carries chi+(w.h / w.n), so the lobe is 0 when the viewer or
// the light is below the shading normal or the half vector is: no specular from back-facing
// microfacets (a normal map can tilt n away from a viewer the geometric normal still faces).
// Cook and Torrance 1982: f_s = rho_s F G D / (4 |i.n| |o.n|), anisotropy frame (t, b, n).
vec3 specularLobe(vec3 specularLinear, float f0, float ax, float ay, vec3 i, vec3 o, vec3 n, vec3 t, vec3 b) {
  ax = max(ax, MIN_ALPHA);
  ay = max(ay, MIN_ALPHA);
  vec3 h = normalizeOr(i + o, n);
  float NoI = dot(n, i);
  float NoO = dot(n, o);
  float NoH = dot(n, h);
  if (NoI <= 0.0 || NoO <= 0.0 || NoH <= 0.0 || dot(i, h) <= 0.0 || dot(o, h) <= 0.0) return vec3(0.0);
  float D = D_GGX_Anisotropic(dot(h, t), dot(h, b), NoH, ax, ay);
  float G = G_Smith_Separable(i, o, t, b, n, ax, ay);
#ifdef MODEL_PBR
  // The model's own glTF material (modelPbr.glsl): rho_s = 1 and a per-channel F0 in specularLinear.
  float m = 1.0 - saturate(dot(i, h));
  float m5 = m * m * m * m * m;
  vec3 F = specularLinear + (1.0 - specularLinear) * m5;
  return F * (G * D / (4.0 * max(NoI, MIN_COS) * max(NoO, MIN_COS)));
#else
  float F = F_Schlick(f0, dot(i, h));
  return specularLinear * (F * G * D / (4.0 * max(NoI, MIN_COS) * max(NoO, MIN_COS)));
#endif
}

// Lambert 1760.
vec3 diffuseLobe(vec3 diffuseLinear) {
  return Fd_Lambert(diffuseLinear);
}
