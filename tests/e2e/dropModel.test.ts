// Bring your own object from a model as exported: the Khronos SheenChair (.gltf + .bin + PNGs,
// CC-BY 4.0, tests/e2e/fixtures/khronos-sheenchair/SOURCE.md) dropped on the page runs init in a
// Worker, opens in the curator workbench with the chair's own colours, exports its object folder
// as a .zip that the CLI's validator accepts; a bad file says what is wrong and keeps the object.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdir, mkdtemp, readFile, readdir, writeFile } from 'node:fs/promises';
import { execFile, execFileSync } from 'node:child_process';
import { promisify } from 'node:util';
import { fileURLToPath } from 'node:url';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Download, Page } from 'playwright-core';
import { useChromium, errorsOf } from './chromium';
import { dropFiles } from './drop';
import { main } from '../../tools/cli';
import type { ObjectManifest } from '../../src/dataset';
import { decode } from 'fast-png';
import { deltaE2000, srgb8ToLab } from '../../src/colour';

const execFileAsync = promisify(execFile);
const root = fileURLToPath(new URL('../../', import.meta.url));
const fixture = new URL('./fixtures/khronos-sheenchair/', import.meta.url);
const results = new URL('../../test-results/', import.meta.url);
const chromium = useChromium({ beforeAll, afterAll }, { viewport: { width: 960, height: 600 } });
let page: Page;

async function chairFiles(): Promise<{ name: string; bytes: Uint8Array }[]> {
  const names = (await readdir(fixture)).filter((n) => n !== 'SOURCE.md');
  return Promise.all(names.map(async (name) => ({ name, bytes: new Uint8Array(await readFile(new URL(name, fixture))) })));
}

const alertText = (p: Page): Promise<string> => p.evaluate(() => {
  const el = document.querySelector('[role="alert"]') as HTMLElement | null;
  return el && !el.hidden ? el.textContent ?? '' : '';
});

beforeAll(async () => {
  await mkdir(results, { recursive: true });
  page = await chromium.open('object=kimono');
});

