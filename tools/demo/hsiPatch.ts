// The HSI detail cube: a 13 x 17 cm patch of one panel sampled straight from the cloth model (not
// from the atlas), 128 bands over 400-1000 nm, each pixel the same linear mix of the same
// endmembers as the atlas, plus Gaussian noise that grows towards both ends of the range.
import type { HyperCube } from '../../src/spectral/hyperCube';
import type { AtlasLayout } from './atlasLayout';
import type { DyeFading } from './dyeFading';
import { FIBRE_WAVELENGTHS_NM } from './fibreSpectra';
import type { FabricSample, Garment } from './garment';
import { Prng } from './prng';

export const HSI_BANDS = 128;
export const HSI_START_NM = 400;
export const HSI_END_NM = 1000;

export function hsiWavelengthsNm(): Float64Array {
  return Float64Array.from({ length: HSI_BANDS }, (_, b) => HSI_START_NM + (b * (HSI_END_NM - HSI_START_NM)) / (HSI_BANDS - 1));
}

/** Endmember reflectance resampled (linearly, from the 5 nm tables) at the HSI band centres. */
export function resampleToBands(spectrum: Float64Array, bandsNm: Float64Array): Float64Array {
  const w = FIBRE_WAVELENGTHS_NM;
  return bandsNm.map((x) => {
    let i = 0;
    while (i < w.length - 2 && w[i + 1] < x) i++;
    const f = (x - w[i]) / (w[i + 1] - w[i]);
    return spectrum[i] + f * (spectrum[i + 1] - spectrum[i]);
  });
}

/** Noise sigma (reflectance units) per band: ~0.6 % mid-range, rising to ~2 % at the ends. */
export function hsiNoiseSigma(wavelengthNm: number): number {
  const x = (wavelengthNm - 700) / 300;
  return 0.006 + 0.014 * x ** 6;
}

export interface HsiResult {
  cube: HyperCube;
  /** True abundances today, pixel-major: [(y * width + x) * endmembers + j]. */
  abundances: Float32Array;
  /** The same pixels without noise, for the tests' sigma check. */
  noiseSigma: Float64Array;
  pixelMm: number;
  atlasRect: [number, number, number, number];
}

export function renderHsiPatch(garment: Garment, layout: AtlasLayout, fading: DyeFading, pixelMm: number, seed: number): HsiResult {
  const patch = garment.hsiPatch;
  const panel = garment.panels[patch.panelIndex];
  const width = Math.round(patch.widthMm / pixelMm);
  const height = Math.round(patch.heightMm / pixelMm);
  const wavelengths = hsiWavelengthsNm();
  const nE = garment.endmembers.length;
  const ends = garment.endmemberSpectra.map((e) => resampleToBands(e, wavelengths));
  const sigma = wavelengths.map(hsiNoiseSigma);
  const data = new Float32Array(width * height * HSI_BANDS);
  const abundances = new Float32Array(width * height * nE);
  const sample: FabricSample = { abundance0: new Float64Array(nE), exposure: 0, shading: 1, label: 0 };
  const today = new Float64Array(nE);
  const rng = new Prng(seed ^ 0x4851);
  for (let y = 0; y < height; y++) {
    const t = (patch.y0Mm + (y + 0.5) * pixelMm) / (panel.heightM * 1000);
    for (let x = 0; x < width; x++) {
      const s = (patch.x0Mm + (x + 0.5) * pixelMm) / (panel.widthM * 1000);
      garment.surface.sample(patch.panelIndex, s, t, pixelMm, sample);
      fading.apply(sample.abundance0, sample.exposure * garment.doseTodayMlxh, today);
      const p = y * width + x;
      for (let j = 0; j < nE; j++) abundances[p * nE + j] = today[j];
      for (let b = 0; b < HSI_BANDS; b++) {
        let r = 0;
        for (let j = 0; j < nE; j++) r += today[j] * ends[j][b];
        data[p * HSI_BANDS + b] = r + sigma[b] * rng.gaussian();
      }
    }
  }
  const chart = layout.charts[patch.panelIndex];
  const u0 = (chart.x0 + (patch.x0Mm / (panel.widthM * 1000)) * chart.w) / layout.sizePx;
  const v0 = (chart.y0 + (patch.y0Mm / (panel.heightM * 1000)) * chart.h) / layout.sizePx;
  const du = ((patch.widthMm / (panel.widthM * 1000)) * chart.w) / layout.sizePx;
  const dv = ((patch.heightMm / (panel.heightM * 1000)) * chart.h) / layout.sizePx;
  return {
    cube: { width, height, bands: HSI_BANDS, wavelengths, data },
    abundances,
    noiseSigma: sigma,
    pixelMm,
    atlasRect: [u0, v0, du, dv],
  };
}
