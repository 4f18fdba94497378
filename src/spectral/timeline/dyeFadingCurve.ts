// One dye's fading curve: the fraction of the dye left after a light dose, read off the mockup's
// measured ageing steps (linear in dose between them) and, past the last step, the kinetics fitted
// to them (first order, stretched or power law by AICc: fitDyeAmounts) anchored to that step so the
// curve stays continuous where measurement ends. The fit's bootstrap gives the curve its band.
import { fitFirstOrderKinetics, type FirstOrderFit } from '../fitFirstOrderKinetics';
import { fitDyeAmounts, type DyeAmountFit } from '../kinetics/fitDyeAmounts';
import type { KineticsName } from '../kinetics/kineticFamilies';
import { percentile } from './percentile';

/** fitDyeAmounts needs at least this many steps; with fewer the curve extrapolates by first order. */
export const MIN_STEPS_FOR_FITTED_KINETICS = 4;
/** The tabulated tail reaches this many times the last measured dose; beyond, its last log-slope. */
const TAIL_SPAN = 256;
const TAIL_POINTS = 513;

export interface DyeCurveOptions {
  /** 'auto' (default): the family with the lowest AICc; 'first-order' keeps the old exponential tail. */
  kinetics?: 'auto' | KineticsName;
  /** Default 100: half of fitDyeAmounts' 200, enough for a 95 % band, and half the first timeline's cost. */
  bootstrapReplicates?: number;
}

export interface DyeFadingCurve {
  dyeId: string;
  /** Measured steps, strictly increasing; the curve starts at dose 0 (a step there or the fit's a0). */
  doseLuxHours: Float64Array;
  /** Dye amount (abundance units) unmixed at each step. */
  amounts: Float64Array;
  /** Amount at dose 0: the dose-0 step when measured, else the fit's a0. */
  referenceAmount: number;
  /** amounts / referenceAmount: 1 at dose 0. */
  survival: Float64Array;
  /** First-order fit a0 exp(-k D) of the amounts: its rate weighs the dyes in today's dose. */
  fit: FirstOrderFit;
  /** The kinetics fitted to the amounts (null with fewer than MIN_STEPS_FOR_FITTED_KINETICS steps). */
  kinetics: DyeAmountFit | null;
  /** The family the tail follows: the fitted one, or first order without a fit. */
  kineticsName: KineticsName;
  /**
   * The fitted tail tabulated once (the fit's predict allocates, and the per-pixel doses invert
   * the curve for every pixel): doses on a geometric grid from the last step to TAIL_SPAN times it,
   * and the survival there. Empty without fitted kinetics.
   */
  tailDoses: Float64Array;
  tailSurvival: Float64Array;
  /** The last measured dose: beyond it the curve is the fitted model (extrapolated). */
  maxMeasuredDoseLuxHours: number;
}

