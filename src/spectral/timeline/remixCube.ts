// The detail's reflectance cube at a time on the timeline: today's abundances moved along the dye
// curves and remixed with the endmember spectra (r = sum_j a_j(t) e_j). At today it is the unmixing's
// own fit of the cube, so its difference from the measured cube is the unmixing residual.
import type { DisplayConditions } from '../displayDose';
import type { HyperCube } from '../hyperCube';
import { remix } from '../remix';
import { abundancesAt } from './abundancesAt';
import type { SpectralModel } from './spectralModel';

export function remixCube(model: SpectralModel, tYears: number, display: DisplayConditions = model.display): HyperCube {
  const a = abundancesAt(model, tYears, display);
  const data = remix(a, model.k, model.endmembers.map((e) => e.values), model.bands);
  return { width: model.width, height: model.height, bands: model.bands, wavelengths: Float64Array.from(model.wavelengthsNm), data };
}
