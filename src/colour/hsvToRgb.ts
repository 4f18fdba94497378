// HSV → RGB, the inverse of rgbToHsv: used to show segmentation boxes and to build test colours.
import type { Vec3, Vec3Like } from './vec3';

/**
 * Writes [r, g, b] for (h, s, v) into out[offset..offset+2] and returns out. h in degrees (any
 * value; wrapped into [0, 360)), s and v in 0..1.
 */
export function hsvToRgbInto<T extends { [index: number]: number }>(
  h: number,
  s: number,
  v: number,
  out: T,
  offset = 0,
): T {
  let hh = h % 360;
  if (hh < 0) hh += 360;
  const sector = hh / 60;
  const i = Math.min(5, Math.floor(sector));
  const f = sector - i;
  const p = v * (1 - s);
  const q = v * (1 - s * f);
  const t = v * (1 - s * (1 - f));
  let r: number, g: number, b: number;
  switch (i) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  out[offset] = r;
  out[offset + 1] = g;
  out[offset + 2] = b;
  return out;
}

/** [h (deg), s, v] → [r, g, b] in 0..1. */
export function hsvToRgb(hsv: Vec3Like): Vec3 {
  return hsvToRgbInto(hsv[0], hsv[1], hsv[2], [0, 0, 0] as Vec3, 0);
}
