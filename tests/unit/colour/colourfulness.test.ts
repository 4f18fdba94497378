// Hasler & Suesstrunk colourfulness: images whose statistics can be worked by hand, masks, and a
// plain two-pass reference on random and nearly flat images (where naive sums would cancel).
import { mulberry32 as rng } from '../../support/prng';
import { describe, expect, it } from 'vitest';
import { colourfulness } from '../../../src/colour/index';

function image(width: number, height: number, pixel: (x: number, y: number) => [number, number, number, number?]): Uint8Array {
  const out = new Uint8Array(width * height * 4);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const [r, g, b, a = 255] = pixel(x, y);
      out.set([r, g, b, a], (y * width + x) * 4);
    }
  }
  return out;
}

// Two-pass reference, written plainly: means first, then mean squared deviations.
function twoPass(rgba: ArrayLike<number>, n: number, mask?: ArrayLike<number>): number {
  let count = 0, mRg = 0, mYb = 0;
  for (let p = 0; p < n; p++) {
    if (mask && !mask[p]) continue;
    count++;
    mRg += rgba[4 * p] - rgba[4 * p + 1];
    mYb += (rgba[4 * p] + rgba[4 * p + 1]) / 2 - rgba[4 * p + 2];
  }
  mRg /= count;
  mYb /= count;
  let vRg = 0, vYb = 0;
  for (let p = 0; p < n; p++) {
    if (mask && !mask[p]) continue;
    vRg += (rgba[4 * p] - rgba[4 * p + 1] - mRg) ** 2;
    vYb += ((rgba[4 * p] + rgba[4 * p + 1]) / 2 - rgba[4 * p + 2] - mYb) ** 2;
  }
  return Math.sqrt(vRg / count + vYb / count) + 0.3 * Math.sqrt(mRg * mRg + mYb * mYb);
}


describe('colourfulness', () => {
  it('is 0 for a flat grey image', () => {
    expect(colourfulness(image(16, 8, () => [128, 128, 128]), 16, 8)).toBe(0);
  });

  it('is 0.3·|mean| for a flat saturated red image', () => {
    // Every pixel rg = 255, yb = 127.5; both standard deviations are 0.
    const m = colourfulness(image(4, 4, () => [255, 0, 0]), 4, 4);
    expect(m).toBeCloseTo(0.3 * Math.sqrt(255 ** 2 + 127.5 ** 2), 12);
    expect(m).toBeCloseTo(85.5296, 4);
  });

  it('matches the hand-worked value for half red, half blue', () => {
    // Red (255,0,0): rg = 255, yb = 127.5. Blue (0,0,255): rg = 0, yb = −255.
    // Two equal populations: mean = midpoint, population sd = half the gap.
    // mean_rg = 127.5, sd_rg = 127.5; mean_yb = (127.5 − 255)/2 = −63.75, sd_yb = (127.5 + 255)/2 = 191.25.
    // M = sqrt(127.5² + 191.25²) + 0.3·sqrt(127.5² + 63.75²) ≈ 229.8539 + 42.7648 = 272.6187.
    const w = 10, h = 6;
    const rgba = image(w, h, (x) => (x < w / 2 ? [255, 0, 0] : [0, 0, 255]));
    const want = Math.sqrt(127.5 ** 2 + 191.25 ** 2) + 0.3 * Math.sqrt(127.5 ** 2 + 63.75 ** 2);
    expect(colourfulness(rgba, w, h)).toBeCloseTo(want, 10);
    expect(want).toBeCloseTo(272.6187, 3);
  });

  it('counts only the masked pixels', () => {
    const w = 10, h = 6;
    const rgba = image(w, h, (x) => (x < w / 2 ? [255, 0, 0] : [0, 0, 255]));
    const redOnly = new Uint8Array(w * h).map((_, p) => (p % w < w / 2 ? 255 : 0));
    expect(colourfulness(rgba, w, h, redOnly)).toBeCloseTo(0.3 * Math.sqrt(255 ** 2 + 127.5 ** 2), 10);
    const blueOnly = redOnly.map((v) => (v ? 0 : 1)); // any non-zero byte counts
    expect(colourfulness(rgba, w, h, blueOnly)).toBeCloseTo(0.3 * 255, 10);
  });

  it('is 0 for an empty mask and for an empty image', () => {
    const rgba = image(4, 4, () => [255, 0, 0]);
    expect(colourfulness(rgba, 4, 4, new Uint8Array(16))).toBe(0);
    expect(colourfulness(new Uint8Array(0), 0, 0)).toBe(0);
  });

  it('ignores alpha and accepts Uint8ClampedArray', () => {
    const opaque = image(8, 8, (x, y) => [x * 30, y * 20, 100, 255]);
    const clear = image(8, 8, (x, y) => [x * 30, y * 20, 100, 0]);
    expect(colourfulness(new Uint8ClampedArray(clear), 8, 8)).toBe(colourfulness(opaque, 8, 8));
  });

  it('agrees with a two-pass reference on a random image, masked and not', () => {
    const next = rng(11);
    const w = 97, h = 53;
    const rgba = new Uint8Array(w * h * 4).map(() => Math.floor(next() * 256));
    const mask = new Uint8Array(w * h).map(() => (next() < 0.3 ? 1 : 0));
    expect(colourfulness(rgba, w, h)).toBeCloseTo(twoPass(rgba, w * h), 9);
    expect(colourfulness(rgba, w, h, mask)).toBeCloseTo(twoPass(rgba, w * h, mask), 9);
  });

  it('stays accurate on a large, nearly flat saturated image (no cancellation)', () => {
    // 2048² pixels of (250, 10, 5) with one channel flickering by 1: tiny variance under a huge mean.
    const w = 2048, h = 2048;
    const rgba = new Uint8Array(w * h * 4);
    for (let p = 0; p < w * h; p++) {
      rgba[4 * p] = 250;
      rgba[4 * p + 1] = 10 + (p % 3 === 0 ? 1 : 0);
      rgba[4 * p + 2] = 5;
    }
    // rg is 240 on 2/3 of the pixels and 239 on 1/3 (p % 3 === 0 → ceil(n/3) pixels), sd = sqrt(q(1−q)).
    const n = w * h;
    const q = Math.ceil(n / 3) / n;
    const sd = Math.sqrt(q * (1 - q)); // for rg; yb moves by 0.5, so its sd is sd/2
    const meanRg = 240 - q, meanYb = 125 + q / 2;
    const want = Math.sqrt(sd * sd + (sd / 2) ** 2) + 0.3 * Math.sqrt(meanRg ** 2 + meanYb ** 2);
    expect(Math.abs(colourfulness(rgba, w, h) - want)).toBeLessThan(1e-9);
  });

  it('rejects a buffer or mask too small for the stated size', () => {
    expect(() => colourfulness(new Uint8Array(10), 2, 2)).toThrow(RangeError);
    expect(() => colourfulness(new Uint8Array(16), 2, 2, new Uint8Array(3))).toThrow(/mask/);
  });
});
