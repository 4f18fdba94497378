// Reads an ENVI cube (header text + data file bytes) into a pixel-interleaved Float32 HyperCube.
// Every size is checked against the header before anything large is allocated, so a lying or
// truncated file fails with a message instead of a crash or a silently shifted image.
import { CubeFormatError } from './cubeFormatError';
import { ENVI_DATA_TYPE_NAMES, enviBytesPerSample, type EnviDataType } from './enviDataType';
import { parseEnviHeader, type EnviHeader } from './enviHeader';
import type { HyperCube } from './hyperCube';
import { assertWavelengthsIncreasing } from './wavelengthChecks';

/** Default ceiling on the decoded cube: 2 GiB of Float32 samples. */
export const DEFAULT_MAX_CUBE_BYTES = 2 * 1024 ** 3;

export interface ReadEnviOptions {
  /** Largest decoded cube (Float32 bytes) to accept; checked before allocating. */
  maxBytes?: number;
  /** Wavelengths in nm to use when the header has none (or to override it). */
  wavelengthsNm?: ArrayLike<number>;
}

type SampleArray = Uint8Array | Int16Array | Int32Array | Float32Array | Float64Array | Uint16Array;

const HOST_LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;

export function formatBytes(bytes: number): string {
  const units = ['B', 'KiB', 'MiB', 'GiB', 'TiB', 'PiB'];
  let value = bytes;
  let unit = 0;
  while (value >= 1024 && unit < units.length - 1) {
    value /= 1024;
    unit++;
  }
  return `${unit === 0 ? value : value.toFixed(1)} ${units[unit]}`;
}

/** Throws when a width x height x bands Float32 cube would exceed maxBytes. */
export function assertCubeWithinLimit(
  width: number,
  height: number,
  bands: number,
  maxBytes: number = DEFAULT_MAX_CUBE_BYTES,
): void {
  const bytes = width * height * bands * 4;
  if (!(bytes <= maxBytes) || !Number.isSafeInteger(width * height * bands)) {
    throw new CubeFormatError(
      'size',
      `cube of ${width} x ${height} x ${bands} would need ${bytes} bytes (${formatBytes(bytes)}) as Float32, over the limit of ${maxBytes} bytes (${formatBytes(maxBytes)})`,
    );
  }
}

function makeSampleArray(type: EnviDataType, buffer: ArrayBufferLike, byteOffset: number, count: number): SampleArray {
  switch (type) {
    case 1:
      return new Uint8Array(buffer, byteOffset, count);
    case 2:
      return new Int16Array(buffer, byteOffset, count);
    case 3:
      return new Int32Array(buffer, byteOffset, count);
    case 4:
      return new Float32Array(buffer, byteOffset, count);
    case 5:
      return new Float64Array(buffer, byteOffset, count);
    case 12:
      return new Uint16Array(buffer, byteOffset, count);
  }
}

/** The file's samples as a native typed array: a view when possible, else an aligned copy. */
function decodeSamples(header: EnviHeader, bytes: Uint8Array, count: number): SampleArray {
  const size = enviBytesPerSample(header.dataType);
  const start = bytes.byteOffset + header.headerOffset;
  const little = header.byteOrder === 0;
  if (size === 1 || (little === HOST_LITTLE_ENDIAN && start % size === 0)) {
    return makeSampleArray(header.dataType, bytes.buffer, start, count);
  }
  // DataView getters swap bytes and tolerate any alignment; one tight loop per type.
  const view = new DataView(bytes.buffer, start, count * size);
  switch (header.dataType) {
    case 2: {
      const out = new Int16Array(count);
      for (let i = 0; i < count; i++) out[i] = view.getInt16(2 * i, little);
      return out;
    }
    case 12: {
      const out = new Uint16Array(count);
      for (let i = 0; i < count; i++) out[i] = view.getUint16(2 * i, little);
      return out;
    }
    case 3: {
      const out = new Int32Array(count);
      for (let i = 0; i < count; i++) out[i] = view.getInt32(4 * i, little);
      return out;
    }
    case 4: {
      const out = new Float32Array(count);
      for (let i = 0; i < count; i++) out[i] = view.getFloat32(4 * i, little);
      return out;
    }
    default: {
      const out = new Float64Array(count);
      for (let i = 0; i < count; i++) out[i] = view.getFloat64(8 * i, little);
      return out;
    }
  }
}

