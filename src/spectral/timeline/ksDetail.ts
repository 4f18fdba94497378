// The timeline's Kubelka-Munk path (issue 13 (b)): dyes as concentrations inside the fibre, not as
// areas of "dyed" and "undyed" fibre. Each dye's unit K/S spectrum comes from its unaged single-dye
// swatch against the substrate (single-constant theory, K/S - K/S_substrate = sum_i c_i k_i, a
// recipe swatch such as the kimono's green is recognised as the sum of others); the ageing series'
// amounts, every detail pixel's concentrations (with a shade factor, so a fold reads the same dye)
// and the colour at any time all go through K/S. A pixel at time t is its own measured K/S plus the
// model's change sum_i (c_i(t) - c_i(today)) k_i, band by band: at today it is the scan exactly, and
// whatever the model does not describe (the weave, undyed fibre between threads, the noise) is kept.
import { Matrix, SVD, inverse } from 'ml-matrix';
import type { HyperCube } from '../hyperCube';
import { ksBandWeights, KsUnmixer } from '../kubelkaMunk/ksUnmixer';
import { ksFromReflectance, reflectanceFromKs } from '../kubelkaMunk/kubelkaMunk';
import { internalReflectance, measuredReflectance, type SaundersonConstants } from '../kubelkaMunk/saunderson';

/**
 * How the timeline mixes dyes: 'areal' (FCLS areas of fibre states remixed in reflectance, the
 * first release's model) or 'ks' (Kubelka-Munk concentrations, this module).
 */
export type Mixing = 'areal' | 'ks';

/** A light's per-band weights (lightBandTristimulus): xyz[b * 3 + c], band b's weight in the adapted XYZ; [first, end): the bands with any weight. */
export interface BandTristimulus {
  xyz: Float64Array;
  first: number;
  end: number;
}

/** A recipe swatch is the sum of others when its K/S excess is explained to this relative RMS. */
const RECIPE_RESIDUAL = 0.1;
/** A basis dye belongs to the mockup when its unaged amount is at least this share of the largest. */
export const MOCKUP_DYE_SHARE = 0.1;
/** A recipe holds a basis dye when its coefficient is at least this share of its largest. */
const RECIPE_DYE_SHARE = 0.1;

export interface KsComposition {
  /** Endmember index of each basis dye (a single-dye swatch; fugitive or not). */
  basisEndmembers: number[];
  /** Basis dye ids (the endmembers' ids). */
  basisIds: string[];
  /** Unit K/S of each basis dye: its swatch's K/S excess over the substrate (amount 1). */
  unitKs: Float64Array[];
  /** Basis index of each fugitive dye, in the model's dye order. */
  fugitiveBasis: number[];
  /**
   * A change product learnt from the ageing series (withSeriesProduct), the last basis entry: its
   * amount grows by yields[d] per unit of fugitive dye d lost, up to the most the series measured
   * (maxAmount: past the last aged mockup nothing says whether it keeps forming or fades in turn,
   * so it is held). Null or absent: none.
   */
  product?: { basisIndex: number; yields: Float64Array; maxAmount: number } | null;
  /**
   * Added to the substrate's K/S (with a product): the product's amount is counted from a
   * baseline below the unaged mockup, so a pixel less changed than the mockup still has an amount >= 0.
   */
  baselineKs?: Float64Array;
  /**
   * The substrate's yellowing (issue 13 item 5), the last basis entry of a detail's composition:
   * unitKs[basisIndex] is the K/S added per calendar year and a pixel's "concentration" of it is the
   * object's age in years. It is not solved from the pixel (the age is known: buildKsDetail puts
   * today's age in and takes its K/S off before unmixing the dyes), and moves with calendar time,
   * not with light. Absent or null: none.
   */
  yellowing?: { basisIndex: number } | null;
}

/** The K/S every basis amount is counted from: the substrate's, plus the composition's baseline. */
function baseKs(composition: KsComposition, substrate: ArrayLike<number>, saunderson: SaundersonConstants | undefined): Float64Array {
  const base = composition.baselineKs;
  return Float64Array.from(substrate, (r, b) => toKs(r, saunderson) + (base ? base[b] : 0));
}

export interface KsEndmember {
  id: string;
  values: Float64Array;
}

function toKs(r: number, s: SaundersonConstants | undefined): number {
  return ksFromReflectance(s ? internalReflectance(r, s) : r);
}

