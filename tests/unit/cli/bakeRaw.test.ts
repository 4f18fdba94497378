// Issue 15, "the CLI reads what the app reads": bake on models as exported (a third-party glTF with a
// required KHR_texture_transform, a Draco GLB) and on atlases in every format the app opens (JPEG,
// WebP, OpenEXR, Radiance HDR), each against the bake of the same folder with the re-written GLB or
// the PNG of the same pixels.
import { describe, expect, it } from 'vitest';
import { copyFileSync, cpSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import sharp from 'sharp';
import { DataTexture, FloatType, RGBAFormat } from 'three';
import { EXRExporter } from 'three/addons/exporters/EXRExporter.js';
import { runInit, type InitOptions } from '../../../tools/init';
import { main } from '../../../tools/cli';
import { compressGlb } from '../../e2e/fixtures/compressGlb';
import { newDoc, quad, solidPng, writeGlb } from '../../support/modelFixtures';
import { decodeSegmentationPng } from '../../../src/segmentation';
import { srgbToLinear } from '../../../src/colour';

// The Khronos samples' copies in the repo (tests/e2e/fixtures/khronos-*, each with its SOURCE.md and licence).
const data = fileURLToPath(new URL('../../e2e/fixtures/', import.meta.url));
const cloth = join(data, 'khronos-sheencloth', 'SheenCloth.gltf');
const chair = join(data, 'khronos-sheenchair', 'SheenChair.gltf');

const tmp = (): string => mkdtempSync(join(tmpdir(), 'fadeatlas-bakeraw-'));
const quiet = (): void => {};
const opts = (out: string, extra: Partial<InitOptions> = {}): InitOptions => ({ out, atlasSize: 64, fugitive: [], gutterPx: 2, seed: 1, ...extra });

function setJson(folder: string, edit: (j: { model: { gltf: string; atlas: { path: string } }; regions: { fugitive?: boolean }[] }) => void): void {
  const file = join(folder, 'object.json');
  const j = JSON.parse(readFileSync(file, 'utf8'));
  edit(j);
  writeFileSync(file, JSON.stringify(j, null, 2));
}

/** bake (no GPU copies): its exit status and what it printed. */
async function runBake(folder: string): Promise<{ code: number; output: string }> {
  const lines: string[] = [];
  const write = process.stderr.write;
  process.stderr.write = ((s: string) => (lines.push(String(s)), true)) as typeof process.stderr.write;
  try {
    return { code: await main(['bake', folder, '--no-ktx2']), output: lines.join('') };
  } finally {
    process.stderr.write = write;
  }
}

/** bake (no GPU copies) and the label image it wrote. */
async function bakeLabels(folder: string): Promise<Uint8Array> {
  const { code, output } = await runBake(folder);
  if (code !== 0) throw new Error(`bake ${folder} failed:\n${output}`);
  return decodeSegmentationPng(new Uint8Array(readFileSync(join(folder, 'segmentation.png')))).labels;
}

const agreement = (a: Uint8Array, b: Uint8Array): number => {
  let same = 0;
  for (let i = 0; i < a.length; i++) if (a[i] === b[i]) same++;
  return same / a.length;
};
const labelled = (a: Uint8Array): number => a.reduce((n, v) => n + (v ? 1 : 0), 0);

describe('bake reads models as exported', () => {
  it('SheenCloth.gltf itself (required KHR_texture_transform, external .bin and PNGs) bakes to the labels of init\'s re-written GLB', async () => {
    const folder = join(tmp(), 'cloth');
    await runInit(cloth, opts(folder, { atlasSize: 128 }), quiet);
    setJson(folder, (j) => j.regions.forEach((r, i) => (r.fugitive = i === 0)));
    const viaGlb = await bakeLabels(folder);
    const source = join(data, 'khronos-sheencloth');
    for (const f of readdirSync(source)) if (/\.(gltf|bin|png)$/.test(f)) copyFileSync(join(source, f), join(folder, f));
    expect(JSON.parse(readFileSync(join(folder, 'SheenCloth.gltf'), 'utf8')).extensionsRequired).toContain('KHR_texture_transform');
    setJson(folder, (j) => (j.model.gltf = 'SheenCloth.gltf'));
    const raw = await bakeLabels(folder);
    expect(labelled(viaGlb)).toBeGreaterThan(1000);
    // init moved no UV set (TEXCOORD_0 is the cloth's only one), so both models carry the same UVs.
    expect(agreement(raw, viaGlb)).toBe(1);
  }, 60_000);

  it('SheenChair.gltf itself ("./" image URIs, tiled TEXCOORD_0) is read by bake, which warns that its UVs leave 0..1', async () => {
    const folder = join(tmp(), 'chair');
    await runInit(chair, opts(folder, { atlasSize: 64 }), quiet);
    const source = join(data, 'khronos-sheenchair');
    for (const f of readdirSync(source)) if (/\.(gltf|bin|png)$/.test(f)) copyFileSync(join(source, f), join(folder, f));
    expect(readFileSync(join(folder, 'SheenChair.gltf'), 'utf8')).toContain('"./chair_fabric_albedo.png"');
    setJson(folder, (j) => {
      j.model.gltf = 'SheenChair.gltf';
      j.regions.forEach((r, i) => (r.fugitive = i === 0));
    });
    const { code, output } = await runBake(folder);
    expect(code, output).toBe(0);
    expect(output).toMatch(/warning: model\.gltf: \d+ of \d+ texture coordinates \(TEXCOORD_0, [\d.]+ %\) lie outside 0\.\.1/);
  }, 60_000);

  it('a Draco-compressed GLB bakes to the labels of the plain one (within Draco\'s UV quantisation)', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    mesh.addPrimitive(quad(doc, 0, 0.5, 0, 1).setMaterial(doc.createMaterial('a').setBaseColorFactor([0.7, 0.2, 0.02, 1])))
      .addPrimitive(quad(doc, 0.5, 1, 0, 1).setMaterial(doc.createMaterial('b').setBaseColorFactor([0.05, 0.1, 0.6, 1])));
    const folder = join(dir, 'obj');
    await runInit(await writeGlb(doc, dir), opts(folder), quiet);
    setJson(folder, (j) => j.regions.forEach((r, i) => (r.fugitive = i === 0)));
    const plain = await bakeLabels(folder);
    const draco = await compressGlb(new Uint8Array(readFileSync(join(folder, 'model.glb'))), 'draco');
    expect(Buffer.from(draco).toString('latin1')).toMatch(/"extensionsRequired":\[[^\]]*"KHR_draco_mesh_compression"/);
    writeFileSync(join(folder, 'draco.glb'), draco);
    setJson(folder, (j) => (j.model.gltf = 'draco.glb'));
    const got = await bakeLabels(folder);
    expect(labelled(plain)).toBeGreaterThan(1000);
    // Draco stores UVs in 12 bits (1/4096 of the square, well under a 64-texel atlas's texel): no label moves.
    expect(agreement(got, plain)).toBe(1);
  }, 60_000);
});

