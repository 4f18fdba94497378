// CIE 1976 L*a*b* back to XYZ relative to a white: the exact inverse of xyzToLab, using the
// same CIE breakpoints so the round trip is exact to rounding.
import { LAB_EPSILON, LAB_KAPPA, WHITE_D65_XYZ } from './constants';
import type { Vec3, Vec3Like } from './vec3';

/** [L*, a*, b*] → XYZ on the scale of whiteXyz (default white D65, Y = 100). */
export function labToXyz(lab: Vec3Like, whiteXyz: Vec3Like = WHITE_D65_XYZ): Vec3 {
  const L = lab[0];
  const fy = (L + 16) / 116;
  const fx = fy + lab[1] / 500;
  const fz = fy - lab[2] / 200;
  const fx3 = fx * fx * fx;
  const fz3 = fz * fz * fz;
  const xr = fx3 > LAB_EPSILON ? fx3 : (116 * fx - 16) / LAB_KAPPA;
  const yr = L > LAB_KAPPA * LAB_EPSILON ? fy * fy * fy : L / LAB_KAPPA;
  const zr = fz3 > LAB_EPSILON ? fz3 : (116 * fz - 16) / LAB_KAPPA;
  return [xr * whiteXyz[0], yr * whiteXyz[1], zr * whiteXyz[2]];
}
