// Linear sRGB ↔ CIE XYZ (Y = 100 scale) with the IEC 61966-2-1 matrix. The XYZ → RGB direction
// uses the float64 inverse of the standard's 4-decimal matrix (not the standard's separately
// rounded inverse), so linearSrgbToXyz(xyzToLinearSrgb(v)) returns v to rounding error.
import { SRGB_TO_XYZ_MATRIX } from './constants';
import { mat3Invert, mat3MulVec3 } from './mat3';
import type { Vec3, Vec3Like } from './vec3';

/** XYZ (Y = 1 scale) → linear sRGB, the exact inverse of SRGB_TO_XYZ_MATRIX, row-major. */
export const XYZ_TO_SRGB_MATRIX = Object.freeze(mat3Invert(SRGB_TO_XYZ_MATRIX));

/** Linear sRGB (white = 1) → XYZ with Y = 100 for white. */
export function linearSrgbToXyz(rgb: Vec3Like): Vec3 {
  const v = mat3MulVec3(SRGB_TO_XYZ_MATRIX, rgb);
  return [v[0] * 100, v[1] * 100, v[2] * 100];
}

/** XYZ (Y = 100 scale) → linear sRGB, unclipped (out-of-gamut colours give values < 0 or > 1). */
export function xyzToLinearSrgb(xyz: Vec3Like): Vec3 {
  return mat3MulVec3(XYZ_TO_SRGB_MATRIX, [xyz[0] / 100, xyz[1] / 100, xyz[2] / 100]);
}
