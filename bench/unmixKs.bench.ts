// Throughput of the Kubelka-Munk concentration unmixing (unmixKs) on one thread against FCLS on the
// same pixels: a 520 x 680 x 128 cube of a substrate with three dyes (single-constant K/S, random
// amounts 0-1.2) under random shade 0.6-1 with noise; with and without the shade term; median of
// 3 runs. Run: npx tsx bench/unmixKs.bench.ts (or npm run bench -- unmixKs)
import { cpus, loadavg } from 'node:os';
import { pathToFileURL } from 'node:url';
import { fibreReflectance } from '../src/spectral/kubelkaMunk/fibreReflectance';
import { ksBandWeights, KsUnmixer, unmixKs } from '../src/spectral/kubelkaMunk/ksUnmixer';
import { ksFromReflectance, ksSpectrum } from '../src/spectral/kubelkaMunk/kubelkaMunk';
import { resampleSpectrum } from '../src/spectral/resampleSpectrum';
import { buildRichObject, kimonoRichSpec, RICH_PIXEL_MM, RichWorld } from '../tools/demo/richWorld';
import type { HyperCube } from '../src/spectral/hyperCube';
import { unmix } from '../src/spectral/unmix';
import { mulberry32 } from '../tests/support/prng';
import { type BenchRow, median } from './row';

const WIDTH = 520;
const HEIGHT = 680;
const BANDS = 128;
const RUNS = 3;

export async function runKsUnmixBench(): Promise<BenchRow[]> {
  const random = mulberry32(5);
  const wavelengths = Float64Array.from({ length: BANDS }, (_, b) => 400 + (600 * b) / (BANDS - 1));
  const gaussian = (l: number, c: number, w: number): number => Math.exp(-0.5 * ((l - c) / w) ** 2);
  const substrate = Float64Array.from(wavelengths, (l) => 0.8 - 0.2 * Math.exp(-(l - 400) / 40));
  const unitKs = [615, 430, 520].map((c, i) => Float64Array.from(wavelengths, (l) => (1.2 + 0.3 * i) * gaussian(l, c, 35 + 5 * i)));
  const substrateKs = ksSpectrum(substrate);
  const pixels = WIDTH * HEIGHT;
  const data = new Float32Array(pixels * BANDS);
  const spectrum = new Float64Array(BANDS);
  const c = [0, 0, 0];
  for (let p = 0; p < pixels; p++) {
    for (let i = 0; i < 3; i++) c[i] = random() < 0.2 ? 0 : 1.2 * random();
    fibreReflectance(substrateKs, unitKs, c, { shade: 0.6 + 0.4 * random() }, spectrum);
    for (let b = 0; b < BANDS; b++) data[p * BANDS + b] = spectrum[b] + 0.002 * (random() - 0.5);
  }
  const cube: HyperCube = { width: WIDTH, height: HEIGHT, bands: BANDS, wavelengths, data };
  // FCLS baseline on the same pixels: substrate and each dye alone at amount 1 as endmembers.
  const endmembers = [substrate, ...unitKs.map((_, i) => fibreReflectance(substrateKs, unitKs, [0, 1, 2].map((j) => (j === i ? 1 : 0))))];
  // Each case runs over pixels [0, end): a short run first warms up the JIT.
  const cases: [string, (end?: number) => void][] = [
    ['FCLS, 4 endmembers (baseline)', (end) => unmix(cube, endmembers, { method: 'fcls', pixelEnd: end })],
    ['K/S NNLS, 3 dyes, no shade term', (end) => unmixKs(data, { unitKs, substrate, shade: false, pixelEnd: end })],
    ['K/S NNLS, 3 dyes, with shade term', (end) => unmixKs(data, { unitKs, substrate, pixelEnd: end })],
    ['K/S NNLS, 3 dyes, with shade term, warm start', (end) => unmixKs(data, { unitKs, substrate, pixelEnd: end, warmStart: true })],
  ];
  const rows: BenchRow[] = [];
  let baseline = NaN;
  for (const [name, run] of cases) {
    run(20000);
    const rates: number[] = [];
    const cpuRates: number[] = [];
    for (let r = 0; r < RUNS; r++) {
      const cpu0 = process.cpuUsage();
      const t0 = performance.now();
      run();
      rates.push(pixels / ((performance.now() - t0) / 1000));
      const cpu = process.cpuUsage(cpu0);
      cpuRates.push(pixels / ((cpu.user + cpu.system) / 1e6));
    }
    // Ratios from CPU time: less sensitive than wall time to other processes sharing the cores.
    const rate = median(rates);
    const cpuRate = median(cpuRates);
    if (Number.isNaN(baseline)) baseline = cpuRate;
    rows.push({
      name: `unmixKs: ${name} x ${BANDS} bands`,
      median: rate,
      unit: 'px/s',
      runs: RUNS,
      note: `cpu-time ${Math.round(cpuRate).toLocaleString('en-US')} px/s, ${(cpuRate / baseline).toFixed(2)} x FCLS; ${WIDTH}x${HEIGHT} px, one thread, Node ${process.versions.node}, ${cpus()[0]?.model ?? 'cpu'}, load ${loadavg()[0].toFixed(1)}`,
    });
  }
  // The rich world's kimono detail (folds: the shade changes smoothly from pixel to pixel), as the
  // timeline reads it (band weights, brightness bound), starting every pixel fully lit or from the
  // last pixel's shade: band passes per pixel and time, side by side.
  const rich = buildRichObject(new RichWorld(kimonoRichSpec()), RICH_PIXEL_MM);
  const rc = rich.detail.cube;
  const rn = rc.width * rc.height;
  const onBands = (sp: Float64Array): Float64Array => resampleSpectrum(rich.world.wavelengthsNm, sp, rc.wavelengths);
  const sub = onBands(rich.endmemberSpectra[0]);
  const richUnits = [1, 2].map((j) => Float64Array.from(onBands(rich.endmemberSpectra[j]), (r, b) => ksFromReflectance(r) - ksFromReflectance(sub[b])));
  const meanR = new Float64Array(rc.bands);
  for (let p = 0; p < rn; p++) for (let b = 0; b < rc.bands; b++) meanR[b] += rc.data[p * rc.bands + b] / rn;
  const weights = ksBandWeights(meanR);
  const richCase = (warmStart: boolean): { ms: number; passes: number } => {
    const times: number[] = [];
    let passes = 0;
    for (let r = 0; r < RUNS; r++) {
      const u = new KsUnmixer({ unitKs: richUnits, substrate: sub, bandWeights: weights, warmStart });
      const c = new Float64Array(u.k);
      const t0 = performance.now();
      for (let p = 0; p < rn; p++) u.solve(rc.data, p * rc.bands, c);
      times.push(performance.now() - t0);
      passes = u.passes / rn;
    }
    return { ms: median(times), passes };
  };
  richCase(false); // warm-up
  const cold = richCase(false);
  const warm = richCase(true);
  rows.push({ name: `K/S with shade, rich kimono ${rc.width}x${rc.height}x${rc.bands}, fully lit start`, median: cold.ms, unit: 'ms', runs: RUNS, note: `${cold.passes.toFixed(2)} band passes/px` });
  rows.push({ name: `K/S with shade, rich kimono, from the last pixel's shade`, median: warm.ms, unit: 'ms', runs: RUNS, note: `${warm.passes.toFixed(2)} band passes/px, ${(cold.ms / warm.ms).toFixed(2)} x faster` });
  return rows;
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  for (const row of await runKsUnmixBench()) console.log(`${row.name}: ${Math.round(row.median).toLocaleString('en-US')} ${row.unit} (${row.note})`);
}
