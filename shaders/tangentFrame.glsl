// The surface frame: the UV tangent frame (T, B, N) from mesh tangents or screen derivatives, then
// the shading frame (normal map applied, anisotropy axis turned by the rotation channel).
// shadingFrame mirrors shadingFrame() in src/render/brdfReference.ts line for line, except that it takes
// the axis as (cos, sin) of its angle (axisFromDoubled in svbrdf.glsl) instead of the angle: the same
// frame without an atan, a cos and a sin per fragment.
#include <common>

#ifdef USE_TANGENT
// Mikkelsen 2008, "Simulation of Wrinkled Surfaces Revisited" (MikkTSpace mesh tangents, glTF TANGENT);
// w = +-1 is the UV handedness.
mat3 tangentFrame(vec3 N, vec4 tangentWorld) {
  vec3 T = normalizeOr(tangentWorld.xyz - dot(tangentWorld.xyz, N) * N, anyPerpendicular(N));
  vec3 B = cross(N, T) * (tangentWorld.w < 0.0 ? -1.0 : 1.0);
  return mat3(T, B, N);
}
#else
// Schüler 2013, "Normal Mapping Without Precomputed Tangents" (cotangent frame from dFdx/dFdy
// of position and UV). T and B keep their relative lengths: the frame is not orthonormalised.
mat3 tangentFrame(vec3 N, vec3 positionWorld, vec2 uv) {
  vec3 dp1 = dFdx(positionWorld);
  vec3 dp2 = dFdy(positionWorld);
  vec2 duv1 = dFdx(uv);
  vec2 duv2 = dFdy(uv);
  vec3 dp2perp = cross(dp2, N);
  vec3 dp1perp = cross(N, dp1);
  vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
  float m = max(dot(T, T), dot(B, B));
  if (m < 1e-30) {
    // No UV variation across the pixel: any frame will do, the maps are constant here.
    T = anyPerpendicular(N);
    return mat3(T, cross(N, T), N);
  }
  float invmax = inversesqrt(m);
  return mat3(T * invmax, B * invmax, N);
}
#endif

struct ShadingFrame {
  vec3 n;
  vec3 t;
  vec3 b;
};

// normalTangent: decoded tangent-space normal (2 c - 1); axis: (cos, sin) of the anisotropy axis angle from T towards B.
ShadingFrame shadingFrame(mat3 tbn, vec3 normalTangent, vec2 axis) {
  vec3 T = tbn[0];
  vec3 B = tbn[1];
  vec3 Ng = normalizeOr(tbn[2], vec3(0.0, 0.0, 1.0));
  vec3 n = normalizeOr(T * normalTangent.x + B * normalTangent.y + Ng * normalTangent.z, Ng);
  vec3 t0 = normalizeOr(T - dot(n, T) * n, anyPerpendicular(n));
  vec3 b0 = normalizeOr(B - dot(n, B) * n - dot(t0, B) * t0, cross(n, t0));
  float c = axis.x;
  float s = axis.y;
  ShadingFrame f;
  f.n = n;
  f.t = c * t0 + s * b0;
  f.b = -s * t0 + c * b0;
  return f;
}
