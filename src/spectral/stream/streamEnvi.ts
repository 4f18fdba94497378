// Streams an ENVI cube (BSQ, BIL or BIP; every data type, both byte orders) as blocks of lines,
// each a pixel-interleaved Float32 HyperCube tile, reading only that block's byte ranges from a
// ByteSource: memory is one block, whatever the cube's size. The data file's length must equal
// what the header says before anything is read, so a header that lies about its size is refused.
import { CubeFormatError } from '../cubeFormatError';
import { ENVI_DATA_TYPE_NAMES, enviBytesPerSample } from '../enviDataType';
import { parseEnviHeader, type EnviHeader } from '../enviHeader';
import type { HyperCube } from '../hyperCube';
import { formatBytes } from '../readEnvi';
import { assertWavelengthsIncreasing } from '../wavelengthChecks';
import type { ByteSource } from './byteSource';

/** A rectangle of the cube in pixels; the default window is the whole cube. */
export interface CubeWindow {
  x0: number;
  y0: number;
  width: number;
  height: number;
}

/** One block of whole lines (of the window) as a BIP cube of `cube.width` x `cube.height`. */
export interface CubeTile {
  /** Where the tile's first pixel lies in the full cube. */
  x0: number;
  y0: number;
  cube: HyperCube;
}

export interface StreamOptions {
  /** Lines per block; otherwise from blockBytes. */
  linesPerBlock?: number;
  /** Target Float32 bytes of one decoded block (default 16 MiB); at least one line. */
  blockBytes?: number;
  /** Only this rectangle is decoded (whole lines of it are read). */
  window?: CubeWindow;
  /** Wavelengths in nm when the header has none (or to override it). */
  wavelengthsNm?: ArrayLike<number>;
  /** Largest decoded block (Float32 bytes) to accept: a single line over it is refused. */
  maxBlockBytes?: number;
}

export const DEFAULT_BLOCK_BYTES = 16 * 1024 * 1024;

/** The byte ranges one block needs: one for BIL/BIP, one per band for BSQ. */
export interface EnviBlock {
  y0: number;
  lines: number;
  ranges: { offset: number; length: number }[];
}

type SampleArray = Uint8Array | Int16Array | Int32Array | Float32Array | Float64Array | Uint16Array;

const HOST_LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

/** Refuses a data file whose length is not the header's (the same message as readEnvi). */
export function checkEnviDataSize(header: EnviHeader, dataBytes: number): void {
  const { samples: width, lines: height, bands } = header;
  const size = enviBytesPerSample(header.dataType);
  const count = width * height * bands;
  const expected = header.headerOffset + count * size;
  if (!Number.isSafeInteger(expected)) {
    throw new CubeFormatError('size', `cube of ${width} x ${height} x ${bands} is too large to address`);
  }
  if (dataBytes !== expected) {
    const payload = dataBytes - header.headerOffset;
    const plane = width * height * size;
    const hint = payload > 0 && payload % plane === 0 && payload !== count * size ? `; that size would fit ${payload / plane} bands, not ${bands}` : '';
    throw new CubeFormatError(
      'size',
      `data size differs from the header: expected ${expected} bytes (header offset ${header.headerOffset} + ${width} samples x ${height} lines x ${bands} bands x ${size} bytes of ${ENVI_DATA_TYPE_NAMES[header.dataType]}) but the data has ${dataBytes} bytes${hint}`,
    );
  }
}

export function resolveWavelengths(header: EnviHeader, given: ArrayLike<number> | undefined): Float64Array {
  if (given !== undefined) {
    const wavelengths = Float64Array.from(given);
    if (wavelengths.length !== header.bands) {
      throw new CubeFormatError('wavelength', `${wavelengths.length} wavelengths were given for a cube of ${header.bands} bands`);
    }
    assertWavelengthsIncreasing(wavelengths, 'wavelength', 'band');
    return wavelengths;
  }
  if (header.wavelengths !== null) return header.wavelengths;
  throw new CubeFormatError('wavelength', 'the header has no "wavelength" list and none was given');
}

export function checkWindow(window: CubeWindow, width: number, height: number): void {
  const { x0, y0, width: w, height: h } = window;
  const ok = [x0, y0, w, h].every(Number.isInteger) && x0 >= 0 && y0 >= 0 && w >= 1 && h >= 1 && x0 + w <= width && y0 + h <= height;
  if (!ok) throw new CubeFormatError('window', `window x=${x0}, y=${y0}, ${w} x ${h} is not inside the ${width} x ${height} cube`);
}

