// Decoding images for the renderer: browser-decoded bitmaps for textures (fast, off the main
// thread), and exact RGBA bytes (readPng) where the pixels themselves are data.
import { readPng } from '../segmentation';
import { runJob } from '../workers/client';
import { checkImageFile, pngDecodedBytes, checkBudget } from '../dataset';
import { activeBudget } from './budgetState';
import type { DecodedImage } from './material';
import { virtualFile } from './virtualFiles';
import type { FloatImageJob, FloatImageResult } from './floatImage.worker';

/** The bytes at a URL: a dropped file's (see virtualFiles), or fetched from our origin. */
export async function fetchBytes(url: string): Promise<Uint8Array> {
  const dropped = virtualFile(url); // throws for a dropped-folder URL it does not hold: never fetched
  if (dropped) return new Uint8Array(await dropped.arrayBuffer());
  const response = await fetch(url);
  if (!response.ok) throw new Error(`HTTP ${response.status} ${response.statusText}`);
  return new Uint8Array(await response.arrayBuffer());
}

/**
 * A decoded PNG: 8- or 16-bit, 1-4 channels, exact. Native bounded inflate (readPng): fast-png's
 * JavaScript inflate cost about 1 s of every demo object's load for its mockup maps. Throws a plain reason.
 */
export async function decodePng(bytes: Uint8Array): Promise<DecodedImage> {
  // The header is checked first: no decoder allocates whatever IHDR declares.
  checkImageFile(bytes, activeBudget(), 'the PNG');
  checkBudget(activeBudget(), 'maxDecompressedBytes', pngDecodedBytes(bytes), 'the PNG decoded');
  let png;
  try {
    png = await readPng(bytes);
  } catch (e) {
    throw new Error(`not a readable PNG (${(e as Error).message})`);
  }
  if (png.depth !== 8 && png.depth !== 16) throw new Error(`${png.depth}-bit PNGs are not supported`);
  return { width: png.width, height: png.height, channels: png.channels, data: png.data as Uint8Array | Uint16Array };
}

/** The image as RGBA 8-bit (grey expands, alpha 255 where absent, 16-bit takes the high byte). */
export function toRgba8(image: DecodedImage): Uint8Array {
  const n = image.width * image.height;
  const ch = image.channels;
  const shift = image.data instanceof Uint16Array ? 8 : 0;
  if (ch === 4 && shift === 0) return image.data as Uint8Array;
  const out = new Uint8Array(n * 4);
  const d = image.data;
  for (let i = 0; i < n; i++) {
    const s = i * ch;
    const o = i * 4;
    if (ch >= 3) {
      out[o] = d[s] >> shift;
      out[o + 1] = d[s + 1] >> shift;
      out[o + 2] = d[s + 2] >> shift;
    } else {
      out[o] = out[o + 1] = out[o + 2] = d[s] >> shift;
    }
    out[o + 3] = ch === 4 || ch === 2 ? d[s + ch - 1] >> shift : 255;
  }
  return out;
}

/** The browser's own decoder, without colour conversion or premultiplication (data stays data). */
export async function decodeBitmap(bytes: Uint8Array, type = 'image/png'): Promise<ImageBitmap> {
  // The browser decodes whatever size the header declares (a 30000² PNG of 873 kB took 15 GB).
  checkImageFile(bytes, activeBudget(), 'the image');
  const blob = new Blob([bytes as BlobPart], { type });
  try {
    return await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none', imageOrientation: 'from-image' });
  } catch {
    throw new Error('the image could not be decoded');
  }
}

/**
 * A colour image (the atlas) as a bitmap: PNG, JPEG and WebP by the browser's decoder; OpenEXR and
 * Radiance HDR through decodeImage as a colour map (linear floats clamped to 0..1, sRGB-encoded), the
 * same decoder the CLI's bake runs (tools/atlasImage.ts), so both segment the same colours.
 */
