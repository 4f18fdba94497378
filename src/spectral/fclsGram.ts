// Fully constrained least squares for one pixel in the Gram domain: min a^T G a - 2 a^T b with
// a >= 0 and sum(a) = 1, solved exactly by the primal active-set method for convex QP
// (Nocedal & Wright 2006, Algorithm 16.3) started from the best vertex. Each subproblem is the
// sum-to-one equality-constrained least squares on the free set, solved through its KKT system.
import type { GramSystem } from './gramSystem';
import type { SubsetSolver } from './subsetSolver';

const RELATIVE_TOLERANCE = 1e-11;

export class FclsGramSolver {
  private readonly k: number;
  private readonly gram: Float64Array;
  private readonly solver: SubsetSolver;
  private readonly gramMax: number;
  private readonly sqrtGramMax: number;
  private readonly z: Float64Array;
  private readonly gradient: Float64Array;
  private readonly maxIterations: number;

  constructor(system: GramSystem, solver: SubsetSolver) {
    this.k = system.k;
    this.gram = system.gram;
    this.solver = solver;
    this.gramMax = system.gramMax;
    this.sqrtGramMax = Math.sqrt(system.gramMax);
    this.z = new Float64Array(system.k);
    this.gradient = new Float64Array(system.k);
    this.maxIterations = 4 * system.k + 10;
  }

  /** Writes the FCLS abundances for E^T x = b, ||x||^2 = xx into a. */
  solve(b: Float64Array, xx: number, a: Float64Array): void {
    const k = this.k;
    const G = this.gram;
    const z = this.z;
    const g = this.gradient;
    const full = (1 << k) - 1;

    this.solver.solveSumToOne(full, b, z);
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

    // Guess the free set as where that solution is positive (right whenever it only pushed
    // abundances of absent endmembers below zero). If the guess's own solution is feasible it
    // is a valid start, optimal on its free set, and the KKT check below decides.
    let free = 0;
    for (let i = 0; i < k; i++) if (z[i] > 0) free |= 1 << i;
    let started = false;
    if (free !== 0) {
      this.solver.solveSumToOne(free, b, z);
      started = true;
      for (let i = 0; i < k; i++) {
        if (free & (1 << i) && !(z[i] >= 0)) {
          started = false;
          break;
        }
      }
      if (started) for (let i = 0; i < k; i++) a[i] = free & (1 << i) ? z[i] : 0;
    }
    if (!started) {
      // Otherwise start from the vertex e_j with the lowest objective G_jj - 2 b_j.
      let best = 0;
      let bestValue = Infinity;
      for (let j = 0; j < k; j++) {
        const v = G[j * k + j] - 2 * b[j];
        if (v < bestValue) {
          bestValue = v;
          best = j;
        }
        a[j] = 0;
      }
      a[best] = 1;
      free = 1 << best;
    }
    let entered = -1;
    let optimalOnFree = started;
    const tolerance = RELATIVE_TOLERANCE * (this.gramMax + this.sqrtGramMax * Math.sqrt(xx));

    for (let iteration = 0; iteration < this.maxIterations; iteration++) {
      if (!optimalOnFree) {
        this.solver.solveSumToOne(free, b, z);
        let alpha = Infinity;
        let blocking = -1;
        for (let i = 0; i < k; i++) {
          if (!(free & (1 << i)) || z[i] >= 0) continue;
          const ratio = a[i] / (a[i] - z[i]);
          if (ratio < alpha) {
            alpha = ratio;
            blocking = i;
          }
        }
        if (blocking >= 0) {
          if (blocking === entered && a[entered] === 0) return; // rounding: current a is optimal
          for (let i = 0; i < k; i++) {
            if (!(free & (1 << i))) continue;
            a[i] += alpha * (z[i] - a[i]);
            if (i === blocking || a[i] <= 0) {
              a[i] = 0;
              free &= ~(1 << i);
            }
          }
          entered = -1;
          continue;
        }
        for (let i = 0; i < k; i++) a[i] = free & (1 << i) ? z[i] : 0;
      }
      optimalOnFree = false;

      // KKT: gradient g = G a - b; on the free set g_i = -mu; a fixed variable may leave its
      // bound when its multiplier lambda_j = g_j + mu is negative.
      let mu = 0;
      let nFree = 0;
      for (let i = 0; i < k; i++) {
        let s = -b[i];
        for (let l = 0; l < k; l++) s += G[i * k + l] * a[l];
        g[i] = s;
        if (free & (1 << i)) {
          mu -= s;
          nFree++;
        }
      }
      mu /= nFree;
      let enter = -1;
      let most = -tolerance;
      for (let j = 0; j < k; j++) {
        if (free & (1 << j)) continue;
        const lambda = g[j] + mu;
        if (lambda < most) {
          most = lambda;
          enter = j;
        }
      }
      if (enter < 0) return;
      free |= 1 << enter;
      entered = enter;
    }
  }
}
