// Issue 18: `fadeatlas init` reads KHR_materials_sheen into model.sheen. The expected values are read
// here straight from the sample's JSON (factors) and its sheen texture (mean), not through the module.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decode } from 'fast-png';
import { readModel } from '../../../tools/init/readModel';
import { materialFor } from '../../../tools/init/baseColourSource';
import { modelSheen } from '../../../tools/init/modelSheen';
import { srgbToLinear } from '../../../src/colour';
import type { Primitive } from '@gltf-transform/core';

// The Khronos samples' copies in the repo (tests/e2e/fixtures/khronos-*, each with its SOURCE.md and licence).
const data = fileURLToPath(new URL('../../e2e/fixtures/', import.meta.url));

async function sheenOf(path: string, variant?: string) {
  const { document } = await readModel(path);
  const prims: Primitive[] = document.getRoot().listMeshes().flatMap((m) => m.listPrimitives());
  return modelSheen(prims, prims.map((p) => materialFor(p, variant)));
}

describe('init: the model sheen from KHR_materials_sheen', () => {
  it('SheenChair: the fabric of each variant (the largest sheen material) with its factors', async () => {
    const gltf = JSON.parse(readFileSync(join(data, 'khronos-sheenchair', 'SheenChair.gltf'), 'utf8'));
    for (const [variant, name] of [['Mango Velvet', 'fabric Mystere Mango Velvet'], ['Peacock Velvet', 'fabric Mystere Peacock Velvet']]) {
      const want = gltf.materials.find((m: { name: string }) => m.name === name).extensions.KHR_materials_sheen;
      const got = await sheenOf(join(data, 'khronos-sheenchair', 'SheenChair.gltf'), variant);
      console.log(`${variant}: ${JSON.stringify(got)}`);
      expect(got?.material).toBe(name);
      got!.sheen.colour.forEach((c, k) => expect(c).toBeCloseTo(want.sheenColorFactor[k], 3));
      expect(got!.sheen.roughness).toBeCloseTo(want.sheenRoughnessFactor, 3);
      expect(got!.share).toBeGreaterThan(0.3);
    }
  });

  it('SheenCloth: factor x the mean of the sheen texture (colour sRGB-decoded, roughness from its alpha)', async () => {
    const png = decode(readFileSync(join(data, 'khronos-sheencloth', 'technicalFabricSmall_sheen_256.png')));
    const ch = png.channels, n = png.width * png.height;
    const mean = [0, 0, 0, 0];
    for (let i = 0; i < n; i++) {
      for (let k = 0; k < 3; k++) mean[k] += srgbToLinear(png.data[i * ch + k] / 255) / n;
      mean[3] += (ch === 4 ? png.data[i * ch + 3] / 255 : 1) / n;
    }
    const got = await sheenOf(join(data, 'khronos-sheencloth', 'SheenCloth.gltf'));
    console.log(`SheenCloth: ${JSON.stringify(got)}; texture mean ${mean.map((v) => v.toFixed(4)).join(', ')}`);
    got!.sheen.colour.forEach((c, k) => expect(c).toBeCloseTo(mean[k], 3));
    expect(got!.sheen.roughness).toBeCloseTo(mean[3], 3);
  });
});
