// Hostile input in the browser (issue #17): a 10-byte "OpenEXR" map, a 30000² PNG atlas bomb, a
// 1 kB GLB with 30 M vertices, a lying BIN chunk, a .gltf whose buffer climbs to the site root, a
// whitespace-prefixed path, and a dropped folder that tries the same escape. Each must be refused
// by name in the alert within two seconds, the JS heap must stay bounded (CDP), the previous
// object must stay on screen, and no request may leave the object's folder.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Browser, CDPSession, Page } from 'playwright-core';
import { launchChromium, openPage, waitForReady } from './chromium';
import { tinyManifest, tinyObjectFiles } from '../fixtures/bad/badObjects';
import { TEN_BYTE_EXR, glbBinClaim, glbHugeAccessor, gltfWithBufferUri, ktx2Bomb, writePngBomb } from '../fixtures/bad/bombs';
import { flatPng } from '../fixtures/bad/tinyAssets';

const baseUrl = inject('baseUrl');
const servedDir = process.env.FADEATLAS_E2E_DIST ?? fileURLToPath(new URL('../../dist-test/', import.meta.url));
const datasetsDir = join(servedDir, 'datasets');
const PREVIOUS = 'kimono';

type Json = Record<string, unknown>;
interface HostileCase {
  id: string;
  what: string;
  /** Text the rejection and the alert must contain. */
  names: RegExp;
}

const CASES: HostileCase[] = [
  { id: 'exr-10-bytes', what: 'a 10-byte OpenEXR specular map', names: /mockups\[0\]\.maps\.specular.*truncated OpenEXR/ },
  { id: 'png-bomb', what: 'a 30000² PNG atlas of a few MB', names: /atlas\.png.*30000 x 30000.*maxImagePixels/ },
  { id: 'glb-30m', what: 'a 1 kB GLB with 30 M vertices', names: /model\.glb.*accessors\[0\]\.count.*maxVertices/ },
  { id: 'glb-bin-claim', what: 'a BIN chunk that claims 0x7ffffff0 bytes', names: /model\.glb.*truncated GLB.*2147483632/ },
  { id: 'gltf-escape', what: 'a .gltf whose buffer is ../../../secret.bin', names: /model\.gltf.*buffers\[0\]\.uri.*"\.\."/ },
  { id: 'space-escape', what: 'an atlas path " ../escape/atlas.png"', names: /model\.atlas\.path.*whitespace/ },
];

let browser: Browser;
let page: Page;
let cdp: CDPSession;
const requests: string[] = [];
const folders: string[] = [];
let baselineTriangles = 0;
const figures: string[] = [];

function writeObject(id: string, edit: (m: Json, files: Record<string, string | Uint8Array>) => void): string {
  const m = tinyManifest(`hostile-${id}`);
  const files = tinyObjectFiles(m);
  edit(m, files);
  files['object.json'] = JSON.stringify(m, null, 2);
  const folder = join(datasetsDir, `hostile-${id}`);
  rmSync(folder, { recursive: true, force: true });
  for (const [path, content] of Object.entries(files)) {
    mkdirSync(join(folder, path, '..'), { recursive: true });
    writeFileSync(join(folder, path), content);
  }
  folders.push(folder);
  return folder;
}

const mockup = (specularPath: string): Json => ({
  id: 'swatch',
  label: 'swatch',
  ageingHours: 0,
  sizeMm: [50, 50],
  maps: {
    diffuse: { path: 'm/diffuse.png', colourSpace: 'srgb' },
    normal: { path: 'm/normal.png', colourSpace: 'linear', encoding: 'unorm-tangent' },
    specular: { path: specularPath, colourSpace: 'linear' },
    roughness: { path: 'm/roughness.png', colourSpace: 'linear', rotationRange: [0, 180] },
  },
});

