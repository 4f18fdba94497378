// CPU benchmark of the atlas segmentation (issue "Atlas-based segmentation"): a synthetic 4096 x 4096
// atlas through eq. 1 + opening/closing radius 2 + gutter dilation, one thread, median of several
// runs. Goal: <= 400 ms. Run: `npx tsx bench/segmentation.bench.ts`.
import { pathToFileURL } from 'node:url';
import {
  dilateIntoGutter, fillHoles, openCloseLabels, rasteriseUvCoverage, removeSmallComponents, segmentAtlasSync,
  segmentRegions,
} from '../src/segmentation';
import type { RegionRule } from '../src/segmentation';
import { type BenchRow, median } from './row';

const SIZE = 4096;
const RUNS = 5;

/** Deterministic xorshift32, so every run and machine sees the same atlas. */
function rng(seed: number): () => number {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13; s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5; s >>>= 0;
    return s / 4294967296;
  };
}

/**
 * A textile-like atlas: a green ground with red and yellow motifs (discs), smooth shading, per-texel
 * noise (a woven texture gives few repeated neighbours) and 1 % white speckle.
 */
export function syntheticAtlas(size: number): { rgba: Uint8Array; uvs: Float32Array; indices: Uint32Array } {
  const rand = rng(12345);
  const rgba = new Uint8Array(size * size * 4);
  const cell = size / 16;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const i = (y * size + x) * 4;
      const cx = (x % cell) - cell / 2;
      const cy = (y % cell) - cell / 2;
      const motif = cx * cx + cy * cy < (cell * 0.3) ** 2 ? ((((x / cell) | 0) + ((y / cell) | 0)) % 2 ? 1 : 2) : 0;
      // Low-frequency shading (folds, lighting) times the dye colour, plus per-channel weave noise:
      // about a million distinct colours, as in a photographed atlas.
      const shade = 0.8 + 0.25 * Math.sin(x / 310) * Math.cos(y / 420);
      let r: number, g: number, b: number;
      if (motif === 1) { r = 190; g = 40; b = 50; } // red
      else if (motif === 2) { r = 210; g = 180; b = 40; } // yellow
      else { r = 60; g = 130; b = 70; } // green ground
      r = r * shade + (rand() - 0.5) * 30;
      g = g * shade + (rand() - 0.5) * 30;
      b = b * shade + (rand() - 0.5) * 30;
      if (rand() < 0.01) { r = g = b = 235; } // white speckle
      rgba[i] = Math.max(0, Math.min(255, r));
      rgba[i + 1] = Math.max(0, Math.min(255, g));
      rgba[i + 2] = Math.max(0, Math.min(255, b));
      rgba[i + 3] = 255;
    }
  }
  // UV layout: a 4 x 4 grid of cells; each holds a rectangle chart (two triangles) or a triangle
  // chart, inset so 24 px gutters separate them.
  const uvs: number[] = [];
  const idx: number[] = [];
  const g = 4;
  const inset = 12 / size;
  for (let j = 0; j < g; j++) {
    for (let i = 0; i < g; i++) {
      const u0 = i / g + inset, v0 = j / g + inset, u1 = (i + 1) / g - inset, v1 = (j + 1) / g - inset;
      const base = uvs.length / 2;
      if ((i + j) % 3 === 2) {
        uvs.push(u0, v0, u1, v0, u0, v1);
        idx.push(base, base + 1, base + 2);
      } else {
        uvs.push(u0, v0, u1, v0, u1, v1, u0, v1);
        idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
      }
    }
  }
  return { rgba, uvs: new Float32Array(uvs), indices: new Uint32Array(idx) };
}

const RULES: RegionRule[] = [
  { id: 'ground', priority: 1, boxes: [{ h: [80, 170], s: [0.2, 1], v: [0.15, 1] }] },
  { id: 'red', priority: 2, boxes: [{ h: [330, 20], s: [0.4, 1], v: [0.3, 1] }] },
  { id: 'yellow', priority: 2, boxes: [{ h: [35, 70], s: [0.4, 1], v: [0.4, 1] }, { h: [30, 35], s: [0.6, 1], v: [0.6, 1] }] },
];

