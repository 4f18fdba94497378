import { mulberry32 as rng } from '../../support/prng';
import { describe, expect, it } from 'vitest';
import { labToSrgb8, srgb8ToLab, srgbToLinear, SRGB_TO_XYZ_MATRIX, WHITE_D65_XYZ, xyzToLab } from '../../../src/colour';
import { regionLabStats, regionLabStatsPair, transferLab } from '../../../src/render/colourTransfer';


// A 64 x 64 "weave": region 1 a faded turquoise with a stripe pattern, region 2 a brown, 0 the rest.
function synthetic() {
  const w = 64, h = 64, r = rng(5);
  const rgba = new Uint8Array(w * h * 4), labels = new Uint8Array(w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = y * w + x, o = i * 4;
      const label = x < 40 ? 1 : y < 32 ? 2 : 0;
      labels[i] = label;
      const weave = ((x + y) % 4 < 2 ? 18 : -18) + (r() - 0.5) * 10;
      const base = label === 1 ? [110, 170, 165] : label === 2 ? [120, 80, 50] : [200, 200, 190];
      for (let c = 0; c < 3; c++) rgba[o + c] = Math.max(0, Math.min(255, Math.round(base[c] + weave)));
      rgba[o + 3] = 255;
    }
  }
  return { w, h, rgba, labels };
}

// Independent two-pass statistics through src/colour's srgb8ToLab.
function twoPass(rgba: Uint8Array, labels: Uint8Array, label: number) {
  const labs: number[][] = [];
  for (let i = 0; i < labels.length; i++) if (labels[i] === label) labs.push(srgb8ToLab([rgba[i * 4], rgba[i * 4 + 1], rgba[i * 4 + 2]]));
  const mean = [0, 1, 2].map((c) => labs.reduce((s, v) => s + v[c], 0) / labs.length);
  const sd = [0, 1, 2].map((c) => Math.sqrt(labs.reduce((s, v) => s + (v[c] - mean[c]) ** 2, 0) / labs.length));
  return { count: labs.length, mean, sd };
}

