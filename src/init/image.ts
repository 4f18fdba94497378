// What init needs of an image decoder, and the signature check both decoders share: the CLI decodes
// with fast-png and sharp (tools/init/decodeImage.ts), the browser with fast-png and createImageBitmap
// (src/workers/initImages.ts); the core only calls the function it is given.
import { decode } from 'fast-png';

export interface Rgba8Image {
  width: number;
  height: number;
  data: Uint8Array;
}

/** Decodes a PNG, JPEG or WebP to sRGB8 RGBA (not premultiplied); throws an InitError naming `name`. */
export type DecodeImage = (bytes: Uint8Array, name: string) => Promise<Rgba8Image>;

export type ImageSignature = 'png' | 'jpeg' | 'webp' | 'unknown';

export function imageSignature(b: Uint8Array): ImageSignature {
  if (b.length >= 8 && b[0] === 0x89 && b[1] === 0x50 && b[2] === 0x4e && b[3] === 0x47) return 'png';
  if (b.length >= 3 && b[0] === 0xff && b[1] === 0xd8 && b[2] === 0xff) return 'jpeg';
  if (b.length >= 12 && b[0] === 0x52 && b[1] === 0x49 && b[2] === 0x46 && b[3] === 0x46 && b[8] === 0x57 && b[9] === 0x45 && b[10] === 0x42 && b[11] === 0x50) return 'webp';
  return 'unknown';
}

/** RGBA8 of an 8-bit PNG (fast-png), whatever its channel count: grey copied to R, G and B, a missing alpha 255; null for 16-bit. */
export function rgba8OfPng(png: ReturnType<typeof decode>): Uint8Array | null {
  if (png.depth !== 8) return null;
  const n = png.width * png.height;
  const src = png.data as Uint8Array;
  if (png.channels === 4) return src;
  const out = new Uint8Array(n * 4);
  for (let i = 0; i < n; i++) {
    const s = i * png.channels;
    if (png.channels >= 3) {
      out[i * 4] = src[s];
      out[i * 4 + 1] = src[s + 1];
      out[i * 4 + 2] = src[s + 2];
      out[i * 4 + 3] = 255;
    } else {
      out[i * 4] = out[i * 4 + 1] = out[i * 4 + 2] = src[s];
      out[i * 4 + 3] = png.channels === 2 ? src[s + 1] : 255;
    }
  }
  return out;
}

/**
 * A PNG to RGBA8 with fast-png, in the CLI and the browser alike, so a PNG texture gives the same
 * bytes in both (a canvas would premultiply alpha and may colour-manage). 16-bit keeps the high byte.
 */
export function decodePngRgba8(bytes: Uint8Array): Rgba8Image {
  const png = decode(bytes);
  let data = rgba8OfPng(png);
  if (!data) {
    const src = png.data as Uint16Array;
    const n = png.width * png.height;
    const c = png.channels;
    data = new Uint8Array(n * 4);
    for (let i = 0; i < n; i++) {
      const g = src[i * c] >> 8;
      data[4 * i] = g;
      data[4 * i + 1] = c >= 3 ? src[i * c + 1] >> 8 : g;
      data[4 * i + 2] = c >= 3 ? src[i * c + 2] >> 8 : g;
      data[4 * i + 3] = c === 4 ? src[i * c + 3] >> 8 : c === 2 ? src[i * c + 1] >> 8 : 255;
    }
  }
  return { width: png.width, height: png.height, data };
}

export function unknownImageMessage(kind: ImageSignature): string {
  return `is not a PNG, JPEG or WebP image (its first bytes say ${kind}); KTX2/Basis textures are not read by init`;
}
