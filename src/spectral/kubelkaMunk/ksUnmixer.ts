// Per-pixel dye concentrations from a reflectance spectrum: non-negative least squares in K/S
// (single-constant Kubelka-Munk, K/S - K/S_substrate = sum_i c_i k_i) with a shade factor s,
// R_observed = s R(c), so a fold that gets 10 % less light gives the same concentrations instead of
// more dye. The shade is found by Gauss-Newton on the variable-projection residual (the NNLS is
// re-solved at each step in the Gram domain), so a pixel costs a few passes over its bands and
// nothing is allocated per pixel. Without a Saunderson correction a pixel costs one pass whatever the
// steps (ksShadeSums.ts: K/S(tR) is, band by band, a sum of 1/t, t and a constant), where no band clips.
import { buildGramSystem, type GramSystem } from '../gramSystem';
import { NnlsGramSolver } from '../nnlsGram';
import { createSubsetSolver, type SubsetSolver } from '../subsetSolver';
import { MIN_REFLECTANCE, ksFromReflectance } from './kubelkaMunk';
import { internalReflectance, type SaundersonConstants } from './saunderson';
import { furtherGroupSums, KsShadeSums, storeSums, type BandBasis } from './ksShadeSums';

export interface KsUnmixerOptions {
  /** Unit K/S spectrum of each dye (unitKsFromMockups), on the pixels' bands. */
  unitKs: readonly ArrayLike<number>[];
  /** Reflectance of the undyed substrate, on the same bands. */
  substrate: ArrayLike<number>;
  /** Added to the substrate's K/S on every band (a baseline the basis amounts are counted from); default none. */
  baselineKs?: ArrayLike<number>;
  /**
   * Weight of each band's K/S residual (default 1): K/S magnifies reflectance noise and anything
   * mixed by area (undyed fibre between dyed threads) without bound where a pixel is dark, so a
   * weight of 1 / |dK/S/dR| at a typical reflectance of the pixels (ksBandWeights) keeps the dark
   * bands from deciding the shade.
   */
  bandWeights?: ArrayLike<number>;
  saunderson?: SaundersonConstants;
  /** Solve a shade factor per pixel (default true); false reads every pixel as fully lit. */
  shade?: boolean;
  /** Range the shade factor is kept in (default 0.05..1.5). */
  shadeRange?: readonly [number, number];
  /**
   * Dyes only absorb: a pixel brightened by 1 / shade may reflect at most this many times the
   * undyed substrate on any band (where it reflects above 2 %). Default 1.1 (noise, a fibre a little
   * brighter than the swatch); Infinity turns the bound off. Without it, a dark pixel brightened
   * until its bands clip at reflectance 1 reads as undyed in a deep shadow (the clipped bands' K/S
   * residual is then the substrate's, which is small): a spurious optimum the rich world's folds
   * fell into (shade 0.05-0.12 where the truth is 0.66-0.7).
   */
  substrateBrightness?: number;
  /**
   * Start each pixel's shade search from the last solved pixel's shade instead of fully lit
   * (default false): neighbouring pixels of a cube share their light, so the search takes one or two
   * steps instead of four or five. The result is the same optimum unless a pixel has two.
   */
  warmStart?: boolean;
  /**
   * Take the shade search's steps from one pass over the bands (default true; see the top of the
   * file); false evaluates every step by a pass over the bands, as the Saunderson path always does.
   * The same optimum either way (tests/unit/kinetics/kubelkaMunk.test.ts compares them).
   */
  closedForm?: boolean;
}

const MAX_SHADE_ITERATIONS = 12;

