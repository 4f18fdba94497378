// The rules of paper eq. 1 flattened for the GPU preview: every box of every region in the order
// overlaps are decided (priority, then rule order, as segmentRegions does), each with its label.
// Written into caller-owned arrays, so a slider drag allocates nothing.
import { ruleOrder, type RegionRule } from '../../segmentation';

/** Boxes the preview shader holds; more are dropped (and reported) rather than failing. */
export const MAX_PREVIEW_BOXES = 32;

export interface PreviewBoxArrays {
  /** Per box: hMin, hMax, sMin, sMax. */
  hs: Float32Array;
  /** Per box: vMin, vMax, label (1-based region index), 0. */
  vl: Float32Array;
}

export function createPreviewBoxArrays(): PreviewBoxArrays {
  return { hs: new Float32Array(MAX_PREVIEW_BOXES * 4), vl: new Float32Array(MAX_PREVIEW_BOXES * 4) };
}

/** Fills `out` and returns the number of boxes written (at most MAX_PREVIEW_BOXES). */
export function flattenPreviewBoxes(rules: readonly RegionRule[], out: PreviewBoxArrays): number {
  const order = ruleOrder(rules.map((r) => r.priority));
  let n = 0;
  for (const ri of order) {
    for (const b of rules[ri].boxes) {
      if (n >= MAX_PREVIEW_BOXES) return n;
      out.hs[n * 4] = b.h[0];
      out.hs[n * 4 + 1] = b.h[1];
      out.hs[n * 4 + 2] = b.s[0];
      out.hs[n * 4 + 3] = b.s[1];
      out.vl[n * 4] = b.v[0];
      out.vl[n * 4 + 1] = b.v[1];
      out.vl[n * 4 + 2] = ri + 1;
      out.vl[n * 4 + 3] = 0;
      n++;
    }
  }
  return n;
}

/** The shader's decision on the CPU (for tests and the pick readout): label of the first box hit, else 0. */
export function previewLabel(boxes: PreviewBoxArrays, count: number, hDeg: number, s: number, v: number): number {
  for (let k = 0; k < count; k++) {
    const o = k * 4;
    if (s < boxes.hs[o + 2] || s > boxes.hs[o + 3] || v < boxes.vl[o] || v > boxes.vl[o + 1]) continue;
    const h0 = boxes.hs[o];
    const h1 = boxes.hs[o + 1];
    if (h0 <= h1 ? hDeg >= h0 && hDeg <= h1 : hDeg >= h0 || hDeg <= h1) return boxes.vl[o + 2];
  }
  return 0;
}
