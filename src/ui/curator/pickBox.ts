// "Pick a colour": the HSV box of paper eq. 1 around one picked texel, with a tolerance per axis.
// Hue wraps through 0/360 (a box with hMin > hMax), so a picked red near 355° still catches 5°.
import { rgbToHsv } from '../../colour';
import type { HsvBox } from '../../segmentation';

export interface HsvTolerance {
  /** ± degrees of hue; 180 or more takes every hue. */
  hDeg: number;
  /** ± saturation (0..1). */
  s: number;
  /** ± value (0..1). */
  v: number;
}

export const DEFAULT_TOLERANCE: HsvTolerance = { hDeg: 15, s: 0.15, v: 0.2 };

const clamp01 = (x: number): number => (x < 0 ? 0 : x > 1 ? 1 : x);
/** Degrees into [0, 360). */
const wrapDeg = (h: number): number => ((h % 360) + 360) % 360;

/** The box around (hDeg, s, v) ± tolerance: saturation and value clamp to 0..1, hue wraps. */
export function boxAroundHsv(hDeg: number, s: number, v: number, tol: HsvTolerance): HsvBox {
  const sBox: [number, number] = [clamp01(s - tol.s), clamp01(s + tol.s)];
  const vBox: [number, number] = [clamp01(v - tol.v), clamp01(v + tol.v)];
  if (tol.hDeg >= 180) return { h: [0, 360], s: sBox, v: vBox };
  const lo = wrapDeg(hDeg - tol.hDeg);
  const hi = wrapDeg(hDeg + tol.hDeg);
  return { h: [lo, hi], s: sBox, v: vBox };
}

/** The HSV of atlas texel (x, y) of 8-bit RGBA bytes, exactly as the segmentation computes it. */
export function texelHsv(rgba: Uint8Array, width: number, x: number, y: number): [number, number, number] {
  const p = (y * width + x) * 4;
  const [h, s, v] = rgbToHsv([rgba[p] / 255, rgba[p + 1] / 255, rgba[p + 2] / 255]);
  return [h, s, v];
}

/** The atlas texel under a UV (glTF convention: (0, 0) is the image's top-left), clamped to the image. */
export function uvToTexel(u: number, v: number, width: number, height: number): { x: number; y: number } {
  const fu = u - Math.floor(u);
  const fv = v - Math.floor(v);
  return { x: Math.min(width - 1, Math.floor(fu * width)), y: Math.min(height - 1, Math.floor(fv * height)) };
}
