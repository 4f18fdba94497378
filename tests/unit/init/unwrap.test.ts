// Issue 15 item 1: a fresh non-overlapping UV layout by xatlas where no UV set can hold the atlas.
// On the Khronos SheenChair (a real export, in the repo as a test fixture) asked for a fresh layout,
// every part keeps its surface (the same triangles, the same area) and its own colours: each part's
// atlas mean against its base colour averaged over its 3D surface by random points, no atlas involved
// (xatlas's uniform texel density makes the two the same; the chair's own 0..1 set weights its wood
// unevenly, 5.2 CIEDE2000 off); on a generated model with no UV set at all, big enough that xatlas gets it in pieces, every triangle
// comes back once with its own positions. Without an unwrapper, init says what is missing.
import { describe, expect, it } from 'vitest';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { Document, NodeIO, type Primitive } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import { parseInitArgs, runInit, InitError, type InitOptions } from '../../../tools/init';
import { main } from '../../../tools/cli';
import { initCore } from '../../../src/init';
import { cutIntoPieces, MAX_PIECE_VERTICES } from '../../../src/init/unwrap';
import { modelIo } from '../../../tools/modelIo';
import { decodeImage } from '../../../tools/init/decodeImage';
import { rasteriseUvCoverage } from '../../../src/segmentation';
import { deltaE2000, srgb8ToLab, srgbToLinear, linearToSrgb } from '../../../src/colour';
import { writeGlb } from '../../support/modelFixtures';
import sharp from 'sharp';
import type { Transform } from '@gltf-transform/extensions';

const chair = fileURLToPath(new URL('../../e2e/fixtures/khronos-sheenchair/SheenChair.gltf', import.meta.url));
const SIZE = 512;
const opts = (out: string, extra: Partial<InitOptions> = {}): InitOptions => ({ out, atlasSize: SIZE, fugitive: [], gutterPx: 2, seed: 1, ...extra });
const tmp = (): string => mkdtempSync(join(tmpdir(), 'fadeatlas-unwrap-'));
type Rgb = [number, number, number];

async function readGlb(path: string): Promise<Document> {
  return new NodeIO().registerExtensions(ALL_EXTENSIONS).read(path);
}

function trianglesOf(p: Primitive): Uint32Array {
  const ind = p.getIndices()?.getArray();
  return ind ? Uint32Array.from(ind) : Uint32Array.from({ length: p.getAttribute('POSITION')!.getCount() }, (_, i) => i);
}

/** Surface area of a primitive in its own units, and each triangle as a sorted key of its corner positions. */
function surface(p: Primitive): { area: number; keys: string[] } {
  const pos = p.getAttribute('POSITION')!;
  const idx = trianglesOf(p);
  const a = [0, 0, 0], b = [0, 0, 0], c = [0, 0, 0];
  let area = 0;
  const keys: string[] = [];
  for (let t = 0; t < idx.length; t += 3) {
    pos.getElement(idx[t], a);
    pos.getElement(idx[t + 1], b);
    pos.getElement(idx[t + 2], c);
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    area += 0.5 * Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
    keys.push([a, b, c].map((x) => x.map((q) => q.toFixed(5)).join(',')).sort().join('|'));
  }
  return { area, keys: keys.sort() };
}

/** Mean sRGB8 (averaged in linear light) of the atlas texels whose centre lies in a primitive's TEXCOORD_<set>. */
function meanOver(rgba: Uint8Array, p: Primitive, set: number, size: number): Rgb {
  const uv = Float32Array.from(p.getAttribute(`TEXCOORD_${set}`)!.getArray()!);
  const mask = rasteriseUvCoverage(uv, trianglesOf(p), size, size, 'centre');
  const s = [0, 0, 0];
  let n = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    n++;
    for (let c = 0; c < 3; c++) s[c] += srgbToLinear(rgba[4 * i + c] / 255);
  }
  return s.map((x) => Math.round(255 * linearToSrgb(x / n))) as Rgb;
}

