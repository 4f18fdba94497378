// Moves pixels' abundances from today to another time, allocation-free. Each pixel's dose scales
// with the object's: a pixel that has had a share e of the object's dose by today (its own dose
// today over the object's) gets the same share of the dose to come, and had it of the dose before
// (it is the same light on the same place), so a(t) = T a(today) with one state-transition matrix
// per dose group, every group reaching its own 0 ("as made") at the object's dose 0. (Until issue 13's
// rich-world truth tests, every pixel shifted by the object's own dose change, so the protected part
// of a detail faded as fast as the exposed part: the dress's future change came out 2.4-2.9 times the
// truth's.) When restoring (a ratio above 1), the inverse on noisy data needs a clean-up: negative
// states to 0, each dye capped at its unfaded amount (the excess returns to the state without that
// dye), and the substrate takes the rest so the abundances still sum to 1.
import { survivalAt } from './dyeFadingCurve';
import { transitionMatrix } from './stateTransition';
import type { SpectralModel } from './spectralModel';

/**
 * Per dose group g, each dye's survival ratio q[g * dyes + d] = S_d(group's dose at the time) /
 * S_d(group's dose today) for the object at doseLuxHours, times ratioScale[d] when given; restoring[g]
 * is 1 where some ratio is above 1, made[g] where the group is taken back to its own dose 0. Shared
 * by the areal and the Kubelka-Munk steppers.
 */
export function groupSurvivalRatios(
  model: Pick<SpectralModel, 'dyes' | 'todayDoseLuxHours' | 'pixelDoses'>,
  doseLuxHours: number,
  ratioScale: ArrayLike<number> | undefined,
  q: Float64Array,
  restoring: Uint8Array,
  made: Uint8Array,
): { identity: boolean; anyRestoring: boolean } {
  const { dyes, todayDoseLuxHours } = model;
  const dyeCount = dyes.length;
  const shift = doseLuxHours - todayDoseLuxHours;
  const groupDose = model.pixelDoses.groupDoseLuxHours;
  let anyRestoring = false;
  for (let g = 0; g < groupDose.length; g++) {
    const from = groupDose[g];
    // The pixel's share of the object's dose, kept; with no dose today every pixel takes the object's.
    const to = todayDoseLuxHours > 0 ? from * (Math.max(0, doseLuxHours) / todayDoseLuxHours) : Math.max(0, from + shift);
    let r = 0;
    for (let d = 0; d < dyeCount; d++) {
      const now = survivalAt(dyes[d], from);
      // A dye gone today cannot be scaled back; it stays gone (q = 1) rather than dividing by 0.
      const v = (now > 1e-9 ? survivalAt(dyes[d], to) / now : 1) * (ratioScale ? ratioScale[d] : 1);
      q[g * dyeCount + d] = v;
      if (v > 1) r = 1;
    }
    restoring[g] = r;
    made[g] = r && to === 0 ? 1 : 0;
    if (r) anyRestoring = true;
  }
  return { identity: shift === 0 && !ratioScale, anyRestoring };
}

export class AbundanceStepper {
  readonly k: number;
  readonly groups: number;
  /** matrices[g * k * k + target * k + source] for the prepared dose. */
  readonly matrices: Float64Array;
  /** 1 where group g restores (some dye's ratio above 1) and needs the clean-up. */
  readonly restoringGroup: Uint8Array;
  /** 1 where group g is taken all the way back to its own dose 0 (as made). */
  readonly madeGroup: Uint8Array;
  /** No pixel moves (the prepared time is today). */
  identity = true;
  anyRestoring = false;
  private readonly groupRatios: Float64Array;
  private readonly amounts: Float64Array;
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
    this.madeGroup = new Uint8Array(this.groups);
    this.groupRatios = new Float64Array(this.groups * this.dyeCount);
    this.amounts = new Float64Array(this.dyeCount);
    this.masks = Int32Array.from(model.endmembers, (e) => e.dyeMask);
    this.withoutDye = model.transitions.withoutDye;
    // Areal amounts are shares of the pixel: in the Kubelka-Munk model (whose unfaded amounts are
    // concentrations) the abundance maps cap a dye at the whole pixel.
    this.unfaded = model.mixing === 'ks' ? new Float64Array(this.dyeCount).fill(1) : model.unfadedAmounts;
    this.substrate = model.substrateIndex;
  }

  /**
   * Sets up every group's matrix for the object at this dose (lx h). ratioScale (per dye) multiplies
   * each dye's survival ratio, for the edges of the kinetics' band (ratioBandFactors).
   */
  prepare(doseLuxHours: number, ratioScale?: ArrayLike<number>): this {
    const kk = this.k * this.k;
    const flags = groupSurvivalRatios(this.model, doseLuxHours, ratioScale, this.groupRatios, this.restoringGroup, this.madeGroup);
    this.identity = flags.identity;
    this.anyRestoring = flags.anyRestoring;
    for (let g = 0; g < this.groups; g++) {
      transitionMatrix(this.model.transitions, this.groupRatios.subarray(g * this.dyeCount, (g + 1) * this.dyeCount), this.matrices.subarray(g * kk, (g + 1) * kk));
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
    const dyeCount = this.dyeCount;
    const amounts = this.amounts;
    const unfaded = this.unfaded;
    const substrate = this.substrate;
    // One pass: clamp, sum the dyes and the non-substrate share.
    for (let d = 0; d < dyeCount; d++) amounts[d] = 0;
    let others = 0;
    for (let j = 0; j < k; j++) {
      let v = a[j];
      if (v < 0) {
        v = 0;
        a[j] = 0;
      }
      const m = masks[j];
      if (m !== 0) for (let d = 0; d < dyeCount; d++) if (m & (1 << d)) amounts[d] += v;
      if (j !== substrate) others += v;
    }
    for (let d = 0; d < dyeCount; d++) {
      const amount = amounts[d];
      const cap = unfaded[d];
      if (!(amount > cap)) continue;
      const bit = 1 << d;
      const keep = cap / amount;
      for (let j = 0; j < k; j++) {
        if (!(masks[j] & bit)) continue;
        const moved = a[j] * (1 - keep);
        a[j] -= moved;
        a[this.withoutDye[j * dyeCount + d]] += moved;
      }
      others = 0;
      for (let j = 0; j < k; j++) if (j !== substrate) others += a[j];
    }
    if (others > 1) {
      const f = 1 / others;
      for (let j = 0; j < k; j++) a[j] *= f;
      a[substrate] = 0;
    } else {
      a[substrate] = 1 - others;
    }
  }
}
