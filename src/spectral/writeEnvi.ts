// Writes a HyperCube as an ENVI header + data file in any supported layout, so the demo
// generator can ship a cube and tests can round-trip every interleave, type and byte order.
import { CubeFormatError } from './cubeFormatError';
import {
  ENVI_DATA_TYPE_NAMES,
  enviBytesPerSample,
  enviIsInteger,
  enviValueRange,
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

function writeSample(view: DataView, type: EnviDataType, offset: number, value: number, little: boolean): void {
  switch (type) {
    case 1:
      view.setUint8(offset, value);
      break;
    case 2:
      view.setInt16(offset, value, little);
      break;
    case 3:
      view.setInt32(offset, value, little);
      break;
    case 4:
      view.setFloat32(offset, value, little);
      break;
    case 5:
      view.setFloat64(offset, value, little);
      break;
    case 12:
      view.setUint16(offset, value, little);
      break;
  }
}

/** File-order sample index -> BIP index, for each interleave. */
function bipIndex(interleave: EnviInterleave, i: number, width: number, height: number, bands: number): number {
  if (interleave === 'bip') return i;
  if (interleave === 'bsq') {
    const plane = width * height;
    const b = Math.floor(i / plane);
    return (i - b * plane) * bands + b;
  }
  const row = width * bands;
  const y = Math.floor(i / row);
  const rest = i - y * row;
  const b = Math.floor(rest / width);
  const x = rest - b * width;
  return (y * width + x) * bands + b;
}

export function writeEnvi(cube: HyperCube, options: WriteEnviOptions = {}): EnviFiles {
  const interleave = options.interleave ?? 'bsq';
  const dataType = options.dataType ?? 4;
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
  const view = new DataView(buffer);
  const little = byteOrder === 0;
  const integer = enviIsInteger(dataType);
  const [min, max] = enviValueRange(dataType);
  for (let i = 0; i < cube.data.length; i++) {
    const j = bipIndex(interleave, i, width, height, bands);
    let value = cube.data[j] * (scale ?? 1);
    if (integer) {
      value = Math.round(value);
      if (!(value >= min && value <= max)) {
        const pixel = Math.floor(j / bands);
        throw new CubeFormatError(
          'data type',
          `value ${cube.data[j]} at pixel x=${pixel % width}, y=${Math.floor(pixel / width)}, band ${j % bands} does not fit ${ENVI_DATA_TYPE_NAMES[dataType]} (scaled to ${value}); choose another data type or reflectance scale factor`,
        );
      }
    }
    writeSample(view, dataType, headerOffset + i * size, value, little);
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
