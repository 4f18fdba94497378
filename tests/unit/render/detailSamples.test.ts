// The scan texels under a hyperspectral detail (regionSamples.detailSamples): which texels an
// atlasRect covers (texel centres inside [u0, u0 + du) x [v0, v0 + dv), v down the image), only the
// region's label, alpha 0 skipped, balanced and clamped, an even sample when there are many; and
// detailRectsOf reading them from an object.json's hyperspectral entries.
import { describe, expect, it } from 'vitest';
import { srgbToLinear } from '../../../src/colour';
import { detailRectsOf, detailSamples } from '../../../src/render/regionSamples';

const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** A w x h atlas whose texel (x, y) has red = 10 x, green = 10 y (sRGB codes), blue 0, alpha 255. */
function atlas(w: number, h: number): Uint8Array {
  const rgba = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) rgba.set([10 * x, 10 * y, 0, 255], (y * w + x) * 4);
  return rgba;
}

/** The (x, y) each sampled texel came from, decoded from its colour. */
function positions(sample: Float32Array): Array<[number, number]> {
  const out: Array<[number, number]> = [];
  for (let i = 0; i < sample.length; i += 3) {
    const x = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9].find((v) => Math.abs(srgbToLinear((10 * v) / 255) - sample[i]) < 1e-6)!;
    const y = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9].find((v) => Math.abs(srgbToLinear((10 * v) / 255) - sample[i + 1]) < 1e-6)!;
    out.push([x, y]);
  }
  return out;
}

describe('detailSamples', () => {
  it('takes the texels whose centres lie inside the rect, of the region only, skipping alpha 0', () => {
    const w = 10, h = 10;
    const rgba = atlas(w, h);
    const labels = new Uint8Array(w * h).fill(1);
    labels[4 * w + 3] = 2; // (3, 4) belongs to another region
    rgba[(3 * w + 5) * 4 + 3] = 0; // (5, 3) is transparent
    // u 0.2..0.6 covers texel centres x + 0.5 in [2, 6): x = 2..5; v 0.3..0.5: y = 3, 4.
    const out = detailSamples(rgba, labels, w, h, 2, [{ label: 1, rect: [0.2, 0.3, 0.4, 0.2] }], IDENTITY);
    expect(out).toHaveLength(3);
    expect(out[0]).toBeNull();
    expect(out[2]).toBeNull();
    const got = positions(out[1]!).map(([x, y]) => `${x},${y}`).sort();
    const want = ['2,3', '3,3', '4,3', '2,4', '4,4', '5,4'].sort();
    expect(got).toEqual(want);
  });

  it('balances and clamps as the region samples do, and samples evenly when the rect holds more than asked', () => {
    const w = 10, h = 10;
    const rgba = atlas(w, h);
    const labels = new Uint8Array(w * h).fill(1);
    const gain = [2, 0, 0, 0, 1, 0, 0, 0, 1]; // column-major: red x 2
    const full = detailSamples(rgba, labels, w, h, 1, [{ label: 1, rect: [0, 0, 1, 1] }], gain)[1]!;
    expect(full.length / 3).toBe(100);
    // Texel (9, 9): red code 90 balanced by 2.
    expect(full[3 * 99]).toBeCloseTo(2 * srgbToLinear(90 / 255), 6);
    const bright = detailSamples(new Uint8Array([250, 0, 0, 255]), new Uint8Array([1]), 1, 1, 1, [{ label: 1, rect: [0, 0, 1, 1] }], gain)[1]!;
    expect(bright[0]).toBe(1);
    const sparse = detailSamples(rgba, labels, w, h, 1, [{ label: 1, rect: [0, 0, 1, 1] }], IDENTITY, 30)[1]!;
    expect(sparse.length / 3).toBeLessThanOrEqual(30);
    expect(sparse.length / 3).toBeGreaterThanOrEqual(25);
  });

  it('finds the rects of the hyperspectral entries that name a region and an atlasRect', () => {
    const rects = detailRectsOf({
      regions: [{ id: 'ground' }, { id: 'emblem' }],
      hyperspectral: [{ region: 'emblem', atlasRect: [0.1, 0.2, 0.3, 0.4] }, { region: 'ground' }, { atlasRect: [0, 0, 1, 1] }, { region: 'missing', atlasRect: [0, 0, 1, 1] }],
    });
    expect(rects).toEqual([{ label: 2, rect: [0.1, 0.2, 0.3, 0.4] }]);
  });
});
