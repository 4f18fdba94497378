// Physics of the generated objects, recomputed independently of the generator's shortcuts: atlas
// texels equal the colour of the rich world's cloth at their own dose, rate and age (the generator
// tabulates it), they are faded (not the cloth as made), indigo goes first on the kimono, the HSI
// pixels are the world's cloth times the folds' shade plus the stated noise, the dress's flaps
// protected the ground, and the HSV rule of object.json finds the true fugitive ground.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { adaptBradford, deltaE2000, illuminantWhiteXyz, linearSrgbToXyz, linearToSrgb, rgbToHsvInto, spectrumToXyz, srgbToLinear, WHITE_D65_XYZ, xyzToLab, xyzToLinearSrgb } from '../../../src/colour';
import { readEnvi } from '../../../src/spectral/readEnvi';
import { dressGarment } from '../../../tools/demo/dressGarment';
import { hsiNoiseSigma, resampleToBands } from '../../../tools/demo/hsiPatch';
import { kimonoGarment } from '../../../tools/demo/kimonoGarment';
import { richSpecFor, RichWorld } from '../../../tools/demo/richWorld';
import { readCsv, readFloat32, readJson, readPng, testScaleFixture } from './generatedFixture';

interface Probe {
  x: number;
  y: number;
  label: number;
  exposure: number;
  shading: number;
  abundance0: number[];
  rateMultiplier: number;
  doseLuxHours: number;
}
interface Truth {
  seed: number;
  atlasSizePx: number;
  doseTodayLuxHours: number;
  dates: { made: number; today: number };
  captureIlluminant: { kelvin: number; locus: 'daylight' | 'planckian' };
  dyes: Array<{ id: string; kPerLuxHour: number }>;
  endmembers: Array<{ id: string; dyes: string[] }>;
  regions: Array<{ id: string; boxes: Array<{ h: [number, number]; s: [number, number]; v: [number, number] }> }>;
}
interface Manifest {
  spectra: Array<{ path: string; series: Array<{ column: string; ageingHours: number }>; dyes: Array<{ id: string; path: string }> }>;
  regions: Array<{ id: string; rule: { boxes: Array<{ h: [number, number]; s: [number, number]; v: [number, number] }> } }>;
}

const fx = testScaleFixture();
const load = (id: string) => {
  const truth = readJson<Truth>(join(fx.truthDir, id, 'truth.json'));
  const manifest = readJson<Manifest>(join(fx.outDir, id, 'object.json'));
  return {
    truth,
    manifest,
    atlas: readPng(join(fx.outDir, id, 'atlas.png')),
    probes: readJson<Probe[]>(join(fx.truthDir, id, 'atlas-probes.json')),
    exposure: readFloat32(join(fx.truthDir, id, 'exposure.bin')),
    mask: readPng(join(fx.truthDir, id, 'fugitive-mask.png')),
    // The world rebuilt from the truth's seed, to evaluate its cloth directly (not through the generator's tables).
    world: new RichWorld(richSpecFor(id === 'kimono' ? kimonoGarment(truth.seed) : dressGarment(truth.seed + 1), truth.seed)),
  };
};

function srgb8OfSpectrum(wavelengthsNm: readonly number[], r: ArrayLike<number>, shading: number, illuminant: { kelvin: number; locus: 'daylight' | 'planckian' }): number[] {
  // The atlas is not white-balanced: the capture light's cast stays (the app removes it).
  const xyz = spectrumToXyz(wavelengthsNm, Array.from(r), { illuminant });
  return xyzToLinearSrgb(xyz).map((v) => Math.round(255 * Math.min(1, Math.max(0, linearToSrgb(v * shading)))));
}

function hsvAt(rgb: Uint8Array, k: number, out: number[]): number[] {
  return rgbToHsvInto(rgb[k * 3] / 255, rgb[k * 3 + 1] / 255, rgb[k * 3 + 2] / 255, out);
}

/** HSV of an atlas texel as a visitor sees it: the capture light's cast balanced out (Bradford to D65), as the app does. */
function balancedHsvAt(rgb: Uint8Array, k: number, illuminant: { kelvin: number; locus: 'daylight' | 'planckian' }, out: number[]): number[] {
  const lin = [0, 1, 2].map((c) => srgbToLinear(rgb[k * 3 + c] / 255));
  const xyz = adaptBradford(linearSrgbToXyz(lin as [number, number, number]), illuminantWhiteXyz({ illuminant }), illuminantWhiteXyz({ illuminant: 'D65' }));
  const [r, g, b] = xyzToLinearSrgb(xyz).map((v) => linearToSrgb(Math.min(1, Math.max(0, v))));
  return rgbToHsvInto(r, g, b, out);
}

