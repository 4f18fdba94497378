// Small pieces every part of the object.json validator shares: the ranges, the field visitor and
// the kelvin-with-locus rule (used by capture illuminants and by the dose weighting's lights).
import { Sink, expectEnum, expectNumber, expectString, hasOwn, keyPath } from './checks';
import type { Range } from './checks';
import { LIMITS, LOCI } from './shapes';

export type Rec = Record<string, unknown>;

export const UNIT: Range = { min: 0, max: 1 };
export const NON_NEGATIVE: Range = { min: 0 };
export const POSITIVE: Range = { min: 0, minExclusive: true };
export const KELVIN: Range = { min: LIMITS.kelvinMin, max: LIMITS.kelvinMax };

/** Calls `check` with the field's path and value when the key is present. */
export function field(record: Rec, path: string, key: string, check: (path: string, value: unknown) => void): void {
  if (hasOwn(record, key)) check(keyPath(path, key), record[key]);
}

export function validateText(sink: Sink, record: Rec, path: string, key: string, maxLength: number = LIMITS.shortTextMaxLength): void {
  field(record, path, key, (p, v) => expectString(sink, p, v, maxLength, true));
}

/** kelvin within 1000..25000, and within 4000..25000 on the daylight locus, where CIE daylight is defined. */
export function validateKelvinWithLocus(sink: Sink, path: string, record: Rec): void {
  let kelvin: number | undefined;
  field(record, path, 'kelvin', (p, v) => { kelvin = expectNumber(sink, p, v, KELVIN); });
  field(record, path, 'locus', (p, v) => {
    const locus = expectEnum(sink, p, v, LOCI);
    if (locus === 'daylight' && kelvin !== undefined && kelvin < LIMITS.daylightKelvinMin) {
      sink.error(keyPath(path, 'kelvin'), `must be at least ${LIMITS.daylightKelvinMin} on the daylight locus (CIE daylight is defined from 4000 K), got ${kelvin}`);
    }
  });
}

