// The committed CIE data modules: spot values known from the standards, table shapes, and (when the
// shared CSV exports are present, as in CI) an exact comparison with the files they were made from.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  CMF_1931_2,
  CMF_1964_10,
  DAYLIGHT_BASIS,
  ILLUMINANT_A,
  ILLUMINANT_D65,
  ILLUMINANTS_D,
  ILLUMINANTS_FL,
  ILLUMINANTS_LED,
} from '../../../src/colour/index';

describe('CIE data tables', () => {
  it('have the standard ranges and steps', () => {
    for (const cmf of [CMF_1931_2, CMF_1964_10]) {
      expect(cmf.wavelengthsNm[0]).toBe(360);
      expect(cmf.wavelengthsNm.at(-1)).toBe(830);
      expect(cmf.wavelengthsNm.length).toBe(471);
      for (const col of [cmf.xbar, cmf.ybar, cmf.zbar]) expect(col.length).toBe(471);
    }
    for (const t of [ILLUMINANT_D65, ILLUMINANT_A]) {
      expect([t.wavelengthsNm[0], t.wavelengthsNm.at(-1), t.values.length]).toEqual([300, 780, 97]);
    }
    expect([DAYLIGHT_BASIS.wavelengthsNm[0], DAYLIGHT_BASIS.wavelengthsNm.at(-1), DAYLIGHT_BASIS.S2.length]).toEqual([300, 830, 107]);
    for (const set of [ILLUMINANTS_FL, ILLUMINANTS_LED]) {
      expect([set.wavelengthsNm[0], set.wavelengthsNm.at(-1)]).toEqual([380, 780]);
      for (const v of Object.values(set.values) as number[][]) expect(v.length).toBe(81);
    }
  });

  it('carry known spot values of the CIE tables', () => {
    const at = (wl: readonly number[], col: readonly number[], nm: number) => col[wl.indexOf(nm)];
    expect(at(CMF_1931_2.wavelengthsNm, CMF_1931_2.ybar, 555)).toBe(1);
    expect(at(CMF_1931_2.wavelengthsNm, CMF_1931_2.xbar, 600)).toBeCloseTo(1.0622, 4);
    expect(at(CMF_1931_2.wavelengthsNm, CMF_1931_2.zbar, 450)).toBeCloseTo(1.77211, 5);
    expect(at(CMF_1964_10.wavelengthsNm, CMF_1964_10.ybar, 555)).toBeCloseTo(0.9991, 4);
    expect(at(ILLUMINANT_D65.wavelengthsNm, ILLUMINANT_D65.values, 560)).toBe(100);
    expect(at(ILLUMINANT_D65.wavelengthsNm, ILLUMINANT_D65.values, 460)).toBeCloseTo(117.812, 3);
    expect(at(ILLUMINANT_A.wavelengthsNm, ILLUMINANT_A.values, 560)).toBe(100);
    expect(at(DAYLIGHT_BASIS.wavelengthsNm, DAYLIGHT_BASIS.S0, 560)).toBe(100);
    expect(at(DAYLIGHT_BASIS.wavelengthsNm, DAYLIGHT_BASIS.S1, 560)).toBe(0);
    expect(at(ILLUMINANTS_D.wavelengthsNm, ILLUMINANTS_D.values.D50, 560)).toBe(100);
  });
});

const sharedDir = new URL('../../../../shared/data/cie/', import.meta.url);
const haveShared = existsSync(fileURLToPath(sharedDir));
if (!haveShared) {
  console.warn(`colour data.test: skipping the CSV comparison — ${fileURLToPath(sharedDir)} is absent (only checked out beside the repo in CI).`);
}

function csvColumns(name: string): Map<string, number[]> {
  const lines = readFileSync(new URL(name, sharedDir), 'utf8').trim().split(/\r?\n/);
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(',').map(Number));
  return new Map(header.map((h, c) => [h, rows.map((r) => r[c])]));
}

describe.skipIf(!haveShared)('CIE data tables equal the shared CSV exports', () => {
  it.each([
    ['cmf_cie1931_2deg_1nm.csv', CMF_1931_2, ['xbar', 'ybar', 'zbar'], ['xbar', 'ybar', 'zbar']],
    ['cmf_cie1964_10deg_1nm.csv', CMF_1964_10, ['xbar_10', 'ybar_10', 'zbar_10'], ['xbar', 'ybar', 'zbar']],
    ['daylight_basis_S0_S1_S2_5nm.csv', DAYLIGHT_BASIS, ['S0', 'S1', 'S2'], ['S0', 'S1', 'S2']],
  ] as const)('%s', (file, table, csvNames, keys) => {
    const csv = csvColumns(file);
    expect([...table.wavelengthsNm]).toEqual(csv.get('wavelength_nm'));
    csvNames.forEach((n, i) => expect([...(table as unknown as Record<string, number[]>)[keys[i]]]).toEqual(csv.get(n)));
  });

  it.each([
    ['illuminant_D65_5nm.csv', 'D65', ILLUMINANT_D65],
    ['illuminant_A_5nm.csv', 'A', ILLUMINANT_A],
  ] as const)('%s', (file, column, table) => {
    const csv = csvColumns(file);
    expect([...table.wavelengthsNm]).toEqual(csv.get('wavelength_nm'));
    expect([...table.values]).toEqual(csv.get(column));
  });

  it.each([
    ['illuminants_LED_5nm.csv', ILLUMINANTS_LED],
    ['illuminants_FL_5nm.csv', ILLUMINANTS_FL],
    ['illuminants_D_series_5nm.csv', ILLUMINANTS_D],
  ] as const)('%s', (file, set) => {
    const csv = csvColumns(file);
    expect([...set.wavelengthsNm]).toEqual(csv.get('wavelength_nm'));
    for (const [name, values] of Object.entries(set.values) as [string, number[]][]) expect([...values]).toEqual(csv.get(name));
  });
});
