// Normal distribution term D of paper eq. 6.
#include <common>

// Trowbridge and Reitz 1975; Walter et al. 2007 (GGX); anisotropic form Burley 2012.
// h = (ToH, BoH, NoH) in the anisotropy frame; integrates to 1 in projected solid angle.
float D_GGX_Anisotropic(float ToH, float BoH, float NoH, float ax, float ay) {
  float d = ToH * ToH / (ax * ax) + BoH * BoH / (ay * ay) + NoH * NoH;
  return 1.0 / (PI * ax * ay * d * d);
}