/** Lines per block for a window `width` pixels wide: blockBytes of Float32, at least one line. */
export function linesPerBlockFor(width: number, bands: number, options: StreamOptions): number {
  const lineBytes = width * bands * 4;
  if (options.maxBlockBytes !== undefined && lineBytes > options.maxBlockBytes) {
    throw new CubeFormatError('size', `one line of ${width} x ${bands} needs ${formatBytes(lineBytes)} as Float32, over the limit of ${formatBytes(options.maxBlockBytes)}`);
  }
  if (options.linesPerBlock !== undefined) {
    if (!(Number.isInteger(options.linesPerBlock) && options.linesPerBlock >= 1)) throw new RangeError(`linesPerBlock must be a whole number >= 1, got ${options.linesPerBlock}`);
    return options.linesPerBlock;
  }
  return Math.max(1, Math.floor((options.blockBytes ?? DEFAULT_BLOCK_BYTES) / lineBytes));
}

/** The blocks of lines y0 .. y0 + height - 1, in file order, with the byte ranges each needs. */
export function* enviBlocks(header: EnviHeader, y0: number, height: number, linesPerBlock: number): Generator<EnviBlock> {
  const { samples: W, lines: H, bands: B } = header;
  const size = enviBytesPerSample(header.dataType);
  for (let y = y0; y < y0 + height; y += linesPerBlock) {
    const lines = Math.min(linesPerBlock, y0 + height - y);
    if (header.interleave === 'bsq') {
      const ranges = Array.from({ length: B }, (_, b) => ({ offset: header.headerOffset + (b * H + y) * W * size, length: lines * W * size }));
      yield { y0: y, lines, ranges };
    } else {
      yield { y0: y, lines, ranges: [{ offset: header.headerOffset + y * W * B * size, length: lines * W * B * size }] };
    }
  }
}

/** A chunk's samples as a native typed array: a view when aligned and in host order, else a swapped copy. */
function nativeSamples(header: EnviHeader, chunk: Uint8Array): SampleArray {
  const size = enviBytesPerSample(header.dataType);
  const count = chunk.byteLength / size;
  const little = header.byteOrder === 0;
  if (size === 1 || (little === HOST_LITTLE_ENDIAN && chunk.byteOffset % size === 0)) {
    const b = chunk.buffer;
    const o = chunk.byteOffset;
    switch (header.dataType) {
      case 1: return new Uint8Array(b, o, count);
      case 2: return new Int16Array(b, o, count);
      case 3: return new Int32Array(b, o, count);
      case 4: return new Float32Array(b, o, count);
      case 5: return new Float64Array(b, o, count);
      case 12: return new Uint16Array(b, o, count);
    }
  }
  // DataView getters swap bytes and tolerate any alignment; one tight loop per type.
  const view = new DataView(chunk.buffer, chunk.byteOffset, chunk.byteLength);
  switch (header.dataType) {
    case 2: { const out = new Int16Array(count); for (let i = 0; i < count; i++) out[i] = view.getInt16(2 * i, little); return out; }
    case 12: { const out = new Uint16Array(count); for (let i = 0; i < count; i++) out[i] = view.getUint16(2 * i, little); return out; }
    case 3: { const out = new Int32Array(count); for (let i = 0; i < count; i++) out[i] = view.getInt32(4 * i, little); return out; }
    case 4: { const out = new Float32Array(count); for (let i = 0; i < count; i++) out[i] = view.getFloat32(4 * i, little); return out; }
    default: { const out = new Float64Array(count); for (let i = 0; i < count; i++) out[i] = view.getFloat64(8 * i, little); return out; }
  }
}

/**
 * Decodes one block's chunks (as enviBlocks listed them) into `out`, BIP, columns x0 .. x0 + width - 1.
 * Values are divided by the reflectance scale factor in double precision and then rounded to
 * Float32, as readEnvi does, so a streamed cube equals the whole-cube read bit for bit. Also
 * refuses a non-finite sample, naming its pixel in the full cube (block line y0 + l).
 */
