// Shared checks on a wavelength axis: every spectral quantity here assumes a strictly increasing,
// finite grid, and a file that breaks that is refused with the first offending position.
import { CubeFormatError } from './cubeFormatError';

/** Throws a CubeFormatError naming the first non-finite, duplicate or decreasing wavelength. */
export function assertWavelengthsIncreasing(
  wavelengthsNm: ArrayLike<number>,
  field = 'wavelength',
  where = 'band',
): void {
  for (let i = 0; i < wavelengthsNm.length; i++) {
    const w = wavelengthsNm[i];
    if (!Number.isFinite(w)) {
      throw new CubeFormatError(field, `${field} ${i} (${where} ${i}) is not a finite number: ${w}`);
    }
    if (i > 0) {
      const prev = wavelengthsNm[i - 1];
      if (w === prev) {
        throw new CubeFormatError(
          field,
          `duplicate wavelengths: ${where}s ${i - 1} and ${i} are both ${w} nm`,
        );
      }
      if (w < prev) {
        throw new CubeFormatError(
          field,
          `unsorted wavelengths: ${where} ${i} (${w} nm) comes after ${where} ${i - 1} (${prev} nm); wavelengths must increase`,
        );
      }
    }
  }
}
