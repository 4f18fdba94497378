// Linear spectral unmixing of a HyperCube: per pixel, abundances a minimising ||E a - x||
// unconstrained (UCLS), with a >= 0 (NNLS) or with a >= 0 and sum(a) = 1 (FCLS). Everything is
// solved in the k x k Gram domain, so a pixel costs k + 1 dot products over its bands plus a few
// tiny mat-vecs, and the loop allocates nothing. A pixel range, progress and cancellation let a
// Web Worker take a slice of the cube.
import { FclsGramSolver } from './fclsGram';
import { buildGramSystem } from './gramSystem';
import type { HyperCube } from './hyperCube';
import { NnlsGramSolver } from './nnlsGram';
import { createSubsetSolver, type SubsetSolver } from './subsetSolver';

export type UnmixMethod = 'ucls' | 'nnls' | 'fcls';

export interface UnmixOptions {
  method: UnmixMethod;
  /** First pixel (y * width + x) to unmix; default 0. */
  pixelStart?: number;
  /** One past the last pixel; default width * height. */
  pixelEnd?: number;
  /** Called with the fraction done, every few thousand pixels and at the end. */
  onProgress?: (fraction: number) => void;
  /** Checked with each progress step; when true the run throws an AbortError. */
  signal?: { aborted: boolean };
}

export interface UnmixResult {
  /** abundances[(p - pixelStart) * k + j] for pixel p and endmember j. */
  abundances: Float32Array;
  /** rmse[p - pixelStart] = sqrt(||E a - x||^2 / bands). */
  rmse: Float32Array;
}

const PROGRESS_PIXELS = 16384;

/**
 * One pixel against three endmember rows: out[o + j] = e_j . x and out[o + 3] = x . x.
 * The sums run in the same order as projectPixelPair, so a pixel gets bit-identical results
 * whether it is unmixed in a pair or alone (a Worker's slice may start at an odd pixel).
 */
function projectPixelGroup(
  data: Float32Array,
  offset: number,
  bands: number,
  r0: Float64Array,
  r1: Float64Array,
  r2: Float64Array,
  out: Float64Array,
  o: number,
): void {
  let xx = 0;
  let s0 = 0;
  let s1 = 0;
  let s2 = 0;
  for (let i = 0; i < bands; i++) {
    const x = data[offset + i];
    xx += x * x;
    s0 += r0[i] * x;
    s1 += r1[i] * x;
    s2 += r2[i] * x;
  }
  out[o] = s0;
  out[o + 1] = s1;
  out[o + 2] = s2;
  out[o + 3] = xx;
}

/**
 * Two neighbouring pixels against three endmember rows in one pass: each endmember sample is
 * loaded once for both, and the eight sums are independent chains (measured ~1.3x over one
 * pixel at a time). Writes the first pixel's sums at out[oa..oa+3], the second's at out[ob..].
 */
function projectPixelPair(
  data: Float32Array,
  offset: number,
  bands: number,
  r0: Float64Array,
  r1: Float64Array,
  r2: Float64Array,
  out: Float64Array,
  oa: number,
  ob: number,
): void {
  const next = offset + bands;
  let xx = 0;
  let s0 = 0;
  let s1 = 0;
  let s2 = 0;
  let yy = 0;
  let t0 = 0;
  let t1 = 0;
  let t2 = 0;
  for (let i = 0; i < bands; i++) {
    const e0 = r0[i];
    const e1 = r1[i];
    const e2 = r2[i];
    const x = data[offset + i];
    const y = data[next + i];
    xx += x * x;
    s0 += e0 * x;
    s1 += e1 * x;
    s2 += e2 * x;
    yy += y * y;
    t0 += e0 * y;
    t1 += e1 * y;
    t2 += e2 * y;
  }
  out[oa] = s0;
  out[oa + 1] = s1;
  out[oa + 2] = s2;
  out[oa + 3] = xx;
  out[ob] = t0;
  out[ob + 1] = t1;
  out[ob + 2] = t2;
  out[ob + 3] = yy;
}

interface UnmixRun {
  method: UnmixMethod;
  data: Float32Array;
  bands: number;
  k: number;
  gram: Float64Array;
  /** Endmember rows padded with zero rows to a multiple of three (one kernel pass each). */
  padded: Float64Array[];
  subsets: SubsetSolver;
  nnls: NnlsGramSolver;
  fcls: FclsGramSolver;
  b: Float64Array;
  a: Float64Array;
  /**
   * Kernel output for two pixels: per pixel a block of `stride` values, the dot products of
   * group g at 4g..4g+2 and x.x at 4g+3 (every group computes it; the copy in group 0 is used).
   */
  sums: Float64Array;
  stride: number;
  abundances: Float32Array | Float64Array;
  rmse: Float32Array | Float64Array;
  start: number;
}

