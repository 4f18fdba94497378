// Issue 14, item 5: a reference photo is white-balanced by its grey card and its exposure normalised
// from the card's known reflectance (default 18 %), or balanced from its stated capture light. The
// photos are synthesised here with a known cast and exposure, so the true region colour is known.
import { describe, expect, it } from 'vitest';
import { deltaE2000, linearSrgbToXyz, linearToSrgb, mat3Invert, xyzToLab, type Mat3 } from '../../../src/colour';
import { photoRegionStats, DEFAULT_GREY_CARD_REFLECTANCE } from '../../../src/render/referencePhoto';
import { captureWhiteXyz, whiteBalanceLinearSrgb } from '../../../src/render/material/whiteBalance';

const W = 64, H = 32;
const card: [number, number][] = [[2, 2], [28, 2], [28, 29], [2, 29]];
const region: [number, number][] = [[34, 2], [61, 2], [61, 29], [34, 29]];
// A dye's D65-referred linear sRGB (a muted turquoise) and the photo's true colour in CIELAB.
const TRUE_RGB = [0.08, 0.32, 0.3];
const trueLab = xyzToLab(linearSrgbToXyz(TRUE_RGB));

/** A photo whose card (reflectance `cardR`) and region are both seen through `camera` (linear 3x3, row-major). */
function photo(camera: readonly number[], cardR: number): Uint8Array {
  const px = new Uint8Array(W * H * 4);
  const put = (x: number, y: number, rgb: readonly number[]) => {
    const o = (y * W + x) * 4;
    for (let c = 0; c < 3; c++) {
      const v = camera[c * 3] * rgb[0] + camera[c * 3 + 1] * rgb[1] + camera[c * 3 + 2] * rgb[2];
      px[o + c] = Math.round(255 * linearToSrgb(Math.min(1, Math.max(0, v))));
    }
    px[o + 3] = 255;
  };
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) put(x, y, x < 32 ? [cardR, cardR, cardR] : TRUE_RGB);
  return px;
}

const labOf = (s: { meanLab: ArrayLike<number> }) => Array.from(s.meanLab);

describe('reference photos: grey card and stated light', () => {
  it('a warm, under-exposed photo with an 18 % card gives the region its true colour (before: the archive exposure kept)', () => {
    // Tungsten-like cast and 0.55 exposure: per-channel gains on linear values.
    const exposure = 0.55;
    const cast = [1.35 * exposure, 1.0 * exposure, 0.58 * exposure];
    const img = photo([cast[0], 0, 0, 0, cast[1], 0, 0, 0, cast[2]], DEFAULT_GREY_CARD_REFLECTANCE);
    const after = labOf(photoRegionStats(img, W, H, region, card));
    const raw = labOf(photoRegionStats(img, W, H, region));
    console.log(`grey-card photo: true L*a*b* ${trueLab.map((v) => v.toFixed(1))}, raw ${raw.map((v) => v.toFixed(1))} (ΔE00 ${deltaE2000(raw, trueLab).toFixed(1)}), balanced + exposure ${after.map((v) => v.toFixed(1))} (ΔE00 ${deltaE2000(after, trueLab).toFixed(2)})`);
    expect(deltaE2000(raw, trueLab)).toBeGreaterThan(10);
    expect(deltaE2000(after, trueLab)).toBeLessThan(0.6);
    expect(Math.abs(after[0] - trueLab[0])).toBeLessThan(0.5);
  });

  it('takes the card reflectance the object states (a 30 % card read as 18 % would brighten the photo)', () => {
    const img = photo([0.7, 0, 0, 0, 0.7, 0, 0, 0, 0.7], 0.3);
    const stated = labOf(photoRegionStats(img, W, H, region, card, { greyCardReflectance: 0.3 }));
    const assumed = labOf(photoRegionStats(img, W, H, region, card));
    expect(deltaE2000(stated, trueLab)).toBeLessThan(0.6);
    expect(assumed[0] - trueLab[0]).toBeLessThan(-5); // scaled by 0.18 / 0.3
  });

  it('without a card, balances from the stated capture light (Bradford from illuminant A)', () => {
    // The camera records D65-referred colour as under A: the inverse of A's white balance.
    const wbA = whiteBalanceLinearSrgb(captureWhiteXyz({ name: 'A' }));
    const camera = mat3Invert(wbA as unknown as Mat3);
    const img = photo(camera, 0.18);
    const balanced = labOf(photoRegionStats(img, W, H, region, undefined, { captureWhiteXyz: captureWhiteXyz({ name: 'A' }) }));
    const raw = labOf(photoRegionStats(img, W, H, region));
    expect(deltaE2000(raw, trueLab)).toBeGreaterThan(5);
    expect(deltaE2000(balanced, trueLab)).toBeLessThan(0.6);
  });
});
