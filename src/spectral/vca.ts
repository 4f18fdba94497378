// Vertex Component Analysis: Nascimento & Bioucas-Dias 2005, "Vertex component analysis: a fast
// algorithm to unmix hyperspectral data", IEEE TGRS 43(4). Finds k pixels at the vertices of the
// data simplex by repeated projection onto a direction orthogonal to the vertices found so far;
// the SNR test chooses between the paper's two projections, as in the authors' MATLAB code.
import { cubeStatistics, leadingEigenvectors } from './cubeStatistics';
import type { EndmemberExtraction } from './endmemberExtraction';
import type { HyperCube } from './hyperCube';
import { seededRandom } from './seededRandom';

export interface VcaOptions {
  seed?: number;
  /** Pixels used to estimate the signal subspace; larger cubes are sampled on a regular stride. */
  subspaceSamples?: number;
  /** Signal-to-noise ratio in dB; estimated from the data when omitted. */
  snrDb?: number;
}

export function vca(cube: HyperCube, k: number, options: VcaOptions = {}): EndmemberExtraction {
  const { bands, data } = cube;
  const pixels = cube.width * cube.height;
  if (!Number.isInteger(k) || k < 1) throw new Error(`vca needs a positive number of endmembers, got ${k}`);
  if (k > bands) throw new Error(`vca cannot find ${k} endmembers in ${bands} bands`);
  if (k > pixels) throw new Error(`vca cannot find ${k} endmembers among ${pixels} pixels`);
  const random = seededRandom(options.seed ?? 1);

  const stats = cubeStatistics(cube, options.subspaceSamples ?? 65536);
  const { mean, power, samples, stride } = stats;
  const covarianceBasis = leadingEigenvectors(stats.covariance, k);
  let snrDb = options.snrDb;
  if (snrDb === undefined) {
    // P_x: power of the projection onto the k-dimensional signal subspace (plus the mean).
    let projectedPower = 0;
    for (let p = 0; p < pixels; p += stride) {
      const o = p * bands;
      for (const u of covarianceBasis) {
        let s = 0;
        for (let i = 0; i < bands; i++) s += u[i] * (data[o + i] - mean[i]);
        projectedPower += s * s;
      }
    }
    let meanPower = 0;
    for (let i = 0; i < bands; i++) meanPower += mean[i] * mean[i];
    const signalPower = projectedPower / samples + meanPower;
    snrDb = 10 * Math.log10((signalPower - (k / bands) * power) / (power - signalPower));
    if (Number.isNaN(snrDb)) snrDb = Infinity;
  }
  const snrThresholdDb = 15 + 10 * Math.log10(k);

  // y: each pixel as a k-vector, so that the vertices of the data simplex are its extremes.
  const y = new Float64Array(pixels * k);
  if (snrDb < snrThresholdDb) {
    // Low SNR: project the centred data onto k - 1 principal axes and lift by a constant c.
    const basis = covarianceBasis.slice(0, k - 1);
    let c = 0;
    for (let p = 0; p < pixels; p++) {
      const o = p * bands;
      let norm = 0;
      for (let d = 0; d < k - 1; d++) {
        let s = 0;
        const u = basis[d];
        for (let i = 0; i < bands; i++) s += u[i] * (data[o + i] - mean[i]);
        y[p * k + d] = s;
        norm += s * s;
      }
      c = Math.max(c, Math.sqrt(norm));
    }
    for (let p = 0; p < pixels; p++) y[p * k + k - 1] = c;
  } else {
    // High SNR: project onto the k leading axes of R R^T / N, then perspective-project onto the
    // hyperplane u^T y = 1 with u the mean projection.
    const basis = leadingEigenvectors(stats.correlation, k);
    const u = new Float64Array(k);
    for (let p = 0; p < pixels; p++) {
      const o = p * bands;
      for (let d = 0; d < k; d++) {
        let s = 0;
        const e = basis[d];
        for (let i = 0; i < bands; i++) s += e[i] * data[o + i];
        y[p * k + d] = s;
        u[d] += s;
      }
    }
    for (let d = 0; d < k; d++) u[d] /= pixels;
    for (let p = 0; p < pixels; p++) {
      let s = 0;
      for (let d = 0; d < k; d++) s += y[p * k + d] * u[d];
      // A pixel orthogonal to the mean has no perspective image; it cannot be a vertex.
      const scale = Math.abs(s) > 1e-300 ? 1 / s : 0;
      for (let d = 0; d < k; d++) y[p * k + d] *= scale;
    }
  }

  // Orthonormal basis of the span of the chosen vertices, extended one vector per step
  // (the paper's f = (I - A A^#) w, done by Gram-Schmidt instead of a pseudo-inverse).
  const pixelIndices: number[] = [];
  const basis: Float64Array[] = [];
  const initial = new Float64Array(k);
  initial[k - 1] = 1; // the paper's A starts as e_k
  const f = new Float64Array(k);
  for (let step = 0; step < k; step++) {
    const span = step === 0 ? [initial] : basis;
    let norm = 0;
    for (let attempt = 0; attempt < 32 && !(norm > 1e-9); attempt++) {
      for (let d = 0; d < k; d++) f[d] = random();
      for (const q of span) {
        let dot = 0;
        for (let d = 0; d < k; d++) dot += q[d] * f[d];
        for (let d = 0; d < k; d++) f[d] -= dot * q[d];
      }
      norm = Math.hypot(...f);
    }
    let best = -1;
    let bestValue = -Infinity;
    for (let p = 0; p < pixels; p++) {
      let v = 0;
      for (let d = 0; d < k; d++) v += f[d] * y[p * k + d];
      v = Math.abs(v);
      if (v > bestValue) {
        bestValue = v;
        best = p;
      }
    }
    pixelIndices.push(best);
    const q = Float64Array.from(y.subarray(best * k, best * k + k));
    for (const r of basis) {
      let dot = 0;
      for (let d = 0; d < k; d++) dot += r[d] * q[d];
      for (let d = 0; d < k; d++) q[d] -= dot * r[d];
    }
    const qNorm = Math.hypot(...q);
    if (qNorm > 1e-12) {
      for (let d = 0; d < k; d++) q[d] /= qNorm;
      basis.push(q);
    }
  }

  const endmembers = pixelIndices.map((p) => Float64Array.from(data.subarray(p * bands, p * bands + bands)));
  return { endmembers, pixelIndices };
}
