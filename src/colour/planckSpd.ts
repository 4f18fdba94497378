// Blackbody (Planckian) relative spectral power, Planck's law with c2 = 1.4388e-2 m·K, normalised to
// 100 at 560 nm like the CIE tables. Evaluated in a form that neither overflows at low temperatures
// nor loses precision at high ones.
import { PLANCK_C2_M_K } from './constants';

function assertKelvin(kelvin: number): void {
  if (!(kelvin > 0) || !Number.isFinite(kelvin)) {
    throw new RangeError(`planckSpd: temperature must be a finite number of kelvin > 0, got ${kelvin}`);
  }
}

function planckRelative(kelvin: number, nm: number): number {
  // 100·(560/λ)^5 · (e^a560 − 1)/(e^aλ − 1) with a = c2/(λT), rewritten as
  // e^(a560 − aλ) · expm1(−a560)/expm1(−aλ) so huge exponents cancel before they overflow.
  const a = PLANCK_C2_M_K / (nm * 1e-9 * kelvin);
  const a560 = PLANCK_C2_M_K / (560e-9 * kelvin);
  const ratio = Math.exp(a560 - a) * (Math.expm1(-a560) / Math.expm1(-a));
  return 100 * Math.pow(560 / nm, 5) * ratio;
}

/** Relative SPD of a blackbody at `kelvin`, at each wavelength in nm (100 at 560 nm). */
export function planckSpd(kelvin: number, wavelengthsNm: ArrayLike<number>): Float64Array;
export function planckSpd(kelvin: number, wavelengthNm: number): number;
export function planckSpd(kelvin: number, wavelengthsNm: ArrayLike<number> | number): Float64Array | number {
  assertKelvin(kelvin);
  if (typeof wavelengthsNm === 'number') return planckRelative(kelvin, wavelengthsNm);
  const out = new Float64Array(wavelengthsNm.length);
  for (let i = 0; i < out.length; i++) out[i] = planckRelative(kelvin, wavelengthsNm[i]);
  return out;
}
