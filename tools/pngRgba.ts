// RGBA8 bytes of a decoded PNG (fast-png), whatever its channel count: grey is copied to R, G and B,
// a missing alpha is 255. The tools' one conversion (the app has src/render/imagePixels.ts).
import type { decode } from 'fast-png';

/** RGBA8 of an 8-bit PNG; null for 16-bit (the caller says why that will not do). */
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
