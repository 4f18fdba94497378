// The "pick a colour" box: HSV of the picked texel ± tolerance, hue wrapping through 0/360, s and v
// clamped, and the UV → texel mapping (glTF UV, (0, 0) at the image's top-left).
import { describe, expect, it } from 'vitest';
import { boxAroundHsv, texelHsv, uvToTexel } from '../../../src/ui/curator/pickBox';
import { segmentHsv } from '../../../src/segmentation';

describe('boxAroundHsv', () => {
  it('centres a box on the picked colour', () => {
    const b = boxAroundHsv(180, 0.5, 0.6, { hDeg: 10, s: 0.1, v: 0.2 });
    expect(b.h).toEqual([170, 190]);
    [b.s[0], b.s[1], b.v[0], b.v[1]].forEach((x, i) => expect(x).toBeCloseTo([0.4, 0.6, 0.4, 0.8][i], 12));
  });

  it('wraps the hue through 0/360 on either side (hMin > hMax)', () => {
    const low = boxAroundHsv(5, 0.5, 0.5, { hDeg: 15, s: 0.1, v: 0.1 });
    expect(low.h).toEqual([350, 20]);
    const high = boxAroundHsv(352, 0.5, 0.5, { hDeg: 15, s: 0.1, v: 0.1 });
    expect(high.h[0]).toBeCloseTo(337, 12);
    expect(high.h[1]).toBeCloseTo(7, 12);
  });

  it('clamps saturation and value to 0..1 and takes every hue from ±180°', () => {
    const b = boxAroundHsv(90, 0.05, 0.97, { hDeg: 180, s: 0.2, v: 0.2 });
    expect(b.h).toEqual([0, 360]);
    expect(b.s[0]).toBe(0);
    expect(b.s[1]).toBeCloseTo(0.25, 12);
    expect(b.v[0]).toBeCloseTo(0.77, 12);
    expect(b.v[1]).toBe(1);
  });

  it('makes a box that eq. 1 says holds the picked red texel, and not its complement', () => {
    // Pure red (h = 0) and a near-red at h = 355: both inside a wrapped ±10° box around 358°.
    const rgba = new Uint8Array([255, 0, 0, 255, 255, 0, 21, 255, 0, 255, 255, 255]);
    const [h, s, v] = texelHsv(rgba, 3, 1, 0);
    expect(h).toBeCloseTo(360 - (21 / 255) * 60, 9);
    const box = boxAroundHsv(h, s, v, { hDeg: 10, s: 0.1, v: 0.1 });
    expect(Array.from(segmentHsv(rgba, 3, 1, [box]))).toEqual([1, 1, 0]);
  });
});

describe('uvToTexel', () => {
  it('maps UV (0, 0) to the top-left texel and (1 - ε, 1 - ε) to the bottom-right', () => {
    expect(uvToTexel(0, 0, 2048, 1024)).toEqual({ x: 0, y: 0 });
    expect(uvToTexel(0.99999, 0.99999, 2048, 1024)).toEqual({ x: 2047, y: 1023 });
    expect(uvToTexel(0.5, 0.25, 8, 8)).toEqual({ x: 4, y: 2 });
  });

  it('repeats UVs outside 0..1 (as the wrapped atlas sampling does)', () => {
    expect(uvToTexel(1.5, -0.25, 8, 8)).toEqual({ x: 4, y: 6 });
    expect(uvToTexel(1, 1, 8, 8)).toEqual({ x: 0, y: 0 });
  });
});
