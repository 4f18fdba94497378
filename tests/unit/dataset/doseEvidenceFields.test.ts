// The object.json fields of the fading physics: ageing.spectralWeighting (CIE 157:2004 lamp,
// display light and b) and the `protected` flag of a hyperspectral detail or a photo, accepted
// when right and refused with the field's path and a reason when not.
import { describe, expect, it } from 'vitest';
import { validateObject } from '../../../src/dataset';
import { exampleManifest } from './manifestFixtures';

const errorsOf = (m: unknown): string[] => {
  const r = validateObject(m);
  return r.ok ? [] : r.problems.map((p) => `${p.path}: ${p.message}`);
};
const warningsOf = (m: unknown): string[] => {
  const r = validateObject(m);
  return r.ok ? r.warnings.map((p) => p.path) : [];
};

describe('spectral weighting and protected evidence in object.json', () => {
  it('accepts a lamp and a display light (CIE name or CCT on a locus), b and its source, and protected flags', () => {
    const m = exampleManifest();
    m.ageing.spectralWeighting = { lamp: { cie: 'D65' }, display: { kelvin: 3000, locus: 'planckian' }, bPerNm: 0.0125, source: 'CIE 157:2004 table, textiles' };
    m.hyperspectral[0].protected = true;
    m.photos[0].protected = false;
    expect(errorsOf(m)).toEqual([]);
    expect(warningsOf(m)).toEqual([]);
    m.ageing.spectralWeighting.display = { cie: 'LED-B3' };
    expect(errorsOf(m)).toEqual([]);
  });

  it('names the field and the reason when wrong', () => {
    const m = exampleManifest();
    m.ageing.spectralWeighting = { lamp: { cie: 'D66' }, display: { kelvin: 3000, locus: 'daylight' }, bPerNm: 0.5 };
    m.hyperspectral[0].protected = 'yes';
    const errors = errorsOf(m).join('\n');
    expect(errors).toMatch(/ageing\.spectralWeighting\.lamp\.cie: unknown CIE illuminant "D66"; known: .*LED-B3/);
    expect(errors).toMatch(/ageing\.spectralWeighting\.display\.kelvin: .*4000/);
    expect(errors).toMatch(/ageing\.spectralWeighting\.bPerNm: must be within 0\.\.0\.1/);
    expect(errors).toMatch(/hyperspectral\[0\]\.protected: expected true or false/);
    delete m.ageing.spectralWeighting.bPerNm;
    expect(errorsOf(m).join('\n')).toMatch(/ageing\.spectralWeighting\.bPerNm: missing required field/);
  });
});
