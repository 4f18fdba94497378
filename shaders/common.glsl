// Constants and small helpers every chunk may use. The two guards equal MIN_ALPHA and MIN_COS in
// src/render/brdfReference.ts, so GPU and CPU clamp at the same place.
#define PI 3.14159265358979
#define MIN_ALPHA 0.002
#define MIN_COS 1e-4

float saturate(float x) { return clamp(x, 0.0, 1.0); }
vec3 saturate(vec3 x) { return clamp(x, 0.0, 1.0); }

// A zero vector (degenerate UVs, a tangent parallel to the normal) takes the fallback instead of NaN.
vec3 normalizeOr(vec3 v, vec3 fallback) {
  float l2 = dot(v, v);
  return l2 < 1e-24 ? fallback : v * inversesqrt(l2);
}

vec3 anyPerpendicular(vec3 n) {
  vec3 a = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0);
  return normalizeOr(a - dot(a, n) * n, vec3(0.0, 0.0, 1.0));
}
