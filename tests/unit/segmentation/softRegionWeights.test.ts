// Soft region weights against a direct window count written here.
import { describe, expect, it } from 'vitest';
import { softRegionWeights } from '../../../src/segmentation';

function reference(labels: Uint8Array, w: number, h: number, k: number, r: number, cov?: Uint8Array): Uint8Array {
  const out = new Uint8Array(w * h * k);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    const i = y * w + x;
    if (cov && !cov[i]) continue;
    const counts = new Array(k + 1).fill(0);
    let total = 0;
    for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) {
      const xx = x + dx, yy = y + dy;
      if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
      const j = yy * w + xx;
      if (cov && !cov[j]) continue;
      total++;
      counts[labels[j]]++;
    }
    for (let l = 1; l <= k; l++) out[i * k + l - 1] = total ? Math.round((255 * counts[l]) / total) : 0;
  }
  return out;
}

describe('softRegionWeights', () => {
  it('is the share of each label in the clipped window', () => {
    const w = 23, h = 17;
    let s = 3;
    const labels = new Uint8Array(w * h).map((_, i) => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return (i % w) < 8 ? 1 : (s >>> 30) % 3; });
    for (const r of [0, 1, 2, 5]) expect(softRegionWeights(labels, w, h, 2, r)).toEqual(reference(labels, w, h, 2, r));
  });

  it('a straight border blends over the radius: 1/3 and 2/3 next to it for r = 1', () => {
    const w = 6, h = 3;
    const labels = new Uint8Array(w * h).map((_, i) => ((i % w) < 3 ? 1 : 2));
    const wts = softRegionWeights(labels, w, h, 2, 1);
    const y = 1;
    expect([wts[(y * w + 2) * 2], wts[(y * w + 2) * 2 + 1]]).toEqual([170, 85]);
    expect([wts[(y * w + 3) * 2], wts[(y * w + 3) * 2 + 1]]).toEqual([85, 170]);
    expect([wts[(y * w + 0) * 2], wts[(y * w + 0) * 2 + 1]]).toEqual([255, 0]);
  });

  it('with coverage, counts only covered texels and leaves the gutter at 0', () => {
    const w = 12, h = 9;
    const cov = new Uint8Array(w * h).map((_, i) => ((i % w) < 5 || (i % w) > 6 ? 1 : 0));
    const labels = new Uint8Array(w * h).map((_, i) => ((i % w) < 5 ? 1 : (i % w) > 6 ? 2 : 1));
    const wts = softRegionWeights(labels, w, h, 2, 2, cov);
    expect(wts).toEqual(reference(labels, w, h, 2, 2, cov));
    expect(wts[(4 * w + 4) * 2]).toBe(255); // the chart border is not diluted by the gutter
    expect(wts[(4 * w + 5) * 2]).toBe(0); // gutter
  });
});