const dE = (a: Rgb, b: Rgb): number => deltaE2000(srgb8ToLab(a), srgb8ToLab(b));

/**
 * A part's own colour with no atlas at all: its base colour (texture through its UV set and
 * KHR_texture_transform, x factor) averaged over its 3D surface by random points, each triangle
 * sampled in proportion to its area (the texture read at the nearest texel, wrapping).
 */
async function surfaceMean(p: Primitive, samples: number): Promise<Rgb> {
  const m = p.getMaterial()!;
  const factor = m.getBaseColorFactor();
  const info = m.getBaseColorTextureInfo();
  const tex = m.getBaseColorTexture();
  const image = tex ? await sharp(Buffer.from(tex.getImage()!)).ensureAlpha().raw().toBuffer({ resolveWithObject: true }) : null;
  const t = info?.getExtension<Transform>('KHR_texture_transform');
  const [ox, oy] = t?.getOffset() ?? [0, 0];
  const [sx, sy] = t?.getScale() ?? [1, 1];
  const r = t?.getRotation() ?? 0;
  const set = t?.getTexCoord() ?? info?.getTexCoord() ?? 0;
  const pos = p.getAttribute('POSITION')!;
  const uvs = p.getAttribute(`TEXCOORD_${set}`)!;
  const idx = trianglesOf(p);
  const areas: number[] = [];
  const a = [0, 0, 0], b = [0, 0, 0], c = [0, 0, 0];
  for (let k = 0; k < idx.length; k += 3) {
    pos.getElement(idx[k], a); pos.getElement(idx[k + 1], b); pos.getElement(idx[k + 2], c);
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    areas.push(0.5 * Math.hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]));
  }
  const total = areas.reduce((x, y) => x + y, 0);
  let seed = 12345;
  const rand = (): number => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const sum = [0, 0, 0];
  let n = 0;
  const ua = [0, 0], ub = [0, 0], uc = [0, 0];
  for (let k = 0; k < areas.length; k++) {
    const count = (areas[k] / total) * samples;
    let todo = Math.floor(count) + (rand() < count % 1 ? 1 : 0);
    uvs.getElement(idx[3 * k], ua); uvs.getElement(idx[3 * k + 1], ub); uvs.getElement(idx[3 * k + 2], uc);
    while (todo-- > 0) {
      let w1 = rand(), w2 = rand();
      if (w1 + w2 > 1) { w1 = 1 - w1; w2 = 1 - w2; }
      const w0 = 1 - w1 - w2;
      const u = w0 * ua[0] + w1 * ub[0] + w2 * uc[0], v = w0 * ua[1] + w1 * ub[1] + w2 * uc[1];
      let rgb = [1, 1, 1];
      if (image) {
        // KHR_texture_transform as three.js applies it: scale, then rotation, then offset.
        const tu = Math.cos(r) * sx * u + Math.sin(r) * sy * v + ox;
        const tv = -Math.sin(r) * sx * u + Math.cos(r) * sy * v + oy;
        const { width, height } = image.info;
        const x = ((Math.floor(tu * width) % width) + width) % width, y = ((Math.floor(tv * height) % height) + height) % height;
        const o = (y * width + x) * 4;
        rgb = [0, 1, 2].map((ch) => srgbToLinear(image.data[o + ch] / 255));
      }
      for (let ch = 0; ch < 3; ch++) sum[ch] += rgb[ch] * factor[ch];
      n++;
    }
  }
  return sum.map((x) => Math.round(255 * linearToSrgb(x / n))) as Rgb;
}

