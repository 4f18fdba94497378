// The committed fits (src/demo-data/rceFits.ts) against the RCE files they came from, read
// directly: the berberine and indigo shapes follow the measured K/S, and the berberine rate
// reproduces the measured loss at the last dose. Needs ../shared (present here and in CI).
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { berberineAbsorptionShape, indigoAbsorptionShape, rceFadingRates, rceWavelengthsNm } from '../../../src/demo-data/rceFits';

const sharedDir = new URL('../../../../shared/data/dye-microfading-rce/', import.meta.url);
const present = existsSync(fileURLToPath(sharedDir));
if (!present) console.log('rceFits.test: skipped, ../shared/data/dye-microfading-rce is absent (it holds the measurements the fit is checked against)');

function firstColumn(file: string): Map<number, number> {
  const lines = readFileSync(fileURLToPath(new URL(file, sharedDir)), 'utf8').trim().split(/\r?\n/).slice(1);
  return new Map(lines.map((l) => {
    const c = l.split(',').map(Number);
    return [c[0], c[1]];
  }));
}

const ks = (r: number): number => ((1 - r) ** 2) / (2 * r);
const avg = (m: Map<number, number>, w: number): number => {
  let s = 0;
  let n = 0;
  for (let x = w - 6; x <= w + 6; x++) if (m.has(x)) { s += m.get(x)!; n++; }
  return s / n;
};

describe.skipIf(!present)('RCE fits', () => {
  it('berberine shape: K/S excess ratios between 400, 450 and 500 nm as measured', () => {
    const r = firstColumn('yellowwood_yellowwood_single_MFT1_spectra.csv');
    const paper = [...Array(101).keys()].map((i) => r.get(850 + i)!).reduce((a, b) => a + b, 0) / 101;
    const excess = (w: number): number => ks(avg(r, w)) - ks(paper);
    const shape = (w: number): number => berberineAbsorptionShape[rceWavelengthsNm.indexOf(w)];
    expect(shape(450) / shape(400)).toBeCloseTo(excess(450) / excess(400), 2);
    expect(shape(500) / shape(400)).toBeCloseTo(excess(500) / excess(400), 2);
  });

  it('indigo shape peaks where the print reflects least (600-680 nm)', () => {
    const r = firstColumn('indigo_indigo3_mean_MFT2_spectra_mean.csv');
    let minW = 0;
    let minR = Infinity;
    for (let w = 400; w <= 740; w++) if (avg(r, w) < minR) { minR = avg(r, w); minW = w; }
    const peakW = rceWavelengthsNm[indigoAbsorptionShape.indexOf(1)];
    expect(Math.abs(peakW - minW)).toBeLessThanOrEqual(10);
    expect(peakW).toBeGreaterThanOrEqual(600);
    expect(peakW).toBeLessThanOrEqual(680);
  });

  it('berberine rate: 1 - exp(-k Hv) matches the measured loss at 450 nm after the last dose', () => {
    const lines = readFileSync(fileURLToPath(new URL('yellowwood_yellowwood_single_MFT1_spectra.csv', sharedDir)), 'utf8').trim().split(/\r?\n/);
    const row = (w: number): number[] => lines.find((l) => l.startsWith(`${w},`))!.split(',').map(Number);
    const { kPerMlxh, finalHvMlxh } = rceFadingRates.berberineOnPaper;
    expect(kPerMlxh).toBeGreaterThan(0);
    // Loss fraction from the measured rise at the absorption band, relative to the drift in the NIR.
    const r450 = row(450);
    const r900 = row(900);
    const paper = 0.76;
    const drift = r900[r900.length - 1] - r900[1];
    const lost = (r450[r450.length - 1] - r450[1] - drift) / (paper - r450[1]);
    expect(1 - Math.exp(-kPerMlxh * finalHvMlxh)).toBeGreaterThan(0.5 * lost);
    expect(1 - Math.exp(-kPerMlxh * finalHvMlxh)).toBeLessThan(2 * lost);
  });
});
