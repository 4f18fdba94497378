// The detail's reflectance cube at a time on the timeline: today's abundances moved along the dye
// curves and remixed with the endmember spectra (r = sum_j a_j(t) e_j). At today it is the unmixing's
// own fit of the cube, so its difference from the measured cube is the unmixing residual. In the
// Kubelka-Munk model every pixel's measured spectrum is moved by the model's change instead, so at
// today it is the measured cube.
import type { DisplayConditions } from '../displayDose';
import type { HyperCube } from '../hyperCube';
import { remix } from '../remix';
import { abundancesAt } from './abundancesAt';
import { ksPixelSpectrum } from './ksDetail';
import { KsStepper } from './ksStepper';
import { ageAtYears, doseAtYears } from './timelineDose';
import type { SpectralModel } from './spectralModel';

export function remixCube(model: SpectralModel, tYears: number, display: DisplayConditions = model.display): HyperCube {
  let data: Float32Array;
  if (model.ks) {
    // Kubelka-Munk: each pixel's measured spectrum times the model's change (at today the cube itself).
    const stepper = new KsStepper(model).prepare(doseAtYears(model, tYears, display), undefined, ageAtYears(model, tYears, display));
    const pixels = model.width * model.height;
    const c = new Float64Array(stepper.basis);
    const spectrum = new Float64Array(model.bands);
    data = new Float32Array(pixels * model.bands);
    for (let p = 0; p < pixels; p++) data.set(ksPixelSpectrum(model.ks, p, stepper.at(p, model.pixelDoses.group[p], c), spectrum), p * model.bands);
  } else {
    data = remix(abundancesAt(model, tYears, display), model.k, model.endmembers.map((e) => e.values), model.bands);
  }
  return { width: model.width, height: model.height, bands: model.bands, wavelengths: Float64Array.from(model.wavelengthsNm), data };
}
