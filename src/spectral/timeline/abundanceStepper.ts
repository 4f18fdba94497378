// Moves pixels' abundances from today to another time, allocation-free. Every pixel shifts by the
// same dose as the object (dose(t) - D_today), starting from its own dose today and never going
// below its own 0 ("as made"); a(t) = T a(today) with one state-transition matrix per dose group.
// When restoring (a ratio above 1), the inverse on noisy data needs a clean-up: negative states to
// 0, each dye capped at its unfaded amount (the excess returns to the state without that dye), and
// the substrate takes the rest so the abundances still sum to 1.
import { survivalAt } from './dyeFadingCurve';
import { transitionMatrix } from './stateTransition';
import type { SpectralModel } from './spectralModel';

export class AbundanceStepper {
  readonly k: number;
  readonly groups: number;
  /** matrices[g * k * k + target * k + source] for the prepared dose. */
  readonly matrices: Float64Array;
  /** 1 where group g restores (some dye's ratio above 1) and needs the clean-up. */
  readonly restoringGroup: Uint8Array;
  /** No pixel moves (the prepared time is today). */
  identity = true;
  anyRestoring = false;
  private readonly ratios: Float64Array;
  private readonly masks: Int32Array;
  private readonly withoutDye: Int32Array;
  private readonly unfaded: Float64Array;
  private readonly substrate: number;
  private readonly dyeCount: number;

  constructor(private readonly model: SpectralModel) {
    this.k = model.k;
    this.groups = model.pixelDoses.groupDoseLuxHours.length;
    this.dyeCount = model.dyeIds.length;
    this.matrices = new Float64Array(this.groups * this.k * this.k);
    this.restoringGroup = new Uint8Array(this.groups);
    this.ratios = new Float64Array(this.dyeCount);
    this.masks = Int32Array.from(model.endmembers, (e) => e.dyeMask);
    this.withoutDye = model.transitions.withoutDye;
    this.unfaded = model.unfadedAmounts;
    this.substrate = model.substrateIndex;
  }

  /** Sets up every group's matrix for the object at this dose (lx h). */
  prepare(doseLuxHours: number): this {
    const { dyes, todayDoseLuxHours, transitions } = this.model;
    const shift = doseLuxHours - todayDoseLuxHours;
    const groupDose = this.model.pixelDoses.groupDoseLuxHours;
    const kk = this.k * this.k;
    this.identity = shift === 0;
    this.anyRestoring = false;
    for (let g = 0; g < this.groups; g++) {
      const from = groupDose[g];
      const to = Math.max(0, from + shift);
      let restoring = 0;
      for (let d = 0; d < this.dyeCount; d++) {
        const now = survivalAt(dyes[d], from);
        // A dye gone today cannot be scaled back; it stays gone (q = 1) rather than dividing by 0.
        const q = now > 1e-9 ? survivalAt(dyes[d], to) / now : 1;
        this.ratios[d] = q;
        if (q > 1) restoring = 1;
      }
      transitionMatrix(transitions, this.ratios, this.matrices.subarray(g * kk, (g + 1) * kk));
      this.restoringGroup[g] = restoring;
      if (restoring) this.anyRestoring = true;
    }
    return this;
  }

  /** out[0..k) = abundances at the prepared dose of a pixel of dose group g at src[offset..offset+k). */
  apply(src: ArrayLike<number>, offset: number, g: number, out: Float64Array): void {
    const k = this.k;
    const T = this.matrices;
    const base = g * k * k;
    for (let i = 0; i < k; i++) {
      let s = 0;
      const row = base + i * k;
      for (let j = 0; j < k; j++) s += T[row + j] * src[offset + j];
      out[i] = s;
    }
    if (this.restoringGroup[g]) this.fixRestored(out);
  }

  private fixRestored(a: Float64Array): void {
    const k = this.k;
    const masks = this.masks;
    for (let j = 0; j < k; j++) if (a[j] < 0) a[j] = 0;
    for (let d = 0; d < this.dyeCount; d++) {
      const bit = 1 << d;
      let amount = 0;
      for (let j = 0; j < k; j++) if (masks[j] & bit) amount += a[j];
      const cap = this.unfaded[d];
      if (!(amount > cap)) continue;
      const keep = cap / amount;
      for (let j = 0; j < k; j++) {
        if (!(masks[j] & bit)) continue;
        const moved = a[j] * (1 - keep);
        a[j] -= moved;
        a[this.withoutDye[j * this.dyeCount + d]] += moved;
      }
    }
    let others = 0;
    for (let j = 0; j < k; j++) if (j !== this.substrate) others += a[j];
    if (others > 1) {
      const f = 1 / others;
      for (let j = 0; j < k; j++) a[j] *= f;
      a[this.substrate] = 0;
    } else {
      a[this.substrate] = 1 - others;
    }
  }
}
