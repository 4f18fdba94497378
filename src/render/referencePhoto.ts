// Reference-photo evidence: the CIELAB statistics of the fugitive region in a dated photograph,
// after white-balancing the photo from its grey patch (when one is given), so a photo taken under
// warm tungsten and one under cool flash are compared as the same neutral-referred colours.
import { srgbToLinear, linearToSrgb } from '../colour';
import { polygonPixels } from '../spectral';
import { regionLabStats, type RegionLabStats } from './colourTransfer';

type Polygon = readonly (readonly [number, number])[];

/** Per-channel gains (linear sRGB) that make the patch's mean neutral, keeping its luminance. */
export function greyPatchGains(rgba: Uint8Array, width: number, height: number, patch: Polygon): [number, number, number] {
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
  const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  return [y / r, y / g, y / b];
}

export function photoRegionStats(
  rgba: Uint8Array,
  width: number,
  height: number,
  region: Polygon,
  greyPatch?: Polygon,
): RegionLabStats {
  const pixels = polygonPixels(width, height, region);
  if (pixels.length === 0) throw new Error('the region polygon covers no pixel of the photo');
  let balanced = rgba;
  if (greyPatch) {
    const [gr, gg, gb] = greyPatchGains(rgba, width, height, greyPatch);
    const lut = (gain: number) => {
      const t = new Uint8Array(256);
      for (let i = 0; i < 256; i++) t[i] = Math.round(255 * linearToSrgb(Math.min(1, srgbToLinear(i / 255) * gain)));
      return t;
    };
    const lr = lut(gr), lg = lut(gg), lb = lut(gb);
    balanced = new Uint8Array(rgba.length);
    for (const p of pixels) {
      balanced[p * 4] = lr[rgba[p * 4]];
      balanced[p * 4 + 1] = lg[rgba[p * 4 + 1]];
      balanced[p * 4 + 2] = lb[rgba[p * 4 + 2]];
      balanced[p * 4 + 3] = 255;
    }
  }
  const labels = new Uint8Array(width * height);
  for (const p of pixels) labels[p] = 1;
  return regionLabStats(balanced, labels, 1)[1];
}