export function buildDyeFadingCurve(dyeId: string, doses: ArrayLike<number>, amounts: ArrayLike<number>, options: DyeCurveOptions = {}): DyeFadingCurve {
  const n = doses.length;
  if (amounts.length !== n) throw new Error(`dye ${dyeId}: ${n} ageing doses but ${amounts.length} amounts`);
  if (n < 2) throw new Error(`dye ${dyeId}: a fading curve needs at least two measured ageing steps, got ${n}`);
  const order = Array.from({ length: n }, (_, i) => i).sort((i, j) => doses[i] - doses[j]);
  const d = Float64Array.from(order, (i) => doses[i]);
  const a = Float64Array.from(order, (i) => amounts[i]);
  for (let i = 0; i < n; i++) {
    if (!(Number.isFinite(d[i]) && d[i] >= 0)) throw new Error(`dye ${dyeId}: ageing dose ${d[i]} lx h must be finite and >= 0`);
    if (!Number.isFinite(a[i])) throw new Error(`dye ${dyeId}: the amount at ${d[i]} lx h is not finite`);
    if (i > 0 && d[i] === d[i - 1]) throw new Error(`dye ${dyeId}: two ageing steps at the same dose ${d[i]} lx h`);
  }
  const fit = fitFirstOrderKinetics(d, a);
  const referenceAmount = d[0] === 0 ? a[0] : fit.a0;
  if (!(referenceAmount > 0)) {
    throw new Error(`dye ${dyeId}: the unaged mockup holds none of this dye (amount ${referenceAmount}), so its fading cannot be measured`);
  }
  // A first-order request, or too few steps for a fit with a band, keeps the exponential tail.
  const wanted = options.kinetics ?? 'auto';
  const kinetics = n >= MIN_STEPS_FOR_FITTED_KINETICS && wanted !== 'first-order'
    ? fitDyeAmounts(d, a, { kinetics: wanted, bootstrapReplicates: options.bootstrapReplicates ?? 100 })
    : null;
  // A fitted curve that does not fall past the last step (no fading resolved) is no tail at all.
  const usable = kinetics && kinetics.predict(d[n - 1]) > 0 ? kinetics : null;
  const survival = a.map((v) => v / referenceAmount);
  const tailDoses = new Float64Array(usable ? TAIL_POINTS : 0);
  const tailSurvivalTable = new Float64Array(tailDoses.length);
  if (usable) {
    const atLast = usable.predict(d[n - 1]);
    let prev = survival[n - 1];
    for (let i = 0; i < TAIL_POINTS; i++) {
      tailDoses[i] = d[n - 1] * Math.pow(TAIL_SPAN, i / (TAIL_POINTS - 1));
      // Never above the step before: a fitted family does not refill the fibre.
      prev = Math.min(prev, survival[n - 1] * Math.max(0, usable.predict(tailDoses[i])) / atLast);
      tailSurvivalTable[i] = prev;
    }
  }
  return {
    dyeId,
    doseLuxHours: d,
    amounts: a,
    referenceAmount,
    survival,
    fit,
    kinetics: usable,
    tailDoses,
    tailSurvival: tailSurvivalTable,
    kineticsName: usable ? usable.model.kinetics : 'first-order',
    maxMeasuredDoseLuxHours: d[n - 1],
  };
}

/** Fraction of the dye left after doseLuxHours (>= 0; negative doses count as 0). */
export function survivalAt(curve: DyeFadingCurve, doseLuxHours: number): number {
  const d = curve.doseLuxHours;
  const s = curve.survival;
  const n = d.length;
  if (!(doseLuxHours > 0)) return d[0] === 0 ? s[0] : 1;
  if (doseLuxHours >= d[n - 1]) return tailSurvival(curve, doseLuxHours);
  if (doseLuxHours < d[0]) return 1 + (doseLuxHours / d[0]) * (s[0] - 1);
  let i = 1;
  while (d[i] < doseLuxHours) i++;
  if (d[i] === doseLuxHours) return s[i];
  const t = (doseLuxHours - d[i - 1]) / (d[i] - d[i - 1]);
  return s[i - 1] + t * (s[i] - s[i - 1]);
}

/**
 * The dose at which the curve first falls to `survival` (the inverse of survivalAt): 0 for a
 * fraction at or above the start, Infinity when the dye never fades that far (k <= 0 beyond the
 * measured range).
 */
