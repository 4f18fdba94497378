// Issue 13 item 5: the substrate's yellowing as a term of its own, not folded into a dye's rate. A
// textbook single-constant Kubelka-Munk world written here from the formulas (not the app's code):
// a substrate, a yellow dye A and a blue dye B, and a substrate that gains K/S with calendar time,
// Y(lambda) = 1e-3 exp(-(lambda - 400) / 60) per year, whatever the light (its protected part
// yellows too). The mockups are new (age 0); the detail is 150 years old, lit from 0 (protected)
// to 1 across. Without the term the app reads the yellowing as yellow dye; with it, it gets the
// concentrations, the colour as made (no yellowing yet) and the future (more of it) right.
import { describe, expect, it } from 'vitest';
import { deltaE2000, spectrumToXyz, WHITE_D65_XYZ, xyzToLab } from '../../../src/colour';
import { modelNotesFor } from '../../../src/app/timeline';
import { validateObject, type ObjectManifest } from '../../../src/dataset';
import type { HyperCube } from '../../../src/spectral/hyperCube';
import { ageAtYears, buildSpectralModelFromObject, detailColourStats, doseAtYears, yearsSinceMade, type SpectralModel } from '../../../src/spectral/timeline';
import { twoDyeObject } from './twoDyeObject';

const W = Float64Array.from({ length: 31 }, (_, i) => 400 + 10 * i);
const gauss = (mu: number, sigma: number, peak: number): Float64Array => W.map((w) => peak * Math.exp(-0.5 * ((w - mu) / sigma) ** 2));
const SUB_R = W.map((w) => 0.82 - 0.1 * Math.exp(-(w - 400) / 40));
const ks = (r: number): number => ((1 - r) * (1 - r)) / (2 * r);
const reflect = (v: number): number => 1 + v - Math.sqrt(v * v + 2 * v);
const SUB_KS = SUB_R.map(ks);
const K_A = gauss(440, 40, 1.6); // a yellow: it absorbs where the yellowing does
const K_B = gauss(615, 45, 1.4);
const YELLOWING_AT_400 = 1e-3; // K/S per year: 0.15 at 400 nm in 150 years, old silk's few units of b*
const YELLOWING_DECAY_NM = 60;
const Y = W.map((w) => YELLOWING_AT_400 * Math.exp(-(w - 400) / YELLOWING_DECAY_NM));
const AGE_TODAY = 150;
const RATE_A = 0.2; // per Mlx h
const RATE_B = 0.5;
const LOAD = 0.9; // the object's dye load, of the swatch's
const TODAY_MLXH = 2.4;
const DISPLAY = { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 250 }; // 0.1 Mlx h a year

function fibre(a: number, b: number, ageYears: number, out: Float64Array = new Float64Array(W.length)): Float64Array {
  for (let i = 0; i < W.length; i++) out[i] = reflect(SUB_KS[i] + a * K_A[i] + b * K_B[i] + ageYears * Y[i]);
  return out;
}

const WIDTH = 30;
const HEIGHT = 12;
const exposureOf = (p: number): number => (p % WIDTH) / (WIDTH - 1);
/** Pixel p's reflectance at the object's dose and age (its own dose: its exposure share of the object's). */
const pixelAt = (p: number, objectMlxh: number, ageYears: number, out?: Float64Array): Float64Array => {
  const d = exposureOf(p) * objectMlxh;
  return fibre(LOAD * Math.exp(-RATE_A * d), LOAD * Math.exp(-RATE_B * d), ageYears, out);
};

function detail(): HyperCube {
  const data = new Float32Array(WIDTH * HEIGHT * W.length);
  const r = new Float64Array(W.length);
  for (let p = 0; p < WIDTH * HEIGHT; p++) data.set(pixelAt(p, TODAY_MLXH, AGE_TODAY, r), p * W.length);
  return { width: WIDTH, height: HEIGHT, bands: W.length, wavelengths: W, data };
}

const HOURS = [0, 25, 50, 100, 150, 200, 300];
const LUX = 10000;

