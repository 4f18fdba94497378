import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  CubeFormatError,
  ENVI_DATA_TYPES,
  findEnviDataFile,
  parseEnviHeader,
  readEnvi,
  writeEnvi,
  type EnviDataType,
  type EnviInterleave,
} from '../../../src/spectral';
import { quantizedCube } from './testCubes';

const minimalHeader = (extra = '') => `ENVI
samples = 2
lines = 3
bands = 4
header offset = 0
data type = 4
interleave = bip
byte order = 0
wavelength units = nm
wavelength = {400, 500, 600, 700}
${extra}`;

function errorOf(fn: () => unknown): CubeFormatError {
  try {
    fn();
  } catch (error) {
    expect(error).toBeInstanceOf(CubeFormatError);
    return error as CubeFormatError;
  }
  throw new Error('expected an error');
}

describe('parseEnviHeader', () => {
  it('reads keys case-insensitively, with comments and braces spanning lines', () => {
    const header = parseEnviHeader(`ENVI
; a comment line
Description = {A cube
  over two lines}
SAMPLES = 95
Lines   =  7
bands = 3
Header Offset = 128
data type = 12
INTERLEAVE = BIL
byte order = 1
wavelength units = Micrometers
wavelength = {
  0.401, 0.5,
  0.889 }
fwhm = {0.003, 0.003, 0.004}
band names = {Band 1, Band 2, Band 3}
reflectance scale factor = 10000
sensor type = Unknown
`);
    expect(header).toMatchObject({
      samples: 95,
      lines: 7,
      bands: 3,
      headerOffset: 128,
      dataType: 12,
      interleave: 'bil',
      byteOrder: 1,
      wavelengthUnits: 'Micrometers',
      reflectanceScaleFactor: 10000,
      bandNames: ['Band 1', 'Band 2', 'Band 3'],
    });
    expect(header.description).toBe('A cube\n  over two lines');
    // micrometres converted to nanometres
    expect(Array.from(header.wavelengths!)).toEqual([401, 500, 889].map((w) => expect.closeTo(w, 9)));
    expect(header.fwhm![2]).toBeCloseTo(4, 9);
    expect(header.fields.get('sensor type')).toBe('Unknown');
  });

  it('converts every micrometre spelling and keeps nanometres', () => {
    for (const units of ['um', 'µm', 'microns', 'micrometers']) {
      const h = parseEnviHeader(minimalHeader().replace('wavelength units = nm', `wavelength units = ${units}`).replace('{400, 500, 600, 700}', '{0.4, 0.5, 0.6, 0.7}'));
      expect(h.wavelengths![3]).toBeCloseTo(700, 9);
    }
    expect(parseEnviHeader(minimalHeader().replace('= nm', '= Nanometers')).wavelengths![0]).toBe(400);
  });

  it('assumes nanometres without units only when every value is above 100', () => {
    const noUnits = minimalHeader().replace('wavelength units = nm\n', '');
    expect(parseEnviHeader(noUnits).wavelengths![1]).toBe(500);
    const small = noUnits.replace('{400, 500, 600, 700}', '{0.4, 0.5, 0.6, 0.7}');
    expect(errorOf(() => parseEnviHeader(small)).field).toBe('wavelength units');
    expect(errorOf(() => parseEnviHeader(minimalHeader().replace('= nm', '= Wavenumber'))).message).toMatch(/unsupported wavelength units/);
  });

  it('defaults a missing interleave to bsq and byte order to little-endian, as GDAL does', () => {
    const h = parseEnviHeader(minimalHeader().replace('interleave = bip\n', '').replace('byte order = 0\n', ''));
    expect(h.interleave).toBe('bsq');
    expect(h.byteOrder).toBe(0);
    expect(h.headerOffset).toBe(0);
  });

  it('refuses a header without the ENVI magic line', () => {
    expect(errorOf(() => parseEnviHeader(minimalHeader().replace('ENVI', 'samples = 2'))).message).toMatch(/first line must be "ENVI"/);
  });

  it('names each inconsistency', () => {
    const cases: [string, string, RegExp][] = [
      [minimalHeader().replace('{400, 500, 600, 700}', '{400, 500, 600}'), 'wavelength', /3 wavelengths but has 4 bands/],
      [minimalHeader().replace('{400, 500, 600, 700}', '{400, 600, 500, 700}'), 'wavelength', /unsorted wavelengths/],
      [minimalHeader().replace('{400, 500, 600, 700}', '{400, 500, 500, 700}'), 'wavelength', /duplicate wavelengths/],
      [minimalHeader().replace('data type = 4', 'data type = 6'), 'data type', /unsupported data type 6/],
      [minimalHeader().replace('interleave = bip', 'interleave = bsx'), 'interleave', /unsupported interleave/],
      [minimalHeader().replace('byte order = 0', 'byte order = 2'), 'byte order', /unsupported byte order 2/],
      [minimalHeader().replace('samples = 2\n', ''), 'samples', /no "samples"/],
      [minimalHeader().replace('lines = 3', 'lines = three'), 'lines', /must be an integer/],
      [minimalHeader().replace('{400, 500, 600, 700}', '{400, 500, 600, 700'), 'wavelength', /never closed/],
      [minimalHeader('band names = {a, b}'), 'band names', /2 band names but has 4 bands/],
    ];
    for (const [text, field, message] of cases) {
      const error = errorOf(() => parseEnviHeader(text));
      expect(error.field).toBe(field);
      expect(error.message).toMatch(message);
    }
  });
});