beforeAll(async () => {
  writeFileSync(join(servedDir, 'secret.bin'), new Uint8Array(64)); // what an escape would fetch
  writeObject('exr-10-bytes', (m, files) => {
    m.mockups = [mockup('m/specular.exr')];
    (m.regions as Json[])[0].mockups = ['swatch'];
    for (const name of ['diffuse', 'normal', 'roughness']) files[`m/${name}.png`] = flatPng(4, 4, 3, [128, 128, 255]);
    files['m/specular.exr'] = TEN_BYTE_EXR;
  });
  const bomb = writeObject('png-bomb', (m) => Object.assign((m.model as Json).atlas as Json, { widthPx: 30000, heightPx: 30000 }));
  await writePngBomb(join(bomb, 'atlas.png'), 30000, 30000);
  writeObject('glb-30m', (_m, files) => (files['model.glb'] = glbHugeAccessor(30_000_000)));
  writeObject('glb-bin-claim', (_m, files) => (files['model.glb'] = glbBinClaim(0x7ffffff0)));
  writeObject('gltf-escape', (m, files) => {
    (m.model as Json).gltf = 'model.gltf';
    files['model.gltf'] = gltfWithBufferUri('../../../secret.bin').gltf;
  });
  // A GPU copy of the 8 x 8 atlas whose one level states its true 64 bytes and inflates to 64 MiB.
  const liar = await ktx2Bomb(8, 64 * 1024 * 1024, 64);
  writeObject('ktx2-liar', (m, files) => {
    ((m.model as Json).atlas as Json).gpu = { astc4x4: 'atlas.astc4x4.ktx2', bc7: 'atlas.bc7.ktx2' };
    files['atlas.astc4x4.ktx2'] = liar;
    files['atlas.bc7.ktx2'] = liar;
  });
  writeObject('space-escape', (m) => (((m.model as Json).atlas as Json).path = ' ../escape/atlas.png'));
  browser = await launchChromium();
  // gpuCopies by name: on a software renderer (this SwiftShader) the default fetches no GPU copy.
  ({ page } = await openPage(browser, `${baseUrl}?object=${PREVIOUS}&gpuCopies=astc4x4`, { width: 480, height: 320 }));
  page.on('request', (r) => requests.push(r.url()));
  await waitForReady(page);
  cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  await page.evaluate(() => window.fadeatlas.frame());
  baselineTriangles = (await page.evaluate(() => window.fadeatlas.stats())).triangles;
}, 180_000);

afterAll(async () => {
  console.log(`hostile input, browser figures:\n${figures.join('\n')}`);
  await browser?.close();
  for (const f of folders) rmSync(f, { recursive: true, force: true });
  rmSync(join(servedDir, 'secret.bin'), { force: true });
});

async function heapUsed(): Promise<number> {
  const { metrics } = (await cdp.send('Performance.getMetrics')) as { metrics: { name: string; value: number }[] };
  return metrics.find((m) => m.name === 'JSHeapUsedSize')?.value ?? NaN;
}

async function expectPreviousOnScreen(): Promise<void> {
  const state = await page.evaluate(() => window.fadeatlas.getState());
  expect(state.state).toBe('ready');
  expect(state.objectId, 'the previous object stays open').toBe(PREVIOUS);
  await page.evaluate(() => window.fadeatlas.frame());
  expect((await page.evaluate(() => window.fadeatlas.stats())).triangles, 'the previous object is what is drawn').toBe(baselineTriangles);
}

