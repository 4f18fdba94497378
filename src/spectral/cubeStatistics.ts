// Second-order statistics of a cube's spectra (mean, correlation, covariance), the signal
// subspace that VCA and N-FINDR project onto. Large cubes are sampled on a regular pixel stride,
// as a few tens of thousands of spectra pin down a 100-band covariance well.
import { EigenvalueDecomposition, Matrix } from 'ml-matrix';
import type { HyperCube } from './hyperCube';

export interface CubeStatistics {
  mean: Float64Array;
  /** R R^T / N. */
  correlation: Matrix;
  /** Correlation minus mean mean^T. */
  covariance: Matrix;
  /** Mean squared norm of a spectrum. */
  power: number;
  samples: number;
  /** Every stride-th pixel was used. */
  stride: number;
}

export function cubeStatistics(cube: HyperCube, sampleTarget = 65536): CubeStatistics {
  const { bands, data } = cube;
  const pixels = cube.width * cube.height;
  const stride = Math.max(1, Math.floor(pixels / sampleTarget));
  const mean = new Float64Array(bands);
  const sums = new Float64Array(bands * bands);
  let samples = 0;
  let power = 0;
  for (let p = 0; p < pixels; p += stride) {
    const o = p * bands;
    for (let i = 0; i < bands; i++) {
      const xi = data[o + i];
      mean[i] += xi;
      power += xi * xi;
      for (let j = i; j < bands; j++) sums[i * bands + j] += xi * data[o + j];
    }
    samples++;
  }
  for (let i = 0; i < bands; i++) mean[i] /= samples;
  const correlation = new Matrix(bands, bands);
  const covariance = new Matrix(bands, bands);
  for (let i = 0; i < bands; i++) {
    for (let j = i; j < bands; j++) {
      const r = sums[i * bands + j] / samples;
      const c = r - mean[i] * mean[j];
      correlation.set(i, j, r);
      correlation.set(j, i, r);
      covariance.set(i, j, c);
      covariance.set(j, i, c);
    }
  }
  return { mean, correlation, covariance, power: power / samples, samples, stride };
}

/** The d eigenvectors of a symmetric matrix with the largest eigenvalues, largest first. */
export function leadingEigenvectors(matrix: Matrix, d: number): Float64Array[] {
  const evd = new EigenvalueDecomposition(matrix, { assumeSymmetric: true });
  const values = evd.realEigenvalues;
  const order = values.map((_, i) => i).sort((i, j) => values[j] - values[i]);
  const vectors = evd.eigenvectorMatrix;
  return order.slice(0, d).map((column) => Float64Array.from(vectors.getColumn(column)));
}