describe('bake reads every atlas format the app opens', () => {
  // A 128 x 128 atlas of 16 x 16 patches in three colours with a little noise (so that the format's
  // loss is exercised); the regions are init's clusters, the first marked fugitive.
  const W = 128;
  const palette: [number, number, number][] = [[214, 110, 40], [40, 80, 170], [230, 220, 200]];
  const noise = (x: number, y: number, c: number): number => ((x * 7919 + y * 104729 + c * 31337) % 13) - 6;
  const pixel = (x: number, y: number): [number, number, number] => {
    const base = palette[((x >> 4) + 2 * (y >> 4)) % 3];
    return base.map((v, c) => Math.max(0, Math.min(255, v + noise(x, y, c)))) as [number, number, number];
  };
  const rgba = new Uint8Array(W * W * 4);
  for (let y = 0; y < W; y++) for (let x = 0; x < W; x++) rgba.set([...pixel(x, y), 255], 4 * (y * W + x));

  async function pngFolder(): Promise<string> {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    const tex = doc.createTexture('atlas').setImage(solidPng(W, W, pixel)).setMimeType('image/png');
    mesh.addPrimitive(quad(doc, 0, 1, 0, 1).setMaterial(doc.createMaterial('m').setBaseColorTexture(tex)));
    const folder = join(dir, 'obj');
    const r = await runInit(await writeGlb(doc, dir), opts(folder), quiet);
    expect(r.atlas).toBe('kept');
    // Boxes well clear of every patch's colours (init's proposals hug them): a format's loss of a few
    // levels moves no label, while a misread (linear bytes not sRGB-encoded, rows upside down) would.
    setJson(folder, (j) => ((j as unknown as { regions: unknown[] }).regions = [
      { id: 'orange', fugitive: true, priority: 0, rule: { boxes: [{ h: [10, 40], s: [0.6, 1], v: [0.65, 1] }] } },
      { id: 'blue', fugitive: false, priority: 1, rule: { boxes: [{ h: [205, 240], s: [0.55, 1], v: [0.5, 0.85] }] } },
      { id: 'cream', fugitive: false, priority: 2, rule: { boxes: [{ h: [0, 80], s: [0.03, 0.3], v: [0.75, 1] }] } },
    ]));
    return folder;
  }

  /** Linear floats of the atlas, rows bottom-up (GL order, as three's EXR exporter and loader keep them). */
  function linearRowsBottomUp(): Float32Array {
    const f = new Float32Array(W * W * 4);
    for (let y = 0; y < W; y++) for (let x = 0; x < W; x++) {
      const s = 4 * (y * W + x), o = 4 * ((W - 1 - y) * W + x);
      for (let c = 0; c < 3; c++) f[o + c] = srgbToLinear(rgba[s + c] / 255);
      f[o + 3] = 1;
    }
    return f;
  }

  /** A flat (uncompressed) Radiance HDR, RGBE per pixel as Ward's float2rgbe writes it (mantissas truncated). */
  function radianceHdr(): Uint8Array {
    const head = new TextEncoder().encode(`#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y ${W} +X ${W}\n`);
    const body = new Uint8Array(W * W * 4);
    for (let i = 0; i < W * W; i++) {
      const lin = [0, 1, 2].map((c) => srgbToLinear(rgba[4 * i + c] / 255));
      const m = Math.max(...lin);
      if (m < 1e-32) continue;
      const e = Math.floor(Math.log2(m)) + 1; // frexp: m = f * 2^e, f in [0.5, 1)
      const v = 256 / 2 ** e;
      for (let c = 0; c < 3; c++) body[4 * i + c] = Math.floor(lin[c] * v);
      body[4 * i + 3] = e + 128;
    }
    const out = new Uint8Array(head.length + body.length);
    out.set(head);
    out.set(body, head.length);
    return out;
  }

  it('JPEG, WebP, OpenEXR and Radiance HDR atlases bake to the PNG\'s labels', async () => {
    const folder = await pngFolder();
    const reference = await bakeLabels(folder);
    expect(labelled(reference)).toBeGreaterThan(500);
    const raw = sharp(Buffer.from(rgba), { raw: { width: W, height: W, channels: 4 } });
    const exr = await new EXRExporter().parse(new DataTexture(linearRowsBottomUp(), W, W, RGBAFormat, FloatType), { type: FloatType });
    const cases: [string, Uint8Array, number, string][] = [
      // lossless: the same 8-bit pixels, so the same labels
      ['atlas.webp', new Uint8Array(await raw.clone().webp({ lossless: true }).toBuffer()), 1, 'lossless WebP holds the same 8-bit pixels'],
      // 32-bit floats of the linear values: sRGB-encoding them back rounds to the same bytes
      ['atlas.exr', exr, 1, 'float EXR holds the linear values exactly'],
      // RGBE keeps 8 mantissa bits under a shared exponent: a pixel's darker channels lose a level
      // or three after sRGB encoding, far from any box edge
      ['atlas.hdr', radianceHdr(), 1, 'RGBE truncates the smaller channels by a few levels, inside the boxes'],
      // JPEG at quality 95 with full-resolution chroma (4:4:4): errors of a few levels, most at the
      // patch borders, where a texel may cross a box edge (4:2:0 chroma smears the orange/blue
      // borders two texels wide: 86 % agreement on this atlas)
      ['atlas.jpg', new Uint8Array(await raw.clone().jpeg({ quality: 95, chromaSubsampling: '4:4:4' }).toBuffer()), 0.99, 'JPEG is lossy at patch borders'],
    ];
    for (const [name, bytes, least, why] of cases) {
      const copy = join(tmp(), 'obj');
      cpSync(folder, copy, { recursive: true });
      writeFileSync(join(copy, name), bytes);
      setJson(copy, (j) => (j.model.atlas.path = name));
      const got = await bakeLabels(copy);
      const a = agreement(got, reference);
      console.log(`${name}: ${(100 * a).toFixed(2)} % of texels labelled as from the PNG (${why})`);
      expect(a, name).toBeGreaterThanOrEqual(least);
    }
  }, 120_000);

  it('checks the size in the header before decoding: a JPEG of the wrong size is refused by field', async () => {
    const folder = await pngFolder();
    writeFileSync(join(folder, 'atlas.jpg'), await sharp({ create: { width: 32, height: 64, channels: 3, background: { r: 9, g: 9, b: 9 } } }).jpeg().toBuffer());
    setJson(folder, (j) => (j.model.atlas.path = 'atlas.jpg'));
    await expect(bakeLabels(folder)).rejects.toThrow(/model\.atlas: atlas\.jpg is 32 x 64 px but object\.json says 128 x 128/);
  });
});
