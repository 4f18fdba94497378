// Cost of moving the spectral timeline: detailColourStats on synthetic kimono-like details (four
// fibre states, two dyes) of 104 x 136 and 208 x 272 pixels, per call at today, in the future, in
// the past (restoring) and with a new light every call; also the sRGB image and a whole timeline.
// Then the rich world's kimono (tools/demo/richWorld.ts, 104 x 136 x 128 bands) read both ways,
// Kubelka-Munk concentrations against areas of fibre states (forced), side by side: the cost of
// issue 13 (b)'s timeline. Medians of several runs. Run: npx tsx bench/timeline.bench.ts
import { cpus, loadavg } from 'node:os';
import { pathToFileURL } from 'node:url';
import type { HyperCube } from '../src/spectral/hyperCube';
import { seededRandom } from '../src/spectral/seededRandom';
import {
  buildSpectralModel,
  buildTimeline,
  createDetailColourStats,
  detailColourStats,
  detailImageSrgb,
  yearsSinceMade,
  type SpectralModel,
} from '../src/spectral/timeline';
import { buildSpectralModelFromObject, type SpectralObjectManifest } from '../src/spectral/timeline';
import { richKimonoFiles } from './richObject';
import { type BenchRow, median } from './row';

const BANDS = 128;
const wavelengths = Float64Array.from({ length: BANDS }, (_, b) => 400 + (600 * b) / (BANDS - 1));
const gauss = (w: number, c: number, s: number): number => Math.exp(-0.5 * ((w - c) / s) ** 2);
const silk = wavelengths.map((w) => 0.82 - 0.18 * Math.exp(-(w - 400) / 35));
const yellow = wavelengths.map((w) => 0.8 * (1 - 0.8 * gauss(w, 430, 40)) + 0.02);
const indigo = wavelengths.map((w) => 0.78 * (1 - 0.75 * gauss(w, 640, 55)) + 0.03);
const green = wavelengths.map((w) => 0.75 * (1 - 0.8 * gauss(w, 430, 40)) * (1 - 0.7 * gauss(w, 640, 55)) + 0.02);
const SPECTRA = [silk, yellow, indigo, green];
const KY = 1e-7;
const KI = 4e-7;

function state(green0: number, dose: number): number[] {
  const sy = Math.exp(-KY * dose);
  const si = Math.exp(-KI * dose);
  return [1 - green0 * (sy * si + sy * (1 - si) + (1 - sy) * si), green0 * sy * (1 - si), green0 * (1 - sy) * si, green0 * sy * si];
}

function kimonoLike(width: number, height: number): SpectralModel {
  const random = seededRandom(7);
  const data = new Float32Array(width * height * BANDS);
  for (let p = 0; p < width * height; p++) {
    const x = p % width;
    const a = state(0.9 + 0.08 * random(), x < width / 2 ? 0.1e6 : 3e6);
    for (let b = 0; b < BANDS; b++) {
      let v = 0;
      for (let j = 0; j < 4; j++) v += a[j] * SPECTRA[j][b];
      data[p * BANDS + b] = v + 0.004 * (random() - 0.5);
    }
  }
  const cube: HyperCube = { width, height, bands: BANDS, wavelengths, data };
  const series = [0, 0.5e6, 1e6, 2e6].map((d) => {
    const a = state(1, d);
    return { doseLuxHours: d, wavelengthsNm: wavelengths, values: wavelengths.map((_, b) => a.reduce((s, v, j) => s + v * SPECTRA[j][b], 0)) };
  });
  return buildSpectralModel({
    cube,
    endmembers: [
      { id: 'silk', wavelengthsNm: wavelengths, values: silk },
      { id: 'yellow', wavelengthsNm: wavelengths, values: yellow },
      { id: 'indigo', wavelengthsNm: wavelengths, values: indigo },
      { id: 'green', wavelengthsNm: wavelengths, values: green, dyes: ['yellow', 'indigo'] },
    ],
    dyeIds: ['yellow', 'indigo'],
    substrateId: 'silk',
    ageing: { spectra: series },
  });
}

/** Median microseconds per call over `runs` runs of `calls` calls each. */
function time(runs: number, calls: number, fn: (i: number) => void): number {
  for (let i = 0; i < calls; i++) fn(i); // warm-up
  const perCall: number[] = [];
  for (let r = 0; r < runs; r++) {
    const t0 = performance.now();
    for (let i = 0; i < calls; i++) fn(i);
    perCall.push(((performance.now() - t0) * 1000) / calls);
  }
  return median(perCall);
}

