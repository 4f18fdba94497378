// The HSI detail drawn as an sRGB image at a time on the timeline and under a light, for the app to
// show beside today's: every pixel (region or not) remixed, adapted to D65, encoded 8-bit RGBA.
import { linearToSrgb, XYZ_TO_SRGB_MATRIX, type IlluminantOption } from '../../colour';
import type { DisplayConditions } from '../displayDose';
import { AbundanceStepper } from './abundanceStepper';
import { ksPixelXyz } from './ksDetail';
import { KsStepper } from './ksStepper';
import { lightBandTristimulus, lightTristimulus, type LightOptions } from './lightTristimulus';
import type { SpectralModel } from './spectralModel';
import { ageAtYears, doseAtYears } from './timelineDose';

// A module constant, not the imported binding: under tsx an import can be a getter per call.
const toSrgb = linearToSrgb;

function encode8(linear: number): number {
  const v = linear <= 0 ? 0 : linear >= 1 ? 1 : toSrgb(linear);
  return Math.round(v * 255);
}

/** RGBA bytes, row-major width x height, alpha 255; out-of-gamut colours are clipped. */
export function detailImageSrgb(
  model: SpectralModel,
  tYears: number,
  display: DisplayConditions = model.display,
  light: IlluminantOption = 'D65',
  out: Uint8ClampedArray = new Uint8ClampedArray(model.width * model.height * 4),
  lightOptions: LightOptions = {},
): Uint8ClampedArray {
  const pixels = model.width * model.height;
  if (out.length !== pixels * 4) throw new Error(`detailImageSrgb: out holds ${out.length} bytes, needs ${pixels * 4}`);
  const { k, abundancesToday } = model;
  const dose = doseAtYears(model, tYears, display);
  const xyz = lightTristimulus(model, light, lightOptions).xyz;
  const M = XYZ_TO_SRGB_MATRIX;
  const group = model.pixelDoses.group;
  // Areal: abundances moved and remixed; Kubelka-Munk: concentrations moved, through K/S to the spectrum.
  const stepper = model.ks ? null : new AbundanceStepper(model).prepare(dose);
  const ksStepper = model.ks ? new KsStepper(model).prepare(dose, undefined, ageAtYears(model, tYears, display)) : null;
  const bandWeights = model.ks ? lightBandTristimulus(model, light, lightOptions) : null;
  const a = new Float64Array(model.ks ? model.ks.composition.unitKs.length : k);
  const pixelXyz = new Float64Array(3);
  for (let p = 0; p < pixels; p++) {
    let X = 0;
    let Y = 0;
    let Z = 0;
    if (ksStepper) {
      ksPixelXyz(model.ks!, p, ksStepper.at(p, group[p], a), bandWeights!, pixelXyz);
      X = pixelXyz[0];
      Y = pixelXyz[1];
      Z = pixelXyz[2];
    } else {
      stepper!.apply(abundancesToday, p * k, group[p], a);
      for (let j = 0; j < k; j++) {
        X += a[j] * xyz[j * 3];
        Y += a[j] * xyz[j * 3 + 1];
        Z += a[j] * xyz[j * 3 + 2];
      }
    }
    X /= 100;
    Y /= 100;
    Z /= 100;
    const o = p * 4;
    out[o] = encode8(M[0] * X + M[1] * Y + M[2] * Z);
    out[o + 1] = encode8(M[3] * X + M[4] * Y + M[5] * Z);
    out[o + 2] = encode8(M[6] * X + M[7] * Y + M[8] * Z);
    out[o + 3] = 255;
  }
  return out;
}
