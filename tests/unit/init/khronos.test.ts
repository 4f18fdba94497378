// The three Khronos samples (copies in tests/e2e/fixtures/khronos-*, from ../shared/data) through fadeatlas init: each folder validates and its
// atlas shows the sample's own colours, against values computed here independently of the bake
// (the texture's mean in linear light x the material factor; the sofa's factors), in CIEDE2000.
import { describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decode } from 'fast-png';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { runInit, type InitOptions } from '../../../tools/init';
import { main } from '../../../tools/cli';
import { rgba8OfPng } from '../../../tools/pngRgba';
import { rasteriseUvCoverage } from '../../../src/segmentation';
import { deltaE2000, srgb8ToLab, srgbToLinear, linearToSrgb } from '../../../src/colour';

// The samples live in the repo (tests/e2e/fixtures/khronos-*, each with its SOURCE.md and licence).
const fixtures = fileURLToPath(new URL('../../e2e/fixtures/', import.meta.url));

const SIZE = 256;
const opts = (out: string, extra: Partial<InitOptions> = {}): InitOptions => ({ out, atlasSize: SIZE, fugitive: [], gutterPx: 2, seed: 1, ...extra });
const tmp = (): string => mkdtempSync(join(tmpdir(), 'fadeatlas-khronos-'));

type Rgb = [number, number, number];
const toSrgb8 = (lin: number[]): Rgb => lin.map((x) => Math.round(255 * linearToSrgb(Math.min(1, x)))) as Rgb;
const dE = (a: Rgb, b: Rgb): number => deltaE2000(srgb8ToLab(a), srgb8ToLab(b));

/** Mean linear RGB of the atlas texels in `mask`. */
function meanLinear(rgba: Uint8Array, mask: Uint8Array): number[] {
  const s = [0, 0, 0];
  let n = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    n++;
    for (let c = 0; c < 3; c++) s[c] += srgbToLinear(rgba[4 * i + c] / 255);
  }
  return s.map((x) => x / n);
}

/** Mean linear RGB of a PNG file, every texel counted once (one tile of a tiled texture). */
function meanLinearOfPng(path: string): number[] {
  const png = decode(readFileSync(path));
  const rgba = rgba8OfPng(png)!;
  return meanLinear(rgba, new Uint8Array(png.width * png.height).fill(1));
}

/** Texels whose centre lies in one mesh's triangles in UV set `set` (the segmentation module's raster, not the bake's). */
async function maskOf(file: string, meshIndex: number, set: number): Promise<Uint8Array> {
  const doc = await new NodeIO().registerExtensions(ALL_EXTENSIONS).read(file);
  const prim = doc.getRoot().listMeshes()[meshIndex].listPrimitives()[0];
  const uv = prim.getAttribute(`TEXCOORD_${set}`)!.getArray() as Float32Array;
  const idx = Uint32Array.from(prim.getIndices()!.getArray()!);
  return rasteriseUvCoverage(uv, idx, SIZE, SIZE, 'centre');
}