export class KsUnmixer {
  readonly k: number;
  readonly bands: number;
  /** Shade factor of the last solved pixel. */
  lastShade = 1;
  /** RMS K/S residual of the last solved pixel. */
  lastRmse = 0;
  private readonly system: GramSystem;
  private readonly subset: SubsetSolver;
  private readonly nnls: NnlsGramSolver;
  private readonly substrateKs: Float64Array;
  private readonly weights: Float64Array;
  private readonly saunderson: SaundersonConstants | undefined;
  private readonly useShade: boolean;
  private readonly tMin: number;
  private readonly tMax: number;
  private readonly substrateR: Float64Array;
  private readonly brightness: number;
  /** 1 / (brightness x substrate reflectance) per band: the brightness bound by multiplication. */
  private readonly inverseBrightest: Float64Array;
  private readonly warmStart: boolean;
  /**
   * The weighted unit K/S band-major, padded to groups of 4 per band (wide[band * 4 groups + i],
   * zeros past k): the band passes accumulate 4 dyes at a time in scalars, not k array stores per band.
   */
  private readonly wide: Float64Array;
  private readonly groups: number;
  /** y and y' per band, for the groups past the first (more than 4 dyes). */
  private readonly ys: Float64Array;
  private readonly yps: Float64Array;
  /** Band passes made so far (evaluations), for the benchmarks. */
  passes = 0;
  /** The one-pass shade search's sums (null with a Saunderson correction or closedForm false). */
  private readonly sums: KsShadeSums | null;
  private readonly basis: BandBasis;
  /** 1 / the pixel's brightest band (no search starts above it). */
  private tUnclipped = Infinity;
  private readonly b: Float64Array;
  private readonly bd: Float64Array;
  private readonly z: Float64Array;
  private readonly c: Float64Array;
  private readonly cTrial: Float64Array;
  private readonly bTrial: Float64Array;
  private readonly bdTrial: Float64Array;
  // Sums of the last evaluation: y.y, y.y', y'.y'.
  private yy = 0;
  private yd = 0;
  private dd = 0;

  constructor(options: KsUnmixerOptions) {
    const bands = options.substrate.length;
    this.bands = bands;
    const w = options.bandWeights;
    if (w && w.length !== bands) throw new RangeError(`bandWeights has ${w.length} values for ${bands} bands`);
    this.weights = Float64Array.from({ length: bands }, (_, b) => (w ? w[b] : 1));
    this.system = buildGramSystem(w ? options.unitKs.map((row) => Float64Array.from(row, (v, b) => v * this.weights[b])) : options.unitKs, bands);
    this.k = this.system.k;
    this.subset = createSubsetSolver(this.system);
    this.nnls = new NnlsGramSolver(this.system, this.subset);
    this.saunderson = options.saunderson;
    this.substrateKs = Float64Array.from(options.substrate, (r, i) => {
      if (!(r > 0 && r <= 1.5)) throw new RangeError(`substrate[${i}] (${r}) must be a reflectance factor above 0`);
      return ksFromReflectance(this.saunderson ? internalReflectance(r, this.saunderson) : r) + (options.baselineKs ? options.baselineKs[i] : 0);
    });
    this.useShade = options.shade ?? true;
    const [sMin, sMax] = options.shadeRange ?? [0.05, 1.5];
    if (!(sMin > 0 && sMax > sMin)) throw new RangeError(`shadeRange (${sMin}, ${sMax}) must satisfy 0 < min < max`);
    this.tMin = 1 / sMax;
    this.tMax = 1 / sMin;
    this.substrateR = Float64Array.from(options.substrate);
    this.brightness = options.substrateBrightness ?? 1.1;
    this.warmStart = options.warmStart ?? false;
    if (!(this.brightness > 0)) throw new RangeError(`substrateBrightness (${this.brightness}) must be above 0`);
    this.inverseBrightest = Float64Array.from(this.substrateR, (r) => 1 / (this.brightness * r));
    const k = this.k;
    this.groups = Math.max(1, Math.ceil(k / 4));
    this.wide = new Float64Array(bands * this.groups * 4);
    for (let band = 0; band < bands; band++) for (let i = 0; i < k; i++) this.wide[band * this.groups * 4 + i] = this.system.rows[i][band];
    this.ys = new Float64Array(bands);
    this.yps = new Float64Array(bands);
    this.b = new Float64Array(k);
    this.bd = new Float64Array(k);
    this.z = new Float64Array(k);
    this.c = new Float64Array(k);
    this.cTrial = new Float64Array(k);
    this.bTrial = new Float64Array(k);
    this.bdTrial = new Float64Array(k);
    const closedForm = (options.closedForm ?? true) && !this.saunderson;
    this.basis = { k, bands, groups: this.groups, wide: this.wide, weights: this.weights, substrateKs: this.substrateKs };
    this.sums = closedForm ? new KsShadeSums(this.basis) : null;
  }