describe('readEnvi / writeEnvi round trips', () => {
  const interleaves: EnviInterleave[] = ['bsq', 'bil', 'bip'];
  const cube = quantizedCube(5, 3, 4, 42);

  for (const interleave of interleaves) {
    for (const dataType of ENVI_DATA_TYPES) {
      for (const byteOrder of [0, 1] as const) {
        it(`${interleave}, data type ${dataType}, byte order ${byteOrder}`, () => {
          const headerOffset = dataType === 1 ? 3 : 7; // unaligned offsets exercise the copy path
          const files = writeEnvi(cube, { interleave, dataType, byteOrder, headerOffset, reflectanceScaleFactor: 1000 });
          const read = readEnvi(files.header, files.data);
          expect([read.width, read.height, read.bands]).toEqual([5, 3, 4]);
          expect(Array.from(read.wavelengths)).toEqual(Array.from(cube.wavelengths));
          expect(read.data).toEqual(cube.data);
        });
      }
    }
  }

  it('places samples by an independent layout formula for each interleave', () => {
    // Values that encode their own position: v = x + 10 y + 100 b (uint16, no scaling).
    const width = 3;
    const height = 2;
    const bands = 4;
    for (const interleave of interleaves) {
      const buffer = new ArrayBuffer(width * height * bands * 2);
      const view = new DataView(buffer);
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
          for (let b = 0; b < bands; b++) {
            const index =
              interleave === 'bsq'
                ? b * width * height + y * width + x
                : interleave === 'bil'
                  ? y * width * bands + b * width + x
                  : (y * width + x) * bands + b;
            view.setUint16(index * 2, x + 10 * y + 100 * b, false);
          }
        }
      }
      const header = `ENVI\nsamples = ${width}\nlines = ${height}\nbands = ${bands}\ndata type = 12\ninterleave = ${interleave}\nbyte order = 1\nwavelength = {400, 410, 420, 430}\n`;
      const read = readEnvi(header, buffer);
      for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
          for (let b = 0; b < bands; b++) expect(read.data[(y * width + x) * bands + b]).toBe(x + 10 * y + 100 * b);
        }
      }
    }
  });

  it('accepts a Uint8Array view at an odd offset into a larger buffer (Node Buffer)', () => {
    const files = writeEnvi(cube, { interleave: 'bil', dataType: 4, byteOrder: 0 });
    const big = new Uint8Array(files.data.byteLength + 1);
    big.set(new Uint8Array(files.data), 1);
    expect(readEnvi(files.header, big.subarray(1)).data).toEqual(cube.data);
  });
});

