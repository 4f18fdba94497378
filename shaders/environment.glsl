// The ambient term (issue 18): the hemisphere ambient of lights.glsl and, under USE_ENVIRONMENT, a
// gallery room (three.js RoomEnvironment: its specular prefiltered by PMREMGenerator, a mipmapped cube
// map; its diffuse as spherical harmonics) tinted by the key light's colour. Sheen layers over both
// (the scaling of sheen.glsl). The CPU twin (brdfReference.shadePixel) evaluates the hemisphere part;
// the environment is checked in tests/e2e/sheen.test.ts (calibration, SH against the room) and by eye.
#include <common>
#include <lights>
#include <sheen>
#include <svbrdf>
#include <tangentFrame>

#ifdef USE_ENVIRONMENT
uniform samplerCube envMap;
// The key light's linear-sRGB colour (from its SPD, as the spot's) times the environment intensity.
uniform vec3 environmentColour;
// The room's diffuse light E(n) / pi as nine spherical-harmonic terms, colour and intensity folded in
// (src/render/roomSh.ts, shDiffuseCoefficients): on SwiftShader a polynomial costs less than a cube lookup.
uniform vec3 environmentDiffuseSh[9];

// Ramamoorthi and Hanrahan 2001: irradiance from 9 SH coefficients, a quadratic in the unit normal.
vec3 environmentDiffuse(vec3 n) {
  vec3 r = environmentDiffuseSh[0] + environmentDiffuseSh[1] * n.y + environmentDiffuseSh[2] * n.z + environmentDiffuseSh[3] * n.x;
  r += environmentDiffuseSh[4] * (n.x * n.y) + environmentDiffuseSh[5] * (n.y * n.z) + environmentDiffuseSh[6] * (n.z * n.z);
  r += environmentDiffuseSh[7] * (n.x * n.z) + environmentDiffuseSh[8] * (n.x * n.x - n.y * n.y);
  return max(r, vec3(0.0));
}

// Inverse of PMREMGenerator.lodToRoughness (Filament's perceptualRoughnessToLod); ENVMAP_MAX_LOD is injected.
float roughnessToMip(float roughness) {
  float r = saturate(roughness);
  return ENVMAP_MAX_LOD * r * (2.0 - r);
}

// Prefiltered radiance around the reflection of o about n (three.js getIBLRadiance).
vec3 iblRadiance(vec3 o, vec3 n, float roughness) {
  vec3 r = reflect(-o, n);
  float r2 = roughness * roughness;
  r = normalize(mix(r, n, r2 * r2));
  return environmentColour * textureLod(envMap, r, roughnessToMip(roughness)).rgb;
}

// Filament / three.js anisotropic IBL: the normal bent towards the plane across the smoother axis,
// as far as the lobe is anisotropic, then an isotropic lookup at the smoother roughness.
vec3 iblAnisotropicRadiance(ShadingFrame fr, vec3 o, float ax, float ay) {
  float aMin = max(min(ax, ay), MIN_ALPHA);
  float aMax = max(ax, ay);
  float anisotropy = sqrt(saturate((aMax - aMin) / max(1.0 - aMin, 1e-4)));
  float roughness = sqrt(aMin); // perceptual, three.js convention alpha = roughness^2
  vec3 sharpAxis = ax < ay ? fr.t : fr.b; // the axis the highlight stays sharp along
  vec3 bent = normalizeOr(cross(cross(sharpAxis, o), sharpAxis), fr.n);
  float k = 1.0 - anisotropy * (1.0 - roughness);
  k *= k;
  bent = normalizeOr(mix(bent, fr.n, k * k), fr.n);
  return iblRadiance(o, bent, roughness);
}

// Karis 2014, "Physically Based Shading on Mobile": the split-sum DFG terms (scale, bias) of F0.
vec2 DFGApprox(float NoV, float roughness) {
  const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 r = roughness * c0 + c1;
  float a004 = min(r.x * r.x, exp2(-9.28 * NoV)) * r.x + r.y;
  return vec2(-1.04, 1.04) * a004 + r.zw;
}
#endif

// Issue 15 item 5: the glTF occlusion of a mesh drawn with its own material (modelPbr.glsl), set by
// main before shading; it darkens the ambient and environment terms only, never a direct light.
float surfaceOcclusion = 1.0;

// Ambient and environment light reflected towards o, with the sheen layer over it.
vec3 ambientLight(Surface s, ShadingFrame fr, vec3 o, SheenView sheen) {
  float NoV = saturate(sheen.NoV);
  float w = 0.5 + 0.5 * dot(fr.n, ambientUp);
  vec3 irradiance = mix(ambientGround, ambientSky, w); // uniform radiance: rho_d L for Lambert
  vec3 specular = vec3(0.0);
#ifdef USE_ENVIRONMENT
  // Diffuse from the room's spherical harmonics (as three.js's LightProbe; before, the PMREM's roughest level).
  irradiance += environmentDiffuse(fr.n);
  vec2 fab = DFGApprox(NoV, sqrt(max(sqrt(s.ax * s.ay), MIN_ALPHA)));
#ifdef MODEL_PBR
  specular = (s.specular * fab.x + fab.y) * iblAnisotropicRadiance(fr, o, s.ax, s.ay); // per-channel F0, rho_s = 1
#else
  specular = s.specular * (s.f0 * fab.x + fab.y) * iblAnisotropicRadiance(fr, o, s.ax, s.ay);
#endif
#endif
  irradiance *= surfaceOcclusion;
  specular *= surfaceOcclusion;
  return sheen.scale * (s.diffuse * irradiance + specular) + sheen.colour * sheen.Ev * irradiance;
}
