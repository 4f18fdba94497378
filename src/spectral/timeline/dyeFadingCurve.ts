// One dye's fading curve: the fraction of the dye left after a light dose, read off the mockup's
// measured ageing steps (linear in dose between them) and, past the last step, the fitted
// first-order model anchored to that step so the curve stays continuous where measurement ends.
import { fitFirstOrderKinetics, type FirstOrderFit } from '../fitFirstOrderKinetics';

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
  /** First-order fit a0 exp(-k D) of the amounts; residuals are the report of how well it holds. */
  fit: FirstOrderFit;
  /** The last measured dose: beyond it the curve is the fitted model (extrapolated). */
  maxMeasuredDoseLuxHours: number;
}

export function buildDyeFadingCurve(dyeId: string, doses: ArrayLike<number>, amounts: ArrayLike<number>): DyeFadingCurve {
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
  return {
    dyeId,
    doseLuxHours: d,
    amounts: a,
    referenceAmount,
    survival: a.map((v) => v / referenceAmount),
    fit,
    maxMeasuredDoseLuxHours: d[n - 1],
  };
}

/** Fraction of the dye left after doseLuxHours (>= 0; negative doses count as 0). */
export function survivalAt(curve: DyeFadingCurve, doseLuxHours: number): number {
  const d = curve.doseLuxHours;
  const s = curve.survival;
  const n = d.length;
  if (!(doseLuxHours > 0)) return d[0] === 0 ? s[0] : 1;
  if (doseLuxHours >= d[n - 1]) {
    const k = curve.fit.k;
    return k > 0 ? s[n - 1] * Math.exp(-k * (doseLuxHours - d[n - 1])) : s[n - 1];
  }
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
  const k = curve.fit.k;
  if (!(k > 0) || !(survival > 0)) return Infinity;
  return d[n - 1] + Math.log(s[n - 1] / survival) / k;
}
