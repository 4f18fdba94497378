// The tile viewer loads only the tiles in view: a 3000 x 2000 map's pyramid (made here by the
// bake's TilePyramid, served by request interception) is shown in a 256 x 192 canvas; fitted, it
// fetches only the top level's tile(s); zoomed to 100 % it fetches only the level-0 tiles under the
// view (never the other 40-odd), and a pan loads the next column and nothing else.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { encode } from 'fast-png';
import type { Page } from 'playwright-core';
import { fileURLToPath } from 'node:url';
import { TilePyramid } from '../../tools/stream/tilePyramid';
import { openPage, useChromium } from './chromium';

const chromium = useChromium({ beforeAll, afterAll });
const [W, H, T] = [3000, 2000, 256];
const tiles = new Map<string, Uint8Array>();
let index: unknown;

beforeAll(async () => {
  const pyramid = new TilePyramid(W, H, 1, T, async (level, tx, ty, w, h, values) => {
    const g = new Uint8Array(w * h);
    for (let p = 0; p < w * h; p++) g[p] = Math.round(255 * values[p]);
    tiles.set(`tiles/a/${level}/${tx}_${ty}.png`, encode({ width: w, height: h, data: g, channels: 1, depth: 8 }));
  });
  const rows = new Float32Array(16 * W);
  for (let y = 0; y < H; y += 16) {
    for (let r = 0; r < 16; r++) for (let x = 0; x < W; x++) rows[r * W + x] = ((x >> 6) + ((y + r) >> 6)) % 2;
    await pyramid.push(rows, 16);
  }
  index = { tiles: { tileSize: T, path: 'tiles/{map}/{level}/{x}_{y}.png', levels: pyramid.levels, maps: [{ id: 'a', kind: 'abundance', range: [0, 1] }] } };
}, 60_000);

async function served(page: Page): Promise<string[]> {
  const asked: string[] = [];
  await page.route('**/tiles-fixture/**', async (route) => {
    const rel = new URL(route.request().url()).pathname.split('/tiles-fixture/')[1];
    if (rel === 'unmixing.json') return route.fulfill({ contentType: 'application/json', body: JSON.stringify(index) });
    asked.push(rel);
    const png = tiles.get(rel);
    return png ? route.fulfill({ contentType: 'image/png', body: Buffer.from(png) }) : route.fulfill({ status: 404 });
  });
  return asked;
}

const settle = (page: Page, n: number): Promise<unknown> =>
  page.waitForFunction((count) => {
    const imgs = window.tileViewer!.requested().length;
    return imgs >= count;
  }, n, { timeout: 20_000 });

describe('tile viewer', () => {
  it('fetches only the tiles in view, at the level the zoom needs', async () => {
    const { page, log } = await openPage(chromium.browser, 'about:blank', { width: 400, height: 300 });
    const asked = await served(page);
    await page.goto(`${chromium.baseUrl}tests/e2e/pages/tiles.html`);
    await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading', undefined, { timeout: 60_000 });
    expect(await page.evaluate(() => document.documentElement.dataset.state), await page.textContent('#alert') ?? '').toBe('ready');
    const levels = (index as { tiles: { levels: { level: number; columns: number; rows: number }[] } }).tiles.levels;
    const total = levels.reduce((s, l) => s + l.columns * l.rows, 0);
    expect(total).toBeGreaterThan(100);

    // Fitted (256 / 3000 = 0.085): the level whose pixel is >= 1 screen px is 3 (375 x 250: 2 x 1 tiles).
    await settle(page, 1);
    const fitted = await page.evaluate(() => window.tileViewer!.requested().map((u) => u.split('/tiles-fixture/')[1]));
    expect(fitted.sort()).toEqual(['tiles/a/3/0_0.png', 'tiles/a/3/1_0.png']);

    // 100 % about the centre: the view is 256 x 192 full-res px around (1500, 1000): level-0 tiles x 5..6, y 3..4.
    await page.evaluate(() => window.tileViewer!.zoomTo(1));
    await settle(page, fitted.length + 4);
    const zoomed = await page.evaluate(() => window.tileViewer!.requested().map((u) => u.split('/tiles-fixture/')[1]));
    const level0 = zoomed.filter((u) => u.startsWith('tiles/a/0/')).sort();
    expect(level0).toEqual(['tiles/a/0/5_3.png', 'tiles/a/0/5_4.png', 'tiles/a/0/6_3.png', 'tiles/a/0/6_4.png']);

    // Drag 200 px left: the view moves right by 200 full-res px, into column 7 only.
    const box = (await page.locator('canvas').boundingBox())!;
    await page.mouse.move(box.x + 220, box.y + 100);
    await page.mouse.down();
    await page.mouse.move(box.x + 20, box.y + 100, { steps: 4 });
    await page.mouse.up();
    await settle(page, zoomed.length + 2);
    const panned = await page.evaluate(() => window.tileViewer!.requested().map((u) => u.split('/tiles-fixture/')[1]));
    expect(panned.slice(zoomed.length).sort()).toEqual(['tiles/a/0/7_3.png', 'tiles/a/0/7_4.png']);

    // The network saw exactly these, each once; no other tile of the ~50 was ever fetched.
    expect([...asked].sort()).toEqual([...panned].sort());
    expect(new Set(asked).size).toBe(asked.length);
    // What is drawn is the map: the checkerboard's tile-sized squares, not an empty canvas.
    const litFraction = (): number => {
      const c = document.querySelector('canvas')!;
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 200) n++;
      return n / (d.length / 4);
    };
    await page.waitForFunction(`(${litFraction.toString()})() > 0.3`, undefined, { timeout: 20_000 });
    const lit = await page.evaluate(`(${litFraction.toString()})()`);
    expect(lit).toBeLessThan(0.7);
    await page.locator('.tile-viewer').screenshot({ path: fileURLToPath(new URL('../../test-results/tile-viewer.png', import.meta.url)) });
    expect(log.errors).toEqual([]);
    await page.context().close();
  }, 120_000);
});
