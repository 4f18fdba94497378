// Reference photos differ in white balance (the grey card shows each cast) and in fading (after
// correcting by the grey card, 2006 is greener than 2019); the HSI patch holds kept and faded ground.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { rgbToHsvInto, srgbToLinear } from '../../../src/colour';
import { readFloat32, readJson, readPng, testScaleFixture } from './generatedFixture';

const fx = testScaleFixture();

interface Photo { id: string; path: string; region: number[][]; greyPatch: number[][] }

function meanLinearInRect(img: ReturnType<typeof readPng>, poly: number[][], inset: number): number[] {
  const xs = poly.map((p) => p[0]);
  const ys = poly.map((p) => p[1]);
  const x0 = Math.min(...xs) + inset, x1 = Math.max(...xs) - inset;
  const y0 = Math.min(...ys) + inset, y1 = Math.max(...ys) - inset;
  const sum = [0, 0, 0];
  let n = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      const k = (y * img.width + x) * img.channels;
      for (let c = 0; c < 3; c++) sum[c] += srgbToLinear(img.data[k + c] / 255);
      n++;
    }
  }
  return sum.map((s) => s / n);
}

describe('reference photos', () => {
  const m = readJson<{ photos: Photo[] }>(join(fx.outDir, 'kimono', 'object.json'));
  const photos = m.photos.map((p) => ({ ...p, img: readPng(join(fx.outDir, 'kimono', p.path)) }));

  it('each grey card shows a different colour cast', () => {
    const casts = photos.map((p) => {
      const g = meanLinearInRect(p.img, p.greyPatch, 2);
      return [g[0] / g[1], g[2] / g[1]];
    });
    for (let i = 0; i < casts.length; i++) {
      for (let j = i + 1; j < casts.length; j++) {
        expect(Math.max(Math.abs(casts[i][0] - casts[j][0]), Math.abs(casts[i][1] - casts[j][1]))).toBeGreaterThan(0.03);
      }
    }
  });

  it('after grey-card balancing, 2006 front is greener than 2019 front, the 2024 reverse in between', () => {
    const hue = (p: (typeof photos)[number]): number => {
      const g = meanLinearInRect(p.img, p.greyPatch, 2);
      const r = meanLinearInRect(p.img, p.region, 1).map((v, c) => v / g[c]);
      return rgbToHsvInto(r[0] / Math.max(...r), r[1] / Math.max(...r), r[2] / Math.max(...r), [0, 0, 0])[0];
    };
    const h2006 = hue(photos.find((p) => p.id === '2006-front')!);
    const h2019 = hue(photos.find((p) => p.id === '2019-front')!);
    const hReverse = hue(photos.find((p) => p.id === '2024-reverse')!);
    expect(h2006).toBeGreaterThan(h2019 + 5);
    // As the paper found: the light-protected reverse lies between the 2006 and 2019 fronts.
    expect(hReverse).toBeLessThan(h2006);
    expect(hReverse).toBeGreaterThan(h2019);
  });
});

describe.each([['kimono', 'indigo'], ['dress', 'turquoise']])('%s HSI patch', (id, dye) => {
  it(`holds well-kept and faded ground (${dye} remaining)`, () => {
    const meta = readJson<{ width: number; height: number; dyes: string[] }>(join(fx.truthDir, id, 'hsi-truth.json'));
    const conc = readFloat32(join(fx.truthDir, id, 'hsi-concentrations.f32'));
    const labels = readFileSync(join(fx.truthDir, id, 'hsi-labels.u8'));
    const d = meta.dyes.indexOf(dye);
    const nD = meta.dyes.length;
    const n = meta.width * meta.height;
    // Concentrations are shares of the recipe times the threads' uptake: relative to the best-kept ground.
    let full = 0;
    for (let p = 0; p < n; p++) if (labels[p] === 1) full = Math.max(full, conc[p * nD + d]);
    expect(full).toBeGreaterThan(0.5);
    let kept = 0;
    let faded = 0;
    let ground = 0;
    for (let p = 0; p < n; p++) {
      if (labels[p] !== 1) continue;
      ground++;
      const amount = conc[p * nD + d] / full;
      if (amount > 0.85) kept++;
      else if (amount > 0.05 && amount < 0.6) faded++;
    }
    expect(ground / n).toBeGreaterThan(0.3);
    expect(kept / ground).toBeGreaterThan(0.15);
    expect(faded / ground).toBeGreaterThan(0.15);
  });
});