  /**
   * The brightness bound's largest observed / (brightness x substrate) over bands above 2 %, and
   * tUnclipped; with the closed form its pass over the bands (the only one where no band clips).
   */
  private scan(data: ArrayLike<number>, offset: number): number {
    if (this.sums) {
      this.passes++;
      const worst = this.sums.scan(data, offset, this.inverseBrightest);
      this.tUnclipped = this.sums.tUnclipped;
      return worst;
    }
    const inverse = this.inverseBrightest;
    let worst = 0;
    let brightest = 0;
    for (let band = 0; band < this.bands; band++) {
      const observed = data[offset + band];
      if (observed > brightest) brightest = observed;
      if (observed > 0.02) {
        const v = observed * inverse[band];
        if (v > worst) worst = v;
      }
    }
    this.tUnclipped = brightest > 0 ? 1 / brightest : Infinity;
    return worst;
  }

  /** evaluate() at t: from the closed form's sums where they are exact at t, else by a pass over the bands. */
  private evaluateAt(data: ArrayLike<number>, offset: number, t: number, b: Float64Array, bd: Float64Array): void {
    const sums = this.sums;
    if (!sums || !sums.covers(t)) {
      this.evaluate(data, offset, t, b, bd);
      return;
    }
    sums.at(t, b, bd);
    this.yy = sums.yy;
    this.yd = sums.yd;
    this.dd = sums.dd;
  }

  /**
   * One pass over the bands at brightening t = 1 / shade: b = E^T y, bd = E^T y', and the sums,
   * with y = K/S(t R) - K/S_substrate and y' = dy/dt. The basis is read 4 dyes at a time from the
   * padded band-major copy, into scalar accumulators; with more than 4 dyes y and y' are kept per
   * band and each further group of 4 takes a pass over each (furtherGroups).
   */
  private evaluate(data: ArrayLike<number>, offset: number, t: number, b: Float64Array, bd: Float64Array): void {
    const wide = this.wide;
    const sub = this.substrateKs;
    const weights = this.weights;
    const sa = this.saunderson;
    const surface = sa ? (sa.specularExcluded ? 0 : sa.k1) : 0;
    const a = sa ? (1 - sa.k1) * (1 - sa.k2) : 1;
    const k2 = sa ? sa.k2 : 0;
    const bands = this.bands;
    const groups = this.groups;
    const keep = groups > 1;
    const ys = this.ys;
    const yps = this.yps;
    this.passes++;
    let b0 = 0, b1 = 0, b2 = 0, b3 = 0;
    let d0 = 0, d1 = 0, d2 = 0, d3 = 0;
    let yy = 0;
    let yd = 0;
    let dd = 0;
    const stride = groups * 4;
    for (let band = 0; band < bands; band++) {
      const observed = data[offset + band];
      let ri: number;
      let dri: number;
      if (sa) {
        const x = t * observed - surface;
        const denominator = a + k2 * x;
        ri = x / denominator;
        dri = (a / (denominator * denominator)) * observed;
      } else {
        ri = t * observed;
        dri = observed;
      }
      // Outside (0, 1] the layer model does not apply; hold K/S and its slope at the limit.
      if (ri < MIN_REFLECTANCE) {
        ri = MIN_REFLECTANCE;
        dri = 0;
      } else if (ri > 1) {
        ri = 1;
        dri = 0;
      }
      // K/S = (1 - R)^2 / 2R and its slope -(1 - R^2) / 2R^2, with one division.
      const half = 0.5 / ri;
      const one = 1 - ri;
      const w = weights[band];
      const y = (one * one * half - sub[band]) * w;
      const yp = -(1 - ri * ri) * half * half * 2 * dri * w;
      yy += y * y;
      yd += y * yp;
      dd += yp * yp;
      const o = band * stride;
      const e0 = wide[o];
      const e1 = wide[o + 1];
      const e2 = wide[o + 2];
      const e3 = wide[o + 3];
      b0 += e0 * y;
      b1 += e1 * y;
      b2 += e2 * y;
      b3 += e3 * y;
      d0 += e0 * yp;
      d1 += e1 * yp;
      d2 += e2 * yp;
      d3 += e3 * yp;
      if (keep) {
        ys[band] = y;
        yps[band] = yp;
      }
    }
    this.yy = yy;
    this.yd = yd;
    this.dd = dd;
    storeSums(b, 0, this.k, b0, b1, b2, b3);
    storeSums(bd, 0, this.k, d0, d1, d2, d3);
    if (keep) {
      furtherGroupSums(this.basis, ys, b);
      furtherGroupSums(this.basis, yps, bd);
    }
  }

