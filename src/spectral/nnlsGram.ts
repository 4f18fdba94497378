// Non-negative least squares for one pixel in the Gram domain: Lawson & Hanson (1974) active-set
// algorithm on min a^T G a - 2 a^T b, a >= 0, with b = E^T x. Exact up to rounding; the subset
// solves come from a SubsetSolver, and all scratch is allocated once per run.
import type { GramSystem } from './gramSystem';
import type { SubsetSolver } from './subsetSolver';

/** Multiplier tolerance relative to the problem's scale (|b| <= sqrt(G_jj) |x|). */
const RELATIVE_TOLERANCE = 1e-11;

export class NnlsGramSolver {
  private readonly k: number;
  private readonly gram: Float64Array;
  private readonly solver: SubsetSolver;
  private readonly sqrtGramMax: number;
  private readonly z: Float64Array;
  private readonly w: Float64Array;
  private readonly maxIterations: number;

  constructor(system: GramSystem, solver: SubsetSolver) {
    this.k = system.k;
    this.gram = system.gram;
    this.solver = solver;
    this.sqrtGramMax = Math.sqrt(system.gramMax);
    this.z = new Float64Array(system.k);
    this.w = new Float64Array(system.k);
    this.maxIterations = 3 * system.k + 10;
  }

  /** Writes the NNLS abundances for E^T x = b, ||x||^2 = xx into a. */
  solve(b: Float64Array, xx: number, a: Float64Array): void {
    const k = this.k;
    const G = this.gram;
    const z = this.z;
    const w = this.w;
    const full = (1 << k) - 1;

    // Most pixels of a sensible endmember set are interior: one mat-vec settles them.
    this.solver.solveUnconstrained(full, b, z);
    let interior = true;
    for (let i = 0; i < k; i++) {
      if (!(z[i] >= 0)) {
        interior = false;
        break;
      }
    }
    if (interior) {
      for (let i = 0; i < k; i++) a[i] = z[i];
      return;
    }

    const tolerance = RELATIVE_TOLERANCE * this.sqrtGramMax * Math.sqrt(xx);
    // Warm start: the passive set where that solution is positive. If its own solution is
    // strictly positive it is a valid Lawson-Hanson state; otherwise start from a = 0.
    let passive = 0;
    for (let i = 0; i < k; i++) if (z[i] > 0) passive |= 1 << i;
    if (passive !== 0) {
      this.solver.solveUnconstrained(passive, b, z);
      for (let i = 0; i < k; i++) {
        if (passive & (1 << i) && !(z[i] > 0)) {
          passive = 0;
          break;
        }
      }
    }
    for (let i = 0; i < k; i++) a[i] = passive & (1 << i) ? z[i] : 0;
    for (let outer = 0; outer < this.maxIterations; outer++) {
      // w = b - G a: the negative gradient; a zero variable with w_j > 0 should enter.
      let enter = -1;
      let best = tolerance;
      for (let j = 0; j < k; j++) {
        if (passive & (1 << j)) continue;
        let s = b[j];
        for (let l = 0; l < k; l++) s -= G[j * k + l] * a[l];
        w[j] = s;
        if (s > best) {
          best = s;
          enter = j;
        }
      }
      if (enter < 0) return;
      passive |= 1 << enter;

      for (let inner = 0; inner <= k; inner++) {
        this.solver.solveUnconstrained(passive, b, z);
        let alpha = Infinity;
        let blocking = -1;
        for (let i = 0; i < k; i++) {
          if (!(passive & (1 << i)) || z[i] > 0) continue;
          const ratio = a[i] / (a[i] - z[i]);
          if (ratio < alpha) {
            alpha = ratio;
            blocking = i;
          }
        }
        if (blocking < 0) break;
        if (blocking === enter && a[enter] === 0 && inner === 0) {
          // Rounding made the entering variable non-positive: a is optimal to working precision.
          passive &= ~(1 << enter);
          return;
        }
        for (let i = 0; i < k; i++) {
          if (!(passive & (1 << i))) continue;
          a[i] += alpha * (z[i] - a[i]);
          if (i === blocking || a[i] <= 0) {
            a[i] = 0;
            passive &= ~(1 << i);
          }
        }
      }
      for (let i = 0; i < k; i++) a[i] = passive & (1 << i) ? z[i] : 0;
    }
  }
}
