// The endmember side of linear unmixing, computed once per run: endmember rows as Float64Arrays,
// the k x k Gram matrix G = E^T E and its conditioning. Per pixel only E^T x is left to compute.
import { EigenvalueDecomposition, Matrix } from 'ml-matrix';

export interface GramSystem {
  k: number;
  bands: number;
  /** Endmember j as a Float64Array of length bands. */
  rows: Float64Array[];
  /** Row-major k x k, G[i * k + j] = e_i . e_j. */
  gram: Float64Array;
  /** Largest diagonal entry of G, the scale for tolerances. */
  gramMax: number;
}

/** Below this eigenvalue ratio the endmembers are treated as linearly dependent. */
const MIN_GRAM_CONDITION = 1e-13;

export function buildGramSystem(endmembers: readonly ArrayLike<number>[], bands: number): GramSystem {
  const k = endmembers.length;
  if (k === 0) throw new Error('unmixing needs at least one endmember');
  if (k > bands) throw new Error(`${k} endmembers cannot be separated with only ${bands} bands`);
  const rows = endmembers.map((spectrum, j) => {
    if (spectrum.length !== bands) {
      throw new Error(`endmember ${j} has ${spectrum.length} values but the cube has ${bands} bands`);
    }
    const row = Float64Array.from(spectrum);
    for (let b = 0; b < bands; b++) {
      if (!Number.isFinite(row[b])) throw new Error(`endmember ${j} has a non-finite value at band ${b}`);
    }
    return row;
  });

  const gram = new Float64Array(k * k);
  for (let i = 0; i < k; i++) {
    for (let j = i; j < k; j++) {
      let s = 0;
      const ri = rows[i];
      const rj = rows[j];
      for (let b = 0; b < bands; b++) s += ri[b] * rj[b];
      gram[i * k + j] = s;
      gram[j * k + i] = s;
    }
  }
  let gramMax = 0;
  for (let i = 0; i < k; i++) gramMax = Math.max(gramMax, gram[i * k + i]);
  if (!(gramMax > 0)) throw new Error('every endmember is zero');

  const eigenvalues = new EigenvalueDecomposition(gramMatrix(gram, k, (1 << k) - 1), { assumeSymmetric: true })
    .realEigenvalues;
  const minEigen = Math.min(...eigenvalues);
  const maxEigen = Math.max(...eigenvalues);
  if (!(minEigen > MIN_GRAM_CONDITION * maxEigen)) {
    throw new Error(
      `the ${k} endmembers are linearly dependent (Gram eigenvalue ratio ${(minEigen / maxEigen).toExponential(2)}); remove a duplicate or a mixture of the others`,
    );
  }
  return { k, bands, rows, gram, gramMax };
}

/** The principal sub-matrix of G on the endmembers in mask, as an ml-matrix Matrix. */
export function gramMatrix(gram: Float64Array, k: number, mask: number): Matrix {
  const members: number[] = [];
  for (let i = 0; i < k; i++) if (mask & (1 << i)) members.push(i);
  const m = new Matrix(members.length, members.length);
  members.forEach((gi, r) => members.forEach((gj, c) => m.set(r, c, gram[gi * k + gj])));
  return m;
}