function objectFiles(yellowing: boolean, mixing?: 'kubelka-munk' | 'areal') {
  return twoDyeObject({
    id: 'yellowing',
    wavelengthsNm: W,
    hours: HOURS,
    // New mockups aged in a lamp: no calendar years, so no yellowing in the series.
    step: (h) => {
      const d = (LUX * h) / 1e6;
      return fibre(Math.exp(-RATE_A * d), Math.exp(-RATE_B * d), 0);
    },
    swatches: { substrate: SUB_R, a: fibre(1, 0, 0), b: fibre(0, 1, 0), ab: fibre(1, 1, 0) },
    ageing: {
      illuminanceLux: LUX,
      hours: 300,
      display: DISPLAY,
      ...(yellowing ? { substrateYellowing: { ageYears: AGE_TODAY, ksAt400NmPerYear: YELLOWING_AT_400, decayNm: YELLOWING_DECAY_NM, source: 'the test world' } } : {}),
    },
    mixing,
  });
}

const build = (yellowing: boolean, mixing?: 'kubelka-munk' | 'areal'): SpectralModel => {
  const { texts, manifest } = objectFiles(yellowing, mixing);
  return buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube: detail() });
};

/** The truth's mean CIELAB over the model's region pixels at the object's dose and age (D65, as detailColourStats averages). */
function truthLab(model: SpectralModel, objectMlxh: number, ageYears: number): [number, number, number] {
  const sum = [0, 0, 0];
  const r = new Float64Array(W.length);
  for (const p of model.regionPixels) {
    const lab = xyzToLab(spectrumToXyz(W, pixelAt(p, objectMlxh, ageYears, r)), WHITE_D65_XYZ);
    for (let c = 0; c < 3; c++) sum[c] += lab[c] / model.regionPixels.length;
  }
  return sum as [number, number, number];
}

/** Median relative error of dye A's concentration over the region, against the truth's. */
function dyeAError(model: SpectralModel): number {
  const a = model.dyeIds.indexOf('a');
  const errors = Array.from(model.regionPixels, (p, n) => {
    const truth = LOAD * Math.exp(-RATE_A * exposureOf(p) * TODAY_MLXH);
    return Math.abs(model.regionDyeAmounts[n * model.dyeIds.length + a] - truth) / truth;
  }).sort((x, y) => x - y);
  return errors[errors.length >> 1];
}

