// The app shell in real Chromium: it starts, reaches `ready`, draws the object, exposes the
// automation API, and every request stays on our own origin.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { drawnFraction } from './pixels';
import { openPage, waitForReady, useChromium } from './chromium';

const baseUrl = inject('baseUrl');
const chromium = useChromium({ beforeAll, afterAll });

afterAll(async () => {
});

describe('app shell', () => {
  it('reaches ready, draws the default object and exposes window.fadeatlas', async () => {
    const { page, log } = await openPage(chromium.browser, baseUrl);
    await waitForReady(page);
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.state).toBe('ready');
    expect(state.objectId).toBeTruthy();
    const objects = await page.evaluate(() => window.fadeatlas.listObjects());
    expect(objects.map((o) => o.id)).toEqual(expect.arrayContaining(['kimono', 'dress']));
    await page.evaluate(() => window.fadeatlas.frame());
    const shot = await page.locator('#canvas').screenshot();
    const fraction = drawnFraction(new Uint8Array(shot));
    expect(fraction, 'share of canvas pixels that are not background').toBeGreaterThan(0.05);
    const stats = await page.evaluate(() => window.fadeatlas.stats());
    expect(stats.triangles).toBeGreaterThan(1000);
    expect(stats.drawCalls).toBeGreaterThan(0);
    const origin = new URL(baseUrl).origin;
    expect(log.requests.filter((u) => !u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:'))).toEqual([]);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('caps devicePixelRatio and follows resizes', async () => {
    const context = await chromium.browser.newContext({ viewport: { width: 800, height: 500 }, deviceScaleFactor: 3 });
    const page = await context.newPage();
    await page.goto(baseUrl);
    await waitForReady(page);
    const size1 = await page.evaluate(() => {
      const c = document.getElementById('canvas') as HTMLCanvasElement;
      return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight };
    });
    expect(size1.w).toBe(Math.round(size1.cw * 2)); // capped at 2, not 3
    await page.setViewportSize({ width: 640, height: 420 });
    await page.waitForFunction(() => {
      const c = document.getElementById('canvas') as HTMLCanvasElement;
      return c.width === Math.round(c.clientWidth * 2);
    });
    const size2 = await page.evaluate(() => (document.getElementById('canvas') as HTMLCanvasElement).width);
    expect(size2).toBeLessThan(size1.w);
    // A phone held upright: nothing is wider than the screen (the object picker once was, by the
    // longest title), so the page never scrolls sideways.
    await page.setViewportSize({ width: 360, height: 740 });
    const wide = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth,
      client: document.documentElement.clientWidth,
      past: [...document.querySelectorAll<HTMLElement>('body *')].filter((e) => e.getBoundingClientRect().right > document.documentElement.clientWidth + 1).map((e) => e.id || e.className || e.tagName),
    }));
    expect(wide.past, 'elements past the right edge at 360 px').toEqual([]);
    expect(wide.scroll).toBeLessThanOrEqual(wide.client);
    await context.close();
  });
});