describe('readEnvi refuses inconsistent files', () => {
  const cube = quantizedCube(4, 3, 5, 7);
  const files = writeEnvi(cube, { interleave: 'bsq', dataType: 2, byteOrder: 0, reflectanceScaleFactor: 1000 });

  it('a truncated file, with expected and actual sizes', () => {
    const error = errorOf(() => readEnvi(files.header, files.data.slice(0, files.data.byteLength - 2)));
    expect(error.field).toBe('size');
    expect(error.message).toContain('expected 120 bytes');
    expect(error.message).toContain('has 118 bytes');
  });

  it('a header claiming the wrong band count', () => {
    const header = files.header.replace('bands = 5', 'bands = 4').replace(/wavelength = \{[^}]*\}/, 'wavelength = {400, 405, 410, 415}');
    const error = errorOf(() => readEnvi(header, files.data));
    expect(error.message).toMatch(/expected 96 bytes.*has 120 bytes.*would fit 5 bands, not 4/);
  });

  it('a header with an offset the data does not have', () => {
    const error = errorOf(() => readEnvi(files.header.replace('header offset = 0', 'header offset = 4'), files.data));
    expect(error.message).toMatch(/expected 124 bytes/);
  });

  it('a 32-bit file declared as 16-bit (a lying header), by size', () => {
    const float = writeEnvi(cube, { interleave: 'bsq', dataType: 4, byteOrder: 0 });
    const error = errorOf(() => readEnvi(float.header.replace('data type = 4', 'data type = 2'), float.data));
    expect(error.field).toBe('size');
  });

  it('a swapped byte order shows as absurd values, not an error we can detect; a size mismatch we can', () => {
    const little = writeEnvi(cube, { interleave: 'bip', dataType: 12, byteOrder: 0, reflectanceScaleFactor: 1000 });
    const read = readEnvi(little.header.replace('byte order = 0', 'byte order = 1'), little.data);
    // 0.001 stored as 1 reads back as 256 / 1000 when the bytes are swapped: documented limitation.
    expect(read.data).not.toEqual(cube.data);
  });

  it('NaN data, naming the first pixel and band', () => {
    const withNaN = { ...cube, data: cube.data.slice() };
    withNaN.data[(2 * 4 + 1) * 5 + 3] = NaN; // x=1, y=2, band 3
    withNaN.data[(2 * 4 + 3) * 5 + 0] = Infinity;
    const float = writeEnvi(withNaN, { interleave: 'bsq', dataType: 4, byteOrder: 1 });
    const error = errorOf(() => readEnvi(float.header, float.data));
    expect(error.field).toBe('data');
    expect(error.message).toContain('pixel x=1, y=2, band 3');
  });

  it('a cube over the size limit, before allocating', () => {
    const header = `ENVI\nsamples = 100000\nlines = 100000\nbands = 128\ndata type = 4\ninterleave = bsq\nbyte order = 0\n`;
    // no wavelength list either: the size is checked first
    const error = errorOf(() => readEnvi(header, new ArrayBuffer(16), { maxBytes: 1024 ** 3 }));
    expect(error.field).toBe('size');
    expect(error.message).toContain('100000 x 100000 x 128');
    expect(error.message).toContain(String(100000 * 100000 * 128 * 4));
    expect(error.message).toContain('limit of 1073741824 bytes');
    // A cube just under the default limit is not refused for its size but for the missing bytes.
    const small = errorOf(() => readEnvi(header.replace('100000', '10'), new ArrayBuffer(16)));
    expect(small.message).toMatch(/data size differs/);
  });

  it('a header without wavelengths unless they are given', () => {
    const header = files.header.replace(/wavelength = \{[^}]*\}\n/, '');
    expect(errorOf(() => readEnvi(header, files.data)).field).toBe('wavelength');
    const read = readEnvi(header, files.data, { wavelengthsNm: [500, 510, 520, 530, 540] });
    expect(read.wavelengths[4]).toBe(540);
    expect(errorOf(() => readEnvi(header, files.data, { wavelengthsNm: [500, 490, 520, 530, 540] })).message).toMatch(/unsorted/);
  });

  it('unsorted wavelengths in the header', () => {
    const header = files.header.replace(/wavelength = \{[^}]*\}/, 'wavelength = {400, 405, 420, 410, 430}');
    const error = errorOf(() => readEnvi(header, files.data));
    expect(error.field).toBe('wavelength');
    expect(error.message).toMatch(/band 3 \(410 nm\) comes after band 2 \(420 nm\)/);
  });

  it('writeEnvi refuses values the integer type cannot hold', () => {
    expect(() => writeEnvi(cube, { dataType: 1, reflectanceScaleFactor: 10000 })).toThrow(/does not fit uint8/);
    for (const interleave of ['bsq', 'bil', 'bip'] as const) {
      const negative = { ...cube, data: cube.data.slice() };
      negative.data[(2 * 4 + 3) * 5 + 1] = -0.5; // x=3, y=2, band 1
      expect(() => writeEnvi(negative, { interleave, dataType: 12, reflectanceScaleFactor: 1000 })).toThrow(
        'value -0.5 at pixel x=3, y=2, band 1 does not fit uint16',
      );
    }
  });

  it('micrometre wavelengths written and read back as nanometres', () => {
    const um = writeEnvi(cube, { wavelengthUnits: 'Micrometers' });
    expect(um.header).toContain('wavelength units = Micrometers');
    const read = readEnvi(um.header, um.data);
    read.wavelengths.forEach((w, i) => expect(w).toBeCloseTo(cube.wavelengths[i], 9));
  });
});

