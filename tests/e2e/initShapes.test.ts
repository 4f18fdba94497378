// Issue 15 item 9 in the browser: models of each shape a museum export takes (several materials, an
// embedded JPEG, a texture transform, Draco, a second UV set, an OBJ with two texture pages) go
// through the CLI's init -> validate -> bake, open in the app from the user's files, and show their
// own colours on screen; the OBJ (with its .mtl and two pages) also dropped on the page, where init
// runs in the Worker. A drop that fails leaves nothing behind; the curator's folder export of a demo
// object carries its detail's bake. The expected colours come from the models' definitions (factors, the texture
// pixels, the JPEG as sharp decodes it), not from the app.
//
// Colours are read in the diffuse-only view (unlit base colour: no shading or light to model), as
// clusters of the canvas's pixels: each colour a part defines must cover a share of the canvas
// within a just-noticeable difference or two, and what the model does not show (the red half of the
// transformed texture) must not appear.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync, mkdirSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Download, Page } from 'playwright-core';
import sharp from 'sharp';
import { runInit, type InitOptions } from '../../tools/init';
import { main } from '../../tools/cli';
import { compressGlb } from './fixtures/compressGlb';
import { addTransformedRedBlue, newDoc, quad, solidPng, writeGlb } from '../support/modelFixtures';
import { deltaE2000, linearToSrgb, srgb8ToLab, srgbToLinear } from '../../src/colour';
import { useChromium, errorsOf } from './chromium';
import { canvasRgba, pngOf, type RgbaShot } from './pixels';
import { dropFiles } from './drop';

type Rgb = [number, number, number];
const chromium = useChromium({ beforeAll, afterAll }, { viewport: { width: 480, height: 360 } });
const results = new URL('../../test-results/', import.meta.url);
const temp = mkdtempSync(join(tmpdir(), 'fadeatlas-initshapes-'));
let page: Page;

beforeAll(async () => {
  mkdirSync(results, { recursive: true });
  page = await chromium.open('object=kimono');
});
afterAll(() => rmSync(temp, { recursive: true, force: true }));

const factorToSrgb8 = (f: number[]): Rgb => f.slice(0, 3).map((x) => Math.round(255 * linearToSrgb(x))) as Rgb;
const quiet = (): void => {};
const opts = (out: string, id: string): InitOptions => ({ out, id, atlasSize: 256, fugitive: [], gutterPx: 2, seed: 1, metresPerUnit: 0.5 });

/** A model made in `dir` (a file path), and the colours each of its parts defines. */
interface Shape {
  name: string;
  make(dir: string): Promise<{ model: string; colours: Rgb[]; absent?: Rgb[] }>;
}

/** A colour-only dielectric, as a scan's exporter writes it (glTF's default metallicFactor is 1: a metal, no diffuse). */
const matte = (doc: ReturnType<typeof newDoc>['doc'], name: string) => doc.createMaterial(name).setMetallicFactor(0).setRoughnessFactor(1);

/** Moves a primitive's positions by dx (so parts that share UVs do not share space). */
function shifted(p: ReturnType<typeof quad>, dx: number): ReturnType<typeof quad> {
  const a = p.getAttribute('POSITION')!;
  const xyz = Float32Array.from(a.getArray()!);
  for (let i = 0; i < xyz.length; i += 3) xyz[i] += dx;
  a.setArray(xyz);
  return p;
}

