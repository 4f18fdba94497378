// Worker-thread side of the streamed bake: decodes one block of a cube (raw ENVI chunks, or an
// already decoded TIFF tile), unmixes it in the Gram domain and returns its abundances, RMSE and
// the block's sums for the statistics. One per core; the main thread only reads and writes.
import { parentPort } from 'node:worker_threads';
import { decodeEnviBlock, unmixInto, type EnviHeader, type UnmixMethod } from '../../src/spectral';

export interface ThreadInit {
  endmembers: Float64Array[];
  method: UnmixMethod;
  bands: number;
  /** Present for ENVI: blocks then come as raw chunks. */
  header: EnviHeader | null;
  /** RMSE is histogrammed on 0 .. rmseScale. */
  rmseScale: number;
  /** The sample the app reads instead of a cube over its budget: every `sampleStride`-th pixel of every `sampleStride`-th line. */
  sampleStride: number;
}

export interface ThreadJob {
  id: number;
  y0: number;
  lines: number;
  x0: number;
  width: number;
  /** Raw ENVI chunks (transferred), or null when `data` holds the decoded block. */
  chunks: Uint8Array[] | null;
  data: Float32Array | null;
}

export const HISTOGRAM_BINS = 64;

export interface ThreadResult {
  id: number;
  /** [(pixel) * k + j] for the block's pixels. */
  abundances: Float32Array;
  rmse: Float32Array;
  /** Sum over the block's pixels of each band. */
  spectrumSum: Float64Array;
  /** Sum of a_j and of a_j^2, then of rmse and rmse^2. */
  sums: Float64Array;
  rmseMax: number;
  /** HISTOGRAM_BINS counts per map (k abundances on 0..1, then RMSE on 0..rmseScale). */
  histogram: Uint32Array;
  /** The block's sample pixels (lines y % stride == 0, pixels x % stride == 0), band-interleaved by pixel. */
  sample: Float32Array;
}

/** Sample lines of a block and sample pixels of a line, for a stride. */
export function sampleGrid(y0: number, lines: number, width: number, stride: number): { firstLine: number; lineCount: number; perLine: number } {
  const firstLine = Math.ceil(y0 / stride);
  const end = Math.ceil((y0 + lines) / stride);
  return { firstLine, lineCount: Math.max(0, end - firstLine), perLine: Math.ceil(width / stride) };
}

export type ThreadMessage = { result: ThreadResult } | { error: string };

let init: ThreadInit | null = null;

/** One block, decoded and unmixed (also called in-process when the cube is a single block). */
export function unmixBlock(job: ThreadJob, setup: ThreadInit): ThreadResult {
  const { endmembers, method, bands, header, rmseScale, sampleStride } = setup;
  const k = endmembers.length;
  const pixels = job.lines * job.width;
  let data = job.data;
  if (data === null) {
    data = new Float32Array(pixels * bands);
    decodeEnviBlock(header!, job.chunks!, job.y0, job.lines, job.x0, job.width, data);
  }
  const cube = { width: job.width, height: job.lines, bands, wavelengths: new Float64Array(bands), data };
  const abundances = new Float32Array(pixels * k);
  const rmse = new Float32Array(pixels);
  unmixInto(cube, endmembers, { method }, { abundances, rmse });
  const spectrumSum = new Float64Array(bands);
  for (let p = 0; p < pixels; p++) for (let b = 0, o = p * bands; b < bands; b++) spectrumSum[b] += data[o + b];
  const sums = new Float64Array(2 * k + 2);
  const histogram = new Uint32Array((k + 1) * HISTOGRAM_BINS);
  let rmseMax = 0;
  for (let p = 0; p < pixels; p++) {
    for (let j = 0; j < k; j++) {
      const a = abundances[p * k + j];
      sums[2 * j] += a;
      sums[2 * j + 1] += a * a;
      histogram[j * HISTOGRAM_BINS + Math.min(HISTOGRAM_BINS - 1, Math.max(0, Math.floor(a * HISTOGRAM_BINS)))]++;
    }
    const e = rmse[p];
    sums[2 * k] += e;
    sums[2 * k + 1] += e * e;
    if (e > rmseMax) rmseMax = e;
    histogram[k * HISTOGRAM_BINS + Math.min(HISTOGRAM_BINS - 1, Math.floor((e / rmseScale) * HISTOGRAM_BINS))]++;
  }
  // The sample: copied as decoded (the reflectance the app would have read), not as unmixed.
  const grid = sampleGrid(job.y0, job.lines, job.width, sampleStride);
  const sample = new Float32Array(grid.lineCount * grid.perLine * bands);
  for (let l = 0; l < grid.lineCount; l++) {
    const row = (grid.firstLine + l) * sampleStride - job.y0;
    for (let i = 0; i < grid.perLine; i++) {
      const o = (row * job.width + i * sampleStride) * bands;
      sample.set(data.subarray(o, o + bands), (l * grid.perLine + i) * bands);
    }
  }
  return { id: job.id, abundances, rmse, spectrumSum, sums, rmseMax, histogram, sample };
}

if (parentPort) {
  const port = parentPort;
  port.on('message', (message: { init: ThreadInit } | { job: ThreadJob }) => {
    if ('init' in message) {
      init = message.init;
      return;
    }
    try {
      const result = unmixBlock(message.job, init!);
      port.postMessage({ result } satisfies ThreadMessage, [result.abundances.buffer as ArrayBuffer, result.rmse.buffer as ArrayBuffer, result.sample.buffer as ArrayBuffer]);
    } catch (e) {
      port.postMessage({ error: (e as Error).message } satisfies ThreadMessage);
    }
  });
}
