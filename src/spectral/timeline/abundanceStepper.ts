// Moves one pixel's abundances from today to another dose, allocation-free: a(t) = T a(today) with
// the state-transition matrix of this call, and, when restoring (some dye's ratio above 1), the
// clean-up the inverse needs on noisy data: negative states to 0, each dye capped at its unfaded
// amount (the excess returns to the fibre state without that dye), the substrate takes the rest.
import { transitionMatrix } from './stateTransition';
import type { SpectralModel } from './spectralModel';
import { survivalRatios } from './timelineDose';

export class AbundanceStepper {
  readonly k: number;
  /** T[target * k + source] for the prepared dose. */
  readonly matrix: Float64Array;
  readonly ratios: Float64Array;
  restoring = false;
  identity = true;
  private readonly masks: Int32Array;
  private readonly withoutDye: Int32Array;
  private readonly unfaded: Float64Array;
  private readonly substrate: number;
  private readonly dyeCount: number;

  constructor(private readonly model: SpectralModel) {
    this.k = model.k;
    this.dyeCount = model.dyeIds.length;
    this.matrix = new Float64Array(this.k * this.k);
    this.ratios = new Float64Array(this.dyeCount);
    this.masks = Int32Array.from(model.endmembers, (e) => e.dyeMask);
    this.withoutDye = model.transitions.withoutDye;
    this.unfaded = model.unfadedAmounts;
    this.substrate = model.substrateIndex;
  }

  /** Sets up the matrix for this dose (lx h). */
  prepare(doseLuxHours: number): this {
    survivalRatios(this.model, doseLuxHours, this.ratios);
    transitionMatrix(this.model.transitions, this.ratios, this.matrix);
    this.restoring = false;
    this.identity = true;
    for (let d = 0; d < this.dyeCount; d++) {
      if (this.ratios[d] > 1) this.restoring = true;
      if (this.ratios[d] !== 1) this.identity = false;
    }
    return this;
  }

  /** out[0..k) = abundances at the prepared dose of the pixel at src[offset..offset+k). */
  apply(src: ArrayLike<number>, offset: number, out: Float64Array): void {
    const k = this.k;
    const T = this.matrix;
    for (let i = 0; i < k; i++) {
      let s = 0;
      const row = i * k;
      for (let j = 0; j < k; j++) s += T[row + j] * src[offset + j];
      out[i] = s;
    }
    if (this.restoring) this.fixRestored(out);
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