const SHAPES: Shape[] = [
  {
    name: 'a GLB of two materials (a factor, a PNG texture)',
    async make(dir) {
      const { doc, mesh } = newDoc();
      const red = matte(doc, 'red').setBaseColorFactor([0.8, 0.05, 0.02, 1]);
      const green = matte(doc, 'green').setBaseColorTexture(doc.createTexture('g').setImage(solidPng(8, 8, () => [40, 160, 60])).setMimeType('image/png'));
      mesh.addPrimitive(quad(doc, 0, 0.5, 0, 1).setMaterial(red)).addPrimitive(quad(doc, 0.5, 1, 0, 1).setMaterial(green));
      return { model: await writeGlb(doc, dir), colours: [factorToSrgb8([0.8, 0.05, 0.02]), [40, 160, 60]] };
    },
  },
  {
    name: 'an embedded JPEG times a factor',
    async make(dir) {
      const { doc, mesh } = newDoc();
      const jpeg = new Uint8Array(await sharp({ create: { width: 16, height: 16, channels: 3, background: { r: 200, g: 120, b: 40 } } }).jpeg({ quality: 95 }).toBuffer());
      const px = await sharp(jpeg).raw().toBuffer();
      const m = matte(doc, 'j').setBaseColorFactor([0.5, 1, 1, 1]).setBaseColorTexture(doc.createTexture('j').setImage(jpeg).setMimeType('image/jpeg'));
      mesh.addPrimitive(quad(doc, 0, 1, 0, 1).setMaterial(m));
      const expected = [0.5 * srgbToLinear(px[0] / 255), srgbToLinear(px[1] / 255), srgbToLinear(px[2] / 255)];
      return { model: await writeGlb(doc, dir), colours: [factorToSrgb8(expected)] };
    },
  },
  {
    name: 'KHR_texture_transform picking the blue half of a red|blue texture',
    async make(dir) {
      const { doc, mesh } = newDoc();
      addTransformedRedBlue(doc, mesh);
      return { model: await writeGlb(doc, dir), colours: [[20, 20, 220]], absent: [[220, 20, 20]] };
    },
  },
  {
    name: 'a Draco-compressed GLB of two factors',
    async make(dir) {
      const { doc, mesh } = newDoc();
      mesh.addPrimitive(quad(doc, 0, 0.5, 0, 1).setMaterial(matte(doc, 'a').setBaseColorFactor([0.1, 0.3, 0.7, 1])))
        .addPrimitive(quad(doc, 0.5, 1, 0, 1).setMaterial(matte(doc, 'b').setBaseColorFactor([0.7, 0.6, 0.1, 1])));
      const plain = await writeGlb(doc, dir, 'plain.glb');
      const model = join(dir, 'draco.glb');
      writeFileSync(model, await compressGlb(new Uint8Array(readFileSync(plain)), 'draco'));
      return { model, colours: [factorToSrgb8([0.1, 0.3, 0.7]), factorToSrgb8([0.7, 0.6, 0.1])] };
    },
  },
  {
    name: 'two parts overlapping in TEXCOORD_0, laid out in TEXCOORD_1',
    async make(dir) {
      const { doc, mesh } = newDoc();
      const a = quad(doc, 0, 1, 0, 1, [0, 0, 0.5, 0, 0.5, 1, 0, 1]).setMaterial(matte(doc, 'a').setBaseColorFactor([0.6, 0.05, 0.05, 1]));
      const b = shifted(quad(doc, 0, 1, 0, 1, [0.5, 0, 1, 0, 1, 1, 0.5, 1]), 1.2).setMaterial(matte(doc, 'b').setBaseColorFactor([0.05, 0.05, 0.6, 1]));
      mesh.addPrimitive(a).addPrimitive(b);
      return { model: await writeGlb(doc, dir), colours: [factorToSrgb8([0.6, 0.05, 0.05]), factorToSrgb8([0.05, 0.05, 0.6])] };
    },
  },
  {
    name: 'a GLB with no UV set at all (a fresh layout by xatlas)',
    async make(dir) {
      return { model: await writeGlb(noUvModel(), dir, 'bare.glb'), colours: NO_UV_COLOURS.map(factorToSrgb8) };
    },
  },
  {
    name: 'an OBJ with two texture pages',
    async make(dir) {
      for (const [name, bytes] of objFiles()) writeFileSync(join(dir, name), bytes);
      return { model: join(dir, 'scan.obj'), colours: [[200, 30, 30], [30, 30, 200]] };
    },
  },
];

const NO_UV_COLOURS = [[0.7, 0.12, 0.05], [0.05, 0.25, 0.55]];

