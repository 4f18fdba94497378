// Multi-worker FCLS: the same 520 x 680 x 128 cube split by pixel range over 1 and 2 worker
// threads (Node's worker_threads, the cube in a SharedArrayBuffer as the browser's Web Workers
// would transfer slices), wall time per run, median of 5; the speed-up is 1-worker time / 2-worker
// time measured in the same process. Run: npx tsx bench/unmixWorkers.bench.ts
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { cpus } from 'node:os';
import { pathToFileURL } from 'node:url';
import { unmix } from '../src/spectral/unmix';
import { type BenchRow, median } from './row';

const WIDTH = 520;
const HEIGHT = 680;
const BANDS = 128;
const K = 3;
const RUNS = 5;

interface Job {
  data: SharedArrayBuffer;
  endmembers: Float64Array[];
  out: SharedArrayBuffer;
  start: number;
  end: number;
}

if (!isMainThread && parentPort) {
  const port = parentPort;
  port.on('message', (job: Job) => {
    const cube = { width: WIDTH, height: HEIGHT, bands: BANDS, wavelengths: new Float64Array(BANDS), data: new Float32Array(job.data) };
    const { abundances } = unmix(cube, job.endmembers, { method: 'fcls', pixelStart: job.start, pixelEnd: job.end });
    new Float32Array(job.out, job.start * K * 4, (job.end - job.start) * K).set(abundances);
    port.postMessage('done');
  });
  void workerData;
}

function syntheticCube(): { data: SharedArrayBuffer; endmembers: Float64Array[] } {
  let t = 11;
  const random = (): number => {
    t = (t * 1664525 + 1013904223) >>> 0;
    return t / 4294967296;
  };
  const wl = Float64Array.from({ length: BANDS }, (_, b) => 400 + (600 * b) / (BANDS - 1));
  const endmembers = Array.from({ length: K }, (_, j) => wl.map((w) => 0.2 + 0.6 / (1 + Math.exp(-(w - (450 + (450 * j) / K)) / 25))));
  const data = new SharedArrayBuffer(WIDTH * HEIGHT * BANDS * 4);
  const view = new Float32Array(data);
  for (let p = 0; p < WIDTH * HEIGHT; p++) {
    const a = [random(), random(), random()];
    const s = a[0] + a[1] + a[2];
    for (let b = 0; b < BANDS; b++) view[p * BANDS + b] = (a[0] * endmembers[0][b] + a[1] * endmembers[1][b] + a[2] * endmembers[2][b]) / s + 0.004 * (random() - 0.5);
  }
  return { data, endmembers };
}

async function timeWith(workers: Worker[], data: SharedArrayBuffer, endmembers: Float64Array[]): Promise<number> {
  const pixels = WIDTH * HEIGHT;
  const out = new SharedArrayBuffer(pixels * K * 4);
  const t0 = performance.now();
  await Promise.all(
    workers.map(
      (w, i) =>
        new Promise<void>((ok) => {
          w.once('message', () => ok());
          const start = Math.floor((pixels * i) / workers.length);
          const end = Math.floor((pixels * (i + 1)) / workers.length);
          w.postMessage({ data, endmembers, out, start, end } satisfies Job);
        }),
    ),
  );
  return performance.now() - t0;
}


export async function runUnmixWorkersBench(): Promise<BenchRow[]> {
  const { data, endmembers } = syntheticCube();
  // A worker cannot load .ts by itself: a one-line bootstrap registers tsx, then imports this file.
  const bootstrap = `import('tsx/esm/api').then(({ register }) => { register(); return import(${JSON.stringify(import.meta.url)}); });`;
  const spawn = () => new Worker(bootstrap, { eval: true });
  const pool = [spawn(), spawn()];
  // Warm-up: each worker compiles the hot loop once.
  await timeWith(pool, data, endmembers);
  const one: number[] = [];
  const two: number[] = [];
  for (let r = 0; r < RUNS; r++) {
    one.push(await timeWith([pool[0]], data, endmembers));
    two.push(await timeWith(pool, data, endmembers));
  }
  await Promise.all(pool.map((w) => w.terminate()));
  const pixels = WIDTH * HEIGHT;
  const ratios = one.map((t, i) => t / two[i]);
  return [
    { name: 'FCLS k=3, 1 worker thread', median: pixels / (median(one) / 1000), unit: 'px/s', runs: RUNS },
    { name: 'FCLS k=3, 2 worker threads', median: pixels / (median(two) / 1000), unit: 'px/s', runs: RUNS },
    { name: 'FCLS 2-worker speed-up', median: median(ratios), unit: 'x', runs: RUNS, note: `${cpus().length} cores; goal >= 1.7` },
  ];
}

if (isMainThread && process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  for (const row of await runUnmixWorkersBench()) console.log(`${row.name.padEnd(32)} ${row.median.toFixed(row.unit === 'x' ? 2 : 0).padStart(12)} ${row.unit} ${row.note ?? ''}`);
}
