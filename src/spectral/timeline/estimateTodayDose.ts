// Places "today" on the mockup's ageing curve: the object's dye amount today, relative to the
// unfaded amount, is the surviving fraction S(D_today) of each dye's curve; inverting the curve
// gives a dose per dye, and the dyes' doses are combined into the object's equivalent dose.
import { doseForSurvival, survivalAt, type DyeFadingCurve } from './dyeFadingCurve';

/**
 * |dS/dD| of a dye's curve at a dose (central difference over +/-5 %, or the first step's slope at
 * 0): how fast its amount moves there, so how well an amount pins the dose down.
 */
function survivalSlope(curve: DyeFadingCurve, doseLuxHours: number): number {
  const h = doseLuxHours > 0 ? 0.05 * doseLuxHours : Math.max(1, 0.01 * curve.maxMeasuredDoseLuxHours);
  const lo = Math.max(0, doseLuxHours - h);
  return Math.abs(survivalAt(curve, lo) - survivalAt(curve, doseLuxHours + h)) / (doseLuxHours + h - lo);
}
import { percentile } from './percentile';
import type { DyeTodayEstimate, SpectralModel, TodayDoseEstimate, TodayDoseOptions } from './modelTypes';

export type { DyeTodayEstimate, TodayDoseEstimate, TodayDoseOptions } from './modelTypes';

/**
 * With inverse-variance weighting, dyes whose own doses differ by more than this factor are taken
 * to disagree: one dye's curve does not describe the object (the rich kimono's yellow shares its band
 * with a brown photoproduct, so its amounts fade too slowly and its dose comes out four times the
 * indigo's), and averaging would carry that bias. The dye that pins the dose best (the largest weight:
 * the steepest curve where it sits, as a conservator reads the most sensitive dosimeter) is used alone.
 */
export const DYE_DISAGREEMENT_FACTOR = 2;

type ModelCore = Pick<SpectralModel, 'dyeIds' | 'dyes' | 'regionDyeAmounts' | 'regionPixels'>;

export function estimateTodayDose(model: ModelCore, options: TodayDoseOptions = {}): TodayDoseEstimate {
  const { dyeIds, dyes, regionDyeAmounts } = model;
  const dyeCount = dyeIds.length;
  const n = model.regionPixels.length;
  const unfaded = options.unfaded ?? 'percentile';
  if (unfaded !== 'mockup' && unfaded !== 'percentile') throw new Error(`unfaded must be 'mockup' or 'percentile', got ${JSON.stringify(unfaded)}`);
  const weighting = options.weighting ?? 'amount-rate';

  // Per dye, the amount in every region pixel (areal share or K/S concentration).
  const perPixel = Array.from({ length: dyeCount }, (_, d) => Float64Array.from({ length: n }, (_, i) => regionDyeAmounts[i * dyeCount + d]));

  const perDye = dyes.map((curve, d): DyeTodayEstimate => {
    const values = perPixel[d];
    let todayAmount: number;
    const spec = options.todayAmount ?? { percentile: 5 };
    if (spec === 'mean') {
      let s = 0;
      for (let i = 0; i < n; i++) s += values[i];
      todayAmount = s / n;
    } else {
      todayAmount = percentile(values, spec.percentile);
    }
    const unfadedAmount = unfaded === 'mockup' ? curve.referenceAmount : percentile(values, options.unfadedPercentile ?? 99);
    const survival = Math.min(1, Math.max(1e-12, todayAmount / unfadedAmount));
    const doseLuxHours = doseForSurvival(curve, survival);
    const rate = Math.max(0, curve.fit.k);
    const weight = !Number.isFinite(doseLuxHours)
      ? 0
      : weighting === 'amount'
        ? unfadedAmount
        : weighting === 'inverse-variance'
          ? (unfadedAmount * survivalSlope(curve, doseLuxHours)) ** 2
          : unfadedAmount * rate;
    return { dyeId: curve.dyeId, todayAmount, unfadedAmount, survival, doseLuxHours, weight, extrapolated: doseLuxHours > curve.maxMeasuredDoseLuxHours };
  });

  if (options.doseLuxHours !== undefined) {
    if (!(Number.isFinite(options.doseLuxHours) && options.doseLuxHours >= 0)) {
      throw new RangeError(`today's dose must be finite and >= 0, got ${options.doseLuxHours}`);
    }
    return { doseLuxHours: options.doseLuxHours, source: 'given', unfaded, perDye };
  }
  let sw = 0;
  let swd = 0;
  let lo = Infinity;
  let hi = 0;
  let best: DyeTodayEstimate | null = null;
  for (const d of perDye) {
    if (!(d.weight > 0)) continue;
    sw += d.weight;
    swd += d.weight * d.doseLuxHours;
    lo = Math.min(lo, d.doseLuxHours);
    hi = Math.max(hi, d.doseLuxHours);
    if (!best || d.weight > best.weight) best = d;
  }
  if (!(sw > 0)) {
    throw new Error(
      `today's dose cannot be placed on the ageing curve: ${perDye.map((d) => `${d.dyeId} (survival ${d.survival.toFixed(3)}, k ${dyes.find((c) => c.dyeId === d.dyeId)?.fit.k.toExponential(2)} per lx h)`).join(', ')} — no fugitive dye both fades in the mockup series and matches a dose`,
    );
  }
  if (weighting === 'inverse-variance' && best && lo > 0 && hi > DYE_DISAGREEMENT_FACTOR * lo) {
    return { doseLuxHours: best.doseLuxHours, source: 'estimated', unfaded, perDye, combination: { kind: 'most-pinned', dyeId: best.dyeId, weightedLuxHours: swd / sw } };
  }
  return { doseLuxHours: swd / sw, source: 'estimated', unfaded, perDye, combination: { kind: 'weighted' } };
}
