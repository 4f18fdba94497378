// Streams a multi-band TIFF (strips or tiles, chunky or planar) as blocks of lines through
// geotiff.js reading a Blob (a browser File, or Node's fs.openAsBlob), so only the strips or tiles
// of the block in hand are fetched and decoded. A compressed TIFF may inflate without bound, so
// only an uncompressed one whose strip/tile sizes add up streams past the whole-cube limit.
import { CubeFormatError } from '../cubeFormatError';
import { assertCubeWithinLimit, DEFAULT_MAX_CUBE_BYTES } from '../readEnvi';
import { tiffWavelengths } from '../readTiffCube';
import type { ByteSource } from './byteSource';
import { checkWindow, linesPerBlockFor, type CubeTile, type CubeWindow, type StreamOptions } from './streamEnvi';

export interface StreamTiffOptions extends StreamOptions {
  reflectanceScaleFactor?: number;
  imageIndex?: number;
  /** A compressed TIFF is still refused when its decoded Float32 cube exceeds this. */
  maxCubeBytes?: number;
}

export interface TiffStream {
  width: number;
  height: number;
  bands: number;
  wavelengths: Float64Array;
  window: CubeWindow;
  linesPerBlock: number;
  tiles(): AsyncGenerator<CubeTile>;
}

/**
 * An uncompressed TIFF is honest when every strip or tile holds at least the bytes its rows need
 * and lies inside the file: then decoding can never produce more than the file holds.
 */
async function checkUncompressedLayout(image: import('geotiff').GeoTIFFImage, fileSize: number): Promise<void> {
  const fd = image.fileDirectory;
  const tiled = image.isTiled;
  const offsets = (await fd.loadValue(tiled ? 'TileOffsets' : 'StripOffsets')) as ArrayLike<number | bigint>;
  const counts = (await fd.loadValue(tiled ? 'TileByteCounts' : 'StripByteCounts')) as ArrayLike<number | bigint>;
  const width = image.getWidth();
  const height = image.getHeight();
  const tileWidth = image.getTileWidth();
  const tileHeight = image.getTileHeight();
  const planar = image.planarConfiguration === 2;
  const bytesPerPixel = planar ? image.getSampleByteSize(0) : image.getBytesPerPixel();
  const across = Math.ceil(width / tileWidth);
  const down = Math.ceil(height / tileHeight);
  const perPlane = across * down;
  const expectedBlocks = perPlane * (planar ? image.getSamplesPerPixel() : 1);
  if (offsets.length !== expectedBlocks || counts.length !== expectedBlocks) {
    throw new CubeFormatError('size', `TIFF lists ${counts.length} ${tiled ? 'tiles' : 'strips'}, expected ${expectedBlocks} for ${width} x ${height}`);
  }
  for (let i = 0; i < expectedBlocks; i++) {
    const row = Math.floor((i % perPlane) / across);
    // A tile is always full size; the last strip may hold only the rows left.
    const rows = tiled ? tileHeight : Math.min(tileHeight, height - row * tileHeight);
    const need = tileWidth * rows * bytesPerPixel;
    const offset = Number(offsets[i]);
    const count = Number(counts[i]);
    if (count < need || offset + count > fileSize) {
      throw new CubeFormatError('size', `TIFF ${tiled ? 'tile' : 'strip'} ${i} says ${count} bytes at ${offset}, but needs ${need} inside the ${fileSize}-byte file`);
    }
  }
}

/** geotiff.js's source interface over a ByteSource (its reads past the end are clipped, as for a file). */
function geotiffSource(source: ByteSource): unknown {
  return {
    fileSize: source.size,
    async fetch(slices: { offset: number; length: number }[]): Promise<ArrayBuffer[]> {
      return Promise.all(slices.map(async ({ offset, length }) => {
        const n = Math.max(0, Math.min(length, source.size - offset));
        return (await source.read(offset, n)).buffer as ArrayBuffer;
      }));
    },
    async close(): Promise<void> {},
  };
}

export async function openTiff(source: ByteSource, options: StreamTiffOptions = {}): Promise<TiffStream> {
  const { GeoTIFF } = await import('geotiff');
  const tiff = await GeoTIFF.fromSource(geotiffSource(source) as Parameters<typeof GeoTIFF.fromSource>[0]);
  const image = await tiff.getImage(options.imageIndex ?? 0);
  const width = image.getWidth();
  const height = image.getHeight();
  const bands = image.getSamplesPerPixel();
  const maxCube = options.maxCubeBytes ?? DEFAULT_MAX_CUBE_BYTES;
  const compression = Number(image.fileDirectory.getValue('Compression') ?? 1);
  if (compression !== 1) {
    // No size check can bound an inflated strip, so the whole-cube limit stands for it.
    assertCubeWithinLimit(width, height, bands, maxCube);
  } else if (width * height * bands * 4 > maxCube) {
    await checkUncompressedLayout(image, source.size);
    // geotiff decodes whole strips or tiles: one row of them must fit the limit too.
    const rowBytes = width * image.getTileHeight() * bands * 4;
    if (rowBytes > maxCube) throw new CubeFormatError('size', `one row of TIFF ${image.isTiled ? 'tiles' : 'strips'} (${image.getTileHeight()} lines) needs ${rowBytes} bytes as Float32, over the limit of ${maxCube} bytes; write it in smaller strips or tiles`);
  }
  const wavelengths = await tiffWavelengths(image, bands, options.wavelengthsNm);
  const win = options.window ?? { x0: 0, y0: 0, width, height };
  checkWindow(win, width, height);
  // Blocks on the file's own strip/tile rows, so no strip is decoded twice (an odd linesPerBlock still works, slower).
  const fileRows = image.getTileHeight();
  const planned = linesPerBlockFor(win.width, bands, options);
  const linesPerBlock = options.linesPerBlock !== undefined ? planned : Math.max(fileRows, planned - (planned % fileRows));
  const scale = options.reflectanceScaleFactor ?? 1;
  if (!(scale > 0)) throw new CubeFormatError('reflectance scale factor', `reflectance scale factor must be positive, got ${scale}`);

  async function* tiles(): AsyncGenerator<CubeTile> {
    const { x0, width: w } = win;
    for (let y = win.y0; y < win.y0 + win.height; y += linesPerBlock) {
      const lines = Math.min(linesPerBlock, win.y0 + win.height - y);
      const raster = await image.readRasters({ window: [x0, y, x0 + w, y + lines], interleave: true });
      const count = w * lines * bands;
      if (raster.length !== count) throw new CubeFormatError('size', `TIFF block at line ${y} holds ${raster.length} samples, expected ${w} x ${lines} x ${bands}`);
      const data = new Float32Array(count);
      // Same arithmetic as readTiffCube (Number(v) / scale, rounded to Float32): bit-identical.
      for (let i = 0; i < count; i++) {
        const v = Number(raster[i]) / scale;
        if (!Number.isFinite(v)) {
          const pixel = Math.floor(i / bands);
          throw new CubeFormatError('data', `the TIFF holds a non-finite value (${v}) at pixel x=${x0 + (pixel % w)}, y=${y + Math.floor(pixel / w)}, band ${i % bands}`);
        }
        data[i] = v;
      }
      yield { x0, y0: y, cube: { width: w, height: lines, bands, wavelengths, data } };
    }
  }
  return { width, height, bands, wavelengths, window: win, linesPerBlock, tiles };
}