export async function decodeColourBitmap(bytes: Uint8Array, name: string): Promise<ImageBitmap> {
  const kind = imageKind(bytes, name);
  if (kind !== 'exr' && kind !== 'hdr') return decodeBitmap(bytes, `image/${kind}`);
  const image = await decodeImage(bytes, name, true);
  const rgba = image.data as Uint8Array;
  const pixels = new ImageData(new Uint8ClampedArray(rgba.buffer as ArrayBuffer, rgba.byteOffset, rgba.byteLength), image.width, image.height);
  return createImageBitmap(pixels, { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
}

/** RGBA bytes of a bitmap (for statistics; the caller drops them once measured). */
export function bitmapRgba(bitmap: ImageBitmap): Uint8Array {
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d', { willReadFrequently: true });
  if (!ctx) throw new Error('no 2D canvas to read the image');
  ctx.drawImage(bitmap, 0, 0);
  const data = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
  return new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
}

export type ImageKind = 'png' | 'jpeg' | 'webp' | 'exr' | 'hdr';

/** The image format, from the file's signature (the name's extension only breaks ties). */
export function imageKind(bytes: Uint8Array, name: string): ImageKind {
  const b = bytes;
  if (b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) return 'png';
  if (b[0] === 0xff && b[1] === 0xd8 && b[2] === 0xff) return 'jpeg';
  if (b[0] === 0x52 && b[1] === 0x49 && b[2] === 0x46 && b[3] === 0x46 && b[8] === 0x57 && b[9] === 0x45 && b[10] === 0x42 && b[11] === 0x50) return 'webp';
  if (b[0] === 0x76 && b[1] === 0x2f && b[2] === 0x31 && b[3] === 0x01) return 'exr';
  if (b[0] === 0x23 && b[1] === 0x3f) return 'hdr'; // "#?RADIANCE" / "#?RGBE"
  const ext = name.toLowerCase().split('.').pop();
  throw new Error(`is not a PNG, JPEG, WebP, OpenEXR or Radiance HDR image${ext ? ` (its name ends in .${ext})` : ''}`);
}

/**
 * Any map image as 8-bit pixels for packing. PNG through fast-png (exact, 16-bit kept), JPEG and
 * WebP through the browser's decoder, OpenEXR and Radiance HDR through three.js's loaders in a worker with a timeout — their
 * linear floats are clamped to 0..1 and stored sRGB-encoded when `srgbStorage` (the map's texture
 * is decoded as sRGB by the GPU), linearly otherwise.
 */
export async function decodeImage(bytes: Uint8Array, name: string, srgbStorage: boolean): Promise<DecodedImage> {
  const kind = imageKind(bytes, name);
  // Every format's header is read in full before a decoder sees it: size against the budget, and
  // an OpenEXR header that ends inside the file (three.js's parser loops forever on one that does not).
  checkImageFile(bytes, activeBudget(), name);
  if (kind === 'png') return decodePng(bytes);
  if (kind === 'jpeg' || kind === 'webp') {
    const bitmap = await decodeBitmap(bytes, kind === 'jpeg' ? 'image/jpeg' : 'image/webp');
    try {
      return { width: bitmap.width, height: bitmap.height, channels: 4, data: bitmapRgba(bitmap) };
    } finally {
      bitmap.close();
    }
  }
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  // three.js's float parsers run in a worker the page terminates after FLOAT_DECODE_TIMEOUT_MS:
  // a parser bug the header checks did not foresee costs a refusal, never a frozen page.
  const job = runJob<FloatImageJob, FloatImageResult>(
    () => new Worker(new URL('./floatImage.worker.ts', import.meta.url), { type: 'module' }),
    { kind, bytes: buffer, srgbStorage },
    [buffer],
  );
  let timer: ReturnType<typeof setTimeout> | undefined;
  const timeout = new Promise<never>((_, fail) => {
    timer = setTimeout(() => {
      job.cancel();
      fail(new Error(`took over ${FLOAT_DECODE_TIMEOUT_MS / 1000} s to decode as ${kind === 'exr' ? 'OpenEXR' : 'Radiance HDR'}; refused`));
    }, FLOAT_DECODE_TIMEOUT_MS);
  });
  try {
    const { width, height, data } = await Promise.race([job.promise, timeout]);
    return { width, height, channels: 4, data };
  } finally {
    clearTimeout(timer);
  }
}

/** How long an OpenEXR or Radiance HDR map may take to decode (in its worker) before it is refused. */
export const FLOAT_DECODE_TIMEOUT_MS = 10_000;
