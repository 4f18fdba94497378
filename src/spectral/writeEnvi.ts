// Writes a HyperCube as an ENVI header + data file in any supported layout, so the demo
// generator can ship a cube and tests can round-trip every interleave, type and byte order.
import { CubeFormatError } from './cubeFormatError';
import {
  ENVI_DATA_TYPE_NAMES,
  enviBytesPerSample,
  enviIsInteger,
  enviValueRange,
  isEnviDataType,
  type EnviDataType,
} from './enviDataType';
import type { EnviInterleave } from './enviHeader';
import type { HyperCube } from './hyperCube';

export interface WriteEnviOptions {
  interleave?: EnviInterleave;
  dataType?: EnviDataType;
  byteOrder?: 0 | 1;
  /** Zero bytes written before the samples, declared as 'header offset'. */
  headerOffset?: number;
  /** Stored value = reflectance x factor (rounded for integer types); declared in the header. */
  reflectanceScaleFactor?: number;
  /** Write wavelengths in micrometres instead of nanometres. */
  wavelengthUnits?: 'Nanometers' | 'Micrometers';
  description?: string;
  bandNames?: string[];
}

export interface EnviFiles {
  header: string;
  data: ArrayBuffer;
}

/** Pixels per tile when gathering band planes, so the pixels being read stay in cache. */
const BSQ_TILE_PIXELS = 1024;

/** Where file-order sample i lies in the image, for error messages. */
function describeFileSample(i: number, interleave: EnviInterleave, width: number, height: number, bands: number): string {
  let x: number;
  let y: number;
  let b: number;
  if (interleave === 'bsq') {
    b = Math.floor(i / (width * height));
    const p = i - b * width * height;
    x = p % width;
    y = Math.floor(p / width);
  } else if (interleave === 'bil') {
    y = Math.floor(i / (width * bands));
    const rest = i - y * width * bands;
    b = Math.floor(rest / width);
    x = rest % width;
  } else {
    const p = Math.floor(i / bands);
    b = i % bands;
    x = p % width;
    y = Math.floor(p / width);
  }
  return `pixel x=${x}, y=${y}, band ${b}`;
}

/** The cube's samples in the file's order (the inverse of readEnvi's reordering). */
function fileOrder(cube: HyperCube, interleave: EnviInterleave): Float32Array {
  const { width, height, bands, data } = cube;
  if (interleave === 'bip') return data;
  const pixels = width * height;
  const out = new Float32Array(data.length);
  if (interleave === 'bsq') {
    for (let p0 = 0; p0 < pixels; p0 += BSQ_TILE_PIXELS) {
      const p1 = Math.min(pixels, p0 + BSQ_TILE_PIXELS);
      for (let b = 0; b < bands; b++) {
        let dst = b * pixels + p0;
        for (let p = p0, src = p0 * bands + b; p < p1; p++, src += bands) out[dst++] = data[src];
      }
    }
  } else {
    let dst = 0;
    for (let y = 0; y < height; y++) {
      for (let b = 0; b < bands; b++) {
        for (let x = 0, src = y * width * bands + b; x < width; x++, src += bands) out[dst++] = data[src];
      }
    }
  }
  return out;
}

export function writeEnvi(cube: HyperCube, options: WriteEnviOptions = {}): EnviFiles {
  const interleave = options.interleave ?? 'bsq';
  if (interleave !== 'bsq' && interleave !== 'bil' && interleave !== 'bip') {
    throw new CubeFormatError('interleave', `unsupported interleave ${JSON.stringify(interleave)}`);
  }
  const dataType = options.dataType ?? 4;
  if (!isEnviDataType(dataType)) throw new CubeFormatError('data type', `unsupported data type ${dataType}`);
  const byteOrder = options.byteOrder ?? 0;
  const headerOffset = options.headerOffset ?? 0;
  const scale = options.reflectanceScaleFactor;
  const { width, height, bands } = cube;
  if (cube.data.length !== width * height * bands) {
    throw new CubeFormatError('data', `cube data has ${cube.data.length} samples, expected ${width * height * bands}`);
  }
  if (cube.wavelengths.length !== bands) {
    throw new CubeFormatError('wavelength', `cube has ${cube.wavelengths.length} wavelengths for ${bands} bands`);
  }

  const size = enviBytesPerSample(dataType);
  const buffer = new ArrayBuffer(headerOffset + cube.data.length * size);
  const view = new DataView(buffer, headerOffset);
  const little = byteOrder === 0;
  const values = fileOrder(cube, interleave);
  const factor = scale ?? 1;
  const count = values.length;
  if (enviIsInteger(dataType)) {
    const [min, max] = enviValueRange(dataType);
    const stored = new Float64Array(Math.min(count, 65536));
    // In chunks: round and range-check, then store with one tight loop per type.
    for (let chunk = 0; chunk < count; chunk += stored.length) {
      const n = Math.min(stored.length, count - chunk);
      for (let i = 0; i < n; i++) {
        const value = Math.round(values[chunk + i] * factor);
        if (!(value >= min && value <= max)) {
          throw new CubeFormatError(
            'data type',
            `value ${values[chunk + i]} at ${describeFileSample(chunk + i, interleave, width, height, bands)} does not fit ${ENVI_DATA_TYPE_NAMES[dataType]} (scaled to ${value}); choose another data type or reflectance scale factor`,
          );
        }
        stored[i] = value;
      }
      const o = chunk * size;
      if (dataType === 1) for (let i = 0; i < n; i++) view.setUint8(o + i, stored[i]);
      else if (dataType === 2) for (let i = 0; i < n; i++) view.setInt16(o + 2 * i, stored[i], little);
      else if (dataType === 12) for (let i = 0; i < n; i++) view.setUint16(o + 2 * i, stored[i], little);
      else for (let i = 0; i < n; i++) view.setInt32(o + 4 * i, stored[i], little);
    }
  } else if (dataType === 4) {
    for (let i = 0; i < count; i++) view.setFloat32(4 * i, values[i] * factor, little);
  } else {
    for (let i = 0; i < count; i++) view.setFloat64(8 * i, values[i] * factor, little);
  }

  const micrometres = options.wavelengthUnits === 'Micrometers';
  const wavelengths = Array.from(cube.wavelengths, (w) => String(micrometres ? w / 1000 : w));
  const lines = [
    'ENVI',
    `description = {${(options.description ?? 'written by fadeatlas').replace(/[{}]/g, '')}}`,
    `samples = ${width}`,
    `lines = ${height}`,
    `bands = ${bands}`,
    `header offset = ${headerOffset}`,
    'file type = ENVI Standard',
    `data type = ${dataType}`,
    `interleave = ${interleave}`,
    `byte order = ${byteOrder}`,
  ];
  if (scale !== undefined) lines.push(`reflectance scale factor = ${scale}`);
  lines.push(`wavelength units = ${micrometres ? 'Micrometers' : 'Nanometers'}`);
  lines.push(`wavelength = {${wavelengths.join(', ')}}`);
  if (options.bandNames !== undefined) {
    if (options.bandNames.length !== bands) {
      throw new CubeFormatError('band names', `${options.bandNames.length} band names for ${bands} bands`);
    }
    lines.push(`band names = {${options.bandNames.map((n) => n.replace(/[{},]/g, ' ')).join(', ')}}`);
  }
  return { header: lines.join('\n') + '\n', data: buffer };
}
