// The streamed unmixing of one hyperspectral detail: blocks of lines go to one worker thread per
// core (decode + Gram-domain FCLS), come back in any order and are written in order as they come:
// abundances.f32 / rmse.f32 by position, and a mip-mapped PNG tile pyramid of every map with the
// statistics the app needs. Everything goes to `<out>.partial` and is renamed at the end, so an
// interrupted bake (Ctrl-C, a crash) never leaves an output a later step could take for done.
import { EventEmitter } from 'node:events';
import { rmSync } from 'node:fs';
import { cpus } from 'node:os';
import { join } from 'node:path';
import { Worker } from 'node:worker_threads';
import { encode } from 'fast-png';
import type { ObjectFolder } from '../objectFolder';
import type { BakeCube } from './cubeJobs';
import { TilePyramid } from './tilePyramid';
import { HISTOGRAM_BINS, sampleGrid, type ThreadInit, type ThreadJob, type ThreadMessage, type ThreadResult, unmixBlock } from './unmixThread';

export const TILE_SIZE = 256;
/** The RMSE maps and histograms span 0 .. this reflectance (stated in unmixing.json). */
export const RMSE_SCALE = 0.05;
/**
 * The sample the app's spectral model reads when the cube is over the browser's budget: every s-th
 * pixel of every s-th line, s the smallest stride that keeps it within this many pixels (65,536
 * pixels of 128 bands: 32 MiB of Float32). A regular grid, not a mean: the spread of the colours
 * (the model's colour statistics) survives; a 2x2 mean would shrink it.
 */
export const SAMPLE_MAX_PIXELS = 65_536;

/** The sample's stride for a cube: 1 (the whole cube) when it already fits. */
export function sampleStrideFor(width: number, height: number, maxPixels = SAMPLE_MAX_PIXELS): number {
  let s = Math.max(1, Math.ceil(Math.sqrt((width * height) / maxPixels)));
  while (Math.ceil(width / s) * Math.ceil(height / s) > maxPixels) s++;
  return s;
}

/** The sample's ENVI header: Float32, BIP, little-endian, on the cube's wavelengths. */
function sampleHeader(width: number, height: number, wavelengths: ArrayLike<number>, stride: number, detailId: string): string {
  return [
    'ENVI',
    `description = {fadeatlas bake: one pixel in ${stride} x ${stride} of ${detailId.replace(/[{}\r\n]/g, '')}}`,
    `samples = ${width}`,
    `lines = ${height}`,
    `bands = ${wavelengths.length}`,
    'header offset = 0',
    'file type = ENVI Standard',
    'data type = 4',
    'interleave = bip',
    'byte order = 0',
    'wavelength units = Nanometers',
    `wavelength = {${Array.from(wavelengths, (w) => String(w)).join(', ')}}`,
    '',
  ].join('\n');
}

export interface StreamUnmixOptions {
  /** Worker threads; default one per core. */
  workers?: number;
  progress?: (fraction: number, stage?: string) => void;
}

export interface StreamUnmixSummary {
  seconds: number;
  pixelsPerSecond: number;
  meanRmse: number;
  /** Worker threads used (0: the cube was one block, unmixed in this thread). */
  workers: number;
  linesPerBlock: number;
  /** Blocks in flight at most (read, being unmixed, or waiting to be written). */
  inFlight: number;
}

/** A worker that cannot load .ts by itself: a bootstrap registers tsx, then imports the thread. */
function spawnThread(): Worker {
  const url = new URL('./unmixThread.ts', import.meta.url).href;
  const bootstrap = `import('tsx/esm/api').then(({ register }) => { register(); return import(${JSON.stringify(url)}); });`;
  return new Worker(bootstrap, { eval: true });
}

/**
 * The same protocol in this thread, for a cube of one block: starting a worker (tsx compiling the
 * thread's modules) costs more than unmixing a small cube.
 */
class InlineThread extends EventEmitter {
  private setup: ThreadInit | null = null;

  postMessage(message: { init: ThreadInit } | { job: ThreadJob }, _transfer?: unknown): void {
    if ('init' in message) {
      this.setup = message.init;
      return;
    }
    setImmediate(() => {
      try {
        this.emit('message', { result: unmixBlock(message.job, this.setup!) } satisfies ThreadMessage);
      } catch (e) {
        this.emit('message', { error: (e as Error).message } satisfies ThreadMessage);
      }
    });
  }

  async terminate(): Promise<number> {
    return 0;
  }
}

function eta(seconds: number): string {
  return seconds < 90 ? `${Math.ceil(seconds)} s` : `${Math.ceil(seconds / 60)} min`;
}

