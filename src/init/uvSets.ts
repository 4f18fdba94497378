// Which UV set of a model can hold one atlas: a set every primitive has, inside 0..1 (the atlas
// does not wrap) and without overlapping charts (two surfaces on one texel would share a colour and
// a fade). Overlap is measured by rasterising every triangle at 256 x 256 and counting texels hit twice.
import type { Primitive } from '@gltf-transform/core';
import { rasteriseTriangle } from '../segmentation/uvRaster';

export interface UvSetStats {
  set: number;
  /** Share of UV coordinates within [0, 1] (1e-3 tolerance: Draco quantises UVs to about 2e-4). */
  inRange: number;
  /** Of the texels any triangle covers, the share covered by more than one (at 256 x 256). */
  overlap: number;
  /** Share of the 0..1 square the charts cover. */
  coverage: number;
}

const GRID = 256;
export const MAX_OVERLAP = 0.05;
export const MIN_IN_RANGE = 0.999;

/** Indices of a triangle primitive, or 0..n-1 when it has none. */
export function trianglesOf(prim: Primitive): Uint32Array {
  const ind = prim.getIndices()?.getArray();
  const n = prim.getAttribute('POSITION')?.getCount() ?? 0;
  if (ind) return ind instanceof Uint32Array ? ind : Uint32Array.from(ind);
  const out = new Uint32Array(n);
  for (let i = 0; i < n; i++) out[i] = i;
  return out;
}

/** UV coordinates as plain floats (a quantised or normalised accessor read through getElement). */
export function uvArrayOf(prim: Primitive, set: number): Float32Array | null {
  const acc = prim.getAttribute(`TEXCOORD_${set}`);
  if (!acc) return null;
  const arr = acc.getArray();
  if (arr instanceof Float32Array && !acc.getNormalized()) return arr;
  const out = new Float32Array(acc.getCount() * 2);
  const el = [0, 0];
  for (let i = 0; i < acc.getCount(); i++) {
    acc.getElement(i, el);
    out[2 * i] = el[0];
    out[2 * i + 1] = el[1];
  }
  return out;
}

export function uvSetsOf(prims: Primitive[]): number[] {
  const sets: number[] = [];
  for (let s = 0; s < 8; s++) if (prims.length > 0 && prims.every((p) => p.getAttribute(`TEXCOORD_${s}`))) sets.push(s);
  return sets;
}

export function uvSetStats(prims: Primitive[], set: number): UvSetStats {
  const count = new Uint16Array(GRID * GRID);
  let inside = 0, total = 0;
  let spanCount = count; // the callback writes here without capturing a fresh closure per triangle
  const onSpan = (y: number, x0: number, x1: number): void => {
    for (let x = x0; x <= x1; x++) if (spanCount[y * GRID + x] < 65535) spanCount[y * GRID + x]++;
  };
  for (const prim of prims) {
    const uv = uvArrayOf(prim, set);
    if (!uv) continue;
    for (let i = 0; i < uv.length; i++) {
      total++;
      if (uv[i] >= -1e-3 && uv[i] <= 1 + 1e-3) inside++;
    }
    const idx = trianglesOf(prim);
    for (let t = 0; t + 2 < idx.length; t += 3) {
      const a = idx[t], b = idx[t + 1], c = idx[t + 2];
      rasteriseTriangle(uv[2 * a] * GRID, uv[2 * a + 1] * GRID, uv[2 * b] * GRID, uv[2 * b + 1] * GRID, uv[2 * c] * GRID, uv[2 * c + 1] * GRID, GRID, GRID, 'centre', onSpan);
    }
  }
  spanCount = count;
  let covered = 0, twice = 0;
  for (let i = 0; i < count.length; i++) {
    if (count[i] >= 1) covered++;
    if (count[i] >= 2) twice++;
  }
  return { set, inRange: total ? inside / total : 0, overlap: covered ? twice / covered : 1, coverage: covered / count.length };
}

export function fits(s: UvSetStats): boolean {
  return s.inRange >= MIN_IN_RANGE && s.overlap <= MAX_OVERLAP && s.coverage > 0;
}

/** The fitting set with the least overlap (ties: the lower index), or null. */
export function chooseUvSet(stats: UvSetStats[]): UvSetStats | null {
  let best: UvSetStats | null = null;
  for (const s of stats) if (fits(s) && (!best || s.overlap < best.overlap)) best = s;
  return best;
}
