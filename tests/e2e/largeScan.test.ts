// A hyperspectral scan over the page's budget (issue #19): the demo dress with its detail tiled 3 x 3
// (312 x 408 x 128, 65 MB as Float32) and baked by the bake's own code, served with the site budget at
// 32 MiB. The app must open it with its spectral modes, modelled from the bake's sample, without
// ever requesting the scan's data file; the spectral mode must draw what it draws for the dress
// itself (same textures, same statistics up to the sample); the "about the model" notes say so; and
// the detail panel shows the baked maps from their tiles, also when the folder is dropped on the page
// (tiles read from the drop, not the site), where the curator unmixes a centred window of the dropped scan.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from 'playwright-core';
import { canvasRgba } from './pixels';
import { readEnvi, writeEnvi } from '../../src/spectral';
import type { ObjectManifest } from '../../src/dataset';
import { bakeUnmixing } from '../../tools/bakeUnmixing';
import { resolveBudget } from '../../src/dataset';
import { openPage, useChromium, waitForReady } from './chromium';
import { tiledCube } from '../fixtures/tiledCube';

const chromium = useChromium({ beforeAll, afterAll });
const datasets = fileURLToPath(new URL('../../public/datasets/', import.meta.url));
const MAX_CUBE_BYTES = 32 * 1024 * 1024;
let temp: string;
let folder: string;

beforeAll(async () => {
  temp = mkdtempSync(join(tmpdir(), 'fadeatlas-large-scan-'));
  folder = join(temp, 'dress-large');
  cpSync(join(datasets, 'dress'), folder, { recursive: true });
  const manifest = JSON.parse(readFileSync(join(folder, 'object.json'), 'utf8')) as ObjectManifest;
  const hsi = manifest.hyperspectral![0];
  const cube = readEnvi(readFileSync(join(folder, hsi.header!), 'utf8'), readFileSync(join(folder, hsi.data!)));
  const files = writeEnvi(tiledCube(cube, 3), { interleave: 'bil', dataType: 2, reflectanceScaleFactor: 10000 });
  writeFileSync(join(folder, hsi.header!), files.header);
  writeFileSync(join(folder, hsi.data!), new Uint8Array(files.data));
  const baked = await bakeUnmixing(folder, { ...manifest, id: 'dress-large', title: 'Dress with a large scan' }, () => undefined, () => undefined, resolveBudget({}).budget, { workers: 2 });
  writeFileSync(join(folder, 'object.json'), JSON.stringify(baked, null, 1));
}, 240_000);
afterAll(() => rmSync(temp, { recursive: true, force: true }));

/** The site's index with the budget lowered and the large object listed; its files served from the temp folder. */
async function serve(page: Page): Promise<string[]> {
  const asked: string[] = [];
  await page.route('**/datasets/index.json', async (route) => {
    const index = (await (await route.fetch()).json()) as { objects: unknown[]; budget?: unknown };
    index.budget = { maxCubeBytes: MAX_CUBE_BYTES };
    index.objects.push({ id: 'dress-large', path: 'dress-large/object.json', title: 'Dress with a large scan' });
    await route.fulfill({ contentType: 'application/json', body: JSON.stringify(index) });
  });
  await page.route('**/datasets/dress-large/**', async (route) => {
    const rel = decodeURIComponent(new URL(route.request().url()).pathname.split('/datasets/dress-large/')[1]);
    asked.push(rel);
    const file = join(folder, rel);
    if (!existsSync(file)) return route.fulfill({ status: 404 });
    await route.fulfill({ body: readFileSync(file), contentType: rel.endsWith('.json') ? 'application/json' : rel.endsWith('.png') ? 'image/png' : 'application/octet-stream' });
  });
  return asked;
}

async function spectralShot(page: Page): Promise<{ data: Uint8Array; channels: number; width: number; height: number }> {
  await page.evaluate(async () => {
    window.fadeatlas.setMode('spectral');
    window.fadeatlas.setTime(-20);
  });
  return canvasRgba(page);
}

const notes = async (page: Page): Promise<string> => (await page.locator('.about').textContent()) ?? '';

/** Share of the detail panel's map canvas that is not blank (the tiles drew). */
const mapsDrawn = (page: Page): Promise<number> =>
  page.evaluate(() => {
    const c = document.querySelector<HTMLCanvasElement>('.detail-maps canvas');
    if (!c) return 0;
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3] > 0 && d[i] + d[i + 1] + d[i + 2] > 30) n++;
    return n / (d.length / 4);
  });

