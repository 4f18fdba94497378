// The integration grid every colorimetric sum in this module uses (1 nm, 360–780 nm, the CIE 015
// visible range) and the linear resampling onto it, values held at their end samples outside.
export const SPECTRAL_GRID_START_NM = 360;
export const SPECTRAL_GRID_END_NM = 780;
export const SPECTRAL_GRID_STEP_NM = 1;
export const SPECTRAL_GRID_LENGTH = SPECTRAL_GRID_END_NM - SPECTRAL_GRID_START_NM + 1;

/** 360, 361, …, 780 nm. Shared and read-only by convention; copy before changing. */
export const SPECTRAL_GRID_NM: Float64Array = (() => {
  const grid = new Float64Array(SPECTRAL_GRID_LENGTH);
  for (let i = 0; i < grid.length; i++) grid[i] = SPECTRAL_GRID_START_NM + i * SPECTRAL_GRID_STEP_NM;
  return grid;
})();

/** Throws a RangeError unless wavelengths and values are equally long, finite and strictly ascending. */
export function assertSampledSpectrum(what: string, wavelengthsNm: ArrayLike<number>, values: ArrayLike<number>): void {
  const n = wavelengthsNm.length;
  if (n === 0) throw new RangeError(`${what}: no samples`);
  if (values.length !== n) {
    throw new RangeError(`${what}: ${n} wavelengths but ${values.length} values`);
  }
  for (let i = 0; i < n; i++) {
    const w = wavelengthsNm[i];
    if (!Number.isFinite(w) || !Number.isFinite(values[i])) {
      throw new RangeError(`${what}: sample ${i} is not finite (wavelength ${w} nm, value ${values[i]})`);
    }
    if (i > 0 && !(w > wavelengthsNm[i - 1])) {
      throw new RangeError(`${what}: wavelengths must be strictly ascending (${wavelengthsNm[i - 1]} then ${w} nm)`);
    }
  }
}

/**
 * Linear interpolation of (wavelengthsNm, values) at the ascending targetNm, held at the first/last
 * value outside the samples. Writes into out (which may be any length ≥ targetNm.length) and returns it.
 */
export function resampleLinearHeld<T extends { [index: number]: number }>(
  wavelengthsNm: ArrayLike<number>,
  values: ArrayLike<number>,
  targetNm: ArrayLike<number>,
  out: T,
): T {
  const n = wavelengthsNm.length;
  const first = wavelengthsNm[0];
  const last = wavelengthsNm[n - 1];
  let j = 0;
  for (let i = 0; i < targetNm.length; i++) {
    const w = targetNm[i];
    if (w <= first) out[i] = values[0];
    else if (w >= last) out[i] = values[n - 1];
    else {
      while (wavelengthsNm[j + 1] < w) j++;
      const w0 = wavelengthsNm[j];
      const t = (w - w0) / (wavelengthsNm[j + 1] - w0);
      out[i] = values[j] + (values[j + 1] - values[j]) * t;
    }
  }
  return out;
}

/** Linear interpolation at one wavelength, held at the ends (for unsorted or scalar lookups). */
export function interpolateLinearHeldAt(wavelengthsNm: ArrayLike<number>, values: ArrayLike<number>, nm: number): number {
  const n = wavelengthsNm.length;
  if (nm <= wavelengthsNm[0]) return values[0];
  if (nm >= wavelengthsNm[n - 1]) return values[n - 1];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (wavelengthsNm[mid] <= nm) lo = mid;
    else hi = mid;
  }
  const t = (nm - wavelengthsNm[lo]) / (wavelengthsNm[hi] - wavelengthsNm[lo]);
  return values[lo] + (values[hi] - values[lo]) * t;
}
