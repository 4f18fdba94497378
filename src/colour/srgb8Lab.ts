// Convenience conversions between 8-bit sRGB triplets and CIELAB under D65 (the sRGB white),
// for region colour statistics and CIEDE2000 on photographs and texture atlases.
import { WHITE_D65_XYZ } from './constants';
import { labToXyz } from './labToXyz';
import { linearSrgbToXyz, xyzToLinearSrgb } from './srgbMatrix';
import { linearToSrgb, srgbToLinear } from './srgbTransfer';
import { xyzToLab } from './xyzToLab';
import type { Vec3, Vec3Like } from './vec3';

/**
 * [r, g, b] in 0..255 (sRGB-encoded) → [L*, a*, b*] relative to WHITE_D65_XYZ. Non-integer input
 * is accepted. Note sRGB white (255, 255, 255) comes out at L* = 100, |a*|, |b*| < 0.01, because the
 * standard's 4-decimal matrix sums to a white a hair off the xy (0.3127, 0.3290) D65 white.
 */
export function srgb8ToLab(rgb: Vec3Like): Vec3 {
  const linear: Vec3 = [srgbToLinear(rgb[0] / 255), srgbToLinear(rgb[1] / 255), srgbToLinear(rgb[2] / 255)];
  return xyzToLab(linearSrgbToXyz(linear), WHITE_D65_XYZ);
}

/** [L*, a*, b*] (D65) → [r, g, b] integers in 0..255, clipped to the sRGB gamut then rounded. */
export function labToSrgb8(lab: Vec3Like): Vec3 {
  const linear = xyzToLinearSrgb(labToXyz(lab, WHITE_D65_XYZ));
  const out: Vec3 = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    const encoded = linearToSrgb(Math.min(1, Math.max(0, linear[c])));
    out[c] = Math.round(encoded * 255);
  }
  return out;
}
