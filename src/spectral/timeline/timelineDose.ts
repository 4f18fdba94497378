// Time on the timeline: t in years relative to today (negative = past), turned into the object's
// light dose at the curator's display conditions, clamped at 0 (as made); and the per-dye ratio
// of what survives at t to what survives today, which moves every pixel's abundances.
import { doseFromDisplay, yearsFromDose, type DisplayConditions } from '../displayDose';
import { survivalAt } from './dyeFadingCurve';
import type { SpectralModel } from './spectralModel';

type DoseModel = Pick<SpectralModel, 'todayDoseLuxHours' | 'display'>;

/** The object's dose (lx h) at tYears from today: D_today + display dose, never below 0. */
export function doseAtYears(model: DoseModel, tYears: number, display: DisplayConditions = model.display): number {
  if (!Number.isFinite(tYears)) throw new RangeError(`years must be finite, got ${tYears}`);
  return Math.max(0, model.todayDoseLuxHours + doseFromDisplay(display, tYears));
}

type AgeModel = Pick<SpectralModel, 'todayDoseLuxHours' | 'display' | 'yellowing'>;

/**
 * The object's calendar age (years since made) at the object's dose, for the substrate's yellowing:
 * into the future today's age plus the years the extra dose takes at the display conditions; into
 * the past in proportion to the dose (light and years taken to have accrued together, so "as made",
 * dose 0, is age 0). Undefined when the model has no yellowing term.
 */
export function ageAtDose(model: AgeModel, doseLuxHours: number, display: DisplayConditions = model.display): number | undefined {
  const y = model.yellowing;
  if (!y) return undefined;
  const d0 = model.todayDoseLuxHours;
  if (doseLuxHours > d0) return y.ageYearsToday + yearsFromDose(display, doseLuxHours - d0);
  if (doseLuxHours === d0 || !(d0 > 0)) return y.ageYearsToday;
  return (y.ageYearsToday * Math.max(0, doseLuxHours)) / d0;
}

/** The object's age at tYears from today (ageAtDose of doseAtYears; exactly today's age + t into the future). */
export function ageAtYears(model: AgeModel, tYears: number, display: DisplayConditions = model.display): number | undefined {
  const y = model.yellowing;
  if (!y) return undefined;
  if (tYears >= 0) return y.ageYearsToday + tYears;
  return ageAtDose(model, doseAtYears(model, tYears, display), display);
}

/** Years from "as made" (dose 0) to today at these display conditions. */
export function yearsSinceMade(model: DoseModel, display: DisplayConditions = model.display): number {
  return yearsFromDose(display, model.todayDoseLuxHours);
}

/** q[d] = S_d(dose) / S_d(today): < 1 into the future, > 1 into the past. */
export function survivalRatios(model: Pick<SpectralModel, 'dyes' | 'todayDoseLuxHours'>, doseLuxHours: number, out: Float64Array): Float64Array {
  const { dyes, todayDoseLuxHours } = model;
  for (let d = 0; d < dyes.length; d++) {
    const now = survivalAt(dyes[d], todayDoseLuxHours);
    const then = survivalAt(dyes[d], doseLuxHours);
    // A dye gone today cannot be scaled back; it stays gone (q = 1) rather than dividing by 0.
    out[d] = now > 1e-9 ? then / now : 1;
  }
  return out;
}
