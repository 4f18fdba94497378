// The sRGB transfer curve (IEC 61966-2-1), per number and unclipped. Negative inputs are mirrored
// (f(-v) = -f(v)) so out-of-gamut values survive a round trip instead of turning into NaN.

/** Linear-light value → sRGB-encoded value. */
export function linearToSrgb(linear: number): number {
  const a = Math.abs(linear);
  const encoded = a <= 0.0031308 ? 12.92 * a : 1.055 * Math.pow(a, 1 / 2.4) - 0.055;
  return linear < 0 ? -encoded : encoded;
}

/** sRGB-encoded value → linear-light value. */
export function srgbToLinear(encoded: number): number {
  const a = Math.abs(encoded);
  const linear = a <= 0.04045 ? a / 12.92 : Math.pow((a + 0.055) / 1.055, 2.4);
  return encoded < 0 ? -linear : linear;
}
