// Moves pixels' Kubelka-Munk concentrations from today to another time, allocation-free: each
// fugitive dye's concentration is scaled by its survival ratio for the pixel's dose group (the same
// ratios as the areal AbundanceStepper: a pixel keeps its share of the object's dose), the dyes that
// do not fade stay; a change product learnt from the series follows the dye lost. Restoring (a
// ratio above 1) stops at the unfaded concentration, or at today's where a pixel already holds more
// (noise), so restoring never takes dye away. The substrate's yellowing, where the model has it,
// is set to the object's age at the time (calendar years, the same for every pixel: protected
// fabric yellows too).
import { groupSurvivalRatios } from './abundanceStepper';
import { ageAtDose } from './timelineDose';
import type { KsComposition, KsDetail } from './ksDetail';

/**
 * Moves basis concentrations c (in place) by each fugitive dye's survival ratio q[qOffset + d]; with
 * caps, a dye restored past its cap (or past its amount before, if that is more) stops there. The
 * change product grows with the dye lost and goes as the dye is restored, held at the most the series
 * measured (or at the amount before, where a pixel already has more). With a yellowing term and an
 * ageYears, its entry becomes that age. Shared by the stepper and the fading curve.
 */
export function moveConcentrations(composition: KsComposition, c: Float64Array, q: ArrayLike<number>, qOffset: number, caps: ArrayLike<number> | null, ageYears?: number): Float64Array {
  const fugitive = composition.fugitiveBasis;
  const product = composition.product;
  let formed = 0;
  for (let d = 0; d < fugitive.length; d++) {
    const i = fugitive[d];
    const before = c[i];
    let v = before * q[qOffset + d];
    if (caps) {
      const cap = Math.max(caps[d], before);
      if (v > cap) v = cap;
    }
    c[i] = v;
    if (product) formed += product.yields[d] * (before - v);
  }
  if (product) {
    const before = c[product.basisIndex];
    c[product.basisIndex] = Math.max(0, Math.min(before + formed, Math.max(before, product.maxAmount)));
  }
  if (composition.yellowing && ageYears !== undefined) c[composition.yellowing.basisIndex] = ageYears;
  return c;
}
import type { SpectralModel } from './modelTypes';

export class KsStepper {
  readonly groups: number;
  readonly basis: number;
  readonly dyeCount: number;
  readonly ratios: Float64Array;
  readonly restoringGroup: Uint8Array;
  readonly madeGroup: Uint8Array;
  identity = true;
  anyRestoring = false;
  /** The object's age (years since made) at the prepared time, for the yellowing term; undefined without one. */
  ageYears: number | undefined = undefined;
  readonly ks: KsDetail;
  private readonly unfaded: Float64Array;

  constructor(private readonly model: SpectralModel) {
    if (!model.ks) throw new Error('KsStepper: the model has no Kubelka-Munk detail (mixing is areal)');
    this.ks = model.ks;
    this.groups = model.pixelDoses.groupDoseLuxHours.length;
    this.basis = model.ks.composition.unitKs.length;
    this.dyeCount = model.dyeIds.length;
    this.ratios = new Float64Array(this.groups * this.dyeCount);
    this.restoringGroup = new Uint8Array(this.groups);
    this.madeGroup = new Uint8Array(this.groups);
    this.unfaded = model.unfadedAmounts;
  }

  /**
   * Prepares the object's dose; ageYears is its age then (default ageAtDose at the model's display
   * conditions: callers that know the time in years at other conditions pass ageAtYears).
   */
  prepare(doseLuxHours: number, ratioScale?: ArrayLike<number>, ageYears?: number): this {
    const flags = groupSurvivalRatios(this.model, doseLuxHours, ratioScale, this.ratios, this.restoringGroup, this.madeGroup);
    this.ageYears = this.model.yellowing?.applied ? (ageYears ?? ageAtDose(this.model, doseLuxHours)) : undefined;
    const ageToday = this.model.yellowing?.applied ? this.model.yellowing.ageYearsToday : undefined;
    this.identity = flags.identity && this.ageYears === ageToday;
    this.anyRestoring = flags.anyRestoring;
    return this;
  }

  /** out[0..basis) = pixel p's basis concentrations at the prepared dose (p indexes ks.concentrations). */
  at(p: number, g: number, out: Float64Array): Float64Array {
    const basis = this.basis;
    const c = this.ks.concentrations;
    for (let i = 0; i < basis; i++) out[i] = c[p * basis + i];
    return moveConcentrations(this.ks.composition, out, this.ratios, g * this.dyeCount, this.restoringGroup[g] === 1 ? this.unfaded : null, this.ageYears);
  }
}
