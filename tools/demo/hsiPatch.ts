// The HSI detail's bands, noise and place in the atlas. The cube itself (a 13 x 17 cm patch of one
// panel sampled straight from the cloth, not from the atlas) is rendered by the rich world
// (richWorld.renderRichDetail): 128 bands over 400-1000 nm, noise that grows towards both ends.
import type { AtlasLayout } from './atlasLayout';
import { FIBRE_WAVELENGTHS_NM } from './fibreSpectra';
import type { Garment } from './garment';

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

/** The patch's rectangle in the atlas, [u0, v0, du, dv] in 0..1 (object.json's atlasRect). */
export function hsiAtlasRect(garment: Garment, layout: AtlasLayout): [number, number, number, number] {
  const patch = garment.hsiPatch;
  const panel = garment.panels[patch.panelIndex];
  const chart = layout.charts[patch.panelIndex];
  const u0 = (chart.x0 + (patch.x0Mm / (panel.widthM * 1000)) * chart.w) / layout.sizePx;
  const v0 = (chart.y0 + (patch.y0Mm / (panel.heightM * 1000)) * chart.h) / layout.sizePx;
  const du = ((patch.widthMm / (panel.widthM * 1000)) * chart.w) / layout.sizePx;
  const dv = ((patch.heightMm / (panel.heightM * 1000)) * chart.h) / layout.sizePx;
  return [u0, v0, du, dv];
}
