// Objects in the browser: each demo object loads and renders; an object opened from the user's
// files (the "bring your own object" path) renders too; a broken manifest lists its problems in the
// alert element and leaves the object that was open on screen.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { cpSync, mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Browser, Page } from 'playwright-core';
import { decode } from 'fast-png';
import { launchChromium, waitForReady } from './chromium';

const baseUrl = inject('baseUrl');
const datasets = new URL('../../public/datasets/', import.meta.url);
let browser: Browser;
const temp: string[] = [];

beforeAll(async () => {
  browser = await launchChromium();
});
afterAll(async () => {
  await browser?.close();
  for (const t of temp) rmSync(t, { recursive: true, force: true });
});

async function open(query: string): Promise<Page> {
  const context = await browser.newContext({ viewport: { width: 640, height: 480 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(`${baseUrl}?${query}`);
  await waitForReady(page);
  return page;
}

/** Share of canvas pixels that differ from the top-left (background) pixel, from a screenshot. */
async function drawn(page: Page): Promise<number> {
  await page.evaluate(() => window.fadeatlas.frame());
  const img = decode(new Uint8Array(await page.locator('#canvas').screenshot()));
  const d = img.data as Uint8Array;
  const ch = img.channels;
  let n = 0;
  for (let i = 0; i < img.width * img.height; i++) {
    const k = i * ch;
    if (Math.abs(d[k] - d[0]) + Math.abs(d[k + 1] - d[1]) + Math.abs(d[k + 2] - d[2]) > 12) n++;
  }
  return n / (img.width * img.height);
}

function copyObject(id: string, edit?: (json: Record<string, unknown>) => void): string {
  const dir = mkdtempSync(join(tmpdir(), `fadeatlas-${id}-`));
  temp.push(dir);
  const folder = join(dir, id);
  cpSync(new URL(id, datasets), folder, { recursive: true });
  if (edit) {
    const file = join(folder, 'object.json');
    const json = JSON.parse(readFileSync(file, 'utf8')) as Record<string, unknown>;
    edit(json);
    writeFileSync(file, JSON.stringify(json));
  }
  return folder;
}

describe('objects in the browser', () => {
  it.each(['kimono', 'dress'])('%s loads and renders', async (id) => {
    const page = await open(`object=${id}`);
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.objectId).toBe(id);
    expect(await drawn(page)).toBeGreaterThan(0.05);
    const stats = await page.evaluate(() => window.fadeatlas.stats());
    expect(stats.triangles).toBeGreaterThan(20_000);
    await page.context().close();
  });

  it('opens an object folder from the user\'s files', async () => {
    const page = await open('object=kimono');
    const folder = copyObject('dress', (j) => {
      j.id = 'my-dress';
      j.title = 'A museum\'s own dress';
    });
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => window.fadeatlas.getState().objectId === 'my-dress' && window.fadeatlas.getState().state === 'ready', undefined, { timeout: 60_000 });
    expect(await page.locator('#object-picker').evaluate((s: HTMLSelectElement) => s.selectedOptions[0].textContent)).toContain('A museum\'s own dress');
    expect(await drawn(page)).toBeGreaterThan(0.05);
    await page.context().close();
  });

  it('a broken manifest lists its problems and keeps the object that was open', async () => {
    const page = await open('object=kimono');
    const before = await drawn(page);
    const folder = copyObject('dress', (j) => {
      j.format = 'fadeatlas/9';
      (j.model as Record<string, unknown>).metresPerUnit = -1;
      (j.regions as { rule: { boxes: { h: number[] }[] } }[])[0].rule.boxes[0].h = [10, 400];
    });
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => !(document.getElementById('alert') as HTMLElement).hidden, undefined, { timeout: 30_000 });
    const alert = await page.locator('[role="alert"]').textContent();
    expect(alert).toContain('format');
    expect(alert).toContain('model.metresPerUnit');
    expect(alert).toContain('regions[0].rule.boxes[0].h[1]');
    expect(alert).toContain('still shown');
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.state).toBe('ready');
    expect(state.objectId).toBe('kimono');
    expect(Math.abs((await drawn(page)) - before)).toBeLessThan(0.01);
    await page.context().close();
  });

  it('a missing or undecodable asset is named, and the previous object stays', async () => {
    const page = await open('object=dress');
    const folder = copyObject('kimono');
    writeFileSync(join(folder, 'atlas.png'), 'not a png');
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => !(document.getElementById('alert') as HTMLElement).hidden, undefined, { timeout: 30_000 });
    expect(await page.locator('[role="alert"]').textContent()).toContain('atlas.png');
    expect(await page.evaluate(() => window.fadeatlas.getState().objectId)).toBe('dress');
    await page.context().close();
  });
});
