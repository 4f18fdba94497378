// The colourfulness (Hasler & Suesstrunk) of a demo object's fugitive ground as the generator's
// world has it, as made and at any number of years from today, over the atlas texels the truth
// labels as ground, under D65 (balanced, as a visitor's eye adapts): what the app's timeline should
// follow. The paper's Figure 12 trend (the past more colourful than the future) is not a law: the
// demo dress's turquoise as made lies outside sRGB and clips, and the kimono's green turns towards
// a more colourful olive yellow. Used by the e2e tests of the rendered timeline.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { decode } from 'fast-png';
import { colourfulness } from '../../src/colour';
import { layoutAtlas } from './atlasLayout';
import { linearToSrgb8 } from './captureColour';
import { dressGarment } from './dressGarment';
import type { FabricSample } from './garment';
import { kimonoGarment } from './kimonoGarment';
import { RichCapture } from './richCapture';
import { richSpecFor, RichWorld } from './richWorld';

interface TruthJson {
  id: 'kimono' | 'dress';
  seed: number;
  atlasSizePx: number;
  gutterPx: number;
}

/** 'made' (no light, no age) or a number of years from today at the object's display conditions. */
export type TruthTime = 'made' | number;

/** Colourfulness of the ground's atlas texels at each time (truthDir: generated/truth/<id>). */
export function truthGroundColourfulness(truthDir: string, times: readonly TruthTime[], step = 2): number[] {
  const truth = JSON.parse(readFileSync(join(truthDir, 'truth.json'), 'utf8')) as TruthJson;
  // generateDemo seeds the kimono with the run's seed and the dress with seed + 1; the world with the run's.
  const garment = truth.id === 'kimono' ? kimonoGarment(truth.seed) : dressGarment(truth.seed + 1);
  const world = new RichWorld(richSpecFor(garment, truth.seed));
  const layout = layoutAtlas(garment.panels, truth.atlasSizePx, truth.gutterPx);
  const n = layout.sizePx;
  const maskPng = decode(readFileSync(join(truthDir, 'fugitive-mask.png')));
  const mask = new Uint8Array(n * n);
  for (let i = 0; i < n * n; i++) mask[i] = (maskPng.data as Uint8Array)[i * maskPng.channels] === 255 && (i % n) % step === 0 && Math.floor(i / n) % step === 0 ? 1 : 0;
  const d = garment.ageing.display;
  const perYear = d.illuminanceLux * d.hoursPerDay * d.daysPerYear;
  const sample: FabricSample = { abundance0: new Float64Array(garment.endmembers.length), exposure: 0, shading: 1, label: 0 };
  const lin = new Float64Array(3);
  return times.map((time) => {
    const dose = time === 'made' ? 0 : world.spec.doseTodayLuxHours + perYear * time;
    const age = time === 'made' ? 0 : world.spec.ageYears + time;
    const camera = new RichCapture(world, { illuminant: 'D65', ageYears: age, maxEffectiveDoseLuxHours: 3 * dose + 1 });
    const img = new Uint8ClampedArray(n * n * 4);
    garment.panels.forEach((panel, pi) => {
      const c = layout.charts[pi];
      for (let y = c.y0; y < c.y0 + c.h; y++) {
        for (let x = c.x0; x < c.x0 + c.w; x++) {
          const k = y * n + x;
          if (!mask[k]) continue;
          const s = (x + 0.5 - c.x0) / c.w;
          const t = (y + 0.5 - c.y0) / c.h;
          garment.surface.sample(pi, s, t, layout.texelM * 1000, sample);
          camera.mixLinear(sample.abundance0, sample.exposure * dose, world.rateMultiplierAt(pi, s * panel.widthM * 1000, t * panel.heightM * 1000), sample.shading, lin);
          for (let q = 0; q < 3; q++) img[k * 4 + q] = linearToSrgb8(lin[q]);
          img[k * 4 + 3] = 255;
        }
      }
    });
    return colourfulness(img, n, n, mask);
  });
}
