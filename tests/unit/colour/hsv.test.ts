// RGB ↔ HSV: reference colours worked by hand, hue wrap, grey and black, random round trips, and
// the allocation-free variant agreeing bit for bit with the allocating one.
import { mulberry32 as rng } from '../../support/prng';
import { describe, expect, it } from 'vitest';
import { hsvToRgb, hsvToRgbInto, rgbToHsv, rgbToHsvInto } from '../../../src/colour/index';


describe('rgbToHsv', () => {
  it.each([
    [[1, 0, 0], [0, 1, 1]],
    [[1, 1, 0], [60, 1, 1]],
    [[0, 1, 0], [120, 1, 1]],
    [[0, 1, 1], [180, 1, 1]],
    [[0, 0, 1], [240, 1, 1]],
    [[1, 0, 1], [300, 1, 1]],
    [[0.5, 0.25, 0.25], [0, 0.5, 0.5]],
    // max = g = 0.8, min = b = 0.2, Δ = 0.6: h = 60·((0.2 − 0.5)/0.6 + 2) = 90, s = 0.6/0.8.
    [[0.5, 0.8, 0.2], [90, 0.75, 0.8]],
  ])('%j → %j', (rgb, hsv) => {
    const got = rgbToHsv(rgb);
    for (let c = 0; c < 3; c++) expect(got[c]).toBeCloseTo(hsv[c], 12);
  });

  it('wraps hues just below red into [0, 360)', () => {
    // max = r, (g − b)/Δ = −0.001 → h = 60·(6 − 0.001) = 359.94.
    expect(rgbToHsv([1, 0, 0.001])[0]).toBeCloseTo(359.94, 9);
    const h = rgbToHsv([1, 0, 1e-17])[0];
    expect(h).toBeGreaterThanOrEqual(0);
    expect(h).toBeLessThan(360);
  });

  it('gives h = 0, s = 0 for greys and s = 0 for black', () => {
    expect(rgbToHsv([0.4, 0.4, 0.4])).toEqual([0, 0, 0.4]);
    expect(rgbToHsv([0, 0, 0])).toEqual([0, 0, 0]);
    expect(rgbToHsv([1, 1, 1])).toEqual([0, 0, 1]);
  });

  it('rgbToHsvInto writes at an offset and agrees bit for bit with rgbToHsv', () => {
    const next = rng(7);
    const out64 = new Float64Array(9);
    const out32 = new Float32Array(9);
    const outArr = [0, 0, 0, 0, 0];
    for (let i = 0; i < 2000; i++) {
      const r = next(), g = next(), b = next();
      const ref = rgbToHsv([r, g, b]);
      expect(rgbToHsvInto(r, g, b, out64, 3)).toBe(out64);
      rgbToHsvInto(r, g, b, out32, 6);
      rgbToHsvInto(r, g, b, outArr, 2);
      for (let c = 0; c < 3; c++) {
        expect(Object.is(out64[3 + c], ref[c])).toBe(true);
        expect(Object.is(out32[6 + c], Math.fround(ref[c]))).toBe(true);
        expect(Object.is(outArr[2 + c], ref[c])).toBe(true);
      }
    }
    expect(outArr.slice(0, 2)).toEqual([0, 0]);
  });
});

describe('hsvToRgb', () => {
  it('inverts the reference colours and wraps any hue', () => {
    expect(hsvToRgb([0, 1, 1])).toEqual([1, 0, 0]);
    expect(hsvToRgb([360, 1, 1])).toEqual([1, 0, 0]);
    expect(hsvToRgb([720 + 120, 1, 1])).toEqual([0, 1, 0]);
    expect(hsvToRgb([-120, 1, 1])).toEqual([0, 0, 1]);
    const mid = hsvToRgb([90, 0.75, 0.8]);
    [0.5, 0.8, 0.2].forEach((v, c) => expect(mid[c]).toBeCloseTo(v, 12));
  });

  it('gives grey for s = 0 whatever the hue', () => {
    expect(hsvToRgb([200, 0, 0.3])).toEqual([0.3, 0.3, 0.3]);
  });

  it('round-trips random colours RGB → HSV → RGB and HSV → RGB → HSV to 1e-12', () => {
    const next = rng(42);
    const into = new Float64Array(3);
    for (let i = 0; i < 5000; i++) {
      const rgb = [next(), next(), next()];
      const back = hsvToRgb(rgbToHsv(rgb));
      for (let c = 0; c < 3; c++) expect(Math.abs(back[c] - rgb[c])).toBeLessThan(1e-12);

      const hsv = [next() * 360, 0.01 + 0.99 * next(), 0.01 + 0.99 * next()];
      const again = rgbToHsv(hsvToRgbInto(hsv[0], hsv[1], hsv[2], into));
      expect(Math.abs(again[1] - hsv[1])).toBeLessThan(1e-12);
      expect(Math.abs(again[2] - hsv[2])).toBeLessThan(1e-12);
      const dh = Math.abs(again[0] - hsv[0]);
      expect(Math.min(dh, 360 - dh)).toBeLessThan(1e-9);
    }
  });
});
