// Solves the small least-squares problems of active-set unmixing in the Gram domain, for the
// endmember subset named by a bitmask. For k <= TABLE_MAX_K the inverses of all 2^k principal
// sub-Gram matrices are computed once, so a per-pixel solve is one k x k mat-vec and no allocation.
import { CholeskyDecomposition, Matrix } from 'ml-matrix';
import { gramMatrix, type GramSystem } from './gramSystem';

export interface SubsetSolver {
  /** out = argmin over a (zero outside mask) of a^T G a - 2 a^T b. */
  solveUnconstrained(mask: number, b: Float64Array, out: Float64Array): void;
  /** The same with sum(a) = 1: a = H b - mu H 1, mu = (1^T H b - 1) / (1^T H 1), H = G_SS^-1. */
  solveSumToOne(mask: number, b: Float64Array, out: Float64Array): void;
}

/** 2^12 subsets x 144 doubles = 4.7 MB, still cheap to build; beyond that solve on the fly. */
export const TABLE_MAX_K = 12;

export function createSubsetSolver(system: GramSystem): SubsetSolver {
  return system.k <= TABLE_MAX_K ? new TableSubsetSolver(system) : new CholeskySubsetSolver(system);
}

class TableSubsetSolver implements SubsetSolver {
  private readonly k: number;
  /** inverse[mask * k * k + i * k + j], zero outside the subset so mat-vecs need no branches. */
  private readonly inverse: Float64Array;
  /** rowSums[mask * k + i] = (H 1)_i. */
  private readonly rowSums: Float64Array;
  /** totals[mask] = 1^T H 1. */
  private readonly totals: Float64Array;

  constructor(system: GramSystem) {
    const k = system.k;
    const subsets = 1 << k;
    this.k = k;
    this.inverse = new Float64Array(subsets * k * k);
    this.rowSums = new Float64Array(subsets * k);
    this.totals = new Float64Array(subsets);
    for (let mask = 1; mask < subsets; mask++) {
      const sub = gramMatrix(system.gram, k, mask);
      const inv = new CholeskyDecomposition(sub).solve(Matrix.eye(sub.rows));
      const members: number[] = [];
      for (let i = 0; i < k; i++) if (mask & (1 << i)) members.push(i);
      let total = 0;
      members.forEach((gi, r) => {
        let rowSum = 0;
        members.forEach((gj, c) => {
          // Average the two triangles so H stays exactly symmetric.
          const v = 0.5 * (inv.get(r, c) + inv.get(c, r));
          this.inverse[mask * k * k + gi * k + gj] = v;
          rowSum += v;
        });
        this.rowSums[mask * k + gi] = rowSum;
        total += rowSum;
      });
      this.totals[mask] = total;
    }
  }

  solveUnconstrained(mask: number, b: Float64Array, out: Float64Array): void {
    const k = this.k;
    const inv = this.inverse;
    let o = mask * k * k;
    for (let i = 0; i < k; i++) {
      let s = 0;
      for (let j = 0; j < k; j++) s += inv[o + j] * b[j];
      out[i] = s;
      o += k;
    }
  }

  solveSumToOne(mask: number, b: Float64Array, out: Float64Array): void {
    const k = this.k;
    const inv = this.inverse;
    const h = this.rowSums;
    const ho = mask * k;
    let o = mask * k * k;
    let hb = 0;
    for (let i = 0; i < k; i++) {
      let s = 0;
      for (let j = 0; j < k; j++) s += inv[o + j] * b[j];
      out[i] = s;
      hb += h[ho + i] * b[i];
      o += k;
    }
    const mu = (hb - 1) / this.totals[mask];
    for (let i = 0; i < k; i++) out[i] -= mu * h[ho + i];
  }
}

/** For many endmembers: a Cholesky factorisation per solve, in preallocated scratch. */
class CholeskySubsetSolver implements SubsetSolver {
  private readonly k: number;
  private readonly gram: Float64Array;
  private readonly factor: Float64Array;
  private readonly members: Int32Array;
  private readonly rhs: Float64Array;
  private readonly ones: Float64Array;

  constructor(system: GramSystem) {
    this.k = system.k;
    this.gram = system.gram;
    this.factor = new Float64Array(system.k * system.k);
    this.members = new Int32Array(system.k);
    this.rhs = new Float64Array(system.k);
    this.ones = new Float64Array(system.k);
  }

  /** Factors G_SS into L L^T (lower, row-major n x n); returns n. */
  private factorize(mask: number): number {
    const k = this.k;
    const L = this.factor;
    let n = 0;
    for (let i = 0; i < k; i++) if (mask & (1 << i)) this.members[n++] = i;
    for (let r = 0; r < n; r++) {
      for (let c = 0; c <= r; c++) {
        let s = this.gram[this.members[r] * k + this.members[c]];
        for (let t = 0; t < c; t++) s -= L[r * n + t] * L[c * n + t];
        L[r * n + c] = r === c ? Math.sqrt(s) : s / L[c * n + c];
      }
    }
    return n;
  }

  /** Solves L L^T y = v in place (v length n). */
  private substitute(n: number, v: Float64Array): void {
    const L = this.factor;
    for (let r = 0; r < n; r++) {
      let s = v[r];
      for (let t = 0; t < r; t++) s -= L[r * n + t] * v[t];
      v[r] = s / L[r * n + r];
    }
    for (let r = n - 1; r >= 0; r--) {
      let s = v[r];
      for (let t = r + 1; t < n; t++) s -= L[t * n + r] * v[t];
      v[r] = s / L[r * n + r];
    }
  }

  solveUnconstrained(mask: number, b: Float64Array, out: Float64Array): void {
    const n = this.factorize(mask);
    for (let r = 0; r < n; r++) this.rhs[r] = b[this.members[r]];
    this.substitute(n, this.rhs);
    out.fill(0);
    for (let r = 0; r < n; r++) out[this.members[r]] = this.rhs[r];
  }

  solveSumToOne(mask: number, b: Float64Array, out: Float64Array): void {
    const n = this.factorize(mask);
    for (let r = 0; r < n; r++) {
      this.rhs[r] = b[this.members[r]];
      this.ones[r] = 1;
    }
    this.substitute(n, this.rhs);
    this.substitute(n, this.ones);
    let hb = 0;
    let total = 0;
    for (let r = 0; r < n; r++) {
      hb += this.rhs[r];
      total += this.ones[r];
    }
    // 1^T H b = sum of H b because H is symmetric.
    const mu = (hb - 1) / total;
    out.fill(0);
    for (let r = 0; r < n; r++) out[this.members[r]] = this.rhs[r] - mu * this.ones[r];
  }
}
