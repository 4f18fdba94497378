import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { CubeFormatError, readSpectraCsv } from '../../../src/spectral';

function errorOf(text: string): CubeFormatError {
  try {
    readSpectraCsv(text);
  } catch (error) {
    expect(error).toBeInstanceOf(CubeFormatError);
    return error as CubeFormatError;
  }
  throw new Error('expected an error');
}

describe('readSpectraCsv', () => {
  it('reads a wavelength column and one series per column, skipping comments', () => {
    const table = readSpectraCsv('# mockup ageing series\nwavelength_nm,h0,h259\n400,0.10,0.12\n# a note\n410,0.2,0.25\n\n420,3e-1,.35\n');
    expect(Array.from(table.wavelengthsNm)).toEqual([400, 410, 420]);
    expect(table.series.map((s) => s.name)).toEqual(['h0', 'h259']);
    expect(Array.from(table.series[0].values)).toEqual([0.1, 0.2, 0.3]);
    expect(Array.from(table.series[1].values)).toEqual([0.12, 0.25, 0.35]);
  });

  it('accepts semicolons (with decimal commas), tabs, quotes, CRLF and other wavelength headers', () => {
    const semi = readSpectraCsv('"Wavelength";"indigo"\r\n400;0,5\r\n500;0,25\r\n');
    expect(Array.from(semi.series[0].values)).toEqual([0.5, 0.25]);
    const tab = readSpectraCsv('nm\tyellow\tred\n380\t1\t2\n385\t3\t4\n');
    expect(tab.series[1].name).toBe('red');
    expect(Array.from(tab.series[1].values)).toEqual([2, 4]);
    const lambda = readSpectraCsv('a,lambda\n0.7,450\n0.8,460\n');
    expect(Array.from(lambda.wavelengthsNm)).toEqual([450, 460]);
    expect(lambda.series[0].name).toBe('a');
    const um = readSpectraCsv('wavelength_um,x\n0.4,1\n0.5,2\n');
    expect(um.wavelengthsNm[1]).toBeCloseTo(500, 9);
  });

  it('names each error with its line and column', () => {
    const cases: [string, RegExp][] = [
      ['wavelength_nm,a\n400,0.1\n410,abc\n', /non-numeric cell "abc" at data row 2 \(line 3\), column 2 "a"/],
      ['wavelength_nm,a\n400,0.1\n410,\n', /non-numeric cell "" at data row 2 \(line 3\)/],
      ['wavelength_nm,a\n400,NaN\n', /NaN at data row 1 \(line 2\), column 2 "a"/],
      ['wavelength_nm,a\n400,0.1\n390,0.2\n', /unsorted wavelengths: 390 nm at data row 2 \(line 3\) follows 400 nm/],
      ['wavelength_nm,a\n400,0.1\n400,0.2\n', /duplicate wavelength 400 nm at data row 2 \(line 3\)/],
      ['wavelength_nm,a,b\n400,0.1,0.2\n410,0.1\n', /ragged row: data row 2 \(line 3\) has 2 cells but the header has 3 columns/],
      ['wavelength_nm\n400\n410\n', /no series columns/],
      ['x,y\n1,2\n', /no wavelength column/],
      ['wavelength_nm,a,a\n400,1,2\n', /two columns are named "a"/],
      ['# only a comment\n', /empty/],
      ['wavelength_nm,a\n', /no data rows/],
      ['wavelength_nm,a\n400,1e999\n', /out of range/],
    ];
    for (const [text, message] of cases) expect(errorOf(text).message).toMatch(message);
  });

  const shared = new URL('../../../../shared/data/', import.meta.url);
  const present = existsSync(fileURLToPath(new URL('hsi-samson/samson_candidate_endmember_library.csv', shared)));
  if (!present) console.log(`skipping the shared CSV test: ${fileURLToPath(shared)} is absent`);
  it.skipIf(!present)('reads the Samson endmember library (105 series on the cube grid)', () => {
    const table = readSpectraCsv(readFileSync(new URL('hsi-samson/samson_candidate_endmember_library.csv', shared), 'utf8'));
    expect(table.wavelengthsNm.length).toBe(156);
    expect(table.wavelengthsNm[0]).toBe(401);
    expect(table.wavelengthsNm[155]).toBe(889);
    expect(table.series.length).toBe(105);
    expect(table.series[0].name).toBe('soil_01');
    expect(table.series[104].name).toBe('water_45');
    expect(table.series[0].values[0]).toBe(0.0542083);
  });
});