/** Two folded quads of two factor materials, with no TEXCOORD at all: init must unwrap them. */
function noUvModel(): ReturnType<typeof newDoc>['doc'] {
  const { doc, mesh } = newDoc();
  NO_UV_COLOURS.forEach((c, k) => {
    const p = quad(doc, k, k + 1, 0, 1);
    p.setAttribute('TEXCOORD_0', null);
    const xyz = Float32Array.from(p.getAttribute('POSITION')!.getArray()!);
    xyz[2] = xyz[11] = 0.3 * k; // lift one edge: not a plane
    p.getAttribute('POSITION')!.setArray(xyz);
    mesh.addPrimitive(p.setMaterial(matte(doc, `c${k}`).setBaseColorFactor([c[0], c[1], c[2], 1])));
  });
  return doc;
}

/** The OBJ export: two quads side by side, each with its own material and texture page. */
function objFiles(): [string, Uint8Array][] {
  const text = (s: string): Uint8Array => new TextEncoder().encode(s);
  return [
    ['page1.png', solidPng(8, 8, () => [200, 30, 30])],
    ['page2.png', solidPng(8, 8, () => [30, 30, 200])],
    ['scan.mtl', text('newmtl p1\nKd 1 1 1\nmap_Kd page1.png\nnewmtl p2\nKd 1 1 1\nmap_Kd page2.png\n')],
    ['scan.obj', text(['mtllib scan.mtl', 'v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'v 2 0 0', 'v 2 1 0',
      'vt 0 0', 'vt 1 0', 'vt 1 1', 'vt 0 1',
      'usemtl p1', 'f 1/1 2/2 3/3 4/4', 'usemtl p2', 'f 2/1 5/2 6/3 3/4', ''].join('\n'))],
  ];
}

/** Share of the canvas's pixels within `tolerance` CIEDE2000 of `colour`. */
function shareNear(shot: RgbaShot, colour: Rgb, tolerance: number): number {
  const target = srgb8ToLab(colour);
  const seen = new Map<number, boolean>();
  let n = 0;
  const px = shot.width * shot.height;
  for (let i = 0; i < px; i++) {
    const k = i * 4;
    const key = (shot.data[k] << 16) | (shot.data[k + 1] << 8) | shot.data[k + 2];
    let near = seen.get(key);
    if (near === undefined) {
      near = deltaE2000(srgb8ToLab([shot.data[k], shot.data[k + 1], shot.data[k + 2]]), target) < tolerance;
      seen.set(key, near);
    }
    if (near) n++;
  }
  return n / px;
}

/** The nearest colour on the canvas to `colour` (ΔE00), for the failure message. */
function nearest(shot: RgbaShot, colour: Rgb): string {
  const target = srgb8ToLab(colour);
  let best = Infinity;
  let at: Rgb = [0, 0, 0];
  for (let i = 0; i < shot.width * shot.height; i += 7) {
    const c: Rgb = [shot.data[i * 4], shot.data[i * 4 + 1], shot.data[i * 4 + 2]];
    const d = deltaE2000(srgb8ToLab(c), target);
    if (d < best) [best, at] = [d, c];
  }
  return `nearest ${at.join(',')} at ΔE00 ${best.toFixed(2)}`;
}

async function diffuseShot(name: string): Promise<RgbaShot> {
  await page.evaluate(async () => {
    window.fadeatlas.setMode('original', { diffuseOnly: true });
    await window.fadeatlas.frame();
  });
  const shot = await canvasRgba(page);
  writeFileSync(new URL(`initShapes-${name}.png`, results), pngOf(shot));
  return shot;
}

function expectColours(shot: RgbaShot, colours: Rgb[], absent: Rgb[] = []): string {
  const report: string[] = [];
  for (const c of colours) {
    const share = shareNear(shot, c, 2);
    report.push(`${c.join(',')}: ${(100 * share).toFixed(1)} % within ΔE00 2 (${nearest(shot, c)})`);
    expect(share, `${c.join(',')} on screen; ${nearest(shot, c)}`).toBeGreaterThan(0.02);
  }
  for (const c of absent) {
    const share = shareNear(shot, c, 10);
    report.push(`absent ${c.join(',')}: ${(100 * share).toFixed(2)} % within ΔE00 10`);
    expect(share, `${c.join(',')} must not show`).toBeLessThan(0.002);
  }
  return report.join('; ');
}