/** Solves pixel p from its kernel sums at sums[o..], writing its abundances and rmse. */
function solvePixel(run: UnmixRun, p: number, o: number): void {
  const { method, bands, k, gram: G, subsets, nnls, fcls, b, a, sums, abundances, rmse, start } = run;
  for (let j = 0; j < k; j++) b[j] = sums[o + j + (j - (j % 3)) / 3];
  const xx = sums[o + 3];
  if (method === 'fcls') fcls.solve(b, xx, a);
  else if (method === 'nnls') nnls.solve(b, xx, a);
  else subsets.solveUnconstrained((1 << k) - 1, b, a);

  // ||E a - x||^2 = ||x||^2 - 2 a.b + a^T G a: no second pass over the bands.
  let residual = xx;
  const out = (p - start) * k;
  for (let i = 0; i < k; i++) {
    let gi = 0;
    for (let j = 0; j < k; j++) gi += G[i * k + j] * a[j];
    residual += a[i] * (gi - 2 * b[i]);
    abundances[out + i] = a[i];
  }
  rmse[p - start] = Math.sqrt(residual > 0 ? residual / bands : 0);
}

/** The hot loop over pixels [from, to), a function of its own so the JIT optimises it whole. */
function unmixPixels(run: UnmixRun, from: number, to: number): void {
  const { data, bands, padded, sums, stride } = run;
  const groups = padded.length / 3;
  let p = from;
  for (; p + 1 < to; p += 2) {
    for (let g = 0; g < groups; g++) {
      projectPixelPair(data, p * bands, bands, padded[3 * g], padded[3 * g + 1], padded[3 * g + 2], sums, 4 * g, stride + 4 * g);
    }
    solvePixel(run, p, 0);
    solvePixel(run, p + 1, stride);
  }
  if (p < to) {
    for (let g = 0; g < groups; g++) {
      projectPixelGroup(data, p * bands, bands, padded[3 * g], padded[3 * g + 1], padded[3 * g + 2], sums, 4 * g);
    }
    solvePixel(run, p, 0);
  }
}

function abortError(): Error {
  const error = new Error('unmixing aborted');
  error.name = 'AbortError';
  return error;
}

export function unmix(
  cube: HyperCube,
  endmembers: ArrayLike<number>[],
  options: UnmixOptions,
): UnmixResult {
  const pixels = cube.width * cube.height;
  const count = (options.pixelEnd ?? pixels) - (options.pixelStart ?? 0);
  const k = endmembers.length;
  const result = {
    abundances: new Float32Array(Math.max(0, count * k)),
    rmse: new Float32Array(Math.max(0, count)),
  };
  unmixInto(cube, endmembers, options, result);
  return result;
}

/** Output arrays for unmixInto: views on shared memory, or Float64Array for full precision. */
export interface UnmixOutput {
  abundances: Float32Array | Float64Array;
  rmse: Float32Array | Float64Array;
}

/** unmix() writing into caller-owned arrays of (pixelEnd - pixelStart) x k and (pixelEnd - pixelStart). */
export function unmixInto(
  cube: HyperCube,
  endmembers: ArrayLike<number>[],
  options: UnmixOptions,
  output: UnmixOutput,
): void {
  const { bands, data } = cube;
  const pixels = cube.width * cube.height;
  if (data.length !== pixels * bands) {
    throw new Error(`cube data has ${data.length} samples, expected ${cube.width} x ${cube.height} x ${bands}`);
  }
  const method = options.method;
  if (method !== 'ucls' && method !== 'nnls' && method !== 'fcls') {
    throw new Error(`unknown unmixing method ${JSON.stringify(method)} (expected ucls, nnls or fcls)`);
  }
  const start = options.pixelStart ?? 0;
  const end = options.pixelEnd ?? pixels;
  if (!Number.isInteger(start) || !Number.isInteger(end) || start < 0 || end > pixels || start > end) {
    throw new Error(`pixel range ${start}..${end} is not within 0..${pixels}`);
  }

  const system = buildGramSystem(endmembers, bands);
  const k = system.k;
  const subsets = createSubsetSolver(system);
  const nnls = new NnlsGramSolver(system, subsets);
  const fcls = new FclsGramSolver(system, subsets);
  const zero = new Float64Array(bands);
  const padded = system.rows.slice();
  while (padded.length % 3 !== 0) padded.push(zero);
  const stride = (padded.length / 3) * 4;

  const count = end - start;
  if (output.abundances.length !== count * k || output.rmse.length !== count) {
    throw new Error(`unmix output must hold ${count} x ${k} abundances and ${count} rmse values`);
  }
  const run: UnmixRun = {
    method,
    data,
    bands,
    k,
    gram: system.gram,
    padded,
    subsets,
    nnls,
    fcls,
    b: new Float64Array(k),
    a: new Float64Array(k),
    sums: new Float64Array(2 * stride),
    stride,
    abundances: output.abundances,
    rmse: output.rmse,
    start,
  };
  const { onProgress, signal } = options;
  for (let chunkStart = start; chunkStart < end; chunkStart += PROGRESS_PIXELS) {
    if (signal?.aborted) throw abortError();
    const chunkEnd = Math.min(end, chunkStart + PROGRESS_PIXELS);
    unmixPixels(run, chunkStart, chunkEnd);
    onProgress?.((chunkEnd - start) / count);
  }
  if (count === 0) onProgress?.(1);
}