describe('dropping a model file', () => {
  it('runs init in a Worker and opens the curator on the chair, with its own colours', async () => {
    await dropFiles(page, await chairFiles());
    // The CLI on the same files meanwhile, in its own process (its core with a NodeIO and sharp
    // instead of a WebIO and the browser's decoder), with its defaults as the drop has them.
    const cliOut = await mkdtemp(join(tmpdir(), 'fadeatlas-drop-cli-'));
    const cliRun = execFileAsync(process.execPath, ['--import', 'tsx', 'tools/cli.ts', 'init', new URL('SheenChair.gltf', fixture).pathname, '--out', cliOut], { cwd: root });
    await page.waitForFunction(() => document.querySelector('.init-status')?.getAttribute('data-state') === 'running', undefined, { timeout: 10_000 });
    await page.waitForFunction(
      () => window.fadeatlas.getState().objectId === 'sheenchair' && window.fadeatlas.getState().state === 'ready' && !!window.fadeatlasCurator,
      undefined,
      { timeout: 150_000 },
    );
    const status = await page.evaluate(() => {
      const el = document.querySelector('.init-status') as HTMLElement;
      return { state: el.dataset.state, ms: Number(el.dataset.ms), text: el.textContent };
    });
    console.log(`init in the Worker: ${status.ms} ms; ${status.text}`);
    expect(status.state).toBe('done');

    // The same proposals as the CLI's.
    await cliRun;
    const cli = JSON.parse(await readFile(join(cliOut, 'object.json'), 'utf8')) as ObjectManifest;
    const regions = await page.evaluate(() => window.fadeatlasCurator!.regions().map((r) => ({ id: r.id, label: r.label, boxes: r.boxes })));
    expect(regions).toEqual(cli.regions!.map((r) => ({ id: r.id, label: r.label, boxes: r.rule.boxes })));
    // Its own colours: the mango velvet (chair_fabric_albedo x factor) is one of them (its label names
    // the cluster's mean sRGB), and the page draws it.
    const means = regions.map((r) => /#([0-9a-f]{6})/.exec(r.label)![1]).map((h) => [0, 2, 4].map((k) => parseInt(h.slice(k, k + 2), 16)) as [number, number, number]);
    const fabric = { meanSrgb8: means.reduce((a, b) => (b[0] - b[2] > a[0] - a[2] ? b : a)) };
    expect(fabric.meanSrgb8[0]).toBeGreaterThan(180);
    // One screenshot of the canvas left of the panel, every 6th pixel.
    const shot = decode(await page.locator('#canvas').screenshot());
    const pixels: number[][] = [];
    for (let y = 0; y < shot.height; y += 6) for (let x = 0; x < shot.width - 340; x += 6) {
      const i = (y * shot.width + x) * shot.channels;
      pixels.push([shot.data[i], shot.data[i + 1], shot.data[i + 2]]);
    }
    const near = pixels.filter((p) => deltaE2000(srgb8ToLab([p[0], p[1], p[2]]), srgb8ToLab(fabric.meanSrgb8)) < 25);
    console.log(`${near.length} of ${pixels.length} sampled pixels within ΔE00 25 of the fabric's sRGB (${fabric.meanSrgb8.join(', ')})`);
    expect(near.length).toBeGreaterThan(10);
    expect(await alertText(page)).toBe('');
    await page.screenshot({ path: new URL('dropModel-curator.png', results).pathname });
  });

  it('exports the object folder as a .zip that unpacks into a folder the validator accepts', async () => {
    const title = page.locator('.lil-gui .lil-title', { hasText: 'Import / export' });
    await title.click();
    const [download] = (await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export object folder (.zip)' }).click()])) as [Download, void];
    expect(download.suggestedFilename()).toBe('sheenchair.zip');
    const zipPath = join(await mkdtemp(join(tmpdir(), 'fadeatlas-drop-zip-')), 'sheenchair.zip');
    await download.saveAs(zipPath);
    const dir = await mkdtemp(join(tmpdir(), 'fadeatlas-drop-folder-'));
    expect(execFileSync('/usr/bin/unzip', ['-t', zipPath], { encoding: 'utf8' })).toMatch(/No errors detected/);
    execFileSync('/usr/bin/unzip', ['-q', zipPath, '-d', dir]);
    expect((await readdir(dir)).sort()).toEqual(['atlas.png', 'model.glb', 'object.json']);
    expect(await main(['validate', dir])).toBe(0);
    const json = JSON.parse(await readFile(join(dir, 'object.json'), 'utf8'));
    const regions = await page.evaluate(() => window.fadeatlasCurator!.regions().map((r) => ({ id: r.id, priority: r.priority, boxes: r.boxes })));
    expect(json.regions.map((r: { id: string; priority: number; rule: { boxes: unknown } }) => ({ id: r.id, priority: r.priority, boxes: r.rule.boxes }))).toEqual(regions);
    await writeFile(new URL('dropModel-sheenchair.zip', results), await readFile(zipPath));
    await page.screenshot({ path: new URL('dropModel-exported.png', results).pathname });
  });

  it('the curator marks a cluster fugitive: the meshes it covers take the atlas-driven material, the others keep their own, and back', async () => {
    type Row = { mesh: string; own: string | null };
    const meshes = (): Promise<Row[]> => page.evaluate(() => window.fadeatlas.debug.meshMaterials().map((m) => ({ mesh: m.mesh, own: m.own })));
    const before = await meshes();
    expect(before.filter((m) => m.own === null), 'made: nothing fugitive, every mesh on its own material').toEqual([]);
    // The largest cluster (the velvet) marked fugitive through its checkbox in the rules folder.
    const shares = await page.evaluate(() => window.fadeatlasCurator!.regions().map((r) => Number(/([0-9.]+) % of the atlas/.exec(r.label)?.[1] ?? 0)));
    const ri = shares.indexOf(Math.max(...shares));
    const box = page.locator('.lil-gui', { has: page.locator(':scope > .lil-title', { hasText: new RegExp(`^${ri + 1}\\. `) }) }).locator('.lil-controller', { hasText: 'fugitive (fades)' }).locator('input[type="checkbox"]').first();
    const setChecked = (on: boolean): Promise<void> => box.evaluate((el, on) => {
      (el as HTMLInputElement).checked = on;
      el.dispatchEvent(new Event('change', { bubbles: true }));
    }, on);
    await setChecked(true);
    await page.evaluate(() => window.fadeatlas.frame());
    const marked = await meshes();
    console.log(`cluster ${ri + 1} fugitive: ${marked.map((m) => `${m.mesh} ${m.own ?? '(atlas)'}`).join(', ')}`);
    expect(marked.find((m) => /fabric/i.test(m.mesh))?.own, 'the velvet mesh').toBeNull();
    expect(marked.filter((m) => m.own !== null).length, 'wood, metal and label keep their own').toBeGreaterThanOrEqual(2);
    await setChecked(false);
    await page.evaluate(() => window.fadeatlas.frame());
    expect((await meshes()).filter((m) => m.own === null), 'unmarked again: every mesh on its own material').toEqual([]);
    expect(errorsOf(page)).toEqual([]);
  });

  it('runs init again from the curator with other options: the Peacock Velvet variant at 512 px', async () => {
    const regionMeans = (): Promise<[number, number, number][]> => page.evaluate(() => window.fadeatlasCurator!.regions().map((r) => {
      const h = /#([0-9a-f]{6})/.exec(r.label)![1];
      return [0, 2, 4].map((k) => parseInt(h.slice(k, k + 2), 16)) as [number, number, number];
    }));
    // The default (Mango Velvet) chair has an orange cluster; the peacock one has none.
    const orange = (c: [number, number, number]): boolean => c[0] > 150 && c[0] > c[2] + 80;
    expect((await regionMeans()).some(orange)).toBe(true);
    // Far down the workbench's scrolling panel: clicked by event rather than by position.
    await page.locator('.lil-gui .lil-title', { hasText: 'Made from a model (init)' }).dispatchEvent('click');
    const folder = page.locator('.lil-gui', { has: page.locator('.lil-title', { hasText: 'Made from a model (init)' }) }).last();
    await folder.locator('.lil-controller', { hasText: 'variant' }).locator('select').selectOption('Peacock Velvet');
    await folder.locator('.lil-controller', { hasText: 'atlas size' }).locator('select').selectOption('512');
    const before = await page.evaluate(() => (document.querySelector('.init-status') as HTMLElement).dataset.ms);
    await folder.getByRole('button', { name: 'Run init again' }).dispatchEvent('click');
    await page.waitForFunction((ms) => {
      const el = document.querySelector('.init-status') as HTMLElement;
      return el.dataset.state === 'done' && el.dataset.ms !== ms && window.fadeatlas.getState().state === 'ready';
    }, before, { timeout: 150_000 });
    expect(await alertText(page)).toBe('');
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.objectId).toBe('sheenchair');
    const means = await regionMeans();
    console.log(`after "Run init again" with Peacock Velvet at 512 px: cluster means ${means.map((m) => m.join(',')).join(' | ')}`);
    expect(means.some(orange), 'the mango fabric is gone').toBe(false);
    // The peacock velvet (factor 0, 0.094, 0.099 x the albedo): a dark teal cluster, blue and green over red.
    expect(means.some((c) => c[1] > c[0] + 15 && c[2] > c[0] + 15)).toBe(true);
    const atlas = await page.evaluate(() => window.fadeatlas.debug.session());
    expect(atlas.editable).toBe(true);
    expect(errorsOf(page)).toEqual([]);
    await page.screenshot({ path: new URL('dropModel-rerun.png', results).pathname });
  });

  it('a bad model file says what is wrong and keeps the chair open', async () => {
    await dropFiles(page, [{ name: 'broken.glb', bytes: new TextEncoder().encode('glTF but not really a binary glTF') }]);
    await page.waitForFunction(() => /broken\.glb/.test(document.querySelector('[role="alert"]')?.textContent ?? ''), undefined, { timeout: 60_000 });
    const text = await alertText(page);
    console.log(`alert: ${text}`);
    expect(text).toMatch(/broken\.glb: is not a readable GLB/);
    expect(text).toMatch(/still shown/);
    expect(await page.evaluate(() => window.fadeatlas.getState().objectId)).toBe('sheenchair');
    await dropFiles(page, [{ name: 'notes.txt', bytes: new TextEncoder().encode('hello') }]);
    await page.waitForFunction(() => /neither an object\.json nor a model/.test(document.querySelector('[role="alert"]')?.textContent ?? ''), undefined, { timeout: 30_000 });
    expect(await page.evaluate(() => window.fadeatlas.getState())).toMatchObject({ objectId: 'sheenchair', state: 'ready' });
    expect(errorsOf(page)).toEqual([]);
    await page.screenshot({ path: new URL('dropModel-bad.png', results).pathname });
  });
});