export function decodeEnviBlock(header: EnviHeader, chunks: Uint8Array[], y0: number, lines: number, x0: number, width: number, out: Float32Array): void {
  const { samples: W, bands: B } = header;
  const scale = header.reflectanceScaleFactor ?? 1;
  if (out.length !== lines * width * B) throw new RangeError(`block output holds ${out.length} samples, expected ${lines} x ${width} x ${B}`);
  if (header.interleave === 'bsq') {
    for (let b = 0; b < B; b++) {
      const s = nativeSamples(header, chunks[b]);
      for (let l = 0; l < lines; l++) {
        const src = l * W + x0;
        for (let x = 0, dst = l * width * B + b; x < width; x++, dst += B) out[dst] = s[src + x] / scale;
      }
    }
  } else if (header.interleave === 'bil') {
    const s = nativeSamples(header, chunks[0]);
    for (let l = 0; l < lines; l++) {
      for (let b = 0; b < B; b++) {
        const src = (l * B + b) * W + x0;
        for (let x = 0, dst = l * width * B + b; x < width; x++, dst += B) out[dst] = s[src + x] / scale;
      }
    }
  } else {
    const s = nativeSamples(header, chunks[0]);
    const rowSamples = width * B;
    for (let l = 0; l < lines; l++) {
      const src = (l * W + x0) * B;
      const dst = l * rowSamples;
      for (let i = 0; i < rowSamples; i++) out[dst + i] = s[src + i] / scale;
    }
  }
  for (let i = 0; i < out.length; i++) {
    const v = out[i];
    if (v - v !== 0) {
      const pixel = Math.floor(i / B);
      throw new CubeFormatError(
        'data',
        `the cube holds a non-finite value (${v}) at pixel x=${x0 + (pixel % width)}, y=${y0 + Math.floor(pixel / width)}, band ${i % B}; NaN and infinite samples are not accepted`,
      );
    }
  }
}

/** An opened ENVI cube: its size, wavelengths and block plan, checked; nothing of the data read yet. */
export interface EnviStream {
  header: EnviHeader;
  width: number;
  height: number;
  bands: number;
  wavelengths: Float64Array;
  window: CubeWindow;
  linesPerBlock: number;
  /** The blocks of the window, in file order. */
  blocks(): Generator<EnviBlock>;
  /** The raw chunks of one block. */
  readBlock(block: EnviBlock): Promise<Uint8Array[]>;
  /** Decoded tiles of the window, in file order, one block in memory at a time. */
  tiles(): AsyncGenerator<CubeTile>;
}

export function openEnvi(headerText: string | EnviHeader, source: ByteSource, options: StreamOptions = {}): EnviStream {
  const header = typeof headerText === 'string' ? parseEnviHeader(headerText) : headerText;
  const { samples: width, lines: height, bands } = header;
  checkEnviDataSize(header, source.size);
  const wavelengths = resolveWavelengths(header, options.wavelengthsNm);
  const win = options.window ?? { x0: 0, y0: 0, width, height };
  checkWindow(win, width, height);
  const linesPerBlock = linesPerBlockFor(win.width, bands, options);
  const blocks = (): Generator<EnviBlock> => enviBlocks(header, win.y0, win.height, linesPerBlock);
  const readBlock = (block: EnviBlock): Promise<Uint8Array[]> => Promise.all(block.ranges.map((r) => source.read(r.offset, r.length)));
  async function* tiles(): AsyncGenerator<CubeTile> {
    for (const block of blocks()) {
      const data = new Float32Array(block.lines * win.width * bands);
      decodeEnviBlock(header, await readBlock(block), block.y0, block.lines, win.x0, win.width, data);
      yield { x0: win.x0, y0: block.y0, cube: { width: win.width, height: block.lines, bands, wavelengths, data } };
    }
  }
  return { header, width, height, bands, wavelengths, window: win, linesPerBlock, blocks, readBlock, tiles };
}

/** Gathers a stream's tiles into one cube (the window's): for tests and small crops only. */
export async function collectTiles(tiles: AsyncIterable<CubeTile>, width: number, height: number, bands: number, wavelengths: Float64Array): Promise<HyperCube> {
  const data = new Float32Array(width * height * bands);
  let y = 0;
  for await (const tile of tiles) {
    data.set(tile.cube.data, y * width * bands);
    y += tile.cube.height;
  }
  if (y !== height) throw new Error(`the tiles held ${y} lines, expected ${height}`);
  return { width, height, bands, wavelengths, data };
}