  /** evaluate() at t = 1 without the derivative sums: all a fully lit pixel needs. */
  private evaluateLit(data: ArrayLike<number>, offset: number, b: Float64Array): void {
    const wide = this.wide;
    const sub = this.substrateKs;
    const weights = this.weights;
    const sa = this.saunderson;
    const bands = this.bands;
    const groups = this.groups;
    const ys = this.ys;
    const stride = groups * 4;
    let b0 = 0, b1 = 0, b2 = 0, b3 = 0;
    let yy = 0;
    for (let band = 0; band < bands; band++) {
      let ri = sa ? internalReflectance(data[offset + band], sa) : data[offset + band];
      if (ri < MIN_REFLECTANCE) ri = MIN_REFLECTANCE;
      else if (ri > 1) ri = 1;
      const one = 1 - ri;
      const y = ((one * one) / (2 * ri) - sub[band]) * weights[band];
      yy += y * y;
      const o = band * stride;
      b0 += wide[o] * y;
      b1 += wide[o + 1] * y;
      b2 += wide[o + 2] * y;
      b3 += wide[o + 3] * y;
      if (groups > 1) ys[band] = y;
    }
    this.yy = yy;
    storeSums(b, 0, this.k, b0, b1, b2, b3);
    if (groups > 1) furtherGroupSums(this.basis, ys, b);
  }

  /** ||y - E c||^2 from the Gram-domain pieces. */
  private objective(b: Float64Array, c: Float64Array): number {
    const k = this.k;
    const g = this.system.gram;
    let s = this.yy;
    for (let i = 0; i < k; i++) {
      if (c[i] === 0) continue;
      s -= 2 * c[i] * b[i];
      for (let j = 0; j < k; j++) s += c[i] * g[i * k + j] * c[j];
    }
    return s;
  }

