// The streaming cube readers: generated cubes in every ENVI interleave, data type and byte order,
// and uncompressed TIFFs in strips, tiles and planes, streamed in blocks of odd sizes (and through
// a cropped window), must equal the whole-cube read and the generating values bit for bit; a
// header that lies about the data's size is refused before anything is read.
import { describe, expect, it } from 'vitest';
import {
  ENVI_DATA_TYPES, blobSource, bytesSource, collectTiles, openEnvi, openTiff, readEnvi, readTiffCube, writeEnvi, type ByteSource, type EnviInterleave,
} from '../../../src/spectral';
import { quantizedCube } from '../spectral/testCubes';
import { writeTiffU16 } from './tiffWriter';

const bits = (a: Float32Array): Uint32Array => new Uint32Array(a.buffer, a.byteOffset, a.length);

/** A source that counts the bytes read, to show a window reads only its lines. */
function countingSource(inner: ByteSource): ByteSource & { bytesRead: number } {
  const s = { size: inner.size, bytesRead: 0, read: async (o: number, n: number) => ((s.bytesRead += n), inner.read(o, n)) };
  return s;
}

describe('streamed ENVI equals the whole-cube read', () => {
  const cube = quantizedCube(13, 11, 5, 7);
  const layouts: [EnviInterleave, number, 0 | 1][] = [];
  for (const il of ['bsq', 'bil', 'bip'] as EnviInterleave[]) for (const t of ENVI_DATA_TYPES) for (const bo of [0, 1] as const) layouts.push([il, t, bo]);

  it.each(layouts)('%s, data type %i, byte order %i, blocks of 1, 3 and 7 lines and a window', async (interleave, dataType, byteOrder) => {
    // Offset 3 makes every sample misaligned in the file: the decoder must not rely on alignment.
    const files = writeEnvi(cube, { interleave, dataType: dataType as 1, byteOrder, reflectanceScaleFactor: 1000, headerOffset: 3 });
    const bytes = new Uint8Array(files.data);
    const whole = readEnvi(files.header, bytes);
    expect(bits(whole.data)).toEqual(bits(cube.data));
    for (const linesPerBlock of [1, 3, 7]) {
      const s = openEnvi(files.header, blobSource(new Blob([bytes as Uint8Array<ArrayBuffer>])), { linesPerBlock });
      const streamed = await collectTiles(s.tiles(), s.width, s.height, s.bands, s.wavelengths);
      expect(bits(streamed.data)).toEqual(bits(whole.data));
    }
    const window = { x0: 4, y0: 2, width: 5, height: 8 };
    const source = countingSource(bytesSource(bytes));
    const w = openEnvi(files.header, source, { linesPerBlock: 3, window });
    const crop = await collectTiles(w.tiles(), 5, 8, 5, w.wavelengths);
    for (let y = 0; y < 8; y++) {
      const row = whole.data.subarray(((y + 2) * 13 + 4) * 5, ((y + 2) * 13 + 9) * 5);
      expect(bits(crop.data.subarray(y * 25, (y + 1) * 25))).toEqual(bits(row));
    }
    // Whole lines of the window only: 8 of 11 lines.
    expect(source.bytesRead).toBe((bytes.length - 3) * (8 / 11));
  });

  it('refuses a header that lies about the size before reading, by the same message as readEnvi', async () => {
    const header = 'ENVI\nsamples = 100000\nlines = 100000\nbands = 128\ndata type = 12\ninterleave = bil\nwavelength = {' + Array.from({ length: 128 }, (_, i) => 400 + i).join(',') + '}\n';
    const source = countingSource(bytesSource(new Uint8Array(1000)));
    expect(() => openEnvi(header, source)).toThrow(/expected 2560000000000 bytes .* but the data has 1000 bytes/);
    expect(source.bytesRead).toBe(0);
    const files = writeEnvi(cube, { interleave: 'bil', dataType: 12, reflectanceScaleFactor: 1000 });
    const short = new Uint8Array(files.data).slice(0, 100);
    let whole = '';
    try {
      readEnvi(files.header, short);
    } catch (e) {
      whole = (e as Error).message;
    }
    expect(() => openEnvi(files.header, bytesSource(short))).toThrow(whole);
    // A single line over the block limit is refused by name.
    expect(() => openEnvi(files.header, bytesSource(new Uint8Array(files.data)), { maxBlockBytes: 100 })).toThrow(/one line of 13 x 5 needs 260 B as Float32/);
  });

  it('names the pixel of a non-finite sample in full-cube coordinates', async () => {
    const bad = quantizedCube(6, 9, 3, 2);
    bad.data[(7 * 6 + 4) * 3 + 2] = NaN;
    const files = writeEnvi(bad, { interleave: 'bsq', dataType: 4 });
    const s = openEnvi(files.header, bytesSource(new Uint8Array(files.data)), { linesPerBlock: 2 });
    await expect(collectTiles(s.tiles(), 6, 9, 3, s.wavelengths)).rejects.toThrow(/x=4, y=7, band 2/);
  });
});

describe('streamed TIFF equals the whole read and the generating values', () => {
  const [W, H, B] = [37, 29, 4];
  const value = (x: number, y: number, b: number): number => (x * 131 + y * 17 + b * 1009) % 10000;
  const layouts: [string, Parameters<typeof writeTiffU16>[4]][] = [
    ['strips of 5 rows', { rowsPerStrip: 5 }],
    ['one strip', {}],
    ['16 x 16 tiles', { tile: [16, 16] }],
    ['planar strips of 4 rows', { rowsPerStrip: 4, planar: true }],
  ];
  it.each(layouts)('%s, blocks of 1, 6 and 11 lines', async (_name, layout) => {
    const bytes = writeTiffU16(W, H, B, value, layout);
    const wavelengthsNm = [450, 550, 650, 750];
    const whole = await readTiffCube(bytes.buffer as ArrayBuffer, { wavelengthsNm, reflectanceScaleFactor: 10000 });
    for (let p = 0; p < W * H; p++) for (let b = 0; b < B; b++) expect(whole.data[p * B + b]).toBe(Math.fround(value(p % W, Math.floor(p / W), b) / 10000));
    for (const linesPerBlock of [1, 6, 11]) {
      // maxCubeBytes below the cube (17168 B): only the honest-layout path lets it stream; a
      // single strip of the whole cube cannot stream (geotiff decodes whole strips), so it keeps the default.
      const maxCubeBytes = layout.rowsPerStrip || layout.tile ? 10_000 : undefined;
      const s = await openTiff(blobSource(new Blob([bytes as Uint8Array<ArrayBuffer>])), { wavelengthsNm, reflectanceScaleFactor: 10000, linesPerBlock, maxCubeBytes });
      const streamed = await collectTiles(s.tiles(), W, H, B, s.wavelengths);
      expect(bits(streamed.data)).toEqual(bits(whole.data));
    }
  });

  it('refuses an uncompressed TIFF whose strip counts lie, when over the whole-cube limit', async () => {
    const bytes = writeTiffU16(W, H, B, value, { rowsPerStrip: 5 });
    const cut = bytes.slice(0, bytes.length - 50);
    await expect(openTiff(bytesSource(cut), { wavelengthsNm: [1, 2, 3, 4], maxCubeBytes: 10_000 })).rejects.toThrow(/strip 5 says .* inside the \d+-byte file/);
    const one = writeTiffU16(W, H, B, value, {});
    await expect(openTiff(bytesSource(one), { wavelengthsNm: [1, 2, 3, 4], maxCubeBytes: 10_000 })).rejects.toThrow(/one row of TIFF strips \(29 lines\) needs 17168 bytes/);
  });
});
