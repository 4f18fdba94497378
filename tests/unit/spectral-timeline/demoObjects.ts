// The two demo objects as the app loads them (public/datasets, truth in generated/truth), or, when
// `npm run demo` has not been run, generated at the demo scale into a temporary folder. Also the
// true light exposure of every HSI pixel, re-sampled from the generator's cloth model and checked
// against the generator's own truth abundances, so a change of its conventions fails loudly.
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { validateObject } from '../../../src/dataset';
import { readEnvi, type HyperCube } from '../../../src/spectral';
import type { SpectralObjectManifest } from '../../../src/spectral/timeline';
import { DEMO_SCALES } from '../../../tools/demo/demoScale';
import { dressGarment } from '../../../tools/demo/dressGarment';
import { DyeFading } from '../../../tools/demo/dyeFading';
import type { FabricSample } from '../../../tools/demo/garment';
import { DEFAULT_SEED, generateDemo } from '../../../tools/demo/generateDemo';
import { kimonoGarment } from '../../../tools/demo/kimonoGarment';

export type DemoId = 'kimono' | 'dress';

export interface Truth {
  seed: number;
  doseTodayLuxHours: number;
  dyes: { id: string; kPerLuxHour: number }[];
  endmembers: { id: string; dyes: string[] }[];
  hsi: { panelIndex: number; x0Mm: number; y0Mm: number; widthMm: number; heightMm: number; widthPx: number; heightPx: number };
}

export interface DemoObject {
  id: DemoId;
  source: string;
  manifest: SpectralObjectManifest;
  truth: Truth;
  texts: Record<string, string>;
  cube: HyperCube;
  /** Generator's abundances of the HSI pixels today, [(p * endmembers) + j]. */
  trueAbundances: Float32Array;
}

const root = fileURLToPath(new URL('../../../', import.meta.url));
let dirs: { datasets: string; truth: string; source: string } | null = null;

function locate(): { datasets: string; truth: string; source: string } {
  if (dirs) return dirs;
  const datasets = join(root, 'public', 'datasets');
  const truth = join(root, 'generated', 'truth');
  const ok = (['kimono', 'dress'] as const).every((id) => existsSync(join(datasets, id, 'object.json')) && existsSync(join(truth, id, 'truth.json')));
  if (ok) {
    dirs = { datasets, truth, source: 'public/datasets (npm run demo)' };
  } else {
    const tmp = mkdtempSync(join(tmpdir(), 'fadeatlas-timeline-'));
    generateDemo({ scale: DEMO_SCALES.demo, seed: DEFAULT_SEED, outDir: join(tmp, 'datasets'), truthDir: join(tmp, 'truth') });
    dirs = { datasets: join(tmp, 'datasets'), truth: join(tmp, 'truth'), source: `generated now into ${tmp}` };
  }
  return dirs;
}

function readFloat32(path: string): Float32Array {
  const b = readFileSync(path);
  return new Float32Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength));
}

export function loadDemoObject(id: DemoId): DemoObject {
  const { datasets, truth: truthDir, source } = locate();
  const dir = join(datasets, id);
  const validated = validateObject(JSON.parse(readFileSync(join(dir, 'object.json'), 'utf8')));
  if (!validated.ok) throw new Error(`${id}/object.json does not validate: ${JSON.stringify(validated.problems)}`);
  const manifest = validated.manifest;
  const texts: Record<string, string> = {};
  for (const s of manifest.spectra ?? []) {
    texts[s.path] = readFileSync(join(dir, s.path), 'utf8');
    for (const d of s.dyes ?? []) texts[d.path] = readFileSync(join(dir, d.path), 'utf8');
  }
  const hsi = (manifest.hyperspectral ?? [])[0];
  if (!hsi || !('header' in hsi) || !hsi.header || !hsi.data) throw new Error(`${id}: no ENVI hyperspectral detail`);
  const cube = readEnvi(readFileSync(join(dir, hsi.header), 'utf8'), readFileSync(join(dir, hsi.data)));
  const truth = JSON.parse(readFileSync(join(truthDir, id, 'truth.json'), 'utf8')) as Truth;
  const trueAbundances = readFloat32(join(truthDir, id, 'hsi-abundances.bin'));
  return { id, source, manifest, truth, texts, cube, trueAbundances };
}

/**
 * Exposure (0..1, 1 = the most exposed place on the object) of every HSI pixel, from the cloth
 * model the generator sampled; throws unless fading it by exposure x doseToday reproduces the
 * generator's truth abundances.
 */
export function detailExposure(obj: DemoObject): Float64Array {
  const { truth } = obj;
  // generateDemo seeds the kimono with the run's seed and the dress with seed + 1.
  const garment = obj.id === 'kimono' ? kimonoGarment(truth.seed) : dressGarment(truth.seed + 1);
  const fading = new DyeFading(garment.endmembers, garment.dyes);
  const { hsi } = truth;
  const panel = garment.panels[hsi.panelIndex];
  const pixelMm = hsi.widthMm / hsi.widthPx;
  const nE = garment.endmembers.length;
  const sample: FabricSample = { abundance0: new Float64Array(nE), exposure: 0, shading: 1, label: 0 };
  const today = new Float64Array(nE);
  const exposure = new Float64Array(hsi.widthPx * hsi.heightPx);
  let maxError = 0;
  for (let y = 0; y < hsi.heightPx; y++) {
    const t = (hsi.y0Mm + (y + 0.5) * pixelMm) / (panel.heightM * 1000);
    for (let x = 0; x < hsi.widthPx; x++) {
      const s = (hsi.x0Mm + (x + 0.5) * pixelMm) / (panel.widthM * 1000);
      garment.surface.sample(hsi.panelIndex, s, t, pixelMm, sample);
      const p = y * hsi.widthPx + x;
      exposure[p] = sample.exposure;
      fading.apply(sample.abundance0, sample.exposure * (truth.doseTodayLuxHours / 1e6), today);
      for (let j = 0; j < nE; j++) maxError = Math.max(maxError, Math.abs(today[j] - obj.trueAbundances[p * nE + j]));
    }
  }
  if (!(maxError < 1e-5)) throw new Error(`${obj.id}: re-sampled HSI exposure does not reproduce the generator's abundances (max error ${maxError}); the generator's conventions changed`);
  return exposure;
}

/** The folder of a demo object as loadDemoObject reads it (public/datasets, or the generated copy). */
export function demoObjectDir(id: DemoId): string {
  return join(locate().datasets, id);
}

/** The generator's truth folder of a demo object (generated/truth, or the generated copy's). */
export function demoTruthDir(id: DemoId): string {
  return join(locate().truth, id);
}