export async function streamUnmix(
  cube: BakeCube,
  endmembers: Float64Array[],
  endmemberIds: string[],
  access: ObjectFolder,
  outDir: string,
  detailId: string,
  options: StreamUnmixOptions = {},
): Promise<StreamUnmixSummary> {
  const { width, height, bands } = cube;
  const stride = sampleStrideFor(width, height);
  const sampleWidth = Math.ceil(width / stride);
  const sampleHeight = Math.ceil(height / stride);
  const k = endmembers.length;
  const C = k + 1;
  const single = height <= cube.linesPerBlock;
  const n = single ? 1 : Math.max(1, Math.min(options.workers ?? cpus().length, 64));
  const limit = 2 * n;
  const temp = `${outDir}.partial`;
  const pool: (Worker | InlineThread)[] = [];
  // Ctrl-C: stop the threads, remove the partial output, exit as interrupted.
  const onSigint = (): void => {
    for (const w of pool) void w.terminate();
    rmSync(join(access.real, temp), { recursive: true, force: true });
    process.stderr.write(`\ninterrupted: removed ${temp}; ${outDir} is unchanged\n`);
    process.exit(130);
  };
  process.once('SIGINT', onSigint);
  const t0 = performance.now();
  const handles: Awaited<ReturnType<ObjectFolder['openWrite']>>[] = [];
  try {
    await access.remove(temp, 'bake');
    const abundanceFile = await access.openWrite(`${temp}/abundances.f32`, 'bake');
    handles.push(abundanceFile);
    const rmseFile = await access.openWrite(`${temp}/rmse.f32`, 'bake');
    handles.push(rmseFile);
    const sampleFile = await access.openWrite(`${temp}/sample.f32`, 'bake');
    handles.push(sampleFile);
    const mapIds = [...endmemberIds, 'rmse'];
    const grey = new Uint8Array(TILE_SIZE * TILE_SIZE);
    const pyramid = new TilePyramid(width, height, C, TILE_SIZE, async (level, tx, ty, w, h, values) => {
      for (let c = 0; c < C; c++) {
        const scale = c < k ? 255 : 255 / RMSE_SCALE;
        const g = grey.subarray(0, w * h);
        for (let p = 0; p < w * h; p++) g[p] = Math.round(Math.min(255, Math.max(0, values[p * C + c] * scale)));
        await access.write(`${temp}/tiles/${mapIds[c]}/${level}/${tx}_${ty}.png`, encode({ width: w, height: h, data: g, channels: 1, depth: 8 }), 'bake');
      }
    });

    const spectrumSum = new Float64Array(bands);
    const sums = new Float64Array(2 * k + 2);
    const histogram = new Uint32Array(C * HISTOGRAM_BINS);
    let rmseMax = 0;
    let linesDone = 0;

    const results = new Map<number, { result: ThreadResult; y0: number; lines: number }>();
    const starts = new Map<number, { y0: number; lines: number }>();
    let next = 0;
    let inflight = 0;
    let failure: Error | null = null;
    let wake: (() => void) | null = null;
    const notify = (): void => {
      const w = wake;
      wake = null;
      w?.();
    };
    const writeOne = async (result: ThreadResult, y0: number, lines: number): Promise<void> => {
      const px = lines * width;
      await abundanceFile.write(new Uint8Array(result.abundances.buffer), 0, px * k * 4, y0 * width * k * 4);
      await rmseFile.write(new Uint8Array(result.rmse.buffer), 0, px * 4, y0 * width * 4);
      if (result.sample.length) {
        const firstLine = sampleGrid(y0, lines, width, stride).firstLine;
        await sampleFile.write(new Uint8Array(result.sample.buffer, result.sample.byteOffset, result.sample.byteLength), 0, result.sample.byteLength, firstLine * sampleWidth * bands * 4);
      }
      const rows = new Float32Array(px * C);
      for (let p = 0; p < px; p++) {
        for (let j = 0; j < k; j++) rows[p * C + j] = result.abundances[p * k + j];
        rows[p * C + k] = result.rmse[p];
      }
      await pyramid.push(rows, lines);
      for (let b = 0; b < bands; b++) spectrumSum[b] += result.spectrumSum[b];
      for (let i = 0; i < sums.length; i++) sums[i] += result.sums[i];
      for (let i = 0; i < histogram.length; i++) histogram[i] += result.histogram[i];
      rmseMax = Math.max(rmseMax, result.rmseMax);
      linesDone += lines;
      const elapsed = (performance.now() - t0) / 1000;
      const rate = (linesDone * width) / Math.max(elapsed, 1e-3);
      options.progress?.(linesDone / height, `${detailId}, ${(rate / 1e6).toFixed(2)} Mpx/s, about ${eta(((height - linesDone) * width) / rate)} left`);
    };
    let writing: Promise<void> = Promise.resolve();
    const drain = async (): Promise<void> => {
      while (failure === null && results.has(next)) {
        const r = results.get(next)!;
        results.delete(next);
        await writeOne(r.result, r.y0, r.lines);
        next++;
        inflight--;
        notify();
      }
    };
    const fail = (e: Error): void => {
      failure ??= e;
      notify();
    };

    const busy = new Array<number>(n).fill(0);
    const init: ThreadInit = { endmembers, method: 'fcls', bands, header: cube.header, rmseScale: RMSE_SCALE, sampleStride: stride };
    for (let i = 0; i < n; i++) {
      const w = single ? new InlineThread() : spawnThread();
      pool.push(w);
      w.postMessage({ init });
      w.on('error', (e: Error) => fail(e));
      w.on('message', (m: ThreadMessage) => {
        busy[i]--;
        if ('error' in m) return fail(new Error(m.error));
        const s = starts.get(m.result.id)!;
        starts.delete(m.result.id);
        results.set(m.result.id, { result: m.result, ...s });
        writing = writing.then(drain).catch((e: Error) => fail(e));
      });
    }

    let id = 0;
    for await (const block of cube.blocks()) {
      while (failure === null && inflight >= limit) await new Promise<void>((ok) => (wake = ok));
      if (failure) break;
      let w = 0;
      for (let i = 1; i < n; i++) if (busy[i] < busy[w]) w = i;
      const job: ThreadJob = { id, y0: block.y0, lines: block.lines, x0: 0, width, chunks: block.chunks, data: block.data };
      const transfer = block.chunks ? block.chunks.map((c) => c.buffer as ArrayBuffer) : [block.data!.buffer as ArrayBuffer];
      starts.set(id, { y0: block.y0, lines: block.lines });
      busy[w]++;
      inflight++;
      pool[w].postMessage({ job }, transfer);
      id++;
    }
    while (failure === null && next < id) await new Promise<void>((ok) => (wake = ok));
    await writing;
    if (failure) throw failure;

    const pixels = width * height;
    const stat = (j: number): { mean: number; std: number } => {
      const mean = sums[2 * j] / pixels;
      return { mean, std: Math.sqrt(Math.max(0, sums[2 * j + 1] / pixels - mean * mean)) };
    };
    const meanRmse = sums[2 * k] / pixels;
    const seconds = (performance.now() - t0) / 1000;
    const index = {
      format: 'fadeatlas-unmixing/3', // 3: adds `sample`
      detail: detailId,
      method: 'fcls',
      width,
      height,
      endmembers: endmemberIds,
      abundances: { path: 'abundances.f32', type: 'float32', layout: 'pixel-major: [(y * width + x) * endmembers + j]' },
      rmse: { path: 'rmse.f32', type: 'float32', layout: 'y * width + x' },
      // What the app's spectral model reads in place of a cube over its budget (an ENVI pair).
      sample: { header: 'sample.hdr', data: 'sample.f32', stride, width: sampleWidth, height: sampleHeight, bands },
      tiles: {
        format: 'fadeatlas-tiles/1',
        tileSize: TILE_SIZE,
        path: 'tiles/{map}/{level}/{x}_{y}.png',
        levels: pyramid.levels,
        maps: mapIds.map((id, c) => ({ id, kind: c < k ? 'abundance' : 'rmse', range: c < k ? [0, 1] : [0, RMSE_SCALE] })),
      },
      statistics: {
        pixels,
        // Today's concentrations: the detail's mean abundance of each endmember.
        abundance: Object.fromEntries(endmemberIds.map((e, j) => [e, stat(j)])),
        rmse: { mean: meanRmse, std: stat(k).std, max: rmseMax },
        meanSpectrum: { wavelengthsNm: Array.from(cube.wavelengths), reflectance: Array.from(spectrumSum, (s) => s / pixels) },
        histogram: { bins: HISTOGRAM_BINS, maps: Object.fromEntries(mapIds.map((id, c) => [id, Array.from(histogram.subarray(c * HISTOGRAM_BINS, (c + 1) * HISTOGRAM_BINS))])) },
      },
      meanRmse,
      seconds,
    };
    await access.write(`${temp}/sample.hdr`, sampleHeader(sampleWidth, sampleHeight, cube.wavelengths, stride, detailId), 'bake');
    await access.write(`${temp}/unmixing.json`, JSON.stringify(index, null, 1) + '\n', 'bake');
    for (const h of handles.splice(0)) await h.close();
    // The only moment the old output is gone and the new one not yet in place is between these two calls.
    await access.remove(outDir, 'bake');
    await access.rename(temp, outDir, 'bake');
    return { seconds, pixelsPerSecond: pixels / seconds, meanRmse, workers: single ? 0 : n, linesPerBlock: cube.linesPerBlock, inFlight: limit };
  } catch (e) {
    await access.remove(temp, 'bake').catch(() => undefined);
    throw e;
  } finally {
    process.removeListener('SIGINT', onSigint);
    for (const h of handles) await h.close().catch(() => undefined);
    await Promise.all(pool.map((w) => w.terminate()));
  }
}
