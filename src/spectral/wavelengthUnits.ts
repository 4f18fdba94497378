// Wavelength units as written in ENVI headers and GDAL metadata, converted to nanometres.
// Only units that say what they are are converted; 'Unknown' or missing units are accepted as
// nanometres only when the values make that unambiguous.
import { CubeFormatError } from './cubeFormatError';

const NANOMETRE_UNITS = new Set(['nm', 'nanometer', 'nanometers', 'nanometre', 'nanometres']);
const MICROMETRE_UNITS = new Set([
  'um',
  '\u00b5m', // micro sign
  '\u03bcm', // Greek mu
  'micrometer',
  'micrometers',
  'micrometre',
  'micrometres',
  'micron',
  'microns',
]);

export function isMicrometreUnit(units: string | null | undefined): boolean {
  return MICROMETRE_UNITS.has(units?.trim().toLowerCase() ?? '');
}

/**
 * Factor from the header's wavelength units to nanometres. Absent or 'Unknown' units are taken as
 * nanometres only when every value is above 100 (no VNIR/SWIR band lies below 100 nm, and no
 * micrometre value lies above it); anything else is refused rather than guessed.
 */
export function nanometresPerUnit(units: string | null, values: Float64Array, key: string): number {
  const normalized = units?.trim().toLowerCase() ?? '';
  if (NANOMETRE_UNITS.has(normalized)) return 1;
  if (MICROMETRE_UNITS.has(normalized)) return 1000;
  if (normalized === '' || normalized === 'unknown') {
    if (values.every((v) => v > 100)) return 1;
    throw new CubeFormatError(
      'wavelength units',
      `the header gives no usable "wavelength units" and its ${key} values (${values[0]}..${values[values.length - 1]}) are not all above 100, so nanometres cannot be assumed; add "wavelength units = Nanometers" or "Micrometers"`,
    );
  }
  throw new CubeFormatError(
    'wavelength units',
    `unsupported wavelength units ${JSON.stringify(units)} (expected Nanometers/nm or Micrometers/um/microns)`,
  );
}

