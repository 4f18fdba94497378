// Issue 13 (b): the timeline in Kubelka-Munk concentrations. A textbook world written here from the
// single-constant formulas, independently of the code (R = 1 + K/S - sqrt((K/S)^2 + 2 K/S)): two dyes
// A and B with overlapping absorption, a recipe swatch AB, an ageing series in which A fades into a
// coloured product (a broad absorber, part of it where A absorbs), and a detail whose pixels had
// their own share of the light and lie in folds. The app reads it from files as it reads an object.
import { describe, expect, it } from 'vitest';
import { deltaE2000, spectrumToXyz, WHITE_D65_XYZ, xyzToLab } from '../../../src/colour';
import type { HyperCube } from '../../../src/spectral/hyperCube';
import { buildSpectralModelFromObject, detailColourStats, remixCube, type SpectralObjectManifest } from '../../../src/spectral/timeline';
import { ksBasis, swatchUnitKs } from '../../../src/spectral/timeline/ksDetail';
import { spectraCsv, twoDyeObject } from './twoDyeObject';

const W = Float64Array.from({ length: 31 }, (_, i) => 400 + 10 * i);
const gauss = (mu: number, sigma: number, peak: number): Float64Array => W.map((w) => peak * Math.exp(-0.5 * ((w - mu) / sigma) ** 2));
const SUB_R = W.map((w) => 0.8 - 0.15 * Math.exp(-(w - 400) / 40));
const ks = (r: number): number => ((1 - r) * (1 - r)) / (2 * r);
const SUB_KS = SUB_R.map(ks);
const K_A = gauss(450, 35, 2.5);
const K_B = gauss(610, 45, 1.8);
const Q = W.map((w) => 0.6 * Math.exp(-(w - 400) / 120)); // the product: broad, strongest in the violet
const reflect = (v: number): number => 1 + v - Math.sqrt(v * v + 2 * v);
const RATE_A = 0.25; // per Mlx h
const RATE_B = 0.6;
const YIELD = 0.6; // product per unit of A lost
function fibre(a: number, b: number, product: number, out = new Float64Array(W.length)): Float64Array {
  for (let i = 0; i < W.length; i++) out[i] = reflect(SUB_KS[i] + a * K_A[i] + b * K_B[i] + product * Q[i]);
  return out;
}
/** The recipe (amount 1 of each) after a dose, with or without the product. */
const aged = (mlxh: number, withProduct: boolean): Float64Array => {
  const a = Math.exp(-RATE_A * mlxh);
  return fibre(a, Math.exp(-RATE_B * mlxh), withProduct ? YIELD * (1 - a) : 0);
};

const csv = (columns: Record<string, ArrayLike<number>>): string => spectraCsv(W, columns);

const HOURS = [0, 25, 50, 100, 150, 200, 300];
const LUX = 10000; // 0 .. 3 Mlx h
const TODAY_MLXH = 2.4;

/** A detail: exposure from 0.05 (protected) to 1 across, folds (shade 0.65-1) down, dye load 0.9 of the swatch. */
function detail(shaded: boolean, withProduct: boolean): { cube: HyperCube; exposure: Float64Array } {
  const width = 30;
  const height = 20;
  const data = new Float32Array(width * height * W.length);
  const exposure = new Float64Array(width * height);
  const r = new Float64Array(W.length);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const p = y * width + x;
      const e = 0.05 + (0.95 * x) / (width - 1);
      exposure[p] = e;
      const shade = shaded ? 0.65 + 0.35 * Math.abs(Math.cos((Math.PI * y) / 7)) : 1;
      const a = Math.exp(-RATE_A * e * TODAY_MLXH);
      fibre(0.9 * a, 0.9 * Math.exp(-RATE_B * e * TODAY_MLXH), withProduct ? YIELD * 0.9 * (1 - a) : 0, r);
      for (let i = 0; i < W.length; i++) data[p * W.length + i] = shade * r[i];
    }
  }
  return { cube: { width, height, bands: W.length, wavelengths: W, data }, exposure };
}

function objectFiles(withProduct: boolean) {
  return twoDyeObject({
    id: 'textbook',
    wavelengthsNm: W,
    hours: HOURS,
    step: (h) => aged((LUX * h) / 1e6, withProduct),
    swatches: { substrate: SUB_R, a: fibre(1, 0, 0), b: fibre(0, 1, 0), ab: fibre(1, 1, 0) },
    ageing: { illuminanceLux: LUX, hours: 300, display: { illuminanceLux: 200, hoursPerDay: 10, daysPerYear: 300 } },
  });
}

