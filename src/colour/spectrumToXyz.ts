// Reflectance spectrum → CIE XYZ under a chosen light and observer (CIE 015 weighted sum).
//
// Method: on a 1 nm grid over 360–780 nm, the reflectance is linearly interpolated between its
// samples and held at its end values outside them; the illuminant is likewise interpolated from its
// table; X = k·Σ R·S·x̄, Y = k·Σ R·S·ȳ, Z = k·Σ R·S·z̄ with k = 100/Σ S·ȳ on the same grid, so a perfect
// reflector has Y = 100. The S·x̄·k products are cached per light × observer (see spectralWeights),
// so a call costs one pass over the grid and allocates only the result.
import { assertSampledSpectrum, SPECTRAL_GRID_LENGTH, SPECTRAL_GRID_NM } from './spectralGrid';
import { weightTable, type ColorimetryOptions } from './spectralWeights';
import type { Vec3 } from './vec3';

/** XYZ (Y = 100 for a perfect reflector) of reflectance factors `values` (0..1) sampled at `wavelengthsNm`. */
export function spectrumToXyz(
  wavelengthsNm: ArrayLike<number>,
  values: ArrayLike<number>,
  options: ColorimetryOptions = {},
): Vec3 {
  assertSampledSpectrum('spectrumToXyz', wavelengthsNm, values);
  const { wx, wy, wz } = weightTable(options, 'spectrumToXyz');
  const n = wavelengthsNm.length;
  const first = wavelengthsNm[0];
  const last = wavelengthsNm[n - 1];
  // Module constants copied to locals: under tsx/CommonJS interop an imported binding can be a getter.
  const grid = SPECTRAL_GRID_NM;
  const gridLength = SPECTRAL_GRID_LENGTH;
  let X = 0, Y = 0, Z = 0;
  let i = 0;
  // Walk the reflectance segment by segment so each grid point costs one multiply-add, no division.
  for (const r0 = values[0]; i < gridLength && grid[i] <= first; i++) {
    X += r0 * wx[i];
    Y += r0 * wy[i];
    Z += r0 * wz[i];
  }
  for (let j = 0; j < n - 1 && i < gridLength; j++) {
    const w0 = wavelengthsNm[j];
    const w1 = wavelengthsNm[j + 1];
    const v0 = values[j];
    const slope = (values[j + 1] - v0) / (w1 - w0);
    for (; i < gridLength && grid[i] < w1; i++) {
      const r = v0 + slope * (grid[i] - w0);
      X += r * wx[i];
      Y += r * wy[i];
      Z += r * wz[i];
    }
  }
  for (const rN = values[n - 1]; i < gridLength; i++) {
    X += rN * wx[i];
    Y += rN * wy[i];
    Z += rN * wz[i];
  }
  return [X, Y, Z];
}
