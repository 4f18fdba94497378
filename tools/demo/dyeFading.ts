// First-order fading of each dye with light dose, on fibre states that may hold several dyes (an
// over-dyed fibre holds both): every dye survives independently with exp(-k D), and the fibre
// moves to the state holding the surviving subset, so abundances stay linear and sum to 1.
import type { DyeKinetics, Endmember } from './garment';

interface Transition {
  readonly from: number;
  readonly to: number;
  /** Per dye of the source fibre: 1 = this dye survives in the target state, 0 = it was lost. */
  readonly dyeIndex: Int32Array;
  readonly survives: Uint8Array;
}

export class DyeFading {
  private readonly transitions: Transition[] = [];
  private readonly survival: Float64Array;

  constructor(
    readonly endmembers: readonly Endmember[],
    readonly dyes: readonly DyeKinetics[],
  ) {
    this.survival = new Float64Array(dyes.length);
    const key = (ids: readonly string[]): string => [...ids].sort().join('+');
    const byKey = new Map(endmembers.map((e, i) => [key(e.dyes), i]));
    endmembers.forEach((e, from) => {
      const dyeIndex = Int32Array.from(e.dyes.map((d) => {
        const i = dyes.findIndex((k) => k.id === d);
        if (i < 0) throw new Error(`endmember ${e.id}: unknown dye ${d}`);
        return i;
      }));
      for (let mask = 0; mask < 1 << e.dyes.length; mask++) {
        const kept = e.dyes.filter((_, i) => (mask >> i) & 1);
        const to = byKey.get(key(kept));
        if (to === undefined) throw new Error(`endmember ${e.id}: no fibre state holding [${kept.join(', ')}]`);
        const survives = Uint8Array.from(e.dyes.map((_, i) => (mask >> i) & 1));
        this.transitions.push({ from, to, dyeIndex, survives });
      }
    });
  }

  /** Abundances after doseMlxh of light, written into out (may not alias a0). */
  apply(a0: Float64Array, doseMlxh: number, out: Float64Array): Float64Array {
    for (let d = 0; d < this.dyes.length; d++) this.survival[d] = Math.exp(-this.dyes[d].kPerMlxh * doseMlxh);
    out.fill(0);
    for (const tr of this.transitions) {
      const a = a0[tr.from];
      if (a === 0) continue;
      let p = a;
      for (let i = 0; i < tr.dyeIndex.length; i++) {
        const s = this.survival[tr.dyeIndex[i]];
        p *= tr.survives[i] ? s : 1 - s;
      }
      out[tr.to] += p;
    }
    return out;
  }

  /** Total amount of one dye (summed over every fibre state holding it). */
  dyeAmount(abundance: Float64Array, dyeId: string): number {
    let sum = 0;
    this.endmembers.forEach((e, i) => {
      if (e.dyes.includes(dyeId)) sum += abundance[i];
    });
    return sum;
  }
}