describe('fadeatlas init: a fresh UV layout by xatlas', () => {
  it('SheenChair with --uv new: the same surfaces, no overlap, and each part its own colours (its base colour averaged over its 3D surface)', async () => {
    const original = await readGlb(chair);
    const origPrims = original.getRoot().listMeshes().map((m) => m.listPrimitives()[0]);
    const log: string[] = [];
    const fresh = await runInit(chair, opts(join(tmp(), 'chair-new'), { unwrap: true }), (l) => log.push(l));
    const own = await runInit(chair, opts(join(tmp(), 'chair-own')), () => {});
    console.log(log.filter((l) => /unwrapped|fresh/.test(l)).join('\n'));
    expect(own.uvSet).toBe(1);
    const stats = fresh.uvStats.find((s) => s.set === fresh.uvSet)!;
    expect(fresh.uvSet).toBe(2); // the chair has sets 0 and 1
    expect(stats.inRange).toBe(1);
    expect(stats.overlap).toBeLessThan(0.002);
    expect(stats.coverage).toBeGreaterThan(0.3);
    expect(await main(['validate', fresh.folder])).toBe(0);
    const freshDoc = await readGlb(join(fresh.folder, 'model.glb'));
    const ownDoc = await readGlb(join(own.folder, 'model.glb'));
    const freshPrims = freshDoc.getRoot().listMeshes().map((m) => m.listPrimitives()[0]);
    const ownPrims = ownDoc.getRoot().listMeshes().map((m) => m.listPrimitives()[0]);
    expect(freshPrims.length).toBe(origPrims.length);
    for (const [i, p] of freshPrims.entries()) {
      const before = surface(origPrims[i]);
      const after = surface(p);
      // Split at the seams: more vertices, the same triangles at the same places.
      expect(p.getAttribute('POSITION')!.getCount()).toBeGreaterThanOrEqual(origPrims[i].getAttribute('POSITION')!.getCount());
      expect(after.keys).toEqual(before.keys);
      expect(Math.abs(after.area - before.area) / before.area).toBeLessThan(1e-6);
      // Every attribute came along (normals, tangents, the old UV sets after the fresh one).
      expect(p.listSemantics().sort()).toEqual([...origPrims[i].listSemantics(), 'TEXCOORD_2'].sort());
      // xatlas gives every part the same texel density, so the fresh atlas's mean over a part is its
      // surface mean; the chair's own set does not (its wood is laid out unevenly).
      const truth = await surfaceMean(origPrims[i], 200_000);
      const got = meanOver(fresh.rgba, p, 0, SIZE);
      const viaOwn = meanOver(own.rgba, ownPrims[i], 0, SIZE);
      const d = dE(got, truth);
      console.log(`SheenChair part ${i} (${origPrims[i].getMaterial()?.getName()}): surface mean sRGB ${truth}; fresh layout ${got} (ΔE00 ${d.toFixed(2)}), the chair's own set ${viaOwn} (${dE(viaOwn, truth).toFixed(2)})`);
      expect(d).toBeLessThan(2);
    }
  }, 120_000);

  it('a model with no UV set at all, cut into pieces for xatlas: every triangle once, at its own place, both colours in the atlas', async () => {
    // A 250 x 250 vertex sheet, folded, in two materials: more vertices than one xatlas piece takes.
    const n = 250;
    const doc = new Document();
    const buf = doc.createBuffer();
    const mesh = doc.createMesh('sheet');
    doc.createScene().addChild(doc.createNode('n').setMesh(mesh).setScale([0.5, 0.5, 0.5]));
    const pos = new Float32Array(n * n * 3);
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) {
      const x = i / (n - 1), y = j / (n - 1);
      pos.set([x, y, 0.2 * Math.sin(6 * x) * Math.cos(4 * y)], (j * n + i) * 3);
    }
    const halves = [0, 1].map((h) => {
      const idx: number[] = [];
      for (let j = 0; j < n - 1; j++) for (let i = h * (n / 2 - 1); i < (h ? n - 1 : n / 2 - 1); i++) {
        const a = j * n + i, b = a + 1, c = a + n, d = c + 1;
        idx.push(a, c, b, b, c, d);
      }
      return Uint32Array.from(idx);
    });
    const position = doc.createAccessor().setType('VEC3').setBuffer(buf).setArray(pos);
    const colours: [number, number, number][] = [[0.7, 0.1, 0.05], [0.05, 0.2, 0.6]];
    halves.forEach((idx, h) => mesh.addPrimitive(doc.createPrimitive().setAttribute('POSITION', position)
      .setIndices(doc.createAccessor().setType('SCALAR').setBuffer(buf).setArray(idx))
      .setMaterial(doc.createMaterial(`m${h}`).setMetallicFactor(0).setBaseColorFactor([...colours[h], 1]))));
    const dir = tmp();
    const model = await writeGlb(doc, dir, 'sheet.glb');
    const before = mesh.listPrimitives().map(surface);
    expect(position.getCount()).toBeGreaterThan(MAX_PIECE_VERTICES);
    const log: string[] = [];
    const r = await runInit(model, opts(join(dir, 'sheet'), { atlasSize: 256 }), (l) => log.push(l));
    console.log(log.filter((l) => /unwrapped|fresh/.test(l)).join('\n'));
    expect(log.some((l) => /2 of 2 primitives have no UV set/.test(l) && /3 pieces|4 pieces/.test(l))).toBe(true);
    const stats = r.uvStats.find((s) => s.set === r.uvSet)!;
    expect(r.uvSet).toBe(0);
    expect(stats.overlap).toBeLessThan(0.01);
    const out = (await readGlb(join(r.folder, 'model.glb'))).getRoot().listMeshes()[0].listPrimitives();
    out.forEach((p, h) => {
      const after = surface(p);
      expect(after.keys).toEqual(before[h].keys);
      const want = colours[h].map((x) => Math.round(255 * linearToSrgb(x))) as Rgb;
      const got = meanOver(r.rgba, p, 0, 256);
      expect(dE(got, want), `half ${h}: ${got} vs ${want}`).toBeLessThan(1);
    });
    expect(await main(['validate', r.folder])).toBe(0);
  }, 120_000);

  it('cuts triangles into pieces of at most the vertex limit, each triangle once, in order', () => {
    const tris = Uint32Array.from({ length: 3000 }, (_, i) => (i * 7919) % 1000);
    const pieces = cutIntoPieces(tris, 100);
    expect(pieces.length).toBeGreaterThan(9);
    const seen: number[] = [];
    for (const p of pieces) {
      expect(p.vertex.length).toBeLessThanOrEqual(100);
      for (let k = 0; k < p.triangles.length; k++) {
        seen.push(p.triangles[k]);
        for (let c = 0; c < 3; c++) expect(p.vertex[p.local[k * 3 + c]]).toBe(tris[p.triangles[k] * 3 + c]);
      }
    }
    expect(seen).toEqual(Array.from({ length: 1000 }, (_, i) => i));
  });

  it('--uv new parses; with --uv N as well, or without an unwrapper, init says what is wrong', async () => {
    expect(parseInitArgs(['m.glb', '--uv', 'new']).options.unwrap).toBe(true);
    expect(parseInitArgs(['m.glb', '--uv', '1']).options.uv).toBe(1);
    await expect(runInit(chair, opts(join(tmp(), 'x'), { unwrap: true, uv: 1 }), () => {})).rejects.toThrow(/--uv 1 and --uv new/);
    // A model with no UV set, and init run without an unwrapper (as a build without xatlas would).
    const doc = new Document();
    const buf = doc.createBuffer();
    const mesh = doc.createMesh('m');
    doc.createScene().addChild(doc.createNode('n').setMesh(mesh));
    mesh.addPrimitive(doc.createPrimitive().setAttribute('POSITION', doc.createAccessor().setType('VEC3').setBuffer(buf).setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]))));
    const bytes = await new NodeIO().writeBinary(doc);
    const run = initCore({ name: 'bare.glb', bytes, read: async () => null }, opts('unused'), { io: await modelIo(), decodeImage });
    await expect(run).rejects.toThrow(InitError);
    await expect(initCore({ name: 'bare.glb', bytes, read: async () => null }, opts('unused'), { io: await modelIo(), decodeImage })).rejects.toThrow(/1 of 1 primitives have no UV set \(TEXCOORD_0\), and this init has no UV unwrapper/);
  });
});
