// The baked segmentation atlases of both demo objects (npm run demo bakes them with the same
// `fadeatlas bake` a curator runs) against the generator's true fugitive mask.
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { decode } from 'fast-png';
import { decodeSegmentationPng, rasteriseUvCoverage } from '../../../src/segmentation';
import { readMeshData } from '../../../tools/glbMesh';

const root = new URL('../../../', import.meta.url);

describe.each(['kimono', 'dress'])('baked segmentation of %s', (id) => {
  it('matches the true fugitive mask with IoU >= 0.97 over the texels the mesh samples', async () => {
    const segUrl = new URL(`public/datasets/${id}/segmentation.png`, root);
    const truthUrl = new URL(`generated/truth/${id}/fugitive-mask.png`, root);
    if (!existsSync(segUrl) || !existsSync(truthUrl)) throw new Error(`${id}: demo data missing; run \`npm run demo\` first`);
    const { labels, width, height } = decodeSegmentationPng(readFileSync(segUrl));
    const truth = decode(readFileSync(truthUrl));
    expect([truth.width, truth.height]).toEqual([width, height]);
    const manifest = JSON.parse(readFileSync(new URL(`public/datasets/${id}/object.json`, root), 'utf8')) as { regions: { id: string; fugitive?: boolean }[] };
    const ground = manifest.regions.findIndex((r) => r.fugitive !== false) + 1;
    // Gutter texels carry labels dilated outward by design (seam safety); the truth is defined on
    // the charts, so the comparison runs over the texels the mesh's UV triangles cover.
    const mesh = await readMeshData(readFileSync(new URL(`public/datasets/${id}/model.glb`, root)));
    const coverage = rasteriseUvCoverage(mesh.uvs, mesh.indices, width, height, 'centre');
    let inter = 0;
    let union = 0;
    for (let i = 0; i < width * height; i++) {
      if (!coverage[i]) continue;
      const t = (truth.data as Uint8Array)[i * truth.channels] === 255;
      const s = labels[i] === ground;
      if (t && s) inter++;
      if (t || s) union++;
    }
    const iou = inter / union;
    console.log(`${id}: baked ground IoU ${iou.toFixed(4)}`);
    expect(iou).toBeGreaterThanOrEqual(0.97);
  });
});