/** Pixels per tile when scattering band planes, so the output being written stays in cache. */
const BSQ_TILE_PIXELS = 1024;

function reorderToBip(header: EnviHeader, samples: SampleArray, out: Float32Array, scale: number): void {
  const width = header.samples;
  const height = header.lines;
  const bands = header.bands;
  const pixels = width * height;
  if (header.interleave === 'bip') {
    for (let i = 0; i < out.length; i++) out[i] = samples[i] / scale;
  } else if (header.interleave === 'bsq') {
    for (let p0 = 0; p0 < pixels; p0 += BSQ_TILE_PIXELS) {
      const p1 = Math.min(pixels, p0 + BSQ_TILE_PIXELS);
      for (let b = 0; b < bands; b++) {
        let src = b * pixels + p0;
        for (let p = p0, dst = p0 * bands + b; p < p1; p++, dst += bands) out[dst] = samples[src++] / scale;
      }
    }
  } else {
    let src = 0;
    for (let y = 0; y < height; y++) {
      for (let b = 0; b < bands; b++) {
        for (let x = 0, dst = y * width * bands + b; x < width; x++, dst += bands) out[dst] = samples[src++] / scale;
      }
    }
  }
}

function assertFinite(data: Float32Array, width: number, bands: number): void {
  for (let i = 0; i < data.length; i++) {
    const v = data[i];
    if (v - v !== 0) {
      const pixel = Math.floor(i / bands);
      const x = pixel % width;
      const y = Math.floor(pixel / width);
      throw new CubeFormatError(
        'data',
        `the cube holds a non-finite value (${v}) at pixel x=${x}, y=${y}, band ${i % bands}; NaN and infinite samples are not accepted`,
      );
    }
  }
}

export function readEnvi(
  headerText: string,
  data: ArrayBuffer | ArrayBufferView,
  options: ReadEnviOptions = {},
): HyperCube {
  const header = parseEnviHeader(headerText);
  const { samples: width, lines: height, bands } = header;

  assertCubeWithinLimit(width, height, bands, options.maxBytes ?? DEFAULT_MAX_CUBE_BYTES);

  const bytes =
    data instanceof ArrayBuffer
      ? new Uint8Array(data)
      : new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  const count = width * height * bands;
  const size = enviBytesPerSample(header.dataType);
  const expected = header.headerOffset + count * size;
  if (bytes.byteLength !== expected) {
    const payload = bytes.byteLength - header.headerOffset;
    const plane = width * height * size;
    const hint =
      payload > 0 && payload % plane === 0 && payload !== count * size
        ? `; that size would fit ${payload / plane} bands, not ${bands}`
        : '';
    throw new CubeFormatError(
      'size',
      `data size differs from the header: expected ${expected} bytes (header offset ${header.headerOffset} + ${width} samples x ${height} lines x ${bands} bands x ${size} bytes of ${ENVI_DATA_TYPE_NAMES[header.dataType]}) but the data has ${bytes.byteLength} bytes${hint}`,
    );
  }

  let wavelengths: Float64Array;
  if (options.wavelengthsNm !== undefined) {
    wavelengths = Float64Array.from(options.wavelengthsNm);
    if (wavelengths.length !== bands) {
      throw new CubeFormatError('wavelength', `${wavelengths.length} wavelengths were given for a cube of ${bands} bands`);
    }
    assertWavelengthsIncreasing(wavelengths, 'wavelength', 'band');
  } else if (header.wavelengths !== null) {
    wavelengths = header.wavelengths;
  } else {
    throw new CubeFormatError('wavelength', 'the header has no "wavelength" list and none was given');
  }

  const out = new Float32Array(count);
  reorderToBip(header, decodeSamples(header, bytes, count), out, header.reflectanceScaleFactor ?? 1);
  assertFinite(out, width, bands);
  return { width, height, bands, wavelengths, data: out };
}
