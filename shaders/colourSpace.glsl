// Colour management in the shader: the sRGB transfer curve (IEC 61966-2-1), linear sRGB <-> XYZ
// with the standard's 4-decimal matrix and its float64 inverse (as src/colour), XYZ <-> CIELAB (D65).

vec3 srgbEncode(vec3 linear) {
  vec3 lo = 12.92 * linear;
  vec3 hi = 1.055 * pow(max(linear, vec3(0.0031308)), vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, vec3(lessThanEqual(linear, vec3(0.0031308))));
}

vec3 srgbDecode(vec3 encoded) {
  vec3 lo = encoded / 12.92;
  vec3 hi = pow((max(encoded, vec3(0.04045)) + 0.055) / 1.055, vec3(2.4));
  return mix(hi, lo, vec3(lessThanEqual(encoded, vec3(0.04045))));
}

// Column-major: the columns of SRGB_TO_XYZ_MATRIX in src/colour/constants.ts (Y = 1 scale).
const mat3 LINEAR_SRGB_TO_XYZ = mat3(
  0.4124, 0.2126, 0.0193,
  0.3576, 0.7152, 0.1192,
  0.1805, 0.0722, 0.9505);
const mat3 XYZ_TO_LINEAR_SRGB = mat3(
  3.240625477, -0.9689307147, 0.05571012045,
  -1.537207972, 1.875756061, -0.2040210506,
  -0.4986285987, 0.04151752384, 1.056995942);
// D65 from xy (0.3127, 0.3290), Y = 1, as WHITE_D65_XYZ / 100.
const vec3 WHITE_D65_XYZ = vec3(0.9504559271, 1.0, 1.089057751);
const float LAB_EPSILON = 216.0 / 24389.0;
const float LAB_KAPPA = 24389.0 / 27.0;

float labF(float t) {
  return t > LAB_EPSILON ? pow(t, 1.0 / 3.0) : (LAB_KAPPA * t + 16.0) / 116.0;
}

vec3 xyzToLab(vec3 xyz) {
  vec3 r = xyz / WHITE_D65_XYZ;
  float fx = labF(r.x);
  float fy = labF(r.y);
  float fz = labF(r.z);
  return vec3(116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz));
}

vec3 labToXyz(vec3 lab) {
  float fy = (lab.x + 16.0) / 116.0;
  float fx = fy + lab.y / 500.0;
  float fz = fy - lab.z / 200.0;
  float fx3 = fx * fx * fx;
  float fz3 = fz * fz * fz;
  float xr = fx3 > LAB_EPSILON ? fx3 : (116.0 * fx - 16.0) / LAB_KAPPA;
  float yr = lab.x > LAB_KAPPA * LAB_EPSILON ? fy * fy * fy : lab.x / LAB_KAPPA;
  float zr = fz3 > LAB_EPSILON ? fz3 : (116.0 * fz - 16.0) / LAB_KAPPA;
  return vec3(xr, yr, zr) * WHITE_D65_XYZ;
}

vec3 linearSrgbToLab(vec3 rgb) { return xyzToLab(LINEAR_SRGB_TO_XYZ * rgb); }
vec3 labToLinearSrgb(vec3 lab) { return XYZ_TO_LINEAR_SRGB * labToXyz(lab); }