describe.each(['kimono', 'dress'])('%s physics', (id) => {
  const d = load(id);

  const age = d.truth.dates.today - d.truth.dates.made;
  it('atlas texels equal the world\'s cloth at their dose, rate and age -> XYZ (capture light, unbalanced) -> sRGB, within 1/255', () => {
    expect(d.probes.length).toBeGreaterThan(30);
    const w = d.world.wavelengthsNm;
    for (const p of d.probes) {
      expect(p.doseLuxHours).toBeCloseTo(p.exposure * d.truth.doseTodayLuxHours, 3);
      const r = d.world.clothReflectance(p.abundance0, p.doseLuxHours, p.rateMultiplier, age);
      const expected = srgb8OfSpectrum(w, r, p.shading, d.truth.captureIlluminant);
      const k = (p.y * d.truth.atlasSizePx + p.x) * 3;
      for (let c = 0; c < 3; c++) expect(Math.abs(d.atlas.data[k + c] - expected[c]), `probe ${p.x},${p.y}`).toBeLessThanOrEqual(1);
    }
  });

  it('exposed ground is faded: its texels are far from the same cloth as made, and the rate varies over the cloth', () => {
    const w = d.world.wavelengthsNm;
    const lab = (r: ArrayLike<number>): [number, number, number] => xyzToLab(spectrumToXyz(w, Array.from(r)), WHITE_D65_XYZ);
    const exposed = d.probes.filter((p) => p.label === 1 && p.exposure > 0.5);
    expect(exposed.length).toBeGreaterThan(3);
    for (const p of exposed) {
      const change = deltaE2000(lab(d.world.clothReflectance(p.abundance0, 0, 1, 0)), lab(d.world.clothReflectance(p.abundance0, p.doseLuxHours, p.rateMultiplier, age)));
      expect(change, `probe ${p.x},${p.y}`).toBeGreaterThan(3);
    }
    const logs = d.probes.map((p) => Math.log(p.rateMultiplier));
    const mean = logs.reduce((s, v) => s + v, 0) / logs.length;
    const sd = Math.sqrt(logs.reduce((s, v) => s + (v - mean) ** 2, 0) / logs.length);
    expect(sd).toBeGreaterThan(0.1);
    expect(Math.abs(mean)).toBeLessThan(0.15);
  });

  it("the object.json HSV rule segments the true fugitive ground with IoU >= 0.97", () => {
    const rule = d.manifest.regions.find((r) => r.id === 'ground')!.rule;
    const hsv = [0, 0, 0];
    let inter = 0;
    let union = 0;
    const n = d.truth.atlasSizePx * d.truth.atlasSizePx;
    for (let k = 0; k < n; k++) {
      hsvAt(d.atlas.data, k, hsv);
      const inRule = rule.boxes.some((b) => {
        const hIn = b.h[0] <= b.h[1] ? hsv[0] >= b.h[0] && hsv[0] <= b.h[1] : hsv[0] >= b.h[0] || hsv[0] <= b.h[1];
        return hIn && hsv[1] >= b.s[0] && hsv[1] <= b.s[1] && hsv[2] >= b.v[0] && hsv[2] <= b.v[1];
      });
      const truth = d.mask.data[k] === 255;
      if (inRule && truth) inter++;
      if (inRule || truth) union++;
    }
    expect(union).toBeGreaterThan(n / 4);
    expect(inter / union).toBeGreaterThanOrEqual(0.97);
  });

  it("HSI pixels are the world's cloth at their dose, rate and age times the folds' shade, plus noise of the stated sigma", () => {
    const header = readFileSync(join(fx.outDir, id, 'hsi/detail.hdr'), 'utf8');
    const raw = readFileSync(join(fx.outDir, id, 'hsi/detail.raw'));
    const cube = readEnvi(header, raw);
    const meta = readJson<{ width: number; height: number; endmembers: string[] }>(join(fx.truthDir, id, 'hsi-truth.json'));
    const t = (name: string): Float32Array => readFloat32(join(fx.truthDir, id, `hsi-${name}.f32`));
    const [areas, exposure, shade, rate] = ['areas', 'exposure', 'shade', 'rate'].map(t);
    expect(cube.bands).toBe(128);
    expect(cube.wavelengths[0]).toBeCloseTo(400, 6);
    expect(cube.wavelengths[127]).toBeCloseTo(1000, 6);
    expect([cube.width, cube.height]).toEqual([meta.width, meta.height]);
    expect(meta.endmembers).toEqual(d.truth.endmembers.map((e) => e.id));
    const nE = meta.endmembers.length;
    const bandsToCheck = [10, 40, 64, 90, 120];
    const sumSq = new Float64Array(cube.bands);
    const sum = new Float64Array(cube.bands);
    const expectedVar = new Float64Array(cube.bands);
    const pixels = cube.width * cube.height;
    const sigma = Array.from(cube.wavelengths, hsiNoiseSigma);
    for (let p = 0; p < pixels; p++) {
      const r = resampleToBands(d.world.clothReflectance(areas.subarray(p * nE, (p + 1) * nE), exposure[p] * d.truth.doseTodayLuxHours, rate[p], age), cube.wavelengths);
      for (const b of bandsToCheck) {
        const e = cube.data[p * cube.bands + b] - shade[p] * r[b];
        sum[b] += e;
        sumSq[b] += e * e;
        expectedVar[b] += sigma[b] ** 2 + (0.003 * r[b]) ** 2;
      }
    }
    for (const b of bandsToCheck) {
      const ratio = Math.sqrt(sumSq[b] / expectedVar[b]);
      expect(ratio, `band ${b}`).toBeGreaterThan(0.8);
      expect(ratio, `band ${b}`).toBeLessThan(1.2);
      expect(Math.abs(sum[b] / pixels)).toBeLessThan((4 * Math.sqrt(expectedVar[b] / pixels)) / Math.sqrt(pixels) + 2e-4);
    }
    // Noise is higher at the ends of the range than in the middle.
    expect(sigma[0]).toBeGreaterThan(1.5 * sigma[64]);
  });
});