describe('findEnviDataFile', () => {
  it('finds the data file by the usual names', () => {
    expect(findEnviDataFile('hsi/detail.hdr', ['hsi/detail.hdr', 'hsi/detail.raw'])).toBe('hsi/detail.raw');
    expect(findEnviDataFile('cube.hdr', ['cube.HDR', 'CUBE.IMG'])).toBe('CUBE.IMG');
    expect(findEnviDataFile('cube.hdr', ['cube.hdr', 'cube'])).toBe('cube');
    expect(findEnviDataFile('scene.img.hdr', ['scene.img', 'scene.raw'])).toBe('scene.img');
    expect(findEnviDataFile('a/cube.hdr', ['cube.bil'])).toBe('cube.bil');
    expect(findEnviDataFile('a/cube.hdr', ['b/cube.bil'])).toBeNull();
    expect(findEnviDataFile('cube.hdr', ['cube.hdr', 'other.raw', 'cube.txt'])).toBeNull();
    // .raw is preferred over the extension-less stem when both are present
    expect(findEnviDataFile('x.hdr', ['x', 'x.raw'])).toBe('x.raw');
  });
});

describe('the Samson benchmark cube (../shared)', () => {
  const dir = new URL('../../../../shared/data/hsi-samson/', import.meta.url);
  const present = existsSync(fileURLToPath(new URL('samson_cube.hdr', dir)));
  if (!present) console.log(`skipping the Samson cube test: ${fileURLToPath(dir)} is absent (the shared data folder is not checked out beside the repository)`);

  it.skipIf(!present)('reads 95 x 95 x 156 BSQ float32 with the 401-889 nm grid, pixels in the right place', () => {
    const headerText = readFileSync(new URL('samson_cube.hdr', dir), 'utf8');
    const raw = readFileSync(new URL('samson_cube.raw', dir));
    const cube = readEnvi(headerText, raw);
    expect([cube.width, cube.height, cube.bands]).toEqual([95, 95, 156]);
    expect(cube.wavelengths[0]).toBe(401);
    expect(cube.wavelengths[155]).toBe(889);
    expect(cube.wavelengths[1]).toBeCloseTo(404.15, 9);
    // BSQ index = band*95*95 + line*95 + sample (SOURCE.md), read independently with a DataView.
    const view = new DataView(raw.buffer, raw.byteOffset, raw.byteLength);
    for (const [x, y, b] of [[0, 0, 0], [94, 0, 10], [3, 77, 155], [50, 50, 80]]) {
      expect(cube.data[(y * 95 + x) * 156 + b]).toBe(view.getFloat32((b * 95 * 95 + y * 95 + x) * 4, true));
    }
    let max = 0;
    for (const v of cube.data) max = Math.max(max, v);
    expect(max).toBeLessThanOrEqual(1); // "values 0..1 as distributed"
    expect(max).toBeGreaterThan(0.5);
  });
});
