// Region areas on a mesh of two charts with known 3D areas (a unit square, a 2 x 3 rectangle).
import { describe, expect, it } from 'vitest';
import { regionAreaStats } from '../../../src/segmentation';

const W = 16, H = 16;
// Chart A: unit square in z = 0, UV left half (x 0..7, all rows). Chart B: 2 x 3 rectangle in the
// y-z plane (area 6), UV top-right quarter (x 8..15, y 0..7): a different texel density.
const positions = new Float32Array([
  0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,
  5, 0, 0, 5, 2, 0, 5, 2, 3, 5, 0, 3,
]);
const uvs = new Float32Array([
  0, 0, 0.5, 0, 0.5, 1, 0, 1,
  0.5, 0, 1, 0, 1, 0.5, 0.5, 0.5,
]);
const indices = new Uint32Array([0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]);

function labelsFor(f: (x: number, y: number) => number): Uint8Array {
  const l = new Uint8Array(W * H);
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) l[y * W + x] = f(x, y);
  return l;
}

describe('regionAreaStats', () => {
  // Label 1 = chart A, 2 = left half of chart B, 3 = right half of chart B.
  const labels = labelsFor((x, y) => (x < 8 ? 1 : y < 8 ? (x < 12 ? 2 : 3) : 0));

  it('gives texel counts and surface areas of the regions', () => {
    const stats = regionAreaStats(labels, W, H, 3, { positions, uvs, indices });
    expect(stats.map((s) => s.texels)).toEqual([128, 32, 32]);
    expect(stats.map((s) => s.texelFraction)).toEqual([0.5, 0.125, 0.125]);
    expect(stats[0].surfaceArea).toBeCloseTo(1, 10);
    expect(stats[1].surfaceArea).toBeCloseTo(3, 10); // half of the 2 x 3 rectangle
    expect(stats[2].surfaceArea).toBeCloseTo(3, 10);
    expect(stats[0].surfaceFraction).toBeCloseTo(1 / 7, 10);
    expect(stats[1].surfaceFraction).toBeCloseTo(3 / 7, 10);
  });

  it('same with non-indexed triangles; area on label 0 counts only in the total', () => {
    const flatPos: number[] = [];
    const flatUv: number[] = [];
    for (const i of indices) { flatPos.push(...positions.subarray(3 * i, 3 * i + 3)); flatUv.push(...uvs.subarray(2 * i, 2 * i + 2)); }
    // Top half of chart A unlabelled: its area 0.5 leaves region 1.
    const partial = labelsFor((x, y) => (x < 8 ? (y < 8 ? 0 : 1) : y < 8 ? (x < 12 ? 2 : 3) : 0));
    const stats = regionAreaStats(partial, W, H, 3, { positions: new Float32Array(flatPos), uvs: new Float32Array(flatUv), indices: null });
    expect(stats[0].surfaceArea).toBeCloseTo(0.5, 10);
    expect(stats[0].surfaceFraction).toBeCloseTo(0.5 / 7, 10);
    expect(stats[1].surfaceArea + stats[2].surfaceArea).toBeCloseTo(6, 10);
  });

  it('without a mesh reports texels only (surface NaN); a region with no texel has zeros', () => {
    const stats = regionAreaStats(labels, W, H, 4);
    expect(stats).toHaveLength(4);
    expect(Number.isNaN(stats[0].surfaceArea)).toBe(true);
    expect(stats[3].texels).toBe(0);
    const withMesh = regionAreaStats(labels, W, H, 4, { positions, uvs, indices });
    expect(withMesh[3].surfaceArea).toBe(0);
  });
});
