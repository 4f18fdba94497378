// Masking-shadowing term G of paper eq. 7: separable Smith, G = G1(i) G1(o).
#include <common>

// Heitz 2014, "Understanding the Masking-Shadowing Function", eq. 86 (anisotropic GGX Lambda).
float Lambda_GGX_Anisotropic(float ToW, float BoW, float NoW, float ax, float ay) {
  float nz2 = max(NoW * NoW, MIN_COS * MIN_COS);
  return (-1.0 + sqrt(1.0 + (ax * ax * ToW * ToW + ay * ay * BoW * BoW) / nz2)) * 0.5;
}

// Smith 1967: G1 = 1 / (1 + Lambda).
float G1_Smith_Anisotropic(float ToW, float BoW, float NoW, float ax, float ay) {
  return 1.0 / (1.0 + Lambda_GGX_Anisotropic(ToW, BoW, NoW, ax, ay));
}

// Smith 1967 separable form (paper eq. 7), not the height-correlated one.
float G_Smith_Separable(vec3 i, vec3 o, vec3 t, vec3 b, vec3 n, float ax, float ay) {
  return G1_Smith_Anisotropic(dot(i, t), dot(i, b), dot(i, n), ax, ay)
       * G1_Smith_Anisotropic(dot(o, t), dot(o, b), dot(o, n), ax, ay);
}
