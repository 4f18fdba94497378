// The GPU preview's flattened rules decide as segmentRegions does (priority, then rule order, hue
// wrap, inclusive bounds), checked against src/segmentation on random colours.
import { describe, expect, it } from 'vitest';
import { createPreviewBoxArrays, flattenPreviewBoxes, previewLabel, MAX_PREVIEW_BOXES } from '../../../src/render/segmentationPreview';
import { segmentRegions, type RegionRule } from '../../../src/segmentation';
import { rgbToHsv } from '../../../src/colour';

const rules: RegionRule[] = [
  { id: 'ground', priority: 1, boxes: [{ h: [140, 220], s: [0.1, 1], v: [0.15, 1] }] },
  { id: 'red', priority: 2, boxes: [{ h: [325, 20], s: [0.15, 1], v: [0.15, 1] }, { h: [0, 360], s: [0, 0.05], v: [0.9, 1] }] },
  { id: 'brown', priority: 2, boxes: [{ h: [15, 60], s: [0.1, 1], v: [0.1, 0.85] }] },
  { id: 'all', priority: 0, boxes: [{ h: [0, 360], s: [0.5, 1], v: [0, 1] }] },
];

describe('flattenPreviewBoxes / previewLabel', () => {
  it('orders boxes by priority then rule order, labelled with the 1-based rule index', () => {
    const out = createPreviewBoxArrays();
    expect(flattenPreviewBoxes(rules, out)).toBe(5);
    expect(Array.from({ length: 5 }, (_, k) => out.vl[k * 4 + 2])).toEqual([2, 2, 3, 1, 4]);
    expect(Array.from(out.hs.subarray(0, 4))).toEqual([325, 20, 0.15, 1].map(Math.fround));
  });

  it('gives the label segmentRegions gives, on 5000 random colours', () => {
    const n = 5000;
    const rgba = new Uint8Array(n * 4);
    let seed = 12345;
    for (let i = 0; i < rgba.length; i++) {
      seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
      rgba[i] = seed >>> 24;
    }
    const expected = segmentRegions(rgba, n, 1, rules);
    const out = createPreviewBoxArrays();
    const count = flattenPreviewBoxes(rules, out);
    let same = 0;
    for (let i = 0; i < n; i++) {
      const [h, s, v] = rgbToHsv([rgba[i * 4] / 255, rgba[i * 4 + 1] / 255, rgba[i * 4 + 2] / 255]);
      if (previewLabel(out, count, h, s, v) === expected[i]) same++;
    }
    // Bounds are float32 on the GPU: a colour exactly on a float64 bound may fall either side.
    expect(same / n).toBeGreaterThan(0.999);
  });

  it('drops boxes beyond the shader\u2019s capacity instead of overflowing', () => {
    const many: RegionRule[] = [{ id: 'x', priority: 0, boxes: Array.from({ length: MAX_PREVIEW_BOXES + 3 }, () => ({ h: [0, 10] as [number, number], s: [0, 1] as [number, number], v: [0, 1] as [number, number] })) }];
    expect(flattenPreviewBoxes(many, createPreviewBoxArrays())).toBe(MAX_PREVIEW_BOXES);
  });
});
