import { describe, expect, it } from 'vitest';
import { CubeFormatError, readTiffCube } from '../../../src/spectral';
import { quantizedCube } from './testCubes';

/**
 * A minimal baseline TIFF writer, independent of geotiff.js: one strip, chunky (pixel-
 * interleaved) samples, uint16 or float32, little-endian, optional GDAL_METADATA (tag 42112).
 */
function writeTiff(
  width: number,
  height: number,
  bands: number,
  values: ArrayLike<number>,
  format: 'uint16' | 'float32',
  gdalMetadata?: string,
): ArrayBuffer {
  const bytesPerSample = format === 'uint16' ? 2 : 4;
  const stripBytes = width * height * bands * bytesPerSample;
  const metadataBytes = gdalMetadata === undefined ? new Uint8Array(0) : new TextEncoder().encode(gdalMetadata + '\0');
  const tags: [number, number, number, number[] | number][] = []; // tag, type, count, value | offset
  const entries = 11 + (gdalMetadata === undefined ? 0 : 1);
  const ifdOffset = 8;
  const ifdSize = 2 + entries * 12 + 4;
  const bitsOffset = ifdOffset + ifdSize;
  const formatOffset = bitsOffset + bands * 2;
  const metadataOffset = formatOffset + bands * 2;
  const stripOffset = metadataOffset + metadataBytes.length + (metadataBytes.length % 2);
  const SHORT = 3;
  const LONG = 4;
  tags.push([256, LONG, 1, [width]]);
  tags.push([257, LONG, 1, [height]]);
  tags.push([258, SHORT, bands, bands <= 2 ? Array(bands).fill(bytesPerSample * 8) : bitsOffset]);
  tags.push([259, SHORT, 1, [1]]); // no compression
  tags.push([262, SHORT, 1, [1]]); // black is zero
  tags.push([273, LONG, 1, [stripOffset]]);
  tags.push([277, SHORT, 1, [bands]]);
  tags.push([278, LONG, 1, [height]]);
  tags.push([279, LONG, 1, [stripBytes]]);
  tags.push([284, SHORT, 1, [1]]); // chunky
  tags.push([339, SHORT, bands, bands <= 2 ? Array(bands).fill(format === 'uint16' ? 1 : 3) : formatOffset]);
  if (gdalMetadata !== undefined) tags.push([42112, 2, metadataBytes.length, metadataBytes.length <= 4 ? [] : metadataOffset]);

  const buffer = new ArrayBuffer(stripOffset + stripBytes);
  const view = new DataView(buffer);
  view.setUint16(0, 0x4949, true); // 'II'
  view.setUint16(2, 42, true);
  view.setUint32(4, ifdOffset, true);
  view.setUint16(ifdOffset, entries, true);
  tags.forEach(([tag, type, count, value], i) => {
    const o = ifdOffset + 2 + i * 12;
    view.setUint16(o, tag, true);
    view.setUint16(o + 2, type, true);
    view.setUint32(o + 4, count, true);
    if (Array.isArray(value)) {
      value.forEach((v, j) => (type === SHORT ? view.setUint16(o + 8 + 2 * j, v, true) : view.setUint32(o + 8, v, true)));
    } else view.setUint32(o + 8, value, true);
  });
  view.setUint32(ifdOffset + 2 + entries * 12, 0, true);
  for (let b = 0; b < bands; b++) {
    view.setUint16(bitsOffset + 2 * b, bytesPerSample * 8, true);
    view.setUint16(formatOffset + 2 * b, format === 'uint16' ? 1 : 3, true);
  }
  new Uint8Array(buffer, metadataOffset, metadataBytes.length).set(metadataBytes);
  for (let i = 0; i < width * height * bands; i++) {
    if (format === 'uint16') view.setUint16(stripOffset + 2 * i, values[i], true);
    else view.setFloat32(stripOffset + 4 * i, values[i], true);
  }
  return buffer;
}

function gdalMetadata(wavelengths: number[], units: string): string {
  const items = wavelengths
    .map((w, b) => `<Item name="wavelength" sample="${b}">${w}</Item><Item name="wavelength_units" sample="${b}">${units}</Item>`)
    .join('');
  return `<GDALMetadata>${items}</GDALMetadata>`;
}

describe('readTiffCube', () => {
  const cube = quantizedCube(4, 3, 5, 9);

  it('reads float32 bands with wavelengths from GDAL metadata in micrometres', async () => {
    const tiff = writeTiff(4, 3, 5, cube.data, 'float32', gdalMetadata([0.4, 0.45, 0.5, 0.55, 0.6], 'Micrometers'));
    const read = await readTiffCube(tiff);
    expect([read.width, read.height, read.bands]).toEqual([4, 3, 5]);
    expect(Array.from(read.wavelengths)).toEqual([400, 450, 500, 550, 600].map((w) => expect.closeTo(w, 9)));
    expect(read.data).toEqual(cube.data);
  });

  it('reads uint16 with a scale factor and wavelengths from the options', async () => {
    const stored = Array.from(cube.data, (v) => Math.round(v * 1000));
    const tiff = writeTiff(4, 3, 5, stored, 'uint16');
    const read = await readTiffCube(tiff, { wavelengthsNm: [400, 410, 420, 430, 440], reflectanceScaleFactor: 1000 });
    expect(read.data).toEqual(cube.data);
    expect(read.wavelengths[4]).toBe(440);
  });

  it('refuses missing wavelengths, wrong counts, unsorted wavelengths and oversized cubes', async () => {
    const tiff = writeTiff(4, 3, 5, cube.data, 'float32');
    await expect(readTiffCube(tiff)).rejects.toThrow(/no GDAL "wavelength" metadata/);
    await expect(readTiffCube(tiff, { wavelengthsNm: [400, 410] })).rejects.toThrow(/2 wavelengths were given for a TIFF of 5 bands/);
    await expect(readTiffCube(tiff, { wavelengthsNm: [400, 410, 405, 430, 440] })).rejects.toThrow(/unsorted/);
    await expect(readTiffCube(tiff, { wavelengthsNm: [400, 410, 420, 430, 440], maxBytes: 100 })).rejects.toBeInstanceOf(CubeFormatError);
    await expect(readTiffCube(tiff, { wavelengthsNm: [400, 410, 420, 430, 440], maxBytes: 100 })).rejects.toThrow(/4 x 3 x 5 would need 240 bytes/);
  });

  it('refuses NaN samples, naming the pixel and band', async () => {
    const data = cube.data.slice();
    data[(1 * 4 + 2) * 5 + 4] = NaN;
    const tiff = writeTiff(4, 3, 5, data, 'float32');
    await expect(readTiffCube(tiff, { wavelengthsNm: [400, 410, 420, 430, 440] })).rejects.toThrow(/pixel x=2, y=1, band 4/);
  });
});

describe('geotiff loading', () => {
  it('is imported dynamically, so loading the spectral module does not load geotiff', async () => {
    const { readFileSync } = await import('node:fs');
    const source = readFileSync(new URL('../../../src/spectral/readTiffCube.ts', import.meta.url), 'utf8');
    expect(source).toMatch(/await import\('geotiff'\)/);
    expect(source).not.toMatch(/^import[^;]*from 'geotiff'/m);
  });
});
