// The segmentation atlas on disk, encoding `label-ids` (docs/object-format.md): an 8-bit greyscale
// PNG in atlas UV space where texel value 0 = not fugitive and value i (1-based) = regions[i-1].
// Decoding also accepts RGB(A) or grey+alpha files whose colour channels are equal (editors often
// save greyscale that way); anything else is refused with a reason.
import { convertIndexedToRgb, decode, encode, hasPngSignature, type DecodedPng } from 'fast-png';
import { readPng, type PngImage } from './pngRead';

export type SegmentationPngProblem = 'not-png' | 'corrupt' | 'bit-depth' | 'channels' | 'not-grey' | 'size';

export class SegmentationPngError extends Error {
  readonly problem: SegmentationPngProblem;
  constructor(problem: SegmentationPngProblem, message: string) {
    super(`segmentation PNG: ${message}`);
    this.name = 'SegmentationPngError';
    this.problem = problem;
  }
}

/**
 * Encodes a label image (`label-ids`: 0 = not fugitive, i = regions[i-1]) as an 8-bit greyscale PNG.
 */
export function encodeSegmentationPng(labels: Uint8Array, width: number, height: number): Uint8Array {
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) {
    throw new SegmentationPngError('size', `size must be positive integers, got ${width} x ${height}`);
  }
  if (labels.length !== width * height) {
    throw new SegmentationPngError('size', `${labels.length} labels do not fill ${width} x ${height}`);
  }
  return encode({ width, height, data: labels, depth: 8, channels: 1 });
}

/**
 * Decodes a `label-ids` segmentation PNG into one byte per texel (0 = not fugitive, i = regions[i-1]).
 * Accepts 8-bit grey, grey+alpha (alpha ignored), RGB or RGBA with R = G = B (alpha ignored) and
 * palette images whose used colours are grey. Throws `SegmentationPngError` naming the problem.
 */
export function decodeSegmentationPng(bytes: Uint8Array): { labels: Uint8Array; width: number; height: number } {
  if (!hasPngSignature(bytes)) throw new SegmentationPngError('not-png', 'the data does not start with the PNG signature');
  let png;
  try {
    png = decode(bytes);
  } catch (e) {
    throw new SegmentationPngError('corrupt', `the PNG could not be decoded (${(e as Error).message})`);
  }
  return labelsOf(png as PngImage);
}

/**
 * The same as decodeSegmentationPng, with the platform's native, bounded inflate (readPng): the
 * app's loader uses it (a 2048² label image inflated in JavaScript cost about 0.4 s of every load).
 */
export async function readSegmentationPng(bytes: Uint8Array): Promise<{ labels: Uint8Array; width: number; height: number }> {
  if (!hasPngSignature(bytes)) throw new SegmentationPngError('not-png', 'the data does not start with the PNG signature');
  let png;
  try {
    png = await readPng(bytes);
  } catch (e) {
    throw new SegmentationPngError('corrupt', `the PNG could not be decoded (${(e as Error).message})`);
  }
  return labelsOf(png);
}

function labelsOf(png: PngImage): { labels: Uint8Array; width: number; height: number } {
  const { width, height } = png;
  const n = width * height;
  let data = png.data;
  let channels = png.channels;
  if (png.palette) {
    data = convertIndexedToRgb({ ...png, text: {} } as DecodedPng);
    channels = n > 0 ? data.length / n : 3;
  } else if (png.depth !== 8) {
    throw new SegmentationPngError('bit-depth', `bit depth ${png.depth}, label ids need 8 bits per channel`);
  }
  if (channels < 1 || channels > 4 || !Number.isInteger(channels)) {
    throw new SegmentationPngError('channels', `${channels} channels, expected grey, grey+alpha, RGB or RGBA`);
  }
  const labels = new Uint8Array(n);
  if (channels <= 2) {
    for (let i = 0, p = 0; i < n; i++, p += channels) labels[i] = data[p];
    return { labels, width, height };
  }
  for (let i = 0, p = 0; i < n; i++, p += channels) {
    const r = data[p];
    if (data[p + 1] !== r || data[p + 2] !== r) {
      const x = i % width;
      const y = (i - x) / width;
      throw new SegmentationPngError(
        'not-grey',
        `texel (${x}, ${y}) is RGB (${r}, ${data[p + 1]}, ${data[p + 2]}); label ids must be grey (R = G = B)`,
      );
    }
    labels[i] = r;
  }
  return { labels, width, height };
}
