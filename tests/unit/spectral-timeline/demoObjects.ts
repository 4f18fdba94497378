// The two demo objects as the app loads them (public/datasets, truth in generated/truth), or, when
// `npm run demo` has not been run, generated at the demo scale into a temporary folder. Also the
// detail's per-pixel truth (as made, exposure, shade, rate, concentrations today), its exposure
// re-sampled from the generator's cloth model and checked against that truth, so a change of its
// conventions fails loudly, and the noise-free spectrum of any detail pixel from the rich world.
import { existsSync, mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { validateObject } from '../../../src/dataset';
import { readEnvi, type HyperCube } from '../../../src/spectral';
import type { SpectralObjectManifest } from '../../../src/spectral/timeline';
import { DEMO_SCALES } from '../../../tools/demo/demoScale';
import { dressGarment } from '../../../tools/demo/dressGarment';
import type { FabricSample } from '../../../tools/demo/garment';
import { DEFAULT_SEED, generateDemo } from '../../../tools/demo/generateDemo';
import { resampleToBands } from '../../../tools/demo/hsiPatch';
import { kimonoGarment } from '../../../tools/demo/kimonoGarment';
import { richSpecFor, RichWorld, type RichTruth } from '../../../tools/demo/richWorld';

export type DemoId = 'kimono' | 'dress';

export interface Truth {
  seed: number;
  doseTodayLuxHours: number;
  dates: { made: number; today: number };
  dyes: { id: string; kPerLuxHour: number; beta: number }[];
  endmembers: { id: string; dyes: string[] }[];
  hsi: { panelIndex: number; x0Mm: number; y0Mm: number; widthMm: number; heightMm: number; widthPx: number; heightPx: number };
  /** The world's own figures for the detail's ground: as made, today and at future times. */
  rich: RichTruth;
}

/** The detail's per-pixel truth, pixel-major (tools/demo/generateObject.ts writes it). */
export interface DetailTruth {
  endmembers: string[];
  dyes: string[];
  /** Fibre-state areas as made, [p * endmembers + j]. */
  areas: Float32Array;
  /** Concentrations today as shares of the recipe, [p * dyes + d]. */
  concentrations: Float32Array;
  exposure: Float32Array;
  shade: Float32Array;
  rate: Float32Array;
  labels: Uint8Array;
}

export interface DemoObject {
  id: DemoId;
  source: string;
  manifest: SpectralObjectManifest;
  truth: Truth;
  texts: Record<string, string>;
  cube: HyperCube;
  detail: DetailTruth;
  /** The generator's world, rebuilt from the truth's seed. */
  world: RichWorld;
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
  const t = (name: string): Float32Array => readFloat32(join(truthDir, id, `hsi-${name}.f32`));
  const meta = JSON.parse(readFileSync(join(truthDir, id, 'hsi-truth.json'), 'utf8')) as { endmembers: string[]; dyes: string[] };
  const detail: DetailTruth = {
    endmembers: meta.endmembers,
    dyes: meta.dyes,
    areas: t('areas'),
    concentrations: t('concentrations'),
    exposure: t('exposure'),
    shade: t('shade'),
    rate: t('rate'),
    labels: new Uint8Array(readFileSync(join(truthDir, id, 'hsi-labels.u8'))),
  };
  // generateDemo seeds the kimono with the run's seed and the dress with seed + 1; the world with the run's.
  const garment = id === 'kimono' ? kimonoGarment(truth.seed) : dressGarment(truth.seed + 1);
  return { id, source, manifest, truth, texts, cube, detail, world: new RichWorld(richSpecFor(garment, truth.seed)) };
}

/** Noise-free spectrum of detail pixel p on the cube's bands (its shade included) at an object dose (lx h) and age (years). */
export function cleanPixelSpectrum(obj: DemoObject, p: number, objectDoseLuxHours: number, ageYears: number): Float64Array {
  const { detail } = obj;
  const nE = detail.endmembers.length;
  const r = obj.world.clothReflectance(detail.areas.subarray(p * nE, (p + 1) * nE), detail.exposure[p] * objectDoseLuxHours, detail.rate[p], ageYears);
  const onBands = resampleToBands(r, obj.cube.wavelengths);
  for (let b = 0; b < onBands.length; b++) onBands[b] *= detail.shade[p];
  return onBands;
}

/**
 * Exposure (0..1, 1 = the most exposed place on the object) of every HSI pixel, re-sampled from
 * the cloth model the generator sampled; throws unless it and the areas as made are the truth's.
 */
export function detailExposure(obj: DemoObject): Float64Array {
  const { truth } = obj;
  const garment = obj.world.garment;
  const { hsi } = truth;
  const panel = garment.panels[hsi.panelIndex];
  const pixelMm = hsi.widthMm / hsi.widthPx;
  const nE = garment.endmembers.length;
  const sample: FabricSample = { abundance0: new Float64Array(nE), exposure: 0, shading: 1, label: 0 };
  const exposure = new Float64Array(hsi.widthPx * hsi.heightPx);
  let maxError = 0;
  for (let y = 0; y < hsi.heightPx; y++) {
    const t = (hsi.y0Mm + (y + 0.5) * pixelMm) / (panel.heightM * 1000);
    for (let x = 0; x < hsi.widthPx; x++) {
      const s = (hsi.x0Mm + (x + 0.5) * pixelMm) / (panel.widthM * 1000);
      garment.surface.sample(hsi.panelIndex, s, t, pixelMm, sample);
      const p = y * hsi.widthPx + x;
      exposure[p] = sample.exposure;
      maxError = Math.max(maxError, Math.abs(sample.exposure - obj.detail.exposure[p]));
      for (let j = 0; j < nE; j++) maxError = Math.max(maxError, Math.abs(sample.abundance0[j] - obj.detail.areas[p * nE + j]));
    }
  }
  if (!(maxError < 1e-5)) throw new Error(`${obj.id}: re-sampled HSI exposure does not reproduce the generator's truth (max error ${maxError}); the generator's conventions changed`);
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