describe('fading behaviour', () => {
  it('kimono: indigo fades faster than the yellow, so exposed ground turns from green towards yellow', () => {
    const d = load('kimono');
    const k = Object.fromEntries(d.truth.dyes.map((x) => [x.id, x.kPerLuxHour]));
    expect(k.indigo).toBeGreaterThan(k.yellow);
    const hsv = [0, 0, 0];
    const hue = { high: [] as number[], low: [] as number[] };
    for (let i = 0; i < d.exposure.length; i++) {
      if (d.mask.data[i] !== 255) continue;
      balancedHsvAt(d.atlas.data, i, d.truth.captureIlluminant, hsv);
      if (d.exposure[i] > 0.8) hue.high.push(hsv[0]);
      else if (d.exposure[i] < 0.06) hue.low.push(hsv[0]);
    }
    const mean = (a: number[]): number => a.reduce((s, v) => s + v, 0) / a.length;
    expect(hue.high.length).toBeGreaterThan(100);
    expect(hue.low.length).toBeGreaterThan(100);
    // Green (~90-130 deg) where kept, yellow-brown (~30-60 deg) where exposed.
    expect(mean(hue.low)).toBeGreaterThan(80);
    expect(mean(hue.high)).toBeLessThan(65);
    expect(mean(hue.high)).toBeGreaterThan(20);
  });

  it('kimono mockup series: the 259 h spectrum lost more in the red (indigo band) than in the blue (yellow band)', () => {
    const d = load('kimono');
    const s = readCsv(join(fx.outDir, 'kimono', d.manifest.spectra[0].path));
    const at = (col: string, nm: number): number => s.columns[col][s.wavelengthsNm.indexOf(nm)];
    const redGain = at('h259', 650) / at('h0', 650);
    const blueGain = at('h259', 450) / at('h0', 450);
    expect(redGain).toBeGreaterThan(blueGain);
    // Columns are monotonic in time at the indigo band: reflectance rises as indigo goes.
    const cols = d.manifest.spectra[0].series.map((x) => x.column);
    for (let i = 1; i < cols.length; i++) expect(at(cols[i], 650)).toBeGreaterThan(at(cols[i - 1], 650));
  });

  it('dress: the ground the flaps protected is more saturated than the exposed ground', () => {
    const d = load('dress');
    const hsv = [0, 0, 0];
    const sat = { kept: [] as number[], exposed: [] as number[] };
    for (let i = 0; i < d.exposure.length; i++) {
      if (d.mask.data[i] !== 255) continue;
      hsvAt(d.atlas.data, i, hsv);
      if (d.exposure[i] < 0.1) sat.kept.push(hsv[1]);
      else if (d.exposure[i] > 0.7) sat.exposed.push(hsv[1]);
    }
    const mean = (a: number[]): number => a.reduce((s, v) => s + v, 0) / a.length;
    expect(sat.kept.length).toBeGreaterThan(50);
    expect(mean(sat.kept)).toBeGreaterThan(mean(sat.exposed) + 0.2);
  });
});
