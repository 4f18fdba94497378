// fadeatlas init on generated models of each shape a museum export takes: several materials, an
// embedded JPEG, a texture transform, Draco, a second UV set, an OBJ with two texture pages. Each
// result must validate and its atlas must hold the colours the model's materials define.
import { describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { NodeIO } from '@gltf-transform/core';
import { decode } from 'fast-png';
import { addTransformedRedBlue, solidPng, quad, newDoc, writeGlb } from '../../support/modelFixtures';
import sharp from 'sharp';
import { runInit, InitError, type InitOptions } from '../../../tools/init';
import { main } from '../../../tools/cli';
import { compressGlb } from '../../e2e/fixtures/compressGlb';
import { decodeSegmentationPng } from '../../../src/segmentation';
import { deltaE2000, srgb8ToLab, srgbToLinear, linearToSrgb } from '../../../src/colour';

const opts = (out: string, extra: Partial<InitOptions> = {}): InitOptions => ({ out, atlasSize: 64, fugitive: [], gutterPx: 2, seed: 1, ...extra });
const tmp = (): string => mkdtempSync(join(tmpdir(), 'fadeatlas-init-'));
const quiet = (): void => {};

/** Mean sRGB8 (averaged in linear light) of the atlas texels whose centre lies in the UV box. */
function meanIn(rgba: Uint8Array, w: number, h: number, u0: number, u1: number, v0: number, v1: number): [number, number, number] {
  const s = [0, 0, 0];
  let n = 0;
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
    const u = (x + 0.5) / w, v = (y + 0.5) / h;
    if (u < u0 || u > u1 || v < v0 || v > v1) continue;
    for (let c = 0; c < 3; c++) s[c] += srgbToLinear(rgba[4 * (y * w + x) + c] / 255);
    n++;
  }
  return s.map((x) => Math.round(255 * linearToSrgb(x / n))) as [number, number, number];
}

const dE = (a: [number, number, number], b: [number, number, number]): number => deltaE2000(srgb8ToLab(a), srgb8ToLab(b));
const factorToSrgb8 = (f: number[]): [number, number, number] => f.slice(0, 3).map((x) => Math.round(255 * linearToSrgb(x))) as [number, number, number];

async function validates(folder: string): Promise<void> {
  expect(await main(['validate', folder])).toBe(0);
}

