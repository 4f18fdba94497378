// Diffuse term of paper eq. 3.
#include <common>

// Lambert 1760: f_d = rho_d / pi.
vec3 Fd_Lambert(vec3 diffuseLinear) {
  return diffuseLinear / PI;
}