export function doseForSurvival(curve: DyeFadingCurve, survival: number): number {
  const d = curve.doseLuxHours;
  const s = curve.survival;
  const n = d.length;
  // Knots of the piecewise-linear curve, starting at dose 0.
  let prevD = 0;
  let prevS = d[0] === 0 ? s[0] : 1;
  if (survival >= prevS) return 0;
  for (let i = d[0] === 0 ? 1 : 0; i < n; i++) {
    if (s[i] <= survival) {
      const t = prevS === s[i] ? 0 : (prevS - survival) / (prevS - s[i]);
      return prevD + t * (d[i] - prevD);
    }
    prevD = d[i];
    prevS = s[i];
  }
  if (!(survival > 0)) return Infinity;
  if (!curve.kinetics) {
    const k = curve.fit.k;
    if (!(k > 0)) return Infinity;
    return d[n - 1] + Math.log(s[n - 1] / survival) / k;
  }
  // The tabulated tail is non-increasing: binary search for the first knot at or below the
  // survival (every pixel of a detail inverts the curve), then linear.
  const td = curve.tailDoses;
  const ts = curve.tailSurvival;
  const m = td.length;
  if (survival >= ts[0]) return td[0];
  if (ts[m - 1] <= survival) {
    let lo = 0;
    let hi = m - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (ts[mid] <= survival) hi = mid;
      else lo = mid;
    }
    const t = ts[lo] === ts[hi] ? 0 : ts[hi] > 0 ? Math.log(ts[lo] / survival) / Math.log(ts[lo] / ts[hi]) : (ts[lo] - survival) / (ts[lo] - ts[hi]);
    return td[lo] + t * (td[hi] - td[lo]);
  }
  const slope = tailLogSlope(curve);
  if (!(slope > 0) || !(ts[m - 1] > 0)) return Infinity;
  return td[m - 1] + Math.log(ts[m - 1] / survival) / slope;
}

/** -d ln S / dD over the table's last segment, for the tail beyond it. */
function tailLogSlope(curve: DyeFadingCurve): number {
  const td = curve.tailDoses;
  const ts = curve.tailSurvival;
  const m = td.length;
  if (!(ts[m - 1] > 0 && ts[m - 2] > 0)) return 0;
  return Math.log(ts[m - 2] / ts[m - 1]) / (td[m - 1] - td[m - 2]);
}

/** Past the last measured step: that step's survival carried by the fitted kinetics' own ratio. */
function tailSurvival(curve: DyeFadingCurve, doseLuxHours: number): number {
  const d = curve.doseLuxHours;
  const n = d.length;
  const last = curve.survival[n - 1];
  const td = curve.tailDoses;
  const m = td.length;
  if (m > 0) {
    const ts = curve.tailSurvival;
    if (doseLuxHours >= td[m - 1]) return ts[m - 1] * Math.exp(-tailLogSlope(curve) * (doseLuxHours - td[m - 1]));
    // Geometric grid: the knot index from the logarithm, no search.
    const x = (Math.log(doseLuxHours / td[0]) / Math.log(TAIL_SPAN)) * (m - 1);
    const i = Math.min(m - 2, Math.max(0, Math.floor(x)));
    const t = (doseLuxHours - td[i]) / (td[i + 1] - td[i]);
    // Linear in log survival: exact for a first-order segment, and what the inverse undoes.
    return ts[i + 1] > 0 ? ts[i] * Math.pow(ts[i + 1] / ts[i], t) : ts[i] + t * (ts[i + 1] - ts[i]);
  }
  const k = curve.fit.k;
  return k > 0 ? last * Math.exp(-k * (doseLuxHours - d[n - 1])) : last;
}

/**
 * The band of the change from one dose to another: percentiles over the bootstrap replicates of
 * each replicate's own ratio amount(to) / amount(from), divided by the central fit's ratio. A
 * survival ratio q from the curve times these factors spans where the measurement noise allows it.
 * [1, 1] without fitted kinetics (nothing to say).
 */
export function ratioBandFactors(curve: DyeFadingCurve, fromLuxHours: number, toLuxHours: number, level = 0.95, out = new Float64Array(2)): Float64Array {
  out[0] = 1;
  out[1] = 1;
  const fit = curve.kinetics;
  if (!fit || fromLuxHours === toLuxHours) return out;
  const central = fit.predict(toLuxHours) / fit.predict(fromLuxHours);
  if (!(central > 0 && Number.isFinite(central))) return out;
  const a = fit.samples(fromLuxHours);
  const b = fit.samples(toLuxHours);
  const q = new Float64Array(a.length);
  let m = 0;
  for (let r = 0; r < a.length; r++) if (a[r] > 0) q[m++] = Math.max(0, b[r]) / a[r];
  if (m < 10) return out;
  const used = q.subarray(0, m);
  const tail = (100 * (1 - level)) / 2;
  out[0] = percentile(used, tail) / central;
  out[1] = percentile(used, 100 - tail) / central;
  return out;
}
