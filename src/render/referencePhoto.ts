// Reference-photo evidence: the CIELAB statistics of the fugitive region in a dated photograph,
// after white-balancing the photo from its grey patch (or else from its stated capture light), so a
// photo taken under warm tungsten and one under cool flash are compared as the same neutral-referred
// colours; with a grey card the exposure is normalised too, from the card's known reflectance.
import { srgbToLinear, linearToSrgb, type Vec3Like } from '../colour';
import { polygonPixels } from '../spectral';
import { regionLabStats, type RegionLabStats } from './colourTransfer';
import { whiteBalanceLinearSrgb } from './material/whiteBalance';

type Polygon = readonly (readonly [number, number])[];

/** A grey card's reflectance when object.json states none: the photographic 18 % grey. */
export const DEFAULT_GREY_CARD_REFLECTANCE = 0.18;

/**
 * Per-channel gains (linear sRGB) that make the patch's mean neutral. With `reflectance` (0..1] the
 * patch is also brought to that luminance (exposure normalised: an archive print's exposure is the
 * photographer's choice, the card's reflectance is known); without it the patch keeps its luminance.
 */
export function greyPatchGains(rgba: Uint8Array, width: number, height: number, patch: Polygon, reflectance?: number): [number, number, number] {
  const pixels = polygonPixels(width, height, patch);
  if (pixels.length === 0) throw new Error('the grey patch polygon covers no pixel of the photo');
  let r = 0, g = 0, b = 0;
  for (const p of pixels) {
    r += srgbToLinear(rgba[p * 4] / 255);
    g += srgbToLinear(rgba[p * 4 + 1] / 255);
    b += srgbToLinear(rgba[p * 4 + 2] / 255);
  }
  r /= pixels.length; g /= pixels.length; b /= pixels.length;
  if (r <= 0 || g <= 0 || b <= 0) throw new Error('the grey patch is black in a channel, so it cannot balance the photo');
  if (reflectance !== undefined && !(reflectance > 0 && reflectance <= 1)) throw new RangeError(`greyCardReflectance must be in (0, 1], got ${reflectance}`);
  const y = reflectance ?? 0.2126 * r + 0.7152 * g + 0.0722 * b;
  return [y / r, y / g, y / b];
}

export interface PhotoBalance {
  /** The grey card's known reflectance (default 18 %): the card is brought to this luminance. */
  greyCardReflectance?: number;
  /** The photo's stated capture light (white XYZ), used where there is no grey patch. */
  captureWhiteXyz?: Vec3Like;
}

export function photoRegionStats(
  rgba: Uint8Array,
  width: number,
  height: number,
  region: Polygon,
  greyPatch?: Polygon,
  balance: PhotoBalance = {},
): RegionLabStats {
  const pixels = polygonPixels(width, height, region);
  if (pixels.length === 0) throw new Error('the region polygon covers no pixel of the photo');
  let balanced = rgba;
  // m: row-major linear-sRGB matrix applied to the region's pixels (diagonal for the grey card).
  let m: number[] | null = null;
  if (greyPatch) {
    const [gr, gg, gb] = greyPatchGains(rgba, width, height, greyPatch, balance.greyCardReflectance ?? DEFAULT_GREY_CARD_REFLECTANCE);
    m = [gr, 0, 0, 0, gg, 0, 0, 0, gb];
  } else if (balance.captureWhiteXyz) {
    m = whiteBalanceLinearSrgb(balance.captureWhiteXyz);
  }
  if (m) {
    // 256-entry decode table and a 4096-step encode table: no per-pixel transfer-curve evaluation.
    const decode = new Float64Array(256);
    for (let i = 0; i < 256; i++) decode[i] = srgbToLinear(i / 255);
    const encode = new Uint8Array(4097);
    for (let i = 0; i <= 4096; i++) encode[i] = Math.round(255 * linearToSrgb(i / 4096));
    const enc = (v: number): number => encode[Math.round(Math.min(1, Math.max(0, v)) * 4096)];
    balanced = new Uint8Array(rgba.length);
    for (const p of pixels) {
      const o = p * 4;
      const r = decode[rgba[o]], g = decode[rgba[o + 1]], b = decode[rgba[o + 2]];
      balanced[o] = enc(m[0] * r + m[1] * g + m[2] * b);
      balanced[o + 1] = enc(m[3] * r + m[4] * g + m[5] * b);
      balanced[o + 2] = enc(m[6] * r + m[7] * g + m[8] * b);
      balanced[o + 3] = 255;
    }
  }
  const labels = new Uint8Array(width * height);
  for (const p of pixels) labels[p] = 1;
  return regionLabStats(balanced, labels, 1)[1];
}