/** A single-dye swatch's unit K/S (amount 1): its K/S excess over the substrate's. */
export function swatchUnitKs(e: Float64Array, substrate: Float64Array, s: SaundersonConstants | undefined): Float64Array {
  return Float64Array.from(e, (r, b) => toKs(r, s) - toKs(substrate[b], s));
}

function rms(v: ArrayLike<number>): number {
  let s = 0;
  for (let i = 0; i < v.length; i++) s += v[i] * v[i];
  return Math.sqrt(s / Math.max(1, v.length));
}

/**
 * Which non-substrate endmembers are dyes of their own (a basis) and which are recipes of others:
 * from the largest K/S excess down, an endmember whose excess non-negative least squares explains
 * by the remaining basis to RECIPE_RESIDUAL is a recipe. Returns the basis (endmember indices) and,
 * per endmember, its coefficients on the basis.
 */
export function ksBasis(endmembers: readonly KsEndmember[], substrateIndex: number, saunderson?: SaundersonConstants): { basis: number[]; coefficients: Float64Array[] } {
  const substrate = endmembers[substrateIndex].values;
  const excess = endmembers.map((e) => swatchUnitKs(e.values, substrate, saunderson));
  const candidates = endmembers.map((_, j) => j).filter((j) => j !== substrateIndex && rms(excess[j]) > 1e-6);
  const basis = new Set(candidates);
  const explained = (j: number, by: number[]): { residual: number; c: Float64Array } => {
    const c = new Float64Array(by.length);
    if (by.length === 0) return { residual: 1, c };
    const u = new KsUnmixer({ unitKs: by.map((i) => excess[i]), substrate, saunderson, shade: false });
    u.solve(endmembers[j].values, 0, c);
    return { residual: u.lastRmse / rms(excess[j]), c };
  };
  for (const j of [...candidates].sort((a, b) => rms(excess[b]) - rms(excess[a]))) {
    const others = [...basis].filter((i) => i !== j);
    if (others.length > 0 && explained(j, others).residual < RECIPE_RESIDUAL) basis.delete(j);
  }
  const list = candidates.filter((j) => basis.has(j));
  const coefficients = endmembers.map((_, j) => {
    if (j === substrateIndex) return new Float64Array(list.length);
    const at = list.indexOf(j);
    if (at >= 0) return Float64Array.from(list, (_, i) => (i === at ? 1 : 0));
    return explained(j, list).c;
  });
  return { basis: list, coefficients };
}

/** The fugitive dyes each endmember holds (for the areal abundance maps), from its basis coefficients. */
export function holdsFromCoefficients(endmembers: readonly KsEndmember[], composition: KsComposition, coefficients: readonly Float64Array[]): Record<string, string[]> {
  const holds: Record<string, string[]> = {};
  endmembers.forEach((e, j) => {
    const c = coefficients[j];
    let max = 0;
    for (let i = 0; i < c.length; i++) max = Math.max(max, c[i]);
    holds[e.id] = composition.fugitiveBasis.filter((b) => max > 0 && c[b] >= RECIPE_DYE_SHARE * max).map((b) => composition.basisIds[b]);
  });
  return holds;
}

/**
 * The composition when the dyes are given: each fugitive dye's basis is the endmember holding it
 * alone; every other non-substrate endmember holding no fugitive dye (a print, an emblem) is a
 * basis dye that does not fade. A reason instead when K/S cannot be used: a dye without a
 * single-dye swatch, or swatches whose K/S excesses are not independent (one is a recipe of others).
 */
export function givenKsComposition(
  endmembers: readonly (KsEndmember & { dyes: readonly string[] })[],
  substrateIndex: number,
  dyeIds: readonly string[],
  saunderson?: SaundersonConstants,
): KsComposition | { reason: string } {
  const substrate = endmembers[substrateIndex].values;
  const fugitive = dyeIds.map((d) => endmembers.findIndex((e) => e.dyes.length === 1 && e.dyes[0] === d));
  if (fugitive.some((j) => j < 0)) {
    return { reason: `no single-dye swatch for ${dyeIds.filter((_, i) => fugitive[i] < 0).join(', ')} (Kubelka-Munk needs each fugitive dye's unit K/S)` };
  }
  const others = endmembers.map((e, j) => ({ e, j })).filter(({ e, j }) => j !== substrateIndex && e.dyes.length === 0).map(({ j }) => j);
  const basis = [...fugitive, ...others];
  const unitKs = basis.map((j) => swatchUnitKs(endmembers[j].values, substrate, saunderson));
  try {
    new KsUnmixer({ unitKs, substrate, saunderson, shade: false });
  } catch (error) {
    return { reason: `the swatches ${basis.map((j) => endmembers[j].id).join(', ')} are not independent in K/S (${(error as Error).message})` };
  }
  return { basisEndmembers: basis, basisIds: basis.map((j) => endmembers[j].id), unitKs, fugitiveBasis: fugitive.map((_, i) => i) };
}

