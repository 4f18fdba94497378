// The GLBs load in an independent reader (glTF-Transform) with the triangle count truth.json
// states and all UVs inside 0..1 and inside their chart; the demo and paper scales meet their sizes.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { NodeIO } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import { layoutAtlas } from '../../../tools/demo/atlasLayout';
import { DEMO_SCALES } from '../../../tools/demo/demoScale';
import { dressGarment } from '../../../tools/demo/dressGarment';
import { panelGrid } from '../../../tools/demo/garmentMesh';
import { kimonoGarment } from '../../../tools/demo/kimonoGarment';
import { readJson, readPng, testScaleFixture } from './generatedFixture';

interface Truth {
  triangleCount: number;
  vertexCount: number;
  atlasSizePx: number;
  charts: Array<{ panel: string; x0: number; y0: number; w: number; h: number }>;
}

describe.each(['kimono', 'dress'])('%s model', (id) => {
  const fx = testScaleFixture();
  const truth = readJson<Truth>(join(fx.truthDir, id, 'truth.json'));

  it('loads with glTF-Transform: triangles as truth.json says, UVs in 0..1, unit normals and tangents', async () => {
    const doc = await new NodeIO().readBinary(new Uint8Array(readFileSync(join(fx.outDir, id, 'model.glb'))));
    const prims = doc.getRoot().listMeshes().flatMap((m) => m.listPrimitives());
    expect(prims).toHaveLength(1);
    const prim = prims[0];
    expect(prim.getIndices()!.getCount() / 3).toBe(truth.triangleCount);
    const uv = prim.getAttribute('TEXCOORD_0')!.getArray()!;
    expect(uv.length / 2).toBe(truth.vertexCount);
    let inside = true;
    for (let i = 0; i < uv.length; i++) if (!(uv[i] >= 0 && uv[i] <= 1)) inside = false;
    expect(inside).toBe(true);
    // Every vertex's UV lies in one of the charts (in texels, edges included).
    const n = truth.atlasSizePx;
    let outside = 0;
    for (let i = 0; i < uv.length; i += 2) {
      const x = uv[i] * n;
      const y = uv[i + 1] * n;
      if (!truth.charts.some((c) => x >= c.x0 - 1e-3 && x <= c.x0 + c.w + 1e-3 && y >= c.y0 - 1e-3 && y <= c.y0 + c.h + 1e-3)) outside++;
    }
    expect(outside).toBe(0);
    const nrm = prim.getAttribute('NORMAL')!.getArray()!;
    const tan = prim.getAttribute('TANGENT')!.getArray()!;
    for (let i = 0; i < nrm.length / 3; i += 97) {
      expect(Math.hypot(nrm[i * 3], nrm[i * 3 + 1], nrm[i * 3 + 2])).toBeCloseTo(1, 4);
      expect(Math.hypot(tan[i * 4], tan[i * 4 + 1], tan[i * 4 + 2])).toBeCloseTo(1, 4);
      expect(Math.abs(tan[i * 4 + 3])).toBe(1);
      // Tangent perpendicular to the normal.
      expect(Math.abs(nrm[i * 3] * tan[i * 4] + nrm[i * 3 + 1] * tan[i * 4 + 1] + nrm[i * 3 + 2] * tan[i * 4 + 2])).toBeLessThan(1e-4);
    }
    const pos = prim.getAttribute('POSITION')!;
    // Metres: a garment between 1 and 2.5 m tall.
    const height = pos.getMax([0, 0, 0])[1] - pos.getMin([0, 0, 0])[1];
    expect(height).toBeGreaterThan(1);
    expect(height).toBeLessThan(2.5);
  });

  it('atlas PNG has the size truth.json states', () => {
    const png = readPng(join(fx.outDir, id, 'atlas.png'));
    expect([png.width, png.height, png.channels]).toEqual([truth.atlasSizePx, truth.atlasSizePx, 3]);
  });
});

describe('scales', () => {
  const triangles = (g: ReturnType<typeof kimonoGarment>, target: number): number =>
    panelGrid(g.panels, target).reduce((a, [nu, nv]) => a + 2 * nu * nv, 0);

  it('demo scale: 20-60k triangles, 2048 atlas, charts apart by >= 8 px gutters', () => {
    for (const g of [kimonoGarment(1), dressGarment(2)]) {
      const t = triangles(g, DEMO_SCALES.demo.targetTriangles);
      expect(t).toBeGreaterThan(20000);
      expect(t).toBeLessThan(60000);
      const layout = layoutAtlas(g.panels, DEMO_SCALES.demo.atlasPx, DEMO_SCALES.demo.gutterPx);
      expect(layout.sizePx).toBe(2048);
      const c = layout.charts;
      for (let i = 0; i < c.length; i++) {
        expect(c[i].x0).toBeGreaterThanOrEqual(8);
        expect(c[i].y0).toBeGreaterThanOrEqual(8);
        expect(c[i].x0 + c[i].w).toBeLessThanOrEqual(2048 - 8);
        expect(c[i].y0 + c[i].h).toBeLessThanOrEqual(2048 - 8);
        for (let j = i + 1; j < c.length; j++) {
          const gapX = Math.max(c[j].x0 - (c[i].x0 + c[i].w), c[i].x0 - (c[j].x0 + c[j].w));
          const gapY = Math.max(c[j].y0 - (c[i].y0 + c[i].h), c[i].y0 - (c[j].y0 + c[j].h));
          expect(Math.max(gapX, gapY), `${g.panels[i].id} / ${g.panels[j].id}`).toBeGreaterThanOrEqual(8);
        }
      }
    }
  });

  it('paper scale: >= 300k triangles and a 4096 atlas', () => {
    expect(DEMO_SCALES.paper.atlasPx).toBe(4096);
    for (const g of [kimonoGarment(1), dressGarment(2)]) expect(triangles(g, DEMO_SCALES.paper.targetTriangles)).toBeGreaterThanOrEqual(300000);
  });
});
