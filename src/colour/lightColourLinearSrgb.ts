// The colour of a light of given colour temperature as a linear-sRGB multiplier, for relighting RGB
// material maps: the light's chromaticity (no chromatic adaptation) in linear sRGB, normalised so
// that D65's chromaticity is (1, 1, 1), then scaled so the largest channel is 1.
import { cctToXy, type CctLocus } from './cctToXy';
import { WHITE_D65_XYZ } from './constants';
import { xyzToLinearSrgb } from './srgbMatrix';
import { xyToXyz } from './xyChromaticity';
import type { Vec3 } from './vec3';

export const LIGHT_COLOUR_MIN_KELVIN = 1000;
export const LIGHT_COLOUR_MAX_KELVIN = 25000;

// The 4-decimal sRGB matrix maps the xy (0.3127, 0.3290) white to (1, 1, 1) only within ~1e-4;
// dividing by its exact image makes a D65 light exactly neutral.
const D65_LINEAR = xyzToLinearSrgb(WHITE_D65_XYZ);

/**
 * Linear-sRGB colour [r, g, b] (max channel 1) of a Planckian or CIE-daylight light at `kelvin`
 * (1000–25000 K; the daylight locus only 4000–25000 K). Below about 1900 K the Planckian locus
 * leaves the sRGB gamut (blue would be negative) and that channel is clamped to 0.
 */
export function lightColourLinearSrgb(kelvin: number, locus: CctLocus = 'planckian'): Vec3 {
  if (!(kelvin >= LIGHT_COLOUR_MIN_KELVIN && kelvin <= LIGHT_COLOUR_MAX_KELVIN)) {
    throw new RangeError(
      `lightColourLinearSrgb: colour temperature must be ${LIGHT_COLOUR_MIN_KELVIN}–${LIGHT_COLOUR_MAX_KELVIN} K, got ${kelvin} K`,
    );
  }
  const rgb = xyzToLinearSrgb(xyToXyz(cctToXy(kelvin, locus), 100));
  let max = 0;
  for (let c = 0; c < 3; c++) {
    rgb[c] = Math.max(0, rgb[c] / D65_LINEAR[c]);
    if (rgb[c] > max) max = rgb[c];
  }
  return [rgb[0] / max, rgb[1] / max, rgb[2] / max];
}