describe('a hyperspectral scan over the page budget', () => {
  it('opens from the bake sample without fetching the scan, draws as the dress does, and shows its maps', async () => {
    const { page, log } = await openPage(chromium.browser, 'about:blank', { width: 480, height: 360 });
    const asked = await serve(page);
    await page.goto(`${chromium.baseUrl}?object=dress`);
    await waitForReady(page);
    const dress = await spectralShot(page);

    await page.evaluate(() => window.fadeatlas.loadObject('dress-large'));
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.objectId).toBe('dress-large');
    const large = await spectralShot(page); // setMode throws where the object has no spectral evidence
    expect(await page.evaluate(() => window.fadeatlas.getState().mode)).toBe('spectral');
    expect(asked).toContain('bake/detail/sample.f32');
    expect(asked).not.toContain('hsi/detail.raw');
    expect(await notes(page)).toMatch(/312 × 408 px.*one pixel in 2 × 2 \(156 × 204 px\)/s);

    // The same garment, textures and light: only the region's statistics (sample vs whole) differ.
    let sum = 0;
    let far = 0;
    const n = dress.width * dress.height;
    for (let i = 0; i < n; i++) {
      let d = 0;
      for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(dress.data[i * dress.channels + c] - large.data[i * large.channels + c]));
      sum += d;
      if (d > 6) far++;
    }
    console.log(`[large scan] spectral at -20 y, large vs dress: mean max-channel difference ${(sum / n).toFixed(3)} levels, ${far} of ${n} px over 6`);
    expect(sum / n).toBeLessThan(1);
    expect(far / n).toBeLessThan(0.005);

    // The detail panel's map viewer: the tiles of the baked maps, fetched from the bake's folder.
    await page.waitForFunction(() => !!document.querySelector('.detail-maps canvas'), undefined, { timeout: 30_000 });
    await expect.poll(() => mapsDrawn(page), { timeout: 30_000 }).toBeGreaterThan(0.2);
    expect(asked.some((p) => p.startsWith('bake/detail/tiles/'))).toBe(true);
    await page.screenshot({ path: fileURLToPath(new URL('../../test-results/large-scan.png', import.meta.url)), fullPage: true });
    expect(log.errors).toEqual([]);
    await page.context().close();
  }, 240_000);

  it('opens the same folder dropped on the page, its tiles read from the drop; the curator unmixes a window of it', async () => {
    const { page, log } = await openPage(chromium.browser, 'about:blank', { width: 800, height: 600 });
    const asked = await serve(page);
    const network: string[] = [];
    page.on('request', (r) => network.push(new URL(r.url()).pathname));
    await page.goto(`${chromium.baseUrl}?object=kimono&curator=1`);
    await waitForReady(page);
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => window.fadeatlas.getState().objectId === 'dress-large' && window.fadeatlas.getState().state === 'ready', undefined, { timeout: 120_000 });
    await page.evaluate(async () => {
      window.fadeatlas.setMode('spectral');
      await window.fadeatlas.frame();
    });
    expect(await notes(page)).toMatch(/one pixel in 2 × 2/);
    await page.waitForFunction(() => !!document.querySelector('.detail-maps canvas'), undefined, { timeout: 30_000 });
    await expect.poll(() => mapsDrawn(page), { timeout: 30_000 }).toBeGreaterThan(0.2);

    // The curator's live unmixing reads a centred window of the dropped scan through the streaming
    // reader (32 MiB / (128 bands x 4 bytes) = 65,536 px: 256 x 256 of 312 x 408), and says so.
    await page.waitForFunction(() => !!window.fadeatlasCurator);
    const unmixFolder = page.locator(`xpath=//div[contains(concat(' ', @class, ' '), ' lil-gui ')][button[contains(@class, 'lil-title') and normalize-space() = 'Spectral endmembers and unmixing']]`).first();
    if (await unmixFolder.evaluate((el) => el.classList.contains('lil-closed'))) await unmixFolder.locator('xpath=./button').click();
    await page.getByRole('button', { name: 'load and unmix' }).click();
    await page.waitForFunction(() => window.fadeatlasCurator!.unmix() !== null, undefined, { timeout: 120_000 }).catch(async (e: Error) => {
      throw new Error(`${e.message}; the unmixing folder says: ${await unmixFolder.innerText()}`);
    });
    const u = (await page.evaluate(() => window.fadeatlasCurator!.unmix()))!;
    expect([u.width, u.height]).toEqual([256, 256]);
    expect(Math.abs(u.sumMin - 1)).toBeLessThan(1e-3);
    expect(await unmixFolder.locator('.curator-note').first().textContent()).toMatch(/312 x 408 x 128 .* centred 256 x 256 window \(x 28–283, y 76–331\), read from the dropped file/);
    // The curator's own viewer of the baked maps, read from the drop as well.
    await expect.poll(() => page.locator('.curator-maps .tile-viewer').count(), { timeout: 30_000 }).toBe(1);

    expect(asked).toEqual([]); // nothing of the folder came from the site
    expect(network.filter((p) => p.includes('__dropped__'))).toEqual([]);
    expect(log.errors).toEqual([]);
    await page.context().close();
  }, 240_000);
});