const session = (): Promise<{ droppedFolders: number; editable: boolean }> => page.evaluate(() => window.fadeatlas.debug.session());
const alertText = (): Promise<string> => page.evaluate(() => {
  const el = document.querySelector('[role="alert"]') as HTMLElement | null;
  return el && !el.hidden ? el.textContent ?? '' : '';
});

/** An init'd and baked folder of the first shape, in a fresh directory. */
async function madeFolder(id: string): Promise<string> {
  const dir = mkdtempSync(join(temp, `${id}-`));
  const folder = join(dir, id);
  await runInit((await SHAPES[0].make(dir)).model, opts(folder, id), quiet);
  expect(await main(['bake', folder, '--no-ktx2'])).toBe(0);
  return folder;
}

// First, on the visitor page: what a failed drop leaves behind.
describe('a drop that does not open leaves nothing behind', () => {
  it('a model init refuses: the alert names it, the kimono stays, and the next object still opens for visitors (not editable)', async () => {
    const before = await session();
    expect(before.editable).toBe(false);
    await dropFiles(page, [{ name: 'broken.glb', bytes: new TextEncoder().encode('glTF but not really a binary glTF') }]);
    await page.waitForFunction(() => /broken\.glb/.test(document.querySelector('[role="alert"]')?.textContent ?? ''), undefined, { timeout: 60_000 });
    expect(await page.evaluate(() => window.fadeatlas.getState().objectId)).toBe('kimono');
    expect(await session()).toEqual(before);
  });

  it('an object folder whose atlas does not decode: refused by name, and its files are released', async () => {
    const folder = await madeFolder('broken-atlas');
    writeFileSync(join(folder, 'atlas.png'), 'not a PNG at all');
    const before = await session();
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => /atlas\.png/.test(document.querySelector('[role="alert"]')?.textContent ?? ''), undefined, { timeout: 60_000 });
    console.log(`refused: ${await alertText()}`);
    expect(await page.evaluate(() => window.fadeatlas.getState())).toMatchObject({ objectId: 'kimono', state: 'ready' });
    expect(await session(), 'the refused folder is not held in memory').toEqual(before);
    // and a good folder after it opens, holding its one folder
    const good = await madeFolder('good-after');
    await page.setInputFiles('#open-files', good);
    await page.waitForFunction(() => window.fadeatlas.getState().objectId === 'good-after' && window.fadeatlas.getState().state === 'ready', undefined, { timeout: 60_000 });
    expect((await session()).droppedFolders).toBe(before.droppedFolders + 1);
    expect(errorsOf(page)).toEqual([]);
  });
});

