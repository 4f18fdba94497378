// Applies a linear-sRGB 3x3 matrix (the atlas white balance) to 8-bit sRGB pixels on the CPU, so
// statistics measured here match what the shader shows after its own `atlasWhiteBalance`.
import { linearToSrgb, srgbToLinear } from '../colour';

const DECODE = new Float32Array(256);
for (let i = 0; i < 256; i++) DECODE[i] = srgbToLinear(i / 255);
// 4096-step encode table over linear 0..1: finer than 8-bit output needs.
const ENCODE_STEPS = 4096;
const ENCODE = new Uint8Array(ENCODE_STEPS + 1);
for (let i = 0; i <= ENCODE_STEPS; i++) ENCODE[i] = Math.round(255 * linearToSrgb(i / ENCODE_STEPS));

/** `m` in three.js Matrix3.elements order (column-major). Returns a new RGBA buffer. */
export function applyMatrix3ToRgba8(rgba: Uint8Array, m: ArrayLike<number>): Uint8Array {
  const out = new Uint8Array(rgba.length);
  const enc = (v: number): number => ENCODE[Math.round(Math.min(1, Math.max(0, v)) * ENCODE_STEPS)];
  for (let i = 0; i < rgba.length; i += 4) {
    const r = DECODE[rgba[i]], g = DECODE[rgba[i + 1]], b = DECODE[rgba[i + 2]];
    out[i] = enc(m[0] * r + m[3] * g + m[6] * b);
    out[i + 1] = enc(m[1] * r + m[4] * g + m[7] * b);
    out[i + 2] = enc(m[2] * r + m[5] * g + m[8] * b);
    out[i + 3] = rgba[i + 3];
  }
  return out;
}
