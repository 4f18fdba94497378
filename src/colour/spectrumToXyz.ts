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
  const grid = SPECTRAL_GRID_NM;
  let X = 0, Y = 0, Z = 0;
  let j = 0;
  for (let i = 0; i < SPECTRAL_GRID_LENGTH; i++) {
    const w = grid[i];
    let r: number;
    if (w <= first) r = values[0];
    else if (w >= last) r = values[n - 1];
    else {
      while (wavelengthsNm[j + 1] < w) j++;
      const w0 = wavelengthsNm[j];
      r = values[j] + ((values[j + 1] - values[j]) * (w - w0)) / (wavelengthsNm[j + 1] - w0);
    }
    X += r * wx[i];
    Y += r * wy[i];
    Z += r * wz[i];
  }
  return [X, Y, Z];
}
