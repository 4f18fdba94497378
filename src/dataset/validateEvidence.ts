// The fading evidence's part of the object.json validator: spectra files (series, dyes) and the
// ageing dose (lux hours, equivalence, display conditions, CIE 157 spectral weighting).
import {
  Sink, checkUniqueIds, expectArray, expectEnum, expectId, expectNumber, expectRelativePath, expectShape, expectString,
  hasOwn, indexPath, keyPath, quote,
} from './checks';
import { LIMITS, SPECTRA_MIXINGS, SPECTRA_QUANTITIES, shapeFor } from './shapes';
import { ILLUMINANT_NAMES as CIE_ILLUMINANT_NAMES, isIlluminantName } from '../colour';
import { NON_NEGATIVE, POSITIVE, field, validateKelvinWithLocus, validateText, type Rec } from './validateCommon';

export function validateSpectra(sink: Sink, path: string, value: unknown): string | undefined {
  const spectra = expectShape(sink, path, value, 'SpectraSpec');
  if (!spectra) return undefined;
  let id: string | undefined;
  field(spectra, path, 'id', (p, v) => { id = expectId(sink, p, v); });
  field(spectra, path, 'path', (p, v) => expectRelativePath(sink, p, v));
  field(spectra, path, 'quantity', (p, v) => expectEnum(sink, p, v, SPECTRA_QUANTITIES));
  field(spectra, path, 'mixing', (p, v) => expectEnum(sink, p, v, SPECTRA_MIXINGS));
  field(spectra, path, 'series', (p, v) => {
    const series = expectArray(sink, p, v, 1);
    const columns = new Map<string, string>();
    series?.forEach((entryValue, i) => {
      const entryPath = indexPath(p, i);
      const entry = expectShape(sink, entryPath, entryValue, 'SpectraSeriesSpec');
      if (!entry) return;
      field(entry, entryPath, 'column', (cp, cv) => {
        const column = expectString(sink, cp, cv, LIMITS.idMaxLength);
        if (column === undefined) return;
        if (column === 'wavelength_nm') sink.error(cp, '"wavelength_nm" is the wavelength column, not a series');
        else if (columns.has(column)) sink.error(cp, `duplicate column ${quote(column)} (first used at ${columns.get(column)})`);
        else columns.set(column, cp);
      });
      field(entry, entryPath, 'ageingHours', (hp, hv) => expectNumber(sink, hp, hv, NON_NEGATIVE));
    });
  });
  field(spectra, path, 'dyes', (p, v) => {
    const dyes = expectArray(sink, p, v);
    if (!dyes) return;
    const ids: { id: string; path: string }[] = [];
    dyes.forEach((dyeValue, i) => {
      const dyePath = indexPath(p, i);
      const dye = expectShape(sink, dyePath, dyeValue, 'DyeSpectrumSpec');
      if (!dye) return;
      field(dye, dyePath, 'id', (ip, iv) => {
        const dyeId = expectId(sink, ip, iv);
        if (dyeId !== undefined) ids.push({ id: dyeId, path: ip });
      });
      field(dye, dyePath, 'path', (pp, pv) => expectRelativePath(sink, pp, pv));
    });
    checkUniqueIds(sink, ids, 'dye');
  });
  return id;
}

export function validateAgeing(sink: Sink, path: string, value: unknown): void {
  const ageing = expectShape(sink, path, value, 'AgeingSpec');
  if (!ageing) return;
  field(ageing, path, 'illuminanceLux', (p, v) => expectNumber(sink, p, v, NON_NEGATIVE));
  field(ageing, path, 'hours', (p, v) => expectNumber(sink, p, v, NON_NEGATIVE));
  const hasLux = hasOwn(ageing, 'illuminanceLux');
  const hasHours = hasOwn(ageing, 'hours');
  if (hasLux && !hasHours) sink.error(keyPath(path, 'hours'), 'missing: the ageing dose needs both illuminanceLux and hours');
  if (hasHours && !hasLux) sink.error(keyPath(path, 'illuminanceLux'), 'missing: the ageing dose needs both illuminanceLux and hours');
  if (!hasLux && !hasHours && !hasOwn(ageing, 'equivalence')) {
    sink.error(path, 'give the ageing dose (illuminanceLux and hours), an equivalence, or both');
  }
  field(ageing, path, 'equivalence', (p, v) => {
    const equivalence = expectShape(sink, p, v, 'AgeingEquivalence');
    if (!equivalence) return;
    field(equivalence, p, 'hours', (hp, hv) => expectNumber(sink, hp, hv, POSITIVE));
    field(equivalence, p, 'displayYears', (yp, yv) => expectNumber(sink, yp, yv, POSITIVE));
  });
  field(ageing, path, 'display', (p, v) => {
    const display = expectShape(sink, p, v, 'DisplayConditions');
    if (!display) return;
    field(display, p, 'illuminanceLux', (lp, lv) => expectNumber(sink, lp, lv, NON_NEGATIVE));
    field(display, p, 'hoursPerDay', (hp, hv) => expectNumber(sink, hp, hv, { min: 0, max: 24 }));
    field(display, p, 'daysPerYear', (dp, dv) => expectNumber(sink, dp, dv, { min: 0, max: 366 }));
  });
  field(ageing, path, 'spectralWeighting', (p, v) => {
    const weighting = expectShape(sink, p, v, 'SpectralWeightingSpec');
    if (!weighting) return;
    for (const key of ['lamp', 'display']) field(weighting, p, key, (lp, lv) => validateDoseLight(sink, lp, lv));
    // CIE 157:2004 gives b of about 0.004-0.013 per nm; 0.1 would make light above 350 nm harmless.
    field(weighting, p, 'bPerNm', (bp, bv) => expectNumber(sink, bp, bv, { min: 0, max: 0.1 }));
    validateText(sink, weighting, p, 'source');
  });
  field(ageing, path, 'substrateYellowing', (p, v) => {
    const yellowing = expectShape(sink, p, v, 'SubstrateYellowingSpec');
    if (!yellowing) return;
    field(yellowing, p, 'ageYears', (ap, av) => expectNumber(sink, ap, av, { min: 0, max: 10000 }));
    // 0.1 K/S a year would brown undyed fibre within a decade: a slip of the decimal point, not a rate.
    field(yellowing, p, 'ksAt400NmPerYear', (kp, kv) => expectNumber(sink, kp, kv, { min: 0, max: 0.1 }));
    field(yellowing, p, 'decayNm', (dp, dv) => expectNumber(sink, dp, dv, { min: 0, minExclusive: true, max: 1000 }));
    validateText(sink, yellowing, p, 'source');
  });
}

function validateDoseLight(sink: Sink, path: string, value: unknown): void {
  const kind = typeof value === 'object' && value !== null && !Array.isArray(value) ? shapeFor('DoseLightSpec', value as Rec) : 'CctIlluminant';
  const light = expectShape(sink, path, value, kind);
  if (!light) return;
  if (kind === 'CieDoseLight') {
    field(light, path, 'cie', (p, v) => {
      const name = expectString(sink, p, v);
      if (name !== undefined && !isIlluminantName(name)) sink.error(p, `unknown CIE illuminant ${quote(name)}; known: ${CIE_ILLUMINANT_NAMES.join(', ')}`);
    });
    return;
  }
  validateKelvinWithLocus(sink, path, light);
}

