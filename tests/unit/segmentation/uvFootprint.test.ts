// Issue 15 item 5: which meshes keep their own material. A synthetic 16 x 16 label atlas with one
// fugitive label (1, a 4 x 4 block at texels x 8..11, y 8..11) and one protected label (2, fugitive false).
import { describe, expect, it } from 'vitest';
import { footprintTouchesFugitive, fugitiveGrid, fugitiveLabelsOf } from '../../../src/segmentation/uvFootprint';

const W = 16, H = 16;
function atlas(): Uint8Array {
  const labels = new Uint8Array(W * H);
  for (let y = 8; y < 12; y++) for (let x = 8; x < 12; x++) labels[y * W + x] = 1;
  for (let y = 0; y < 3; y++) for (let x = 0; x < 3; x++) labels[y * W + x] = 2; // protected (fugitive: false)
  return labels;
}
const fugitive = fugitiveLabelsOf([{ id: 'dye' } as { fugitive?: boolean }, { fugitive: false }]);
/** One triangle from texel-space corners (u = x / W, v = y / H). */
const tri = (...p: [number, number][]) => ({ uvs: new Float32Array(p.flatMap(([x, y]) => [x / W, y / H])), indices: null });

describe('UV footprint classifier', () => {
  for (const cell of [1, 4]) {
    const grid = fugitiveGrid(atlas(), W, H, fugitive, cell);
    it(`cell ${cell}: a triangle over the fugitive label is fugitive`, () => {
      expect(footprintTouchesFugitive(tri([8.5, 8.5], [11.5, 8.5], [8.5, 11.5]), grid)).toBe(true);
      // wholly inside one texel of the region
      expect(footprintTouchesFugitive(tri([9.2, 9.2], [9.4, 9.2], [9.2, 9.4]), grid)).toBe(true);
    });
    it(`cell ${cell}: a triangle elsewhere (or over the protected label) is not`, () => {
      expect(footprintTouchesFugitive(tri([0.5, 14], [3, 14], [0.5, 15.5]), grid)).toBe(false);
      expect(footprintTouchesFugitive(tri([0.2, 0.2], [2.5, 0.2], [0.2, 2.5]), grid)).toBe(false);
      expect(fugitiveGrid(atlas(), W, H, fugitiveLabelsOf([{ fugitive: false }, { fugitive: false }]), cell).any).toBe(false);
    });
    it(`cell ${cell}: a triangle straddling the region's edge is fugitive`, () => {
      expect(footprintTouchesFugitive(tri([2, 9], [9, 9.5], [2, 10]), grid)).toBe(true);
      // a sliver whose bounding box holds the region (and its one-texel reach, x + y >= 14) while the
      // triangle itself stays at x + y <= 13: only the separating-axis test says no (exact at cell 1)
      if (cell === 1) expect(footprintTouchesFugitive(tri([0, 12], [12, 0], [0.5, 12.5]), grid)).toBe(false);
      if (cell === 1) expect(footprintTouchesFugitive(tri([0, 12], [12, 0], [7.2, 7.2]), grid)).toBe(true);
    });
  }
  it('cell 1: the one-texel reach marks a triangle just beside the region, not two texels away', () => {
    const grid = fugitiveGrid(atlas(), W, H, fugitive, 1);
    expect(footprintTouchesFugitive(tri([12.1, 9], [12.8, 9], [12.1, 10]), grid)).toBe(true); // texel x 12 borders x 11
    expect(footprintTouchesFugitive(tri([13.1, 9], [13.8, 9], [13.1, 10]), grid)).toBe(false);
  });
  it('UVs outside 0..1 sample the clamped edge: beyond a fugitive edge texel is fugitive', () => {
    const labels = new Uint8Array(W * H);
    labels[5 * W + 15] = 1; // right edge, row 5
    const grid = fugitiveGrid(labels, W, H, fugitive, 4);
    expect(footprintTouchesFugitive(tri([20, 5], [22, 5], [20, 6]), grid)).toBe(true);
    expect(footprintTouchesFugitive(tri([20, 12], [22, 12], [20, 13]), grid)).toBe(false);
  });
  it('indexed meshes read their triangles through the indices', () => {
    const grid = fugitiveGrid(atlas(), W, H, fugitive, 4);
    const uvs = new Float32Array([0.5, 14, 3, 14, 0.5, 15.5, 9, 9].flatMap((v, i) => [i % 2 ? v / H : v / W]));
    expect(footprintTouchesFugitive({ uvs, indices: [0, 1, 2] }, grid)).toBe(false);
    expect(footprintTouchesFugitive({ uvs, indices: [0, 1, 2, 0, 1, 3] }, grid)).toBe(true);
  });
});
