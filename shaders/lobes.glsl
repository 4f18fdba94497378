// The two lobes of f = f_d + f_s (paper eqs. 2-4), composed in one place.
#include <common>
#include <distribution>
#include <geometry>
#include <fresnel>
#include <diffuse>

// Cook and Torrance 1982: f_s = rho_s F G D / (4 |i.n| |o.n|), anisotropy frame (t, b, n).
vec3 specularLobe(vec3 specularLinear, float f0, float ax, float ay, vec3 i, vec3 o, vec3 n, vec3 t, vec3 b) {
  ax = max(ax, MIN_ALPHA);
  ay = max(ay, MIN_ALPHA);
  vec3 h = normalizeOr(i + o, n);
  float NoI = dot(n, i);
  float NoO = dot(n, o);
  float D = D_GGX_Anisotropic(dot(h, t), dot(h, b), dot(h, n), ax, ay);
  float G = G_Smith_Separable(i, o, t, b, n, ax, ay);
  float F = F_Schlick(f0, dot(i, h));
  return specularLinear * (F * G * D / (4.0 * max(abs(NoI), MIN_COS) * max(abs(NoO), MIN_COS)));
}

// Lambert 1760.
vec3 diffuseLobe(vec3 diffuseLinear) {
  return Fd_Lambert(diffuseLinear);
}
