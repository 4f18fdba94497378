// CIE 1976 L*a*b* from XYZ relative to a white, with the exact CIE breakpoints
// (epsilon = 216/24389, kappa = 24389/27) so the two branches meet without a kink.
import { LAB_EPSILON, LAB_KAPPA, WHITE_D65_XYZ } from './constants';
import type { Vec3, Vec3Like } from './vec3';

function labF(t: number): number {
  return t > LAB_EPSILON ? Math.cbrt(t) : (LAB_KAPPA * t + 16) / 116;
}

/** XYZ and white on the same scale (e.g. Y = 100; default white D65) → [L*, a*, b*]. */
export function xyzToLab(xyz: Vec3Like, whiteXyz: Vec3Like = WHITE_D65_XYZ): Vec3 {
  const fx = labF(xyz[0] / whiteXyz[0]);
  const fy = labF(xyz[1] / whiteXyz[1]);
  const fz = labF(xyz[2] / whiteXyz[2]);
  return [116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)];
}
