// Throughput of unmix() on one thread: a synthetic 520 x 680 x 128 cube (353,600 pixels) mixed
// from 3 smooth endmembers with noise, unmixed by FCLS, NNLS and UCLS (and FCLS with 6
// endmembers for scale); median of 5 runs. A share of pixels lies outside the simplex, so the
// active sets do work.
// Run: npx tsx bench/unmix.bench.ts
import { cpus, loadavg } from 'node:os';
import { pathToFileURL } from 'node:url';
import type { HyperCube } from '../src/spectral/hyperCube';
import { unmix, type UnmixMethod } from '../src/spectral/unmix';
import { type BenchRow, median } from './row';

const WIDTH = 520;
const HEIGHT = 680;
const BANDS = 128;
const RUNS = 5;

function mulberry32(seed: number): () => number {
  let t = seed >>> 0;
  return () => {
    t = (t + 0x6d2b79f5) >>> 0;
    let r = Math.imul(t ^ (t >>> 15), 1 | t);
    r = (r + Math.imul(r ^ (r >>> 7), 61 | r)) ^ r;
    return ((r ^ (r >>> 14)) >>> 0) / 4294967296;
  };
}

function syntheticCube(K: number): { cube: HyperCube; endmembers: Float64Array[] } {
  const random = mulberry32(7);
  const wavelengths = Float64Array.from({ length: BANDS }, (_, b) => 400 + (600 * b) / (BANDS - 1));
  const endmembers = Array.from({ length: K }, (_, j) =>
    wavelengths.map((w) => 0.2 + 0.6 / (1 + Math.exp(-(w - (450 + (450 * j) / K)) / 25)) + 0.05 * Math.sin(w / (40 + 13 * j))),
  );
  const data = new Float32Array(WIDTH * HEIGHT * BANDS);
  const a = new Float64Array(K);
  for (let p = 0; p < WIDTH * HEIGHT; p++) {
    // Abundances on a slightly enlarged simplex so that a share of pixels hit the constraints.
    let sum = 0;
    for (let j = 0; j < K; j++) {
      a[j] = -Math.log(1 - random()) - 0.45 / K;
      sum += a[j];
    }
    for (let b = 0; b < BANDS; b++) {
      let v = 0;
      for (let j = 0; j < K; j++) v += (a[j] / sum) * endmembers[j][b];
      data[p * BANDS + b] = v + 0.005 * (random() - 0.5);
    }
  }
  return { cube: { width: WIDTH, height: HEIGHT, bands: BANDS, wavelengths, data }, endmembers };
}

export async function runUnmixBench(): Promise<BenchRow[]> {
  const rows: BenchRow[] = [];
  for (const [method, K] of [['fcls', 3], ['nnls', 3], ['ucls', 3], ['fcls', 6]] as [UnmixMethod, number][]) {
    const { cube, endmembers } = syntheticCube(K);
    const pixels = cube.width * cube.height;
    let outside = 0;
    const warm = unmix(cube, endmembers, { method, pixelEnd: 20000 }); // warm up the JIT
    for (let i = 0; i < warm.abundances.length; i++) if (warm.abundances[i] === 0) outside++;
    const rates: number[] = [];
    const cpuRates: number[] = [];
    for (let run = 0; run < RUNS; run++) {
      const cpu0 = process.cpuUsage();
      const t0 = performance.now();
      unmix(cube, endmembers, { method });
      rates.push(pixels / ((performance.now() - t0) / 1000));
      const cpu = process.cpuUsage(cpu0);
      cpuRates.push(pixels / ((cpu.user + cpu.system) / 1e6));
    }
    rows.push({
      name: `unmix ${method.toUpperCase()} ${K} endmembers x ${BANDS} bands`,
      median: median(rates),
      unit: 'px/s',
      runs: RUNS,
      // CPU-time rate: less sensitive to other processes sharing the cores than wall time.
      note: `cpu-time median ${Math.round(median(cpuRates)).toLocaleString('en-US')} px/s; ${Math.round((100 * outside) / (20000 * K))}% of abundances at 0; ${WIDTH}x${HEIGHT} px, one thread, Node ${process.versions.node}, ${cpus()[0]?.model ?? 'cpu'}, load ${loadavg()[0].toFixed(1)}`,
    });
  }
  return rows;
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const rows = await runUnmixBench();
  console.log('name'.padEnd(44) + 'median'.padStart(14) + '  unit  runs');
  for (const row of rows) {
    console.log(row.name.padEnd(44) + Math.round(row.median).toLocaleString('en-US').padStart(14) + `  ${row.unit}  ${row.runs}   ${row.note ?? ''}`);
  }
}
