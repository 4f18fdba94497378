// Numeric constants of the standards the colour module follows, in one place so every function
// uses the same white points, CIELAB breakpoints and radiation constant.
import type { Vec3 } from './vec3';

/** Second radiation constant c2 = hc/k in m·K (the value CIE 015 uses with Planck's law). */
export const PLANCK_C2_M_K = 1.4388e-2;

/** CIE 1976 L*a*b* breakpoints, as exact rationals (CIE 015:2004 / Lindbloom). */
export const LAB_EPSILON = 216 / 24389;
export const LAB_KAPPA = 24389 / 27;

/** Standard 2° white chromaticities (CIE 015; D65 as IEC 61966-2-1 uses it). */
export const WHITE_D65_XY = [0.3127, 0.329] as const;
export const WHITE_D50_XY = [0.3457, 0.3585] as const;
export const WHITE_A_XY = [0.44757, 0.40745] as const;
export const WHITE_E_XY = [1 / 3, 1 / 3] as const;

function whiteXyz(xy: readonly [number, number]): Readonly<Vec3> {
  return Object.freeze([(xy[0] / xy[1]) * 100, 100, ((1 - xy[0] - xy[1]) / xy[1]) * 100]) as Readonly<Vec3>;
}

/** White points on the Y = 100 scale, from the chromaticities above. D65 ≈ (95.0456, 100, 108.9058). */
export const WHITE_D65_XYZ = whiteXyz(WHITE_D65_XY);
export const WHITE_D50_XYZ = whiteXyz(WHITE_D50_XY);
export const WHITE_A_XYZ = whiteXyz(WHITE_A_XY);
export const WHITE_E_XYZ: Readonly<Vec3> = Object.freeze([100, 100, 100]) as Readonly<Vec3>;

/** Linear sRGB → XYZ (Y = 1 scale), the 4-decimal matrix of IEC 61966-2-1:1999, row-major. */
export const SRGB_TO_XYZ_MATRIX = Object.freeze([
  0.4124, 0.3576, 0.1805,
  0.2126, 0.7152, 0.0722,
  0.0193, 0.1192, 0.9505,
] as const);

/** Bradford cone-response matrix (Lam 1985, as used by Lindbloom and ICC), row-major. */
export const BRADFORD_MATRIX = Object.freeze([
  0.8951, 0.2664, -0.1614,
  -0.7502, 1.7135, 0.0367,
  0.0389, -0.0685, 1.0296,
] as const);
