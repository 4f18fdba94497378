// How abundances of fibre states move when each fugitive dye keeps a fraction q of itself: every
// dye survives independently, so a fibre holding dyes H goes to the state holding the surviving
// subset with probability prod(q kept) prod(1 - q lost). The same matrix with q > 1 is the exact
// inverse (restoration): per dye, [[q, 0], [1 - q, 1]] inverted is the same form with 1 / q.
import type { Endmember } from './endmemberSet';

export interface StateTransitions {
  /** k endmembers. */
  k: number;
  /** One entry per (source state, surviving subset): flattened source, target, subset mask, source mask. */
  source: Int32Array;
  target: Int32Array;
  keptMask: Int32Array;
  heldMask: Int32Array;
  /** Per endmember and dye: the state the endmember becomes when it loses that dye (-1: none). */
  withoutDye: Int32Array;
  dyeCount: number;
  /** Subsets with no endmember of their own go to the substrate: counted here for reports. */
  missingStates: string[];
}

export function buildStateTransitions(endmembers: readonly Endmember[], dyeIds: readonly string[], substrateIndex: number): StateTransitions {
  const k = endmembers.length;
  const byMask = new Map<number, number>();
  endmembers.forEach((e, j) => {
    // Non-fugitive materials (mask 0) other than the substrate keep their abundance, so only the
    // substrate receives fibre that has lost every dye.
    if (e.dyeMask !== 0 && !byMask.has(e.dyeMask)) byMask.set(e.dyeMask, j);
  });
  byMask.set(0, substrateIndex);
  const source: number[] = [];
  const target: number[] = [];
  const kept: number[] = [];
  const held: number[] = [];
  const missing = new Set<string>();
  const stateFor = (mask: number): number => {
    const j = byMask.get(mask);
    if (j !== undefined) return j;
    missing.add(dyeIds.filter((_, i) => mask & (1 << i)).join('+'));
    return substrateIndex;
  };
  endmembers.forEach((e, j) => {
    const h = e.dyeMask;
    // Every subset of h, including h itself and the empty set.
    for (let sub = h; ; sub = (sub - 1) & h) {
      source.push(j);
      target.push(h === 0 ? j : stateFor(sub));
      kept.push(sub);
      held.push(h);
      if (sub === 0) break;
    }
  });
  const dyeCount = dyeIds.length;
  const withoutDye = new Int32Array(k * dyeCount).fill(-1);
  endmembers.forEach((e, j) => {
    for (let d = 0; d < dyeCount; d++) {
      if (e.dyeMask & (1 << d)) withoutDye[j * dyeCount + d] = stateFor(e.dyeMask & ~(1 << d));
    }
  });
  return {
    k,
    source: Int32Array.from(source),
    target: Int32Array.from(target),
    keptMask: Int32Array.from(kept),
    heldMask: Int32Array.from(held),
    withoutDye,
    dyeCount,
    missingStates: [...missing],
  };
}

/**
 * The k x k matrix T (row-major, T[target * k + source]) with a(t) = T a(today), for per-dye
 * survival ratios q[d] = S_d(dose at t) / S_d(dose today). Columns sum to 1 whatever q.
 */
export function transitionMatrix(transitions: StateTransitions, q: ArrayLike<number>, out: Float64Array): Float64Array {
  const { k, source, target, keptMask, heldMask, dyeCount } = transitions;
  out.fill(0, 0, k * k);
  for (let e = 0; e < source.length; e++) {
    let w = 1;
    const h = heldMask[e];
    const s = keptMask[e];
    for (let d = 0; d < dyeCount; d++) {
      const bit = 1 << d;
      if (!(h & bit)) continue;
      w *= s & bit ? q[d] : 1 - q[d];
    }
    out[target[e] * k + source[e]] += w;
  }
  return out;
}
