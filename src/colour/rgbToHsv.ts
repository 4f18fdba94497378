// RGB → HSV for segmentation rules (paper eq. 1). rgbToHsvInto is the allocation-free kernel the
// per-texel loops call; rgbToHsv wraps the same code, so both give bit-identical results.
import type { Vec3, Vec3Like } from './vec3';

/**
 * Writes [h, s, v] of (r, g, b) into out[offset..offset+2] and returns out. r, g, b, s, v in 0..1,
 * h in degrees [0, 360). Grey (max == min) gives h = 0, s = 0; black gives s = 0.
 */
export function rgbToHsvInto<T extends { [index: number]: number }>(
  r: number,
  g: number,
  b: number,
  out: T,
  offset = 0,
): T {
  const max = r > g ? (r > b ? r : b) : g > b ? g : b;
  const min = r < g ? (r < b ? r : b) : g < b ? g : b;
  const delta = max - min;
  let h = 0;
  if (delta > 0) {
    if (max === r) {
      h = (g - b) / delta;
      if (h < 0) h += 6;
    } else if (max === g) {
      h = (b - r) / delta + 2;
    } else {
      h = (r - g) / delta + 4;
    }
    h *= 60;
    // (g - b) / delta can be a tiny negative whose +6 rounds to exactly 6.
    if (h >= 360) h -= 360;
  }
  out[offset] = h;
  out[offset + 1] = max > 0 ? delta / max : 0;
  out[offset + 2] = max;
  return out;
}

/** [r, g, b] in 0..1 → [h (deg, [0, 360)), s, v]. */
export function rgbToHsv(rgb: Vec3Like): Vec3 {
  return rgbToHsvInto(rgb[0], rgb[1], rgb[2], [0, 0, 0] as Vec3, 0);
}