const labOf = (spectrum: ArrayLike<number>): [number, number, number] => xyzToLab(spectrumToXyz(W, spectrum), WHITE_D65_XYZ) as [number, number, number];

describe('Kubelka-Munk timeline (issue 13 (b))', () => {
  it('tells dyes from recipes: the AB swatch is A plus B in K/S, A and B are the basis', () => {
    const endmembers = [SUB_R, fibre(1, 0, 0), fibre(0, 1, 0), fibre(1, 1, 0)].map((values, j) => ({ id: ['sub', 'a', 'b', 'ab'][j], values }));
    const { basis, coefficients } = ksBasis(endmembers, 0);
    expect(basis).toEqual([1, 2]);
    expect(coefficients[3][0]).toBeCloseTo(1, 5);
    expect(coefficients[3][1]).toBeCloseTo(1, 5);
    // Each basis dye's unit K/S is its swatch's excess over the substrate: the world's own.
    const unit = swatchUnitKs(endmembers[1].values, SUB_R, undefined);
    for (let i = 0; i < W.length; i++) expect(unit[i]).toBeCloseTo(K_A[i], 9);
  });

  it('chooses K/S over areas, infers the two dyes, learns the product, and places today from the concentrations', () => {
    const { texts, manifest } = objectFiles(true);
    const { cube, exposure } = detail(true, true);
    const model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube });
    const c = model.mixingChoice;
    console.log(`[ks timeline] mixing ${c.mixing}: series RMSE K/S ${c.ksSeriesRmse?.toExponential(2)} vs areal ${c.arealSeriesRmse?.toExponential(2)}; product ${model.ks?.composition.product ? 'learnt' : 'none'}; today ${(model.todayDoseLuxHours / 1e6).toFixed(3)} Mlx h`);
    expect(model.mixing).toBe('ks');
    expect([...model.dyeIds].sort()).toEqual(['a', 'b']);
    expect(model.ks!.composition.product).toBeTruthy();
    // The series in K/S with the product is reproduced to well under the areal model's misfit.
    expect(c.ksSeriesRmse!).toBeLessThan(0.1 * c.arealSeriesRmse!);
    // Today's dose: the 5th percentile of the most exposed columns' dose; the detail's most faded 5 %
    // is its last column (exposure 1), i.e. TODAY_MLXH. The product shares A's band, so A's amounts
    // and rate are read with some of it; within 15 %.
    expect(model.todayDoseLuxHours / 1e6).toBeGreaterThan(0.85 * TODAY_MLXH);
    expect(model.todayDoseLuxHours / 1e6).toBeLessThan(1.15 * TODAY_MLXH);
    // Each pixel's own dose follows its exposure.
    const doses = model.pixelDoses.doseLuxHours;
    let worst = 0;
    for (let p = 0; p < doses.length; p++) worst = Math.max(worst, Math.abs(doses[p] / 1e6 - exposure[p] * (model.todayDoseLuxHours / 1e6)));
    expect(worst).toBeLessThan(0.2 * TODAY_MLXH);
  });

  it('a fold gives the same concentrations and the same dose (shade term and brightness bound)', () => {
    const { texts, manifest } = objectFiles(true);
    const shaded = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube: detail(true, true).cube });
    const flat = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube: detail(false, true).cube });
    const a = shaded.pixelDyeAmounts;
    const b = flat.pixelDyeAmounts;
    let worst = 0;
    for (let i = 0; i < a.length; i++) if (b[i] > 0.05) worst = Math.max(worst, Math.abs(a[i] - b[i]) / b[i]);
    expect(worst).toBeLessThan(1e-3);
    expect(Math.abs(shaded.todayDoseLuxHours / flat.todayDoseLuxHours - 1)).toBeLessThan(1e-3);
  });

  it('today is the scan: the region\'s colour statistics and the remixed cube at t = 0 are the measured detail\'s', () => {
    const { texts, manifest } = objectFiles(true);
    const { cube } = detail(true, true);
    const model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube });
    // Independently: each region pixel's measured spectrum to CIELAB, averaged.
    const mean = [0, 0, 0];
    for (const p of model.regionPixels) {
      const l = labOf(cube.data.subarray(p * W.length, (p + 1) * W.length));
      for (let k = 0; k < 3; k++) mean[k] += l[k] / model.regionPixels.length;
    }
    const s = detailColourStats(model, 0);
    // Within 0.02 CIELAB units: the statistics adapt (Bradford) from the colour-matching table's own
    // D65 white to the CIE's constant one, which moves a* and b* by under 0.01 here.
    for (let k = 0; k < 3; k++) expect(Math.abs(s.meanLab[k] - mean[k])).toBeLessThan(0.02);
    expect(s.deltaE00VsToday).toBe(0);
    const remixed = remixCube(model, 0);
    let worst = 0;
    for (let i = 0; i < cube.data.length; i++) worst = Math.max(worst, Math.abs(remixed.data[i] - cube.data[i]));
    expect(worst).toBeLessThan(1e-5);
  });

  it('predicts the made colour and the future in this world: nearer its truth than no change, and near it', () => {
    const { texts, manifest } = objectFiles(true);
    const { cube, exposure } = detail(false, true);
    const model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube });
    const perYear = (200 * 10 * 300) / 1e6;
    // The world's region mean at a time: every region pixel at its own exposure times the object's dose.
    const truthAt = (objectMlxh: number): [number, number, number] => {
      const mean = [0, 0, 0];
      const r = new Float64Array(W.length);
      for (const p of model.regionPixels) {
        const a = Math.exp(-RATE_A * exposure[p] * objectMlxh);
        const l = labOf(fibre(0.9 * a, 0.9 * Math.exp(-RATE_B * exposure[p] * objectMlxh), YIELD * 0.9 * (1 - a), r));
        for (let k = 0; k < 3; k++) mean[k] += l[k] / model.regionPixels.length;
      }
      return mean as [number, number, number];
    };
    const today = truthAt(TODAY_MLXH);
    const rows: string[] = [];
    for (const [name, years, mlxh] of [['made', -1e4, 0], ['+1 y', 1, TODAY_MLXH + perYear], ['+3 y', 3, TODAY_MLXH + 3 * perYear]] as const) {
      const s = detailColourStats(model, years);
      const truth = truthAt(mlxh);
      const error = deltaE2000(s.meanLab, truth);
      const change = deltaE2000(today, truth);
      rows.push(`${name}: error ${error.toFixed(2)}, true change ${change.toFixed(2)}`);
      expect(error, rows.join('; ')).toBeLessThan(0.25 * change + 0.3);
    }
    console.log(`[ks timeline] textbook world: ${rows.join('; ')}`);
  });

  it('stays areal where areas explain the series (fibre states side by side)', () => {
    const { texts, manifest } = objectFiles(false);
    // The same swatches, but the series is the recipe swatch giving way to undyed fibre by area.
    const ab = fibre(1, 1, 0);
    texts['spectra/ageing.csv'] = csv(Object.fromEntries(HOURS.map((h, i) => {
      const f = Math.min(0.9, i / HOURS.length);
      return [`h${h}`, ab.map((v, b) => (1 - f) * v + f * SUB_R[b])];
    })));
    const flat = detail(false, false).cube;
    const model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube: flat });
    expect(model.mixing).toBe('areal');
    expect(model.mixingChoice.arealSeriesRmse!).toBeLessThan(model.mixingChoice.ksSeriesRmse!);
  });
});