describe('fadeatlas init on generated models', () => {
  it('bakes a multi-material GLB (a factor and a PNG texture) into one atlas, and the folder validates', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    const red = doc.createMaterial('red').setBaseColorFactor([0.8, 0.05, 0.02, 1]);
    const tex = doc.createTexture('green').setImage(solidPng(8, 8, () => [40, 160, 60])).setMimeType('image/png');
    const green = doc.createMaterial('green').setBaseColorTexture(tex);
    mesh.addPrimitive(quad(doc, 0, 0.5, 0, 1).setMaterial(red)).addPrimitive(quad(doc, 0.5, 1, 0, 1).setMaterial(green));
    const r = await runInit(await writeGlb(doc, dir), opts(join(dir, 'obj')), quiet);
    expect(r.atlas).toBe('baked');
    expect(dE(meanIn(r.rgba, 64, 64, 0.05, 0.45, 0.05, 0.95), factorToSrgb8([0.8, 0.05, 0.02]))).toBeLessThan(0.5);
    expect(dE(meanIn(r.rgba, 64, 64, 0.55, 0.95, 0.05, 0.95), [40, 160, 60])).toBeLessThan(0.5);
    expect(r.proposal.regions.length).toBe(2);
    expect(r.proposal.regions.every((x) => x.fugitive === false)).toBe(true);
    await validates(r.folder);
    // the written atlas is the one measured, at the declared size
    const png = decode(readFileSync(join(r.folder, 'atlas.png')));
    expect([png.width, png.height]).toEqual([r.manifest.model.atlas.widthPx, r.manifest.model.atlas.heightPx]);
    // and a region can be marked fugitive by its cluster id; an unknown id is refused by name
    const f = await runInit(await writeGlb(doc, dir), opts(join(dir, 'obj2'), { fugitive: ['c1'] }), quiet);
    expect(f.manifest.regions!.filter((x) => x.fugitive).map((x) => x.id)).toEqual(['c1']);
    await expect(runInit(join(dir, 'model.glb'), opts(join(dir, 'obj3'), { fugitive: ['c9'] }), quiet)).rejects.toThrow(/--fugitive c9: no such cluster/);
    // the folder bakes as it is: the fugitive cluster's texels get label 1 (the bake reads the re-written GLB)
    expect(await main(['bake', f.folder, '--no-ktx2'])).toBe(0);
    const labels = decodeSegmentationPng(new Uint8Array(readFileSync(join(f.folder, 'segmentation.png'))));
    const c1 = f.proposal.clusters.find((c) => c.id === 'c1')!;
    let ones = 0;
    for (let i = 0; i < labels.labels.length; i++) if (labels.labels[i] === 1) ones++;
    expect(ones / f.coverage.reduce((a, b) => a + b, 0)).toBeCloseTo(c1.share, 1);
  });

  it('keeps a model\'s own single atlas as it is', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    const bytes = solidPng(32, 16, (x) => [x * 8, 100, 200 - x * 4]);
    const m = doc.createMaterial('a').setBaseColorTexture(doc.createTexture('t').setImage(bytes).setMimeType('image/png'));
    mesh.addPrimitive(quad(doc, 0, 1, 0, 1).setMaterial(m));
    const r = await runInit(await writeGlb(doc, dir), opts(join(dir, 'obj')), quiet);
    expect(r.atlas).toBe('kept');
    expect(new Uint8Array(readFileSync(join(r.folder, 'atlas.png')))).toEqual(bytes);
    expect([r.manifest.model.atlas.widthPx, r.manifest.model.atlas.heightPx]).toEqual([32, 16]);
    await validates(r.folder);
  });

  it('decodes an embedded JPEG and multiplies it by the factor in linear light', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    const jpeg = new Uint8Array(await sharp({ create: { width: 16, height: 16, channels: 3, background: { r: 200, g: 120, b: 40 } } }).jpeg({ quality: 95 }).toBuffer());
    const decoded = await sharp(jpeg).raw().toBuffer();
    const m = doc.createMaterial('j').setBaseColorFactor([0.5, 1, 1, 1]).setBaseColorTexture(doc.createTexture('j').setImage(jpeg).setMimeType('image/jpeg'));
    mesh.addPrimitive(quad(doc, 0, 1, 0, 1).setMaterial(m));
    const r = await runInit(await writeGlb(doc, dir), opts(join(dir, 'obj')), quiet);
    const expected = [0.5 * srgbToLinear(decoded[0] / 255), srgbToLinear(decoded[1] / 255), srgbToLinear(decoded[2] / 255)];
    expect(dE(meanIn(r.rgba, 64, 64, 0.1, 0.9, 0.1, 0.9), factorToSrgb8(expected))).toBeLessThan(0.5);
    await validates(r.folder);
  });

  it('applies KHR_texture_transform (offset and scale pick the blue half of a red|blue texture)', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    addTransformedRedBlue(doc, mesh);
    const r = await runInit(await writeGlb(doc, dir), opts(join(dir, 'obj')), quiet);
    let blue = 0, n = 0;
    for (let i = 0; i < r.coverage.length; i++) if (r.coverage[i]) { n++; if (r.rgba[4 * i + 2] > 150 && r.rgba[4 * i] < 100) blue++; }
    expect(blue / n).toBeGreaterThan(0.95); // without the transform half would be red
    await validates(r.folder);
  });

  it('reads Draco- and meshopt-compressed GLBs to the same atlas as the plain one', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    mesh.addPrimitive(quad(doc, 0, 0.5, 0, 1).setMaterial(doc.createMaterial('a').setBaseColorFactor([0.1, 0.3, 0.7, 1])))
      .addPrimitive(quad(doc, 0.5, 1, 0, 1).setMaterial(doc.createMaterial('b').setBaseColorFactor([0.7, 0.6, 0.1, 1])));
    const plainPath = await writeGlb(doc, dir);
    const dracoPath = join(dir, 'draco.glb');
    writeFileSync(dracoPath, await compressGlb(new Uint8Array(readFileSync(plainPath)), 'draco'));
    expect(readFileSync(dracoPath).toString('latin1')).toContain('KHR_draco_mesh_compression');
    const plain = await runInit(plainPath, opts(join(dir, 'plain')), quiet);
    const draco = await runInit(dracoPath, opts(join(dir, 'draco')), quiet);
    for (const box of [[0.05, 0.45], [0.55, 0.95]]) {
      expect(dE(meanIn(draco.rgba, 64, 64, box[0], box[1], 0.05, 0.95), meanIn(plain.rgba, 64, 64, box[0], box[1], 0.05, 0.95))).toBeLessThan(0.5);
    }
    expect(readFileSync(join(draco.folder, 'model.glb')).toString('latin1')).not.toContain('KHR_draco_mesh_compression');
    await validates(draco.folder);
    // meshopt (reordered, quantised) too: the re-written GLB is plain floats
    const meshoptPath = join(dir, 'meshopt.glb');
    writeFileSync(meshoptPath, await compressGlb(new Uint8Array(readFileSync(plainPath)), 'meshopt'));
    const mo = await runInit(meshoptPath, opts(join(dir, 'meshopt')), quiet);
    expect(dE(meanIn(mo.rgba, 64, 64, 0.05, 0.45, 0.05, 0.95), meanIn(plain.rgba, 64, 64, 0.05, 0.45, 0.05, 0.95))).toBeLessThan(0.5);
    const moGlb = readFileSync(join(mo.folder, 'model.glb')).toString('latin1');
    expect(moGlb).not.toContain('EXT_meshopt_compression');
    expect(moGlb).not.toContain('KHR_mesh_quantization');
    await validates(mo.folder);
  });

  it('chooses a second UV set when the first overlaps, and writes it as TEXCOORD_0', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    // both quads use all of TEXCOORD_0 (overlap); TEXCOORD_1 puts them side by side
    const a = quad(doc, 0, 1, 0, 1, [0, 0, 0.5, 0, 0.5, 1, 0, 1]).setMaterial(doc.createMaterial('a').setBaseColorFactor([0.6, 0.05, 0.05, 1]));
    const b = quad(doc, 0, 1, 0, 1, [0.5, 0, 1, 0, 1, 1, 0.5, 1]).setMaterial(doc.createMaterial('b').setBaseColorFactor([0.05, 0.05, 0.6, 1]));
    mesh.addPrimitive(a).addPrimitive(b);
    const r = await runInit(await writeGlb(doc, dir), opts(join(dir, 'obj')), quiet);
    expect(r.uvSet).toBe(1);
    expect(r.uvStats.find((s) => s.set === 0)!.overlap).toBeGreaterThan(0.5);
    expect(dE(meanIn(r.rgba, 64, 64, 0.05, 0.45, 0.05, 0.95), factorToSrgb8([0.6, 0.05, 0.05]))).toBeLessThan(0.5);
    expect(dE(meanIn(r.rgba, 64, 64, 0.55, 0.95, 0.05, 0.95), factorToSrgb8([0.05, 0.05, 0.6]))).toBeLessThan(0.5);
    const written = await new NodeIO().read(join(r.folder, 'model.glb'));
    const uv0 = written.getRoot().listMeshes()[0].listPrimitives()[1].getAttribute('TEXCOORD_0')!.getArray();
    expect(Array.from(uv0!)).toEqual([0.5, 0, 1, 0, 1, 1, 0.5, 1]);
    await validates(r.folder);
  });

  it('reads an OBJ with two texture pages and lays the pages out side by side', async () => {
    const dir = tmp();
    writeFileSync(join(dir, 'page1.png'), solidPng(8, 8, () => [200, 30, 30]));
    writeFileSync(join(dir, 'page2.png'), solidPng(8, 8, () => [30, 30, 200]));
    writeFileSync(join(dir, 'scan.mtl'), 'newmtl p1\nKd 1 1 1\nmap_Kd page1.png\nnewmtl p2\nKd 1 1 1\nmap_Kd page2.png\n');
    writeFileSync(join(dir, 'scan.obj'), [
      'mtllib scan.mtl', 'v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'v 2 0 0', 'v 2 1 0',
      'vt 0 0', 'vt 1 0', 'vt 1 1', 'vt 0 1',
      'usemtl p1', 'f 1/1 2/2 3/3 4/4', 'usemtl p2', 'f 2/1 5/2 6/3 3/4', ''].join('\n'));
    const logs: string[] = [];
    const r = await runInit(join(dir, 'scan.obj'), opts(join(dir, 'obj'), { metresPerUnit: 0.5 }), (l) => logs.push(l));
    expect(logs.join('\n')).toMatch(/laid the 2 pages out side by side/);
    const reds = r.proposal.clusters.filter((c) => c.meanSrgb8[0] > 150 && c.meanSrgb8[2] < 80);
    const blues = r.proposal.clusters.filter((c) => c.meanSrgb8[2] > 150 && c.meanSrgb8[0] < 80);
    expect([reds.length, blues.length]).toEqual([1, 1]);
    expect(reds[0].share).toBeGreaterThan(0.4);
    expect(blues[0].share).toBeGreaterThan(0.4);
    // MTL materials are matte dielectrics: not glTF's default metallicFactor 1 (a metal without diffuse)
    const written = await new NodeIO().read(join(r.folder, 'model.glb'));
    expect(written.getRoot().listMaterials().map((m) => [m.getMetallicFactor(), m.getRoughnessFactor()])).toEqual([[0, 1], [0, 1]]);
    await validates(r.folder);
  });

  it('warns when most of the surface is a metal (glTF\'s default metallicFactor 1), not for a few metal parts', async () => {
    const dir = tmp();
    const make = (metalSmall: boolean, metalLarge: boolean) => {
      const { doc, mesh } = newDoc();
      const mat = (name: string, metal: boolean) => (metal ? doc.createMaterial(name) : doc.createMaterial(name).setMetallicFactor(0));
      // a small part (u 0..0.2, 20 % of the area) and a large one (u 0.2..1)
      mesh.addPrimitive(quad(doc, 0, 0.2, 0, 1).setMaterial(mat('bolt', metalSmall))).addPrimitive(quad(doc, 0.2, 1, 0, 1).setMaterial(mat('velvet', metalLarge)));
      return doc;
    };
    const warnings = async (doc: ReturnType<typeof make>, name: string) => (await runInit(await writeGlb(doc, dir, `${name}.glb`), opts(join(dir, name)), quiet)).warnings.join('\n');
    expect(await warnings(make(true, true), 'all')).toMatch(/^100 % of the surface has a fully metallic material \("bolt", "velvet": metallicFactor 0\.5 or more/m);
    expect(await warnings(make(false, true), 'large')).toMatch(/^80 % of the surface has a fully metallic material \("velvet"/m);
    expect(await warnings(make(true, false), 'small')).not.toMatch(/metallic/);
  });

    it('refuses what it cannot use, by name', async () => {
    const dir = tmp();
    writeFileSync(join(dir, 'x.stl'), 'solid');
    await expect(runInit(join(dir, 'x.stl'), opts(join(dir, 'o')), quiet)).rejects.toThrow(/init reads \.glb, \.gltf and \.obj/);
    writeFileSync(join(dir, 'bad.glb'), 'not a glb');
    await expect(runInit(join(dir, 'bad.glb'), opts(join(dir, 'o')), quiet)).rejects.toThrow(/bad\.glb: is not a readable GLB/);
    const { doc, mesh } = newDoc();
    mesh.addPrimitive(quad(doc, 0, 1, 0, 1));
    await expect(runInit(await writeGlb(doc, dir), opts(join(dir, 'o'), { variant: 'Navy' }), quiet)).rejects.toThrow(/--variant Navy: the model has no KHR_materials_variants/);
    expect(InitError).toBeDefined();
  });
});