/**
 * Amounts of each basis dye in each spectrum (no shade: a flat swatch), and how well the model's
 * change predicts each step from the unaged one: the unaged step's own K/S plus the modelled change
 * sum_i (c_i - c_first,i) k_i, back to reflectance (RMSE per step). That is what the timeline does
 * with every pixel, so it is what the choice of mixing should judge.
 */
export function ksSeriesAmounts(
  spectra: readonly Float64Array[],
  composition: KsComposition,
  substrate: Float64Array,
  saunderson: SaundersonConstants | undefined,
  first: number,
): { amounts: Float64Array[]; rmse: number[] } {
  const u = new KsUnmixer({ unitKs: composition.unitKs, substrate, saunderson, shade: false, baselineKs: composition.baselineKs });
  const amounts = spectra.map((s) => {
    const c = new Float64Array(u.k);
    u.solve(s, 0, c);
    return c;
  });
  const rmse = spectra.map((s, i) => {
    let sum = 0;
    for (let b = 0; b < s.length; b++) {
      let ks = toKs(spectra[first][b], saunderson);
      for (let d = 0; d < u.k; d++) ks += (amounts[i][d] - amounts[first][d]) * composition.unitKs[d][b];
      const r = reflectanceFromKs(ks);
      const e = (saunderson ? measuredReflectance(r, saunderson) : r) - s[b];
      sum += e * e;
    }
    return Math.sqrt(sum / s.length);
  });
  return { amounts, rmse };
}

export interface KsDetail {
  composition: KsComposition;
  saunderson: SaundersonConstants | undefined;
  bands: number;
  /** The substrate's K/S on the bands (internal, after Saunderson when given). */
  substrateKs: Float64Array;
  /** Unit K/S of basis dye i at band b: unitKsFlat[i * bands + b]. */
  unitKsFlat: Float64Array;
  /** concentrations[p * basis + i]: every pixel's basis-dye concentrations today. */
  concentrations: Float32Array;
  /** Each pixel's shade factor (1 = fully lit). */
  shade: Float32Array;
  /**
   * ownKs[p * bands + b]: the pixel's own K/S today (its reflectance over its shade, through the
   * surface correction): the timeline adds the modelled change to it, so whatever the model does
   * not describe stays as measured and today is the scan.
   */
  ownKs: Float32Array;
  /** Each pixel's RMS K/S residual. */
  rmse: Float32Array;
}

/**
 * Every pixel of the cube unmixed in K/S (with shade), with its own K/S today. With a yellowing
 * term the substrate is taken as aged by ageYears (its K/S raised by ageYears x ksPerYear) while the
 * dyes are unmixed, so the yellowing is not read as dye, and the term joins the basis (last) at
 * that age.
 */
