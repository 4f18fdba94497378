// CIE daylight (D-series) illuminants at any correlated colour temperature (CIE 015:2004 §3.1):
// the daylight-locus chromaticity from the CIE cubic in 1/T, then S = S0 + M1·S1 + M2·S2 with M1, M2
// rounded to 3 decimals as CIE recommends (that is how the tabulated D65 was made, at 6504 K).
import { DAYLIGHT_BASIS } from './data/daylightBasis';
import { interpolateLinearHeldAt } from './spectralGrid';
import type { Vec2 } from './vec3';

export const DAYLIGHT_MIN_KELVIN = 4000;
export const DAYLIGHT_MAX_KELVIN = 25000;

function assertDaylightKelvin(kelvin: number, caller: string): void {
  if (!(kelvin >= DAYLIGHT_MIN_KELVIN && kelvin <= DAYLIGHT_MAX_KELVIN)) {
    throw new RangeError(
      `${caller}: the CIE daylight locus is defined for ${DAYLIGHT_MIN_KELVIN}–${DAYLIGHT_MAX_KELVIN} K, got ${kelvin} K`,
    );
  }
}

/** CIE daylight-locus chromaticity [x, y] at `kelvin` (4000–25000 K, else RangeError). */
export function daylightLocusXy(kelvin: number): Vec2 {
  assertDaylightKelvin(kelvin, 'daylightLocusXy');
  const t = kelvin;
  const x =
    t <= 7000
      ? -4.607e9 / t ** 3 + 2.9678e6 / t ** 2 + 0.09911e3 / t + 0.244063
      : -2.0064e9 / t ** 3 + 1.9018e6 / t ** 2 + 0.24748e3 / t + 0.23704;
  const y = -3 * x * x + 2.87 * x - 0.275;
  return [x, y];
}

function roundTo3(v: number): number {
  // Symmetric rounding (half away from zero); Math.round alone would bias negative M values.
  return Math.sign(v) * Math.round(Math.abs(v) * 1000) / 1000;
}

/** The daylight mixing coefficients [M1, M2] at `kelvin`, rounded to 3 decimals. */
export function daylightCoefficients(kelvin: number): Vec2 {
  const [x, y] = daylightLocusXy(kelvin);
  const m = 0.0241 + 0.2562 * x - 0.7341 * y;
  return [roundTo3((-1.3515 - 1.7703 * x + 5.9114 * y) / m), roundTo3((0.03 - 31.4424 * x + 30.0717 * y) / m)];
}

/**
 * Relative SPD of CIE daylight at the nominal CCT `kelvin` (e.g. 6504 for D65), at each wavelength
 * in nm. S0, S1, S2 are linearly interpolated from their 5 nm table (held at 300/830 nm outside);
 * the result is 100 at 560 nm because S0(560) = 100 and S1(560) = S2(560) = 0.
 */
export function daylightSpd(kelvin: number, wavelengthsNm: ArrayLike<number>): Float64Array {
  assertDaylightKelvin(kelvin, 'daylightSpd');
  const [m1, m2] = daylightCoefficients(kelvin);
  const { wavelengthsNm: basisNm, S0, S1, S2 } = DAYLIGHT_BASIS;
  const out = new Float64Array(wavelengthsNm.length);
  for (let i = 0; i < out.length; i++) {
    const nm = wavelengthsNm[i];
    out[i] =
      interpolateLinearHeldAt(basisNm, S0, nm) +
      m1 * interpolateLinearHeldAt(basisNm, S1, nm) +
      m2 * interpolateLinearHeldAt(basisNm, S2, nm);
  }
  return out;
}
