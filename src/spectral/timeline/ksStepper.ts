// Moves pixels' Kubelka-Munk concentrations from today to another time, allocation-free: each
// fugitive dye's concentration is scaled by its survival ratio for the pixel's dose group (the same
// ratios as the areal AbundanceStepper: a pixel keeps its share of the object's dose), the dyes that
// do not fade stay; a change product learnt from the series follows the dye lost. Restoring (a ratio above 1) stops at the unfaded concentration, or at today's
// where a pixel already holds more (noise), so restoring never takes dye away.
import { groupSurvivalRatios } from './abundanceStepper';
import type { KsDetail } from './ksDetail';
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
  readonly ks: KsDetail;
  private readonly fugitive: Int32Array;
  private readonly unfaded: Float64Array;
  private readonly yields: Float64Array | null;
  private readonly productIndex: number;
  private readonly productMax: number;

  constructor(private readonly model: SpectralModel) {
    if (!model.ks) throw new Error('KsStepper: the model has no Kubelka-Munk detail (mixing is areal)');
    this.ks = model.ks;
    this.groups = model.pixelDoses.groupDoseLuxHours.length;
    this.basis = model.ks.composition.unitKs.length;
    this.dyeCount = model.dyeIds.length;
    this.ratios = new Float64Array(this.groups * this.dyeCount);
    this.restoringGroup = new Uint8Array(this.groups);
    this.madeGroup = new Uint8Array(this.groups);
    this.fugitive = Int32Array.from(model.ks.composition.fugitiveBasis);
    this.unfaded = model.unfadedAmounts;
    const product = model.ks.composition.product;
    this.yields = product ? product.yields : null;
    this.productIndex = product ? product.basisIndex : -1;
    this.productMax = product ? product.maxAmount : 0;
  }

  prepare(doseLuxHours: number, ratioScale?: ArrayLike<number>): this {
    const flags = groupSurvivalRatios(this.model, doseLuxHours, ratioScale, this.ratios, this.restoringGroup, this.madeGroup);
    this.identity = flags.identity;
    this.anyRestoring = flags.anyRestoring;
    return this;
  }

  /** out[0..basis) = pixel p's basis concentrations at the prepared dose (p indexes ks.concentrations). */
  at(p: number, g: number, out: Float64Array): Float64Array {
    const basis = this.basis;
    const c = this.ks.concentrations;
    for (let i = 0; i < basis; i++) out[i] = c[p * basis + i];
    const restoring = this.restoringGroup[g] === 1;
    let product = 0;
    for (let d = 0; d < this.dyeCount; d++) {
      const i = this.fugitive[d];
      const today = out[i];
      let v = today * this.ratios[g * this.dyeCount + d];
      if (restoring) {
        const cap = Math.max(this.unfaded[d], today);
        if (v > cap) v = cap;
      }
      out[i] = v;
      if (this.yields) product += this.yields[d] * (today - v);
    }
    // The series' change product grows with the dye lost and goes as the dye is restored.
    if (this.productIndex >= 0) {
      const today = out[this.productIndex];
      // Held at the most the series measured (or today's, where a pixel already has more).
      out[this.productIndex] = Math.max(0, Math.min(today + product, Math.max(today, this.productMax)));
    }
    return out;
  }
}