describe('substrate yellowing, a term of its own (issue 13 item 5)', () => {
  const plain = build(false);
  const aged = build(true);
  const yearsBack = -yearsSinceMade(aged);
  const madeTruth = truthLab(aged, 0, 0);
  const made = (m: SpectralModel): number => deltaE2000(detailColourStats(m, -yearsSinceMade(m)).meanLab, madeTruth);
  const future = (m: SpectralModel, years: number): number =>
    deltaE2000(detailColourStats(m, years).meanLab, truthLab(m, TODAY_MLXH + (years * DISPLAY.illuminanceLux * DISPLAY.hoursPerDay * DISPLAY.daysPerYear) / 1e6, AGE_TODAY + years));

  it('holds the term in K/S: today is the scan, the age runs from 0 as made to today and on with calendar years', () => {
    expect(aged.mixing).toBe('ks');
    expect(aged.yellowing?.applied).toBe(true);
    expect(aged.yellowing!.ageYearsToday).toBe(AGE_TODAY);
    for (let b = 0; b < W.length; b++) expect(aged.yellowing!.ksPerYear[b]).toBeCloseTo(Y[b], 12);
    expect(plain.yellowing).toBeNull();
    expect(ageAtYears(aged, 0)).toBe(AGE_TODAY);
    expect(ageAtYears(aged, 20)).toBe(AGE_TODAY + 20);
    expect(ageAtYears(aged, yearsBack)).toBeCloseTo(0, 9);
    expect(ageAtYears(aged, yearsBack / 2)).toBeCloseTo(AGE_TODAY / 2, 6);
    expect(ageAtYears(plain, 20)).toBeUndefined();
    // Today is the scan, with or without the term.
    const today = truthLab(aged, TODAY_MLXH, AGE_TODAY);
    expect(deltaE2000(detailColourStats(aged, 0).meanLab, today)).toBeLessThan(0.01);
    // Twenty years on with no light at all, only the yellowing moves the colour: towards yellow (b* up).
    const dark = { ...DISPLAY, illuminanceLux: 0 };
    expect(doseAtYears(aged, 20, dark)).toBe(aged.todayDoseLuxHours);
    const still = detailColourStats(aged, 20, dark);
    expect(still.meanLab[2] - still.todayMeanLab[2]).toBeGreaterThan(0.05);
    const stillPlain = detailColourStats(plain, 20, dark);
    expect(stillPlain.deltaE00VsToday).toBeLessThan(1e-9);
  });

  it('reads the dyes without the yellowing: concentrations, today\'s dose, the colour as made and the future', () => {
    const rows = [
      ['dye A, median relative error', dyeAError(plain), dyeAError(aged)],
      ['today\'s dose, relative error', Math.abs(plain.todayDoseLuxHours / 1e6 / TODAY_MLXH - 1), Math.abs(aged.todayDoseLuxHours / 1e6 / TODAY_MLXH - 1)],
      ['made, CIEDE2000', made(plain), made(aged)],
      ['+20 years, CIEDE2000', future(plain, 20), future(aged, 20)],
      ['+50 years, CIEDE2000', future(plain, 50), future(aged, 50)],
    ] as const;
    for (const [what, without, withTerm] of rows) console.log(`[yellowing] ${what}: without the term ${without.toFixed(4)}, with it ${withTerm.toFixed(4)}`);
    const [conc, dose, madeRow, f20, f50] = rows;
    // With the term the textbook world is the app's model: the errors are rounding and the kinetic fit's.
    expect(conc[2]).toBeLessThan(0.01);
    expect(dose[2]).toBeLessThan(0.05);
    expect(madeRow[2]).toBeLessThan(0.15);
    expect(f20[2]).toBeLessThan(0.15);
    expect(f50[2]).toBeLessThan(0.2);
    // Without it, 150 years of yellowing read as yellow dye (A absorbs where it does) and the colour
    // as made keeps the yellowing: each at least 3x as far off.
    expect(conc[1]).toBeGreaterThan(3 * conc[2]);
    expect(madeRow[1]).toBeGreaterThan(Math.max(0.5, 3 * madeRow[2]));
    expect(f50[1]).toBeGreaterThan(2 * f50[2]);
  });

  it('is left out, and said so, where the dyes mix by areas', () => {
    const areal = build(true, 'areal');
    expect(areal.mixing).toBe('areal');
    expect(areal.yellowing?.applied).toBe(false);
    expect(detailColourStats(areal, 0).deltaE00VsToday).toBeLessThan(1e-9);
  });

  it('is named under "about the model": applied, left out, or not given', () => {
    const notes = (yellowing: boolean, model: SpectralModel): string => {
      const { manifest } = objectFiles(yellowing);
      return modelNotesFor(manifest as unknown as ObjectManifest, { model, timeline: { bandLevel: 0.95 }, sample: null } as unknown as Parameters<typeof modelNotesFor>[1]).join('\n');
    };
    expect(notes(true, aged)).toMatch(/yellows with age[^\n]*K\/S 1\.0e-3 per year at 400 nm \(the test world\)[^\n]*150 years old/);
    expect(notes(true, build(true, 'areal'))).toMatch(/yellowing with age \(150 years\)[^\n]*left out/);
    expect(notes(false, plain)).toMatch(/No yellowing of the fibre with age is given/);
  });

  it('is validated in object.json with each problem named by its path', () => {
    const { manifest } = objectFiles(true);
    const base = {
      format: 'fadeatlas/1', id: 'y', title: 'Y',
      model: { gltf: 'm.glb', metresPerUnit: 1, atlas: { path: 'a.png', widthPx: 64, heightPx: 64, colourSpace: 'srgb' } },
    };
    const ok = validateObject({ ...base, ageing: manifest.ageing });
    expect(ok.ok).toBe(true);
    const bad = validateObject({ ...base, ageing: { ...manifest.ageing, substrateYellowing: { ageYears: -3, ksAt400NmPerYear: 0.5, decayNm: 0 } } });
    expect(bad.ok).toBe(false);
    const messages = (bad.ok ? [] : bad.problems).map((p) => `${p.path}: ${p.message}`).filter((m) => m.includes('substrateYellowing'));
    expect(messages.some((m) => m.startsWith('ageing.substrateYellowing.ageYears:'))).toBe(true);
    expect(messages.some((m) => m.startsWith('ageing.substrateYellowing.ksAt400NmPerYear:'))).toBe(true);
    expect(messages.some((m) => m.startsWith('ageing.substrateYellowing.decayNm:'))).toBe(true);
    // An unknown field is a warning (ignored), named too.
    const extra = validateObject({ ...base, ageing: { ...manifest.ageing, substrateYellowing: { ...manifest.ageing!.substrateYellowing!, colour: 'x' } } });
    expect(extra.ok).toBe(true);
    expect(extra.ok && extra.warnings.some((w) => w.path === 'ageing.substrateYellowing.colour')).toBe(true);
  });
});