describe('object.json states the mixing (spectra[].mixing)', () => {
  it('"areal" keeps areas on the K/S world, "kubelka-munk" reads K/S, and the choice says it was asked for', () => {
    const { texts, manifest } = objectFiles(true);
    const { cube } = detail(false, true);
    const withMixing = (mixing: 'areal' | 'kubelka-munk'): SpectralObjectManifest => ({ ...manifest, spectra: manifest.spectra!.map((s) => ({ ...s, mixing })) });
    const areal = buildSpectralModelFromObject(withMixing('areal'), { spectraCsvTexts: texts, cube });
    expect(areal.mixing).toBe('areal');
    expect(areal.mixingChoice.requested).toBe('areal');
    const ks = buildSpectralModelFromObject(withMixing('kubelka-munk'), { spectraCsvTexts: texts, cube });
    expect(ks.mixing).toBe('ks');
    expect(ks.mixingChoice.requested).toBe('ks');
  });
});

describe('Kubelka-Munk asked for where it cannot be read', () => {
  it('says which swatches fail, instead of throwing a TypeError', () => {
    const { texts, manifest } = objectFiles(false);
    // Every "dye" swatch is the substrate itself: nothing carries a dye in K/S.
    for (const p of ['spectra/a.csv', 'spectra/b.csv', 'spectra/ab.csv']) texts[p] = texts['spectra/sub.csv'];
    const stated: SpectralObjectManifest = { ...manifest, spectra: manifest.spectra!.map((s) => ({ ...s, mixing: 'kubelka-munk' as const })) };
    expect(() => buildSpectralModelFromObject(stated, { spectraCsvTexts: texts, cube: detail(false, false).cube })).toThrow(/mixing "kubelka-munk" needs a swatch that carries a dye, and none of ab, sub, a, b differs from the substrate/);
  });
});
