// Reads a multi-band TIFF (one sample per band, as GDAL writes hyperspectral GeoTIFFs) into a
// HyperCube through geotiff.js, loaded on first use so the app does not ship it otherwise.
// Wavelengths come from the options or from GDAL band metadata ('wavelength', 'wavelength_units').
import { CubeFormatError } from './cubeFormatError';
import type { HyperCube } from './hyperCube';
import { DEFAULT_MAX_CUBE_BYTES, assertCubeWithinLimit } from './readEnvi';
import { assertWavelengthsIncreasing } from './wavelengthChecks';
import { nanometresPerUnit } from './wavelengthUnits';

export interface ReadTiffCubeOptions {
  /** Band centres in nm; otherwise read from GDAL metadata. */
  wavelengthsNm?: ArrayLike<number>;
  /** Stored values are divided by this. */
  reflectanceScaleFactor?: number;
  /** Largest decoded cube (Float32 bytes) to accept; checked before decoding the rasters. */
  maxBytes?: number;
  /** Which image (IFD) of the file to read; default 0. */
  imageIndex?: number;
}

function findItem(metadata: Record<string, unknown> | null, name: string): string | undefined {
  if (metadata === null) return undefined;
  for (const [key, value] of Object.entries(metadata)) {
    if (key.toLowerCase() === name) return String(value).trim();
  }
  return undefined;
}

/** Band centres in nm of a TIFF image: from the options, else from GDAL band metadata (checked increasing). */
export async function tiffWavelengths(image: import('geotiff').GeoTIFFImage, bands: number, given: ArrayLike<number> | undefined): Promise<Float64Array> {
  const options = { wavelengthsNm: given };
  let wavelengths: Float64Array;
  if (options.wavelengthsNm !== undefined) {
    wavelengths = Float64Array.from(options.wavelengthsNm);
    if (wavelengths.length !== bands) {
      throw new CubeFormatError('wavelength', `${wavelengths.length} wavelengths were given for a TIFF of ${bands} bands`);
    }
  } else {
    const datasetMetadata = await image.getGDALMetadata(null);
    const values = new Float64Array(bands);
    let units = findItem(datasetMetadata, 'wavelength_units') ?? null;
    for (let b = 0; b < bands; b++) {
      const bandMetadata = await image.getGDALMetadata(b);
      const raw = findItem(bandMetadata, 'wavelength');
      if (raw === undefined) {
        throw new CubeFormatError(
          'wavelength',
          `TIFF band ${b} has no GDAL "wavelength" metadata; give the wavelengths in the options`,
        );
      }
      const value = Number(raw);
      if (raw === '' || !Number.isFinite(value)) {
        throw new CubeFormatError('wavelength', `TIFF band ${b} wavelength ${JSON.stringify(raw)} is not a number`);
      }
      values[b] = value;
      const bandUnits = findItem(bandMetadata, 'wavelength_units');
      if (bandUnits !== undefined) {
        if (units !== null && b > 0 && bandUnits.toLowerCase() !== units.toLowerCase()) {
          throw new CubeFormatError('wavelength units', `TIFF bands disagree on wavelength units: ${units} and ${bandUnits}`);
        }
        units = bandUnits;
      }
    }
    const factor = nanometresPerUnit(units, values, 'wavelength');
    wavelengths = factor === 1 ? values : values.map((w) => w * factor);
  }
  assertWavelengthsIncreasing(wavelengths, 'wavelength', 'band');
  return wavelengths;
}

export async function readTiffCube(arrayBuffer: ArrayBuffer, options: ReadTiffCubeOptions = {}): Promise<HyperCube> {
  const { fromArrayBuffer } = await import('geotiff');
  const tiff = await fromArrayBuffer(arrayBuffer);
  const image = await tiff.getImage(options.imageIndex ?? 0);
  const width = image.getWidth();
  const height = image.getHeight();
  const bands = image.getSamplesPerPixel();
  assertCubeWithinLimit(width, height, bands, options.maxBytes ?? DEFAULT_MAX_CUBE_BYTES);

  const wavelengths = await tiffWavelengths(image, bands, options.wavelengthsNm);

  const raster = await image.readRasters({ interleave: true });
  const count = width * height * bands;
  if (raster.length !== count) {
    throw new CubeFormatError('size', `TIFF raster holds ${raster.length} samples, expected ${width} x ${height} x ${bands}`);
  }
  const scale = options.reflectanceScaleFactor ?? 1;
  if (!(scale > 0)) throw new CubeFormatError('reflectance scale factor', `reflectance scale factor must be positive, got ${scale}`);
  const data = new Float32Array(count);
  for (let i = 0; i < count; i++) {
    const v = Number(raster[i]) / scale;
    if (!Number.isFinite(v)) {
      const pixel = Math.floor(i / bands);
      throw new CubeFormatError(
        'data',
        `the TIFF holds a non-finite value (${v}) at pixel x=${pixel % width}, y=${Math.floor(pixel / width)}, band ${i % bands}`,
      );
    }
    data[i] = v;
  }
  return { width, height, bands, wavelengths, data };
}
