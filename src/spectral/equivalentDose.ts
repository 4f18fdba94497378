// The light dose (lx h) an accelerated-ageing step stands for. Either the ageing illuminance is
// known (dose = lux x hours), or the lab states an equivalence ("259 h = 2.5 years of display"),
// which is a dose only together with the display conditions the years refer to.
import { doseFromDisplay, type DisplayConditions } from './displayDose';

export type AgeingDoseBasis =
  | { illuminanceLux: number; hours?: number }
  | { hours: number; displayYears: number; display?: DisplayConditions };

/**
 * Dose after ageingHours of accelerated ageing (default: the basis's own hours). With an
 * illuminance, reciprocity gives lux x hours; with an equivalence, the hours scale the stated
 * years, read at the display conditions given in the basis or as an argument:
 * `equivalentDose({ hours: 259, displayYears: 2.5 }, display)` or `(basis, 100, display)`.
 */
export function equivalentDose(
  basis: AgeingDoseBasis,
  ageingHoursOrDisplay?: number | DisplayConditions,
  displayConditions?: DisplayConditions,
): number {
  const ageingHours = typeof ageingHoursOrDisplay === 'number' ? ageingHoursOrDisplay : undefined;
  if ('illuminanceLux' in basis) {
    const hours = ageingHours ?? basis.hours;
    if (hours === undefined) throw new Error('equivalentDose needs the ageing hours');
    if (!(basis.illuminanceLux >= 0) || !(hours >= 0)) {
      throw new RangeError(`ageing illuminance (${basis.illuminanceLux} lx) and hours (${hours}) must be >= 0`);
    }
    return basis.illuminanceLux * hours;
  }
  const display =
    (typeof ageingHoursOrDisplay === 'object' ? ageingHoursOrDisplay : undefined) ?? displayConditions ?? basis.display;
  if (display === undefined) {
    throw new Error('an equivalence in display years gives a dose only with the display conditions it refers to');
  }
  const hours = ageingHours ?? basis.hours;
  if (!(basis.hours > 0)) throw new RangeError(`equivalence hours must be > 0, got ${basis.hours}`);
  if (!(basis.displayYears >= 0) || !(hours >= 0)) {
    throw new RangeError(`equivalence years (${basis.displayYears}) and hours (${hours}) must be >= 0`);
  }
  return doseFromDisplay(display, (basis.displayYears * hours) / basis.hours);
}