let lastCpuMs = 0;
/** Wall time of fn in ms; its CPU time (user + system, this process) is left in lastCpuMs. */
function time(fn: () => void): number {
  const c0 = process.cpuUsage();
  const t0 = performance.now();
  fn();
  const wall = performance.now() - t0;
  const c = process.cpuUsage(c0);
  lastCpuMs = (c.user + c.system) / 1000;
  return wall;
}

export async function runSegmentationBench(): Promise<BenchRow[]> {
  const { rgba, uvs, indices } = syntheticAtlas(SIZE);
  const w = SIZE, h = SIZE;
  const coverage = rasteriseUvCoverage(uvs, indices, w, h);
  const priorities = RULES.map((r) => r.priority);
  const core = { rules: RULES, openRadius: 2, closeRadius: 2, element: 'disc' as const, coverage, gutterPx: 4 };
  const totals: number[] = [];
  const totalsCpu: number[] = [];
  const stageTimes: Record<string, number[]> = {};
  const full: number[] = [];
  const separate: number[] = [];
  const raster: number[] = [];
  // One warm-up round lets V8 optimise the loops before timing (the app's second run is like that).
  for (let run = -1; run < RUNS; run++) {
    let res = segmentAtlasSync(rgba, w, h, core);
    const tCore = time(() => { res = segmentAtlasSync(rgba, w, h, core); });
    const cpuCore = lastCpuMs;
    const tFull = time(() => { segmentAtlasSync(rgba, w, h, { ...core, minComponentTexels: 64, maxHoleTexels: 64 }); });
    // The same work through the byte-image public functions, one after the other.
    const tSeparate = time(() => {
      let labels = segmentRegions(rgba, w, h, RULES);
      labels = openCloseLabels(labels, w, h, { openRadius: 2, closeRadius: 2, labelCount: RULES.length, priorities, coverage });
      dilateIntoGutter(labels, coverage, w, h, 4);
    });
    const tRaster = time(() => { rasteriseUvCoverage(uvs, indices, w, h); });
    if (run < 0) continue;
    totals.push(tCore);
    totalsCpu.push(cpuCore);
    for (const [k, v] of Object.entries(res.timingsMs)) (stageTimes[k] ??= []).push(v);
    full.push(tFull);
    separate.push(tSeparate);
    raster.push(tRaster);
  }
  const base = segmentAtlasSync(rgba, w, h, { ...core, gutterPx: 0 }).labels;
  const comp: number[] = [];
  const holes: number[] = [];
  for (let run = 0; run < RUNS; run++) {
    comp.push(time(() => { removeSmallComponents(base, w, h, 64, { coverage }); }));
    holes.push(time(() => { fillHoles(base, w, h, 64, { coverage }); }));
  }
  const px = `${SIZE} x ${SIZE}`;
  const covered = coverage.reduce((a, c) => a + c, 0) / (w * h);
  return [
    {
      name: `segmentAtlasSync ${px}: eq.1 + open/close r=2 (disc) + gutter 4 px`, median: median(totals), unit: 'ms', runs: RUNS,
      note: `goal <= 400 ms, one thread; CPU time median ${median(totalsCpu).toFixed(0)} ms (wall exceeds it when the machine is shared); `
        + `3 rules / 4 boxes, ${(covered * 100).toFixed(0)} % covered, 16 charts`,
    },
    ...Object.entries(stageTimes).map(([k, v]) => ({ name: `  stage ${k}`, median: median(v), unit: 'ms', runs: RUNS })),
    { name: `same via segmentRegions + openCloseLabels + dilateIntoGutter`, median: median(separate), unit: 'ms', runs: RUNS },
    { name: `segmentAtlasSync ${px} + components >= 64 + holes <= 64`, median: median(full), unit: 'ms', runs: RUNS },
    { name: `removeSmallComponents ${px} (< 64 texels)`, median: median(comp), unit: 'ms', runs: RUNS },
    { name: `fillHoles ${px} (<= 64 texels)`, median: median(holes), unit: 'ms', runs: RUNS },
    { name: `rasteriseUvCoverage ${px} (16 charts)`, median: median(raster), unit: 'ms', runs: RUNS },
  ];
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  void runSegmentationBench().then((results) => {
    for (const r of results) {
      console.log(`${r.name.padEnd(70)} ${r.median.toFixed(1).padStart(8)} ${r.unit}  (median of ${r.runs})${r.note ? '  ' + r.note : ''}`);
    }
  });
}
