// Decoding images for the renderer: browser-decoded bitmaps for textures (fast, off the main
// thread), and exact RGBA bytes (fast-png) where the pixels themselves are data.
import { decode } from 'fast-png';
import type { DecodedImage } from './material';
import { virtualFile } from './virtualFiles';

/** The bytes at a URL: a dropped file's (see virtualFiles), or fetched from our origin. */
export async function fetchBytes(url: string): Promise<Uint8Array> {
  const dropped = virtualFile(url);
  if (dropped) return new Uint8Array(await dropped.arrayBuffer());
  const response = await fetch(url);
  if (!response.ok) throw new Error(`HTTP ${response.status} ${response.statusText}`);
  return new Uint8Array(await response.arrayBuffer());
}

/** A decoded PNG as fast-png gives it: 8- or 16-bit, 1-4 channels. Throws a plain reason. */
export function decodePng(bytes: Uint8Array): DecodedImage {
  let png;
  try {
    png = decode(bytes);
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
  const blob = new Blob([bytes as BlobPart], { type });
  try {
    return await createImageBitmap(blob, { premultiplyAlpha: 'none', colorSpaceConversion: 'none', imageOrientation: 'from-image' });
  } catch {
    throw new Error('the image could not be decoded');
  }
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