describe('fadeatlas init on the Khronos samples', () => {
  it('SheenChair: bakes on its 0..1 UV set (TEXCOORD_1); the fabric shows chair_fabric_albedo x factor, both variants', async () => {
    const chair = join(fixtures, 'khronos-sheenchair', 'SheenChair.gltf');
    const albedo = meanLinearOfPng(join(fixtures, 'khronos-sheenchair', 'chair_fabric_albedo.png'));
    const fabric = await maskOf(chair, 0, 1);
    for (const [variant, factor] of [[undefined, [0.883, 0.035, 0]], ['Peacock Velvet', [0, 0.094, 0.099]]] as const) {
      const r = await runInit(chair, opts(join(tmp(), 'chair'), { variant }), () => {});
      expect(r.uvSet).toBe(1);
      expect(r.atlas).toBe('baked');
      const got = toSrgb8(meanLinear(r.rgba, fabric));
      const want = toSrgb8(albedo.map((a, c) => a * factor[c]));
      const d = dE(got, want);
      console.log(`SheenChair ${variant ?? 'default (Mango)'} fabric: atlas mean sRGB ${got}, albedo x factor ${want}, ΔE00 ${d.toFixed(2)}`);
      expect(d).toBeLessThan(2);
      expect(await main(['validate', r.folder])).toBe(0);
    }
  }, 60000);

  it('GlamVelvetSofa: colour only in factors; each part of the atlas shows its material factor, default and Pale Pink', async () => {
    const sofa = join(fixtures, 'khronos-glamvelvetsofa', 'GlamVelvetSofa.glb');
    const doc = await new NodeIO().registerExtensions(ALL_EXTENSIONS).read(sofa);
    const factorOf = (name: string): number[] => doc.getRoot().listMaterials().find((m) => m.getName() === name)!.getBaseColorFactor().slice(0, 3);
    const masks = await Promise.all([0, 1, 2].map((m) => maskOf(sofa, m, 0)));
    for (const [variant, fabricMaterial] of [[undefined, 'GlamVelvetSofa_fabric_navy'], ['Pale Pink', 'GlamVelvetSofa_fabric_palepink']] as const) {
      const r = await runInit(sofa, opts(join(tmp(), 'sofa'), { variant }), () => {});
      const expected = [factorOf('GlamVelvetSofa_legs'), factorOf(fabricMaterial), factorOf('GlamVelvetSofa_feet')];
      for (let m = 0; m < 3; m++) {
        // texels on a chart border can blend with a neighbour's; the mean over the part stays its factor
        const got = toSrgb8(meanLinear(r.rgba, masks[m]));
        const d = dE(got, toSrgb8(expected[m]));
        console.log(`GlamVelvetSofa ${variant ?? 'default'} mesh ${m}: atlas ${got} vs factor ${toSrgb8(expected[m])}, ΔE00 ${d.toFixed(2)}`);
        expect(d).toBeLessThan(1);
      }
      expect(await main(['validate', r.folder])).toBe(0);
    }
  }, 60000);

  it('SheenCloth: the 30x tiled, flipped texture (KHR_texture_transform) averages to its own colour; the 11 cm size is flagged', async () => {
    const cloth = join(fixtures, 'khronos-sheencloth', 'SheenCloth.gltf');
    const r = await runInit(cloth, opts(join(tmp(), 'cloth')), () => {});
    const all = new Uint8Array(SIZE * SIZE);
    for (let i = 0; i < all.length; i++) all[i] = r.coverage[i];
    const got = toSrgb8(meanLinear(r.rgba, all));
    const want = toSrgb8(meanLinearOfPng(join(fixtures, 'khronos-sheencloth', 'technicalFabricSmall_basecolor_256.png')));
    const d = dE(got, want);
    console.log(`SheenCloth: atlas mean ${got} vs texture mean ${want}, ΔE00 ${d.toFixed(2)}`);
    expect(d).toBeLessThan(2);
    expect(r.warnings.join('\n')).toMatch(/model\.metresPerUnit: the model is 0\.0721 m across \(0\.0721 file units x metresPerUnit 1\); a garment is 0\.2-3 m/);
    expect(await main(['validate', r.folder])).toBe(0);
    // At --metres-per-unit 10 the camera and lights are in metres as the app scales the model: ten
    // times as far from the origin (before, they stayed in file units, inside the enlarged cloth).
    const big = await runInit(cloth, opts(join(tmp(), 'cloth10'), { metresPerUnit: 10 }), () => {});
    const cam = (f: string): number[] => (JSON.parse(readFileSync(join(f, 'object.json'), 'utf8')) as { camera: { position: number[] } }).camera.position;
    cam(big.folder).forEach((v, k) => expect(v).toBeCloseTo(10 * cam(r.folder)[k], 3));
  }, 60000);
});