/** Requests made while `run` ran that are neither the app's own files nor inside `folderUrl`. */
async function requestsOutside(folderUrl: string, run: () => Promise<unknown>): Promise<string[]> {
  const from = requests.length;
  await run();
  const app = new URL(baseUrl);
  return requests.slice(from).filter((u) => {
    if (u.startsWith(folderUrl) || u.startsWith('blob:') || u.startsWith('data:')) return false;
    const url = new URL(u);
    // The app's own code and decoders (same origin, outside datasets/) are not the object's files.
    return !(url.origin === app.origin && /\/(assets|decoders)\//.test(url.pathname));
  });
}

describe('hostile objects opened by path', () => {
  it.each(CASES.map((c) => [c.id, c] as const))('%s is refused by name, fast, in bounded heap, the previous object kept', async (_id, c) => {
    const heapBefore = await heapUsed();
    let outcome = { ok: true, message: '', ms: 0 };
    const outside = await requestsOutside(`${baseUrl}datasets/hostile-${c.id}/`, async () => {
      outcome = await page.evaluate(async (r) => {
        const t0 = performance.now();
        try {
          await window.fadeatlas.loadObject(r);
          return { ok: true, message: '', ms: performance.now() - t0 };
        } catch (e) {
          return { ok: false, message: String((e as Error)?.message ?? e), ms: performance.now() - t0 };
        }
      }, `datasets/hostile-${c.id}/object.json`.replace(/^datasets\//, ''));
    });
    const heapGrowth = (await heapUsed()) - heapBefore;
    figures.push(`${c.id.padEnd(16)} ${outcome.ms.toFixed(0).padStart(5)} ms, JS heap ${(heapGrowth / 1e6).toFixed(1)} MB: ${outcome.message.split('\n').slice(-1)[0].slice(0, 160)}`);
    if (outcome.ok) await page.evaluate((p) => window.fadeatlas.loadObject(p), PREVIOUS);
    expect(outcome.ok, `${c.what} was opened`).toBe(false);
    expect(outcome.message).toMatch(c.names);
    const alert = await page.evaluate(() => document.querySelector('[role="alert"]')?.textContent ?? '');
    expect(alert).toMatch(c.names);
    expect(outcome.ms, 'refused within two seconds').toBeLessThan(2000);
    expect(heapGrowth, 'the JS heap grows by less than 64 MB').toBeLessThan(64e6);
    expect(outside, 'no request left the object\'s folder').toEqual([]);
    await expectPreviousOnScreen();
  });
});

describe('a lying GPU copy', () => {
  it('a KTX2 level that inflates far past its size is cut off while it streams; the atlas image is used instead', async () => {
    const heapBefore = await heapUsed();
    const outcome = await page.evaluate(async () => {
      const t0 = performance.now();
      await window.fadeatlas.loadObject('hostile-ktx2-liar/object.json');
      return { ms: performance.now() - t0, state: window.fadeatlas.getState() };
    });
    const heapGrowth = (await heapUsed()) - heapBefore;
    const alert = await page.evaluate(() => document.querySelector('[role="alert"]')?.textContent ?? '');
    figures.push(`ktx2-liar        ${outcome.ms.toFixed(0).padStart(5)} ms, JS heap ${(heapGrowth / 1e6).toFixed(1)} MB: ${alert.replace(/\s+/g, ' ').slice(-200)}`);
    await page.evaluate((p) => window.fadeatlas.loadObject(p), PREVIOUS);
    expect(outcome.state.objectId).toBe('hostile-ktx2-liar');
    expect(alert).toMatch(/model\.atlas\.gpu\.(astc4x4|bc7)[\s\S]*level 0 inflates to more than the 64 bytes it must hold/);
    expect(outcome.ms).toBeLessThan(2000);
    expect(heapGrowth).toBeLessThan(64e6);
    await expectPreviousOnScreen();
  });
});

describe('a hostile dropped folder', () => {
  it('a dropped .gltf whose buffer climbs out is refused, and nothing is fetched from the server', async () => {
    const { gltf } = gltfWithBufferUri('../../../secret.bin');
    const manifest = tinyManifest('hostile-dropped');
    (manifest.model as Json).gltf = 'model.gltf';
    const atlas = Array.from(flatPng(8, 8, 3, [60, 150, 70]));
    const from = requests.length;
    const outcome = await page.evaluate(
      async ({ manifestText, gltfText, atlasBytes }) => {
        const files = [
          new File([manifestText], 'object.json'),
          new File([gltfText], 'model.gltf'),
          new File([new Uint8Array(atlasBytes)], 'atlas.png', { type: 'image/png' }),
        ];
        try {
          await window.fadeatlas.openFiles(files);
          return { ok: true, message: '' };
        } catch (e) {
          return { ok: false, message: String((e as Error)?.message ?? e) };
        }
      },
      { manifestText: JSON.stringify(manifest), gltfText: gltf, atlasBytes: atlas },
    );
    const fetched = requests.slice(from).filter((u) => !u.startsWith('blob:') && !u.startsWith('data:') && !/\/(assets|decoders)\//.test(new URL(u).pathname));
    figures.push(`dropped-escape: ${outcome.message.split('\n').slice(-1)[0].slice(0, 160)}`);
    expect(outcome.ok).toBe(false);
    expect(outcome.message).toMatch(/buffers\[0\]\.uri.*"\.\."/);
    expect(fetched, 'a dropped object fetches nothing from the server').toEqual([]);
    expect(requests.some((u) => u.endsWith('/secret.bin'))).toBe(false);
    await expectPreviousOnScreen();
  });
});
