// Linear resampling of a spectrum onto another wavelength grid, e.g. a dye endmember measured
// at 1 nm onto the cube's bands. Extrapolation is refused: a reflectance outside the measured
// range is unknown, and a silently flat tail would bias the unmixing.
import { assertWavelengthsIncreasing } from './wavelengthChecks';

/** Targets within this distance (nm) of the source ends count as inside (decimal round-off). */
const ENDPOINT_TOLERANCE_NM = 1e-6;

export function resampleSpectrum(
  wavelengthsNm: ArrayLike<number>,
  values: ArrayLike<number>,
  targetWavelengthsNm: ArrayLike<number>,
): Float64Array {
  const n = wavelengthsNm.length;
  if (values.length !== n) {
    throw new Error(`spectrum has ${n} wavelengths but ${values.length} values`);
  }
  if (n === 0) throw new Error('cannot resample an empty spectrum');
  assertWavelengthsIncreasing(wavelengthsNm, 'wavelength', 'sample');
  const first = wavelengthsNm[0];
  const last = wavelengthsNm[n - 1];
  let targetMin = Infinity;
  let targetMax = -Infinity;
  for (let i = 0; i < targetWavelengthsNm.length; i++) {
    targetMin = Math.min(targetMin, targetWavelengthsNm[i]);
    targetMax = Math.max(targetMax, targetWavelengthsNm[i]);
  }
  if (targetWavelengthsNm.length > 0 && (targetMin < first - ENDPOINT_TOLERANCE_NM || targetMax > last + ENDPOINT_TOLERANCE_NM)) {
    throw new RangeError(
      `endmember spans ${first}-${last} nm but the cube needs ${targetMin}-${targetMax} nm`,
    );
  }

  const out = new Float64Array(targetWavelengthsNm.length);
  let j = 0;
  for (let i = 0; i < out.length; i++) {
    const w = Math.min(Math.max(targetWavelengthsNm[i], first), last);
    // Targets are usually increasing, so the bracket search resumes where it stopped.
    if (j > 0 && wavelengthsNm[j] > w) j = 0;
    while (j < n - 2 && wavelengthsNm[j + 1] < w) j++;
    if (n === 1) {
      out[i] = values[0];
      continue;
    }
    const w0 = wavelengthsNm[j];
    const w1 = wavelengthsNm[j + 1];
    if (w === w0) out[i] = values[j];
    else if (w === w1) out[i] = values[j + 1];
    else {
      const t = (w - w0) / (w1 - w0);
      out[i] = values[j] + t * (values[j + 1] - values[j]);
    }
  }
  return out;
}
