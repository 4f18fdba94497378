// Dev-time fit of dye absorption shapes and first-order fading rates to the RCE microfading series
// in ../shared/data/dye-microfading-rce (GPL-3.0). Writes src/demo-data/rceFits.ts so that the
// generator, the app and the tests never read ../shared at run time. Run: tsx tools/demo/fitRce.ts
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const rceDir = fileURLToPath(new URL('../../../shared/data/dye-microfading-rce/', import.meta.url));
const outFile = fileURLToPath(new URL('../../src/demo-data/rceFits.ts', import.meta.url));

interface Series { wavelengthsNm: number[]; columns: number[][]; heMJm2: number[] }

function readSpectra(file: string): Series {
  const lines = readFileSync(rceDir + file, 'utf8').trim().split(/\r?\n/);
  const head = lines[0].split(',');
  const heMJm2 = head.slice(1).map((h) => Number(h.replace('He_', '').replace('_MJm2', '')));
  const wavelengthsNm: number[] = [];
  const columns: number[][] = heMJm2.map(() => []);
  for (const line of lines.slice(1)) {
    const cells = line.split(',').map(Number);
    wavelengthsNm.push(cells[0]);
    for (let c = 0; c < heMJm2.length; c++) columns[c].push(cells[c + 1]);
  }
  return { wavelengthsNm, columns, heMJm2 };
}

/** Photometric dose Hv (Mlx h) per radiant dose He, read from the authors' colorimetry table. */
function readHvMlxh(file: string): Map<number, number> {
  const lines = readFileSync(rceDir + file, 'utf8').trim().split(/\r?\n/);
  const head = lines[0].split(',');
  const iHe = head.findIndex((h) => h.startsWith('He'));
  const iHv = head.findIndex((h) => h.startsWith('Hv'));
  const out = new Map<number, number>();
  for (const line of lines.slice(1)) {
    const c = line.split(',').map(Number);
    out.set(c[iHe], c[iHv]);
  }
  return out;
}

/** Reflectance at one wavelength, averaged over +-halfWidth nm to tame the detector noise. */
function smoothAt(s: Series, col: number, wavelengthNm: number, halfWidthNm: number): number {
  let sum = 0;
  let n = 0;
  for (let i = 0; i < s.wavelengthsNm.length; i++) {
    if (Math.abs(s.wavelengthsNm[i] - wavelengthNm) <= halfWidthNm) {
      sum += s.columns[col][i];
      n++;
    }
  }
  return n > 0 ? sum / n : NaN;
}

const ks = (r: number): number => ((1 - r) * (1 - r)) / (2 * r);

const gridNm: number[] = [];
for (let w = 400; w <= 1000; w += 5) gridNm.push(w);

/**
 * Fraction f(D) of the colourant lost at each dose, from the linear mix
 * R(D) = R0 + f (Rref - R0) + c, with a free constant c absorbing the lamp / white drift the single
 * spot files show; then the first-order rate k from -ln(1 - f) = k Hv (least squares through 0).
 */
function fitRate(s: Series, hv: Map<number, number>, refReflectance: number, bandNm: [number, number], dropLast: boolean) {
  const idx = s.wavelengthsNm.map((w, i) => (w >= bandNm[0] && w <= bandNm[1] ? i : -1)).filter((i) => i >= 0);
  const r0 = idx.map((i) => s.columns[0][i]);
  const d = r0.map((r) => refReflectance - r);
  const dMean = d.reduce((a, b) => a + b, 0) / d.length;
  let sxy = 0;
  let sxx = 0;
  const fs: Array<[number, number]> = [];
  const last = dropLast ? s.heMJm2.length - 1 : s.heMJm2.length;
  for (let c = 1; c < last; c++) {
    const dr = idx.map((i, j) => s.columns[c][i] - r0[j]);
    const drMean = dr.reduce((a, b) => a + b, 0) / dr.length;
    let num = 0;
    let den = 0;
    for (let j = 0; j < d.length; j++) {
      num += (d[j] - dMean) * (dr[j] - drMean);
      den += (d[j] - dMean) * (d[j] - dMean);
    }
    const f = num / den;
    const dose = hv.get(s.heMJm2[c]);
    if (dose === undefined || !(dose > 0)) continue;
    const y = -Math.log(1 - Math.min(f, 0.99));
    fs.push([dose, f]);
    sxy += dose * y;
    sxx += dose * dose;
  }
  const k = sxy / sxx;
  const finalDose = fs[fs.length - 1][0];
  return { kPerMlxh: k, doses: fs.length, finalHvMlxh: finalDose, finalLostFraction: fs[fs.length - 1][1] };
}

