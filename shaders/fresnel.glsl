// Fresnel term F of paper eq. 5.
#include <common>

// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering".
float F_Schlick(float f0, float LoH) {
  float m = 1.0 - saturate(LoH);
  float m2 = m * m;
  return f0 + (1.0 - f0) * m2 * m2 * m;
}