export function buildKsDetail(
  cube: HyperCube,
  dyeComposition: KsComposition,
  substrate: Float64Array,
  saunderson?: SaundersonConstants,
  yellowing?: { ksPerYear: Float64Array; ageYears: number },
): KsDetail {
  const bands = cube.bands;
  const solved = dyeComposition.unitKs.length;
  const composition: KsComposition = yellowing
    ? { ...dyeComposition, unitKs: [...dyeComposition.unitKs, yellowing.ksPerYear], yellowing: { basisIndex: solved } }
    : dyeComposition;
  const basis = composition.unitKs.length;
  const unmixBaseline = yellowing
    ? Float64Array.from(yellowing.ksPerYear, (v, b) => yellowing.ageYears * v + (dyeComposition.baselineKs ? dyeComposition.baselineKs[b] : 0))
    : dyeComposition.baselineKs;
  const pixels = cube.width * cube.height;
  // Bands weighted by K/S's noise gain at the cube's mean reflectance (ksBandWeights).
  const mean = new Float64Array(bands);
  for (let p = 0; p < pixels; p++) for (let b = 0; b < bands; b++) mean[b] += cube.data[p * bands + b] / pixels;
  const u = new KsUnmixer({ unitKs: dyeComposition.unitKs, substrate, saunderson, baselineKs: unmixBaseline, bandWeights: ksBandWeights(mean), warmStart: true });
  const concentrations = new Float32Array(pixels * basis);
  const shade = new Float32Array(pixels);
  const rmse = new Float32Array(pixels);
  const ownKs = new Float32Array(pixels * bands);
  const substrateKs = baseKs(dyeComposition, substrate, saunderson);
  const unitKsFlat = new Float64Array(basis * bands);
  composition.unitKs.forEach((k, i) => unitKsFlat.set(k, i * bands));
  const c = new Float64Array(solved);
  const data = cube.data;
  for (let p = 0; p < pixels; p++) {
    const s = u.solve(data, p * bands, c);
    shade[p] = s;
    rmse[p] = u.lastRmse;
    for (let i = 0; i < solved; i++) concentrations[p * basis + i] = c[i];
    if (yellowing) concentrations[p * basis + solved] = yellowing.ageYears;
    for (let b = 0; b < bands; b++) ownKs[p * bands + b] = toKs(data[p * bands + b] / s, saunderson);
  }
  return { composition, saunderson, bands, substrateKs, unitKsFlat, concentrations, shade, ownKs, rmse };
}

/**
 * Pixel p's spectrum with basis concentrations c, as the camera sees it: its own K/S today plus
 * the change sum_i (c_i - c_today,i) k_i, back to reflectance, times its shade; into out.
 */
export function ksPixelSpectrum(ks: KsDetail, p: number, c: ArrayLike<number>, out: Float64Array): Float64Array {
  const { bands, unitKsFlat, ownKs, saunderson, concentrations, shade } = ks;
  const basis = ks.composition.unitKs.length;
  const o = p * bands;
  for (let b = 0; b < bands; b++) {
    let v = ownKs[o + b];
    for (let i = 0; i < basis; i++) v += (c[i] - concentrations[p * basis + i]) * unitKsFlat[i * bands + b];
    const r = v > 0 ? 1 / (1 + v + Math.sqrt(v * v + 2 * v)) : 1;
    out[b] = shade[p] * (saunderson ? measuredReflectance(r, saunderson) : r);
  }
  return out;
}

let deltaScratch = new Float64Array(8);
let movedScratch = new Int32Array(8);

/**
 * Pixel p's XYZ with basis concentrations c under a light given as per-band tristimulus weights
 * (lightBandTristimulus), into out; the same as ksPixelSpectrum then the weights, without the
 * spectrum. Only the bands the weights see are evaluated.
 */
export function ksPixelXyz(ks: KsDetail, p: number, c: ArrayLike<number>, weights: BandTristimulus, out: Float64Array): Float64Array {
  const { bands, unitKsFlat, ownKs, saunderson, concentrations } = ks;
  const basis = ks.composition.unitKs.length;
  const o = p * bands;
  const s = ks.shade[p];
  // The change in concentrations, once per pixel, for the basis entries that change (a dye that
  // does not fade, or the yellowing at today's age, costs nothing per band).
  const delta = deltaScratch.length >= basis ? deltaScratch : (deltaScratch = new Float64Array(basis));
  const moved = movedScratch.length >= basis ? movedScratch : (movedScratch = new Int32Array(basis));
  let m = 0;
  for (let i = 0; i < basis; i++) {
    const d = c[i] - concentrations[p * basis + i];
    if (d !== 0) {
      delta[m] = d;
      moved[m++] = i * bands;
    }
  }
  const offset = saunderson ? (saunderson.specularExcluded ? 0 : saunderson.k1) : 0;
  const scale = saunderson ? (1 - saunderson.k1) * (1 - saunderson.k2) : 1;
  const k2 = saunderson ? saunderson.k2 : 0;
  let X = 0;
  let Y = 0;
  let Z = 0;
  const { xyz: bandXyz, first, end } = weights;
  for (let b = first; b < end; b++) {
    let v = ownKs[o + b];
    for (let j = 0; j < m; j++) v += delta[j] * unitKsFlat[moved[j] + b];
    const r = v > 0 ? 1 / (1 + v + Math.sqrt(v * v + 2 * v)) : 1;
    const measured = s * (offset + (scale * r) / (1 - k2 * r));
    X += measured * bandXyz[b * 3];
    Y += measured * bandXyz[b * 3 + 1];
    Z += measured * bandXyz[b * 3 + 2];
  }
  out[0] = X;
  out[1] = Y;
  out[2] = Z;
  return out;
}