describe('init -> validate -> bake -> open in the browser, per model shape', () => {
  SHAPES.forEach((shape, k) => {
    it(`${shape.name}: its own colours on screen`, async () => {
      const dir = mkdtempSync(join(temp, `shape${k}-`));
      const { model, colours, absent } = await shape.make(dir);
      const id = `shape-${k}`;
      const folder = join(dir, id);
      await runInit(model, opts(folder, id), quiet);
      expect(await main(['validate', folder])).toBe(0);
      expect(await main(['bake', folder, '--no-ktx2'])).toBe(0);
      await page.setInputFiles('#open-files', folder);
      await page.waitForFunction((i) => window.fadeatlas.getState().objectId === i && window.fadeatlas.getState().state === 'ready', id, { timeout: 60_000 });
      // Nothing is marked fugitive: every part draws its own glTF material (issue 15 item 5).
      const meshes = await page.evaluate(() => window.fadeatlas.debug.meshMaterials());
      expect(meshes.length).toBeGreaterThan(0);
      expect(meshes.filter((m) => m.own === null), 'parts on the atlas-driven material').toEqual([]);
      const shot = await diffuseShot(id);
      console.log(`${shape.name}: ${meshes.length} part(s) on their own material; ${expectColours(shot, colours, absent)}`);
      expect(errorsOf(page)).toEqual([]);
    });
  });

  it('a GLB with no UV set dropped on the page: init unwraps it in the browser (xatlas in a worker) and the curator shows both colours', async () => {
    const dir = mkdtempSync(join(temp, 'bare-drop-'));
    const model = await writeGlb(noUvModel(), dir, 'bare-drop.glb');
    await dropFiles(page, [{ name: 'bare-drop.glb', bytes: new Uint8Array(readFileSync(model)) }]);
    await page.waitForFunction(() => ['done', 'failed'].includes(document.querySelector('.init-status')?.getAttribute('data-state') ?? ''), undefined, { timeout: 120_000 });
    expect(await alertText(), 'init failed in the browser').toBe('');
    await page.waitForFunction(() => window.fadeatlas.getState().objectId === 'bare-drop' && window.fadeatlas.getState().state === 'ready' && !!window.fadeatlasCurator, undefined, { timeout: 60_000 });
    const shot = await diffuseShot('dropped-bare');
    console.log(`dropped GLB without UVs: ${expectColours(shot, NO_UV_COLOURS.map(factorToSrgb8))}`);
    expect(errorsOf(page)).toEqual([]);
  });

  it('the OBJ with its .mtl and both pages dropped on the page: init in the Worker, the curator shows both pages', async () => {
    await dropFiles(page, objFiles().map(([name, bytes]) => ({ name, bytes })));
    await page.waitForFunction(() => document.querySelector('.init-status')?.getAttribute('data-state') === 'done' && window.fadeatlas.getState().state === 'ready' && !!window.fadeatlasCurator, undefined, { timeout: 120_000 });
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.objectId).toBe('scan');
    expect((await session()).editable, 'the curator edits what opens next').toBe(true);
    const shot = await diffuseShot('dropped-obj');
    console.log(`dropped OBJ: ${expectColours(shot, [[200, 30, 30], [30, 30, 200]])}`);
    expect(await alertText()).toBe('');
    expect(errorsOf(page)).toEqual([]);
  });
});

describe('the curator exports a demo object with its bake', () => {
  it('the kimono\'s zip holds its detail\'s unmixing.json, maps, sample and tiles, and unpacks into a folder the validator accepts', async () => {
    const curator = await chromium.open('object=kimono&curator=1', { viewport: { width: 1100, height: 700 } });
    await curator.locator('.lil-gui .lil-title', { hasText: 'Import / export' }).click();
    const [download] = (await Promise.all([curator.waitForEvent('download'), curator.getByRole('button', { name: 'Export object folder (.zip)' }).click()])) as [Download, void];
    expect(download.suggestedFilename()).toBe('kimono.zip');
    const dir = mkdtempSync(join(temp, 'export-'));
    const zip = join(dir, 'kimono.zip');
    await download.saveAs(zip);
    const out = join(dir, 'kimono');
    mkdirSync(out);
    execFileSync('/usr/bin/unzip', ['-q', zip, '-d', out]);
    const site = fileURLToPath(new URL('../../public/datasets/kimono/', import.meta.url));
    const bakeOnSite = readdirSync(join(site, 'bake'), { recursive: true, withFileTypes: true }).filter((d) => d.isFile()).map((d) => relative(site, join(d.parentPath, d.name))).sort();
    const bakeInZip = readdirSync(join(out, 'bake'), { recursive: true, withFileTypes: true }).filter((d) => d.isFile()).map((d) => relative(out, join(d.parentPath, d.name))).sort();
    console.log(`kimono export: ${bakeInZip.length} files under bake/ (the site has ${bakeOnSite.length})`);
    expect(bakeInZip).toEqual(bakeOnSite);
    for (const f of bakeInZip) expect(readFileSync(join(out, f)).equals(readFileSync(join(site, f))), f).toBe(true);
    expect(await main(['validate', out])).toBe(0);
    expect(errorsOf(curator)).toEqual([]);
    await curator.context().close();
  });
});