export async function runTimelineBench(): Promise<BenchRow[]> {
  const rows: BenchRow[] = [];
  const RUNS = 7;
  const env = `Node ${process.versions.node}, ${cpus()[0]?.model ?? 'cpu'}, load ${loadavg()[0].toFixed(1)}`;
  for (const [w, h] of [[104, 136], [208, 272]] as const) {
    const t0 = performance.now();
    const model = kimonoLike(w, h);
    const buildMs = performance.now() - t0;
    const region = model.regionPixels.length;
    const out = createDetailColourStats();
    const past = yearsSinceMade(model, model.display);
    const size = `${w}x${h} (${region} region px, k=${model.k})`;
    rows.push({ name: `buildSpectralModel ${size}`, median: buildMs, unit: 'ms', runs: 1, note: 'unmix + kinetics + today, once' });
    rows.push({ name: `detailColourStats today ${size}`, median: time(RUNS, 200, () => detailColourStats(model, 0, undefined, 'D65', out)), unit: 'us/call', runs: RUNS, note: env });
    rows.push({ name: `detailColourStats future ${size}`, median: time(RUNS, 200, (i) => detailColourStats(model, 1 + (i % 50) * 0.3, undefined, 'D65', out)), unit: 'us/call', runs: RUNS });
    rows.push({ name: `detailColourStats past ${size}`, median: time(RUNS, 200, (i) => detailColourStats(model, -past * (0.2 + 0.016 * (i % 50)), undefined, 'D65', out)), unit: 'us/call', runs: RUNS, note: 'restoring: per-pixel clean-up' });
    rows.push({ name: `detailColourStats new light ${size}`, median: time(RUNS, 20, (i) => detailColourStats(model, 2, undefined, { kelvin: 2500 + 37 * i + 1000 * Math.random() }, out)), unit: 'us/call', runs: RUNS, note: 'includes the per-light table and today' });
    const image = new Uint8ClampedArray(w * h * 4);
    rows.push({ name: `detailImageSrgb ${size}`, median: time(RUNS, 10, (i) => detailImageSrgb(model, 5 + i, undefined, 'D65', image)) / 1000, unit: 'ms/call', runs: RUNS });
    rows.push({ name: `buildTimeline (101 samples) ${size}`, median: time(3, 2, () => buildTimeline(model)) / 1000, unit: 'ms/call', runs: 3 });
  }
  // The rich kimono, both mixings on the same files and pixels.
  const { manifest, texts, cube } = richKimonoFiles();
  const build = (mixing: 'ks' | 'areal'): SpectralModel => buildSpectralModelFromObject(manifest as SpectralObjectManifest, { spectraCsvTexts: texts, cube }, { mixing, dyes: { dyeIds: ['yellow', 'indigo'], holds: { silk: [], yellow: ['yellow'], indigo: ['indigo'], green: ['yellow', 'indigo'] } } });
  const figures = (['areal', 'ks'] as const).map((mixing) => {
    const buildMs = time(3, 1, () => build(mixing)) / 1000;
    const model = build(mixing);
    const out = createDetailColourStats();
    return {
      mixing,
      region: model.regionPixels.length,
      buildMs,
      futureUs: time(RUNS, 20, (i) => detailColourStats(model, 1 + (i % 50) * 0.3, undefined, 'D65', out)),
      timelineMs: time(3, 1, () => buildTimeline(model)) / 1000,
    };
  });
  const [areal, ks] = figures;
  const size = `rich kimono 104x136x128 (${ks.region} / ${areal.region} region px)`;
  rows.push({ name: `buildSpectralModel K/S vs areal, ${size}`, median: ks.buildMs, unit: 'ms', runs: 3, note: `areal ${areal.buildMs.toFixed(0)} ms, ratio ${(ks.buildMs / areal.buildMs).toFixed(2)}` });
  rows.push({ name: `detailColourStats future K/S vs areal, ${size}`, median: ks.futureUs, unit: 'us/call', runs: RUNS, note: `areal ${areal.futureUs.toFixed(0)} us, ratio ${(ks.futureUs / areal.futureUs).toFixed(2)}` });
  rows.push({ name: `buildTimeline K/S vs areal, ${size}`, median: ks.timelineMs, unit: 'ms/call', runs: 3, note: `areal ${areal.timelineMs.toFixed(0)} ms, ratio ${(ks.timelineMs / areal.timelineMs).toFixed(2)}` });
  return rows;
}

if (process.argv[1] !== undefined && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const rows = await runTimelineBench();
  console.log('name'.padEnd(62) + 'median'.padStart(10) + '  unit     runs');
  for (const row of rows) console.log(row.name.padEnd(62) + row.median.toFixed(row.median < 10 ? 2 : 0).padStart(10) + `  ${row.unit.padEnd(8)} ${row.runs}   ${row.note ?? ''}`);
}