  /**
   * Concentrations of the pixel at data[offset .. offset + bands) into out[outOffset ..);
   * returns the shade factor (1 = fully lit) and sets lastShade and lastRmse.
   */
  solve(data: ArrayLike<number>, offset: number, out: Float64Array | Float32Array, outOffset = 0): number {
    const k = this.k;
    const { b, bd, c, z } = this;
    // Start fully lit; the brightest-band ratio to the substrate is no safe start (dyes that
    // absorb everywhere, or add scattering, put it far off and into a band-clipped local minimum).
    let t = 1;
    if (!this.useShade) {
      this.evaluateLit(data, offset, b);
      this.nnls.solve(b, this.yy, c);
      const f = this.objective(b, c);
      for (let i = 0; i < k; i++) out[outOffset + i] = c[i];
      this.lastShade = 1;
      this.lastRmse = Math.sqrt(Math.max(0, f) / this.bands);
      return 1;
    }
    // The brightest the pixel may be made: no band above substrateBrightness x the substrate.
    let tMax = this.tMax;
    // t <= brightness x substrate / observed on every band above 2 %: one division, at the band
    // whose observed / (brightness x substrate) is largest (found in the closed form's pass).
    const worst = this.scan(data, offset);
    if (Number.isFinite(this.brightness)) {
      if (worst > 0) tMax = Math.min(tMax, 1 / worst);
      tMax = Math.max(tMax, this.tMin);
    }
    // From the last pixel's shade, but never where the pixel's brightest band would clip (a bright
    // pixel after a deep fold): K/S is flat there, the first steps poor and, without the closed form, each a band pass.
    if (this.warmStart && this.lastShade > 0) t = Math.min(1 / this.lastShade, this.tUnclipped);
    t = Math.min(tMax, Math.max(this.tMin, t));
    this.evaluateAt(data, offset, t, b, bd);
    this.nnls.solve(b, this.yy, c);
    let f = this.objective(b, c);
    for (let iteration = 0; iteration < MAX_SHADE_ITERATIONS; iteration++) {
      // With the active set held, df/dt = 2 e.y' and the Gauss-Newton curvature is
      // 2 y'^T (I - P_active) y', P the projection onto the active dyes' unit K/S.
      let mask = 0;
      let gradient = this.yd;
      for (let i = 0; i < k; i++) {
        if (c[i] > 0) mask |= 1 << i;
        gradient -= c[i] * bd[i];
      }
      let curvature = this.dd;
      if (mask !== 0) {
        this.subset.solveUnconstrained(mask, bd, z);
        for (let i = 0; i < k; i++) if (mask & (1 << i)) curvature -= bd[i] * z[i];
      }
      if (!(curvature > 1e-300)) break;
      // The step is taken in log t: K/S(t R) is far from linear in t over a deep shadow, closer
      // to linear in log t, so fewer steps are needed.
      let step = -gradient / (curvature * t);
      // 1e-7 in log t moves concentrations by about that much relative: far below any noise.
      if (Math.abs(step) <= 1e-7) break;
      let accepted = false;
      for (let halving = 0; halving < 6; halving++) {
        const trial = Math.min(tMax, Math.max(this.tMin, t * Math.exp(step)));
        if (trial === t) break;
        this.evaluateAt(data, offset, trial, this.bTrial, this.bdTrial);
        this.nnls.solve(this.bTrial, this.yy, this.cTrial);
        const fTrial = this.objective(this.bTrial, this.cTrial);
        if (fTrial <= f) {
          step = Math.log(trial / t);
          t = trial;
          f = fTrial;
          b.set(this.bTrial);
          bd.set(this.bdTrial);
          c.set(this.cTrial);
          accepted = true;
          break;
        }
        step /= 2;
      }
      if (!accepted || Math.abs(step) <= 1e-7) break;
    }
    for (let i = 0; i < k; i++) out[outOffset + i] = c[i];
    this.lastShade = 1 / t;
    this.lastRmse = Math.sqrt(Math.max(0, f) / this.bands);
    return this.lastShade;
  }
}

export interface KsUnmixResult {
  /** Concentrations, pixel-major: concentrations[p * k + i]. */
  concentrations: Float32Array;
  /** Shade factor of each pixel. */
  shade: Float32Array;
  /** RMS K/S residual of each pixel. */
  rmse: Float32Array;
}

/** Unmixes every pixel of a pixel-interleaved cube (pixels * bands values) into concentrations. */
export function unmixKs(
  data: Float32Array | Float64Array,
  options: KsUnmixerOptions & { pixelStart?: number; pixelEnd?: number },
): KsUnmixResult {
  const unmixer = new KsUnmixer(options);
  const bands = unmixer.bands;
  if (data.length % bands !== 0) throw new RangeError(`the cube has ${data.length} values, not a multiple of its ${bands} bands`);
  const start = options.pixelStart ?? 0;
  const end = options.pixelEnd ?? data.length / bands;
  const count = end - start;
  const concentrations = new Float32Array(count * unmixer.k);
  const shade = new Float32Array(count);
  const rmse = new Float32Array(count);
  for (let p = 0; p < count; p++) {
    shade[p] = unmixer.solve(data, (start + p) * bands, concentrations, p * unmixer.k);
    rmse[p] = unmixer.lastRmse;
  }
  return { concentrations, shade, rmse };
}

/**
 * Band weights for KsUnmixer from a typical reflectance of the pixels (e.g. their mean): the
 * inverse of K/S's slope there, 1 / |dK/S/dR| = 2 R^2 / (1 - R^2), scaled to a largest weight of 1.
 */
export function ksBandWeights(typicalReflectance: ArrayLike<number>): Float64Array {
  const w = Float64Array.from(typicalReflectance, (r) => {
    const v = Math.min(0.99, Math.max(MIN_REFLECTANCE, r));
    return (2 * v * v) / (1 - v * v);
  });
  let max = 0;
  for (let i = 0; i < w.length; i++) max = Math.max(max, w[i]);
  for (let i = 0; i < w.length; i++) w[i] /= max;
  return w;
}
