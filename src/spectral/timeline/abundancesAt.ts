// Per-pixel abundances of the whole detail at a time on the timeline, for remixing a cube or
// drawing abundance maps; the colour functions run the same step without keeping the result.
import type { DisplayConditions } from '../displayDose';
import { AbundanceStepper } from './abundanceStepper';
import type { SpectralModel } from './spectralModel';
import { doseAtYears } from './timelineDose';

/** abundances[p * k + j] at tYears from today (negative = past); written into out when given. */
export function abundancesAt(
  model: SpectralModel,
  tYears: number,
  display: DisplayConditions = model.display,
  out: Float32Array = new Float32Array(model.abundancesToday.length),
): Float32Array {
  const { k, abundancesToday } = model;
  if (out.length !== abundancesToday.length) throw new Error(`abundancesAt: out holds ${out.length} values, needs ${abundancesToday.length}`);
  const stepper = new AbundanceStepper(model).prepare(doseAtYears(model, tYears, display));
  if (stepper.identity) {
    out.set(abundancesToday);
    return out;
  }
  const a = new Float64Array(k);
  const pixels = model.width * model.height;
  const group = model.pixelDoses.group;
  for (let p = 0; p < pixels; p++) {
    stepper.apply(abundancesToday, p * k, group[p], a);
    for (let j = 0; j < k; j++) out[p * k + j] = a[j];
  }
  return out;
}