describe('colour-statistics transfer', () => {
  it('regionLabStats agrees with a two-pass computation through srgb8ToLab', () => {
    const { rgba, labels } = synthetic();
    const stats = regionLabStats(rgba, labels, 2);
    for (const label of [0, 1, 2]) {
      const ref = twoPass(rgba, labels, label);
      expect(stats[label].count).toBe(ref.count);
      for (let c = 0; c < 3; c++) {
        expect(stats[label].meanLab[c]).toBeCloseTo(ref.mean[c], 8);
        expect(stats[label].sdLab[c]).toBeCloseTo(ref.sd[c], 6);
      }
    }
  });

  it('regionLabStatsPair: the balanced statistics equal a texel-by-texel balance in linear RGB, the captured ones regionLabStats', () => {
    const { rgba, labels } = synthetic();
    // A warm-to-neutral balance as whiteBalanceMatrix gives (column-major), strong enough to clip some texels.
    const m = [0.82, 0.03, -0.01, 0.05, 1.02, 0.02, 0.01, -0.04, 1.45];
    const { captured, balanced } = regionLabStatsPair(rgba, labels, 2, m);
    expect(captured).toEqual(regionLabStats(rgba, labels, 2));
    const M = SRGB_TO_XYZ_MATRIX;
    const clamp = (v: number) => Math.min(1, Math.max(0, v));
    for (const label of [1, 2]) {
      const labs: number[][] = [];
      for (let i = 0; i < labels.length; i++) {
        if (labels[i] !== label) continue;
        const [r, g, b] = [0, 1, 2].map((c) => srgbToLinear(rgba[i * 4 + c] / 255));
        const lin = [clamp(m[0] * r + m[3] * g + m[6] * b), clamp(m[1] * r + m[4] * g + m[7] * b), clamp(m[2] * r + m[5] * g + m[8] * b)];
        const xyz = [0, 1, 2].map((row) => 100 * (M[row * 3] * lin[0] + M[row * 3 + 1] * lin[1] + M[row * 3 + 2] * lin[2]));
        labs.push(xyzToLab(xyz as [number, number, number], WHITE_D65_XYZ));
      }
      for (let c = 0; c < 3; c++) {
        const mean = labs.reduce((s, v) => s + v[c], 0) / labs.length;
        const sd = Math.sqrt(labs.reduce((s, v) => s + (v[c] - mean) ** 2, 0) / labs.length);
        expect(balanced[label].meanLab[c]).toBeCloseTo(mean, 8);
        expect(balanced[label].sdLab[c]).toBeCloseTo(sd, 6);
      }
      // The balance moved the region: the test would not notice a balanced = captured bug otherwise.
      expect(Math.abs(balanced[label].meanLab[2] - captured[label].meanLab[2])).toBeGreaterThan(2);
    }
    const fromOne = regionLabStatsPair(rgba, labels, 2, m, 1);
    expect(fromOne.captured[0].count).toBe(0);
    expect(fromOne.balanced[0].count).toBe(0);
    expect(fromOne.balanced.slice(1)).toEqual(balanced.slice(1));
    const same = regionLabStatsPair(rgba, labels, 2, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(same.balanced).toEqual(same.captured);
    expect(same.balanced).not.toBe(same.captured);
  });

  it('skips transparent texels and labels above regionCount', () => {
    const rgba = new Uint8Array([255, 0, 0, 255, 0, 255, 0, 0, 0, 0, 255, 255]);
    const labels = new Uint8Array([1, 1, 3]);
    const stats = regionLabStats(rgba, labels, 2);
    expect(stats).toHaveLength(3);
    expect(stats[1].count).toBe(1);
    expect(stats[1].meanLab[0]).toBeCloseTo(srgb8ToLab([255, 0, 0])[0], 9);
    expect(stats[2].count).toBe(0);
  });

  it('moves a region to the target mean and spread (within 0.5 in CIELAB after 8-bit round trip)', () => {
    const { rgba, labels } = synthetic();
    const source = regionLabStats(rgba, labels, 2)[1];
    const target = { meanLab: [58, -28, -12] as const, sdLab: [6, 2.5, 3] as const };
    const out = rgba.slice();
    const moved: [number, number, number] = [0, 0, 0];
    for (let i = 0; i < labels.length; i++) {
      if (labels[i] !== 1) continue;
      const o = i * 4;
      transferLab(srgb8ToLab([rgba[o], rgba[o + 1], rgba[o + 2]]), source, target, moved);
      const srgb = labToSrgb8(moved);
      out[o] = srgb[0]; out[o + 1] = srgb[1]; out[o + 2] = srgb[2];
    }
    const after = regionLabStats(out, labels, 2);
    for (let c = 0; c < 3; c++) {
      expect(Math.abs(after[1].meanLab[c] - target.meanLab[c])).toBeLessThan(0.5);
      expect(Math.abs(after[1].sdLab[c] - target.sdLab[c])).toBeLessThan(0.5);
    }
    // The other regions are untouched, and the weave survives: neighbouring texels still differ.
    expect(after[2]).toEqual(regionLabStats(rgba, labels, 2)[2]);
    expect(Math.abs(out[0] - out[8])).toBeGreaterThan(0);
  });

  it('transferLab is the identity for equal statistics and maps the source mean onto the target mean', () => {
    const s = { meanLab: [50, 10, -5] as const, sdLab: [4, 2, 3] as const };
    expect(transferLab([53, 8, -2], s, s)).toEqual([53, 8, -2]);
    const t = { meanLab: [70, -20, 15] as const, sdLab: [8, 1, 6] as const };
    const m = transferLab(s.meanLab, s, t);
    for (let c = 0; c < 3; c++) expect(m[c]).toBeCloseTo(t.meanLab[c], 12);
    // One source sd above the mean lands one target sd above.
    expect(transferLab([54, 10, -5], s, t)[0]).toBeCloseTo(78, 12);
  });
});

describe('relativeTarget', () => {
  it('is the scan at today, and moves it by the modelled change otherwise', async () => {
    const { relativeTarget } = await import('../../../src/render/colourTransfer');
    const scan = { meanLab: [52, -20, 8] as const, sdLab: [4, 2, 2] as const };
    const today = { meanLab: [60, -10, 15] as const, sdLab: [2, 1, 1] as const };
    expect(relativeTarget(scan, today, today)).toEqual({ meanLab: [52, -20, 8], sdLab: [4, 2, 2] });
    const made = { meanLab: [50, -30, 5] as const, sdLab: [1, 0.5, 2] as const };
    const t = relativeTarget(scan, today, made);
    expect(t.meanLab).toEqual([42, -40, -2]);
    expect(t.sdLab).toEqual([2, 1, 4]);
    // A flat detail today (no spread) keeps the scan's spread rather than dividing by zero.
    expect(relativeTarget(scan, { meanLab: [60, -10, 15], sdLab: [0, 0, 0] }, made).sdLab).toEqual([4, 2, 2]);
  });
});
