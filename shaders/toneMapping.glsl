// Output stage: exposure, optional tone mapping, then the sRGB encode (colourSpace chunk).
// TONE_MAPPING 0 = none (clip), 1 = Khronos PBR Neutral. Mirrors outputSrgb8() in brdfReference.ts.
#include <colourSpace>

// Khronos 2024, "PBR Neutral" tone mapper (reference GLSL of the Khronos PBR Neutral specification).
vec3 toneMapPbrNeutral(vec3 colour) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(colour.r, min(colour.g, colour.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  colour -= offset;
  float peak = max(colour.r, max(colour.g, colour.b));
  if (peak < startCompression) return colour;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  colour *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(colour, vec3(newPeak), g);
}

vec3 outputSrgb(vec3 radianceLinear, float exposure) {
  vec3 c = radianceLinear * exposure;
#if TONE_MAPPING == 1
  c = toneMapPbrNeutral(c);
#endif
  return srgbEncode(saturate(c));
}