/** A change product is kept when it brings the series' reflectance RMSE below this share of the fit without it. */
const PRODUCT_GAIN = 0.5;

/**
 * What the dyes' unit K/S spectra cannot explain in the ageing series: a fading dye that leaves a
 * coloured product (the rich world's yellow goes brown), a fibre that changes as it loses dye. In
 * K/S the series' change from its unaged step, with the dyes' part projected out, is nearly one
 * spectrum growing with dose (its first singular vector). It joins the basis as a "product" whose
 * amount follows the dye lost (yields per fugitive dye, non-negative least squares over the
 * steps), so a pixel at any time gains it as its dyes fade and loses it as they are restored. Kept
 * only where it halves the series' misfit; the composition is returned unchanged otherwise.
 */
export function withSeriesProduct(
  composition: KsComposition,
  spectra: readonly Float64Array[],
  first: number,
  substrate: Float64Array,
  saunderson?: SaundersonConstants,
): { composition: KsComposition; amounts: Float64Array[]; rmse: number[] } {
  const plain = ksSeriesAmounts(spectra, composition, substrate, saunderson, first);
  const bands = substrate.length;
  const D = composition.unitKs.length;
  if (spectra.length < 3) return { composition, ...plain };
  const subKs = Float64Array.from(substrate, (r) => toKs(r, saunderson));
  const y = spectra.map((s) => Float64Array.from(s, (r, b) => toKs(r, saunderson) - subKs[b]));
  // P_perp: the part of a K/S change no combination of the basis dyes explains.
  const K = new Matrix(composition.unitKs.map((k) => Array.from(k))); // D x bands
  const gramInverse = (() => {
    try {
      return inverse(K.mmul(K.transpose()));
    } catch {
      return null;
    }
  })();
  if (!gramInverse) return { composition, ...plain };
  const perp = (v: Float64Array): Float64Array => {
    const c = gramInverse.mmul(K.mmul(Matrix.columnVector(Array.from(v))));
    return Float64Array.from(v, (x, b) => {
      let s = x;
      for (let d = 0; d < D; d++) s -= c.get(d, 0) * K.get(d, b);
      return s;
    });
  };
  const changes = y.map((v) => perp(Float64Array.from(v, (x, b) => x - y[first][b])));
  const svd = new SVD(new Matrix(changes.map((c) => Array.from(c))).transpose(), { autoTranspose: true });
  // Nothing the dyes leave unexplained (to rounding): no product.
  let total = 0;
  for (const v of y) for (let b = 0; b < bands; b++) total += (v[b] - y[first][b]) ** 2;
  if (!(svd.diagonal[0] > 1e-6 * Math.sqrt(total))) return { composition, ...plain };
  const p = Float64Array.from(svd.leftSingularVectors.getColumn(0));
  let lastDot = 0;
  const last = spectra.length - 1 === first ? 0 : spectra.length - 1;
  for (let b = 0; b < bands; b++) lastDot += changes[last][b] * p[b];
  if (lastDot < 0) for (let b = 0; b < bands; b++) p[b] = -p[b];
  // The change's direction is known only up to the dyes' own spectra (any part of it along them
  // reads as dye lost or kept). A product absorbs, so its K/S is not negative: add to p the least
  // of each dye's spectrum that makes it so (greedily, band by band, with the dye that absorbs most
  // there). Left orthogonal, the product would claim the absorption it shares with a dye, and that
  // dye would read as fading more slowly than it does.
  makeNonNegative(p, composition.unitKs);
  // The product's amount in each step: the projection of the step's part orthogonal to the dyes onto
  // p (the dyes' spectra added above are orthogonal to that part, so this is the amount along the
  // unit singular vector, which p keeps); and a baseline that puts the least of them one whole series
  // span above zero.
  const absolute = y.map((v) => {
    const r = perp(v);
    let s = 0;
    for (let b = 0; b < bands; b++) s += r[b] * p[b];
    return s;
  });
  const span = Math.max(...absolute) - Math.min(...absolute);
  const offset = Math.min(...absolute) - span;
  const extended: KsComposition = { ...composition, unitKs: [...composition.unitKs, p], product: null, baselineKs: Float64Array.from(p, (v) => offset * v) };
  let fit: { amounts: Float64Array[]; rmse: number[] };
  try {
    fit = ksSeriesAmounts(spectra, extended, substrate, saunderson, first);
  } catch {
    return { composition, ...plain }; // the product is a mix of the dyes after all
  }
  const mean = (v: number[]): number => v.reduce((a, b) => a + b, 0) / v.length;
  if (!(mean(fit.rmse) < PRODUCT_GAIN * mean(plain.rmse))) return { composition, ...plain };
  // The product's amount against each fugitive dye's loss since the unaged step: a = sum_d y_d lost_d.
  const F = composition.fugitiveBasis;
  const lost = fit.amounts.map((c) => F.map((i) => fit.amounts[first][i] - c[i]));
  const a = fit.amounts.map((c) => c[D] - fit.amounts[first][D]);
  const yields = nonNegativeLeastSquares(lost, a, F.length);
  const maxAmount = Math.max(...fit.amounts.map((c) => c[D]));
  return { composition: { ...extended, product: { basisIndex: D, yields, maxAmount } }, amounts: fit.amounts, rmse: fit.rmse };
}

