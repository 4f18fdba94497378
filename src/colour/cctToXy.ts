// Chromaticity of a light given by its colour temperature: on the Planckian locus by integrating
// Planck's law against the CIE 1931 2° CMFs (360–830 nm, 1 nm), or on the CIE daylight locus.
import { CMF_1931_2 } from './data/cmf1931';
import { daylightLocusXy } from './daylightSpd';
import { planckSpd } from './planckSpd';
import type { Vec2 } from './vec3';

export type CctLocus = 'planckian' | 'daylight';

/** [x, y] (CIE 1931 2°) of a Planckian radiator or CIE daylight at `kelvin`. */
export function cctToXy(kelvin: number, locus: CctLocus = 'planckian'): Vec2 {
  if (locus === 'daylight') return daylightLocusXy(kelvin);
  if (locus !== 'planckian') throw new RangeError(`cctToXy: locus must be 'planckian' or 'daylight', got '${String(locus)}'`);
  const { wavelengthsNm, xbar, ybar, zbar } = CMF_1931_2;
  const spd = planckSpd(kelvin, wavelengthsNm);
  let X = 0, Y = 0, Z = 0;
  for (let i = 0; i < spd.length; i++) {
    X += spd[i] * xbar[i];
    Y += spd[i] * ybar[i];
    Z += spd[i] * zbar[i];
  }
  const sum = X + Y + Z;
  if (!(sum > 0)) throw new RangeError(`cctToXy: ${kelvin} K radiates nothing measurable in 360–830 nm`);
  return [X / sum, Y / sum];
}
