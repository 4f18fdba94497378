// Multi-page exports (photogrammetry OBJ with one texture page per material, each page's UVs
// filling 0..1) overlap in UV as a whole, but each page alone fits: a fresh UV set lays the pages
// out side by side in a grid, each inset by a gutter, so one atlas holds every page.
import type { Document, Primitive } from '@gltf-transform/core';
import type { BaseColourSource } from './baseColourSource';
import { fits, uvArrayOf, uvSetStats } from './uvSets';

/** Groups the primitives by material; returns the new set's index, or null when a page alone does not fit. */
export function layOutPages(document: Document, prims: Primitive[], sources: BaseColourSource[], set: number, atlasSize: number, gutterPx: number): number | null {
  const groups = new Map<unknown, Primitive[]>();
  prims.forEach((p, i) => {
    const key = sources[i].material;
    groups.set(key, [...(groups.get(key) ?? []), p]);
  });
  if (groups.size < 2) return null;
  for (const g of groups.values()) if (!fits(uvSetStats(g, set))) return null;
  const n = Math.ceil(Math.sqrt(groups.size));
  const cellPx = atlasSize / n;
  const pad = Math.min(0.25, (gutterPx + 1) / cellPx);
  let newSet = 0;
  while (prims.some((p) => p.getAttribute(`TEXCOORD_${newSet}`))) newSet++;
  const buffer = document.getRoot().listBuffers()[0] ?? document.createBuffer();
  let cell = 0;
  for (const g of groups.values()) {
    const cx = cell % n, cy = Math.floor(cell / n);
    for (const p of g) {
      const uv = uvArrayOf(p, set)!;
      const out = new Float32Array(uv.length);
      for (let i = 0; i < uv.length; i += 2) {
        out[i] = (cx + pad + uv[i] * (1 - 2 * pad)) / n;
        out[i + 1] = (cy + pad + uv[i + 1] * (1 - 2 * pad)) / n;
      }
      p.setAttribute(`TEXCOORD_${newSet}`, document.createAccessor().setType('VEC2').setArray(out).setBuffer(buffer));
    }
    cell++;
  }
  return newSet;
}