/** p += sum_d alpha_d k_d with alpha >= 0, small, until p >= -2 % of its largest value on every band. */
function makeNonNegative(p: Float64Array, unitKs: readonly Float64Array[]): void {
  let max = 0;
  for (let b = 0; b < p.length; b++) max = Math.max(max, p[b]);
  const floor = -0.02 * max;
  for (let iteration = 0; iteration < 4 * p.length; iteration++) {
    let worst = -1;
    for (let b = 0; b < p.length; b++) if (p[b] < floor && (worst < 0 || p[b] < p[worst])) worst = b;
    if (worst < 0) return;
    let dye = -1;
    for (let d = 0; d < unitKs.length; d++) if (unitKs[d][worst] > 0 && (dye < 0 || unitKs[d][worst] > unitKs[dye][worst])) dye = d;
    if (dye < 0) return;
    const alpha = (floor - p[worst]) / unitKs[dye][worst];
    for (let b = 0; b < p.length; b++) p[b] += alpha * unitKs[dye][b];
  }
}

/** min ||A x - b|| with x >= 0 for a few columns (active set by elimination: drop the most negative, refit). */
function nonNegativeLeastSquares(rows: number[][], b: number[], n: number): Float64Array {
  const active = new Set(Array.from({ length: n }, (_, i) => i));
  const x = new Float64Array(n);
  while (active.size > 0) {
    const cols = [...active];
    const A = new Matrix(rows.map((r) => cols.map((c) => r[c])));
    let solution: Matrix;
    try {
      solution = inverse(A.transpose().mmul(A)).mmul(A.transpose()).mmul(Matrix.columnVector(b));
    } catch {
      break;
    }
    let worst = -1;
    cols.forEach((c, i) => {
      const v = solution.get(i, 0);
      if (!(v >= 0) && (worst < 0 || v < solution.get(cols.indexOf(worst), 0))) worst = c;
    });
    if (worst < 0) {
      x.fill(0);
      cols.forEach((c, i) => (x[c] = solution.get(i, 0)));
      return x;
    }
    active.delete(worst);
  }
  x.fill(0);
  return x;
}

/**
 * The areal model's counterpart: each step predicted from the unaged one by the FCLS change,
 * R_first + sum_j (a_ij - a_first,j) e_j, reflectance RMSE per step.
 */
export function arealSeriesChangeRmse(spectra: readonly Float64Array[], abundances: ArrayLike<number>, endmembers: readonly Float64Array[], first: number): number[] {
  const k = endmembers.length;
  return spectra.map((s, i) => {
    let sum = 0;
    for (let b = 0; b < s.length; b++) {
      let v = spectra[first][b];
      for (let j = 0; j < k; j++) v += (abundances[i * k + j] - abundances[first * k + j]) * endmembers[j][b];
      sum += (v - s[b]) ** 2;
    }
    return Math.sqrt(sum / s.length);
  });
}