/** Normalised absorption shape: the Kubelka-Munk K/S the colourant adds over its paper/wool support. */
function absorptionShape(s: Series, refReflectance: number, lastMeasuredNm: number, nirDecayNm: number, flatBandNm?: [number, number]): number[] {
  const raw = gridNm.map((w) => {
    if (w > lastMeasuredNm - 5) return NaN;
    return Math.max(0, ks(smoothAt(s, 0, w, 6)) - ks(refReflectance));
  });
  // Beyond the last trusted wavelength the dye's electronic absorption has ended: continue the
  // last value with an exponential tail (dyes become transparent in the NIR).
  let lastIdx = raw.findIndex((v) => Number.isNaN(v)) - 1;
  if (lastIdx < 0) lastIdx = raw.length - 1;
  const lastValue = raw[lastIdx];
  let shape = raw.map((v, i) => (Number.isNaN(v) ? lastValue * Math.exp(-(gridNm[i] - gridNm[lastIdx]) / nirDecayNm) : v));
  if (flatBandNm) {
    // A wavelength-flat part of K/S (the print's non-selective darkening) is no part of the dye's
    // selective absorption: remove the minimum it reaches in the dye's transmission window.
    const inBand = shape.filter((_, i) => gridNm[i] >= flatBandNm[0] && gridNm[i] <= flatBandNm[1]);
    const floor = Math.min(...inBand);
    shape = shape.map((v, i) => (gridNm[i] <= lastMeasuredNm - 5 ? Math.max(0, v - floor) : v * Math.max(0, 1 - floor / lastValue)));
  }
  const peak = Math.max(...shape);
  return shape.map((v) => Number((v / peak).toFixed(5)));
}

const indigo = readSpectra('indigo_indigo3_mean_MFT2_spectra_mean.csv');
const berberine = readSpectra('yellowwood_yellowwood_single_MFT1_spectra.csv');
// The paper support, seen through the transparent dye in the NIR of the berberine print.
const paperReflectance = smoothAt(berberine, 0, 900, 50);

const indigoShape = absorptionShape(indigo, paperReflectance, 780, 20, [420, 520]);
const berberineShape = absorptionShape(berberine, paperReflectance, 1000, 20);

const rates: Record<string, ReturnType<typeof fitRate>> = {
  indigoOnPaper: fitRate(indigo, readHvMlxh('indigo_indigo3_mean_MFT2_colorimetry.csv'), paperReflectance, [550, 700], true),
  berberineOnPaper: fitRate(berberine, readHvMlxh('yellowwood_yellowwood_single_MFT1_colorimetry.csv'), paperReflectance, [400, 1000], false),
};
for (const [name, stem] of [['bw1', 'bw1_BWS0024'], ['bw2', 'bw2_BWS0025'], ['bw3', 'bw3_BWS0026']] as const) {
  const s = readSpectra(`${stem}_mean_MFT2_spectra_mean.csv`);
  const woolRef = Math.max(...s.columns[0].slice(0, 380));
  rates[`${name}Wool`] = fitRate(s, readHvMlxh(`${stem}_mean_MFT2_colorimetry.csv`), woolRef, [540, 660], true);
}

const fmt = (a: number[]): string => `[${a.join(', ')}]`;
const lines = [
  '// Numbers fitted by tools/demo/fitRce.ts to the RCE microfading series (g-patin/microfading, GPL-3.0),',
  '// see SOURCE.md beside this file. Generated: edit the fit, not this file. Absorption shapes are',
  '// Kubelka-Munk K/S excess over the paper support, normalised to 1 at the peak, on wavelengthsNm.',
  '',
  `export const rceWavelengthsNm: readonly number[] = ${fmt(gridNm)};`,
  '',
  '/** Indigo print (MFT2, 380-780 nm measured; above 775 nm an exponential NIR tail, 20 nm e-fold);',
  '    its wavelength-flat K/S floor (minimum over 420-520 nm) removed as non-selective darkening. */',
  `export const indigoAbsorptionShape: readonly number[] = ${fmt(indigoShape)};`,
  '',
  '/** Berberine print (MFT1, measured over the whole 400-1000 nm). */',
  `export const berberineAbsorptionShape: readonly number[] = ${fmt(berberineShape)};`,
  '',
  `/** Reflectance of the Japanese paper support, from the berberine print's NIR plateau (850-950 nm). */`,
  `export const rcePaperReflectance = ${paperReflectance.toFixed(5)};`,
  '',
  '/** First-order loss rate of colourant per photometric dose (1/Mlx h), f = 1 - exp(-k Hv). */',
  'export const rceFadingRates = {',
  ...Object.entries(rates).map(([k, v]) => `  ${k}: { kPerMlxh: ${v.kPerMlxh.toPrecision(4)}, doses: ${v.doses}, finalHvMlxh: ${v.finalHvMlxh}, finalLostFraction: ${v.finalLostFraction.toPrecision(3)} },`),
  '} as const;',
  '',
];
writeFileSync(outFile, lines.join('\n'));
console.log(lines.slice(-9).join('\n'));
console.log('indigo', indigoShape.filter((_, i) => i % 10 === 0));
console.log('berberine', berberineShape.filter((_, i) => i % 10 === 0));
