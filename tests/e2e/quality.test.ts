// Adaptive quality in real Chromium (SwiftShader: frames take hundreds of ms, far over a kiosk's
// 60 fps budget): while the attract loop turns the object the resolution steps down; once the view
// is still it is drawn again at full resolution; ?quality=full never scales; frame() (screenshots)
// always draws at full resolution.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { useChromium } from './chromium';

const chromium = useChromium({ beforeAll, afterAll });

async function buffer(page: Page): Promise<{ width: number; css: number; scale: number; frames: number }> {
  return page.evaluate(() => {
    const gl = (window.fadeatlas.debug().renderer as { getContext(): WebGL2RenderingContext }).getContext();
    const canvas = document.getElementById('canvas') as HTMLCanvasElement;
    const q = window.fadeatlas.stats().quality;
    return { width: gl.drawingBufferWidth, css: canvas.clientWidth, scale: q.scale, frames: q.changes };
  });
}

describe('adaptive quality', () => {
  it('lowers the resolution while the kiosk turns the object, and draws full resolution when still', async () => {
    // Attract after 5 s idle: long enough that the loop, stopped by the mouse, is seen stopped (with
    // sheen a SwiftShader frame can take over a second, and 1 s of idle restarted it between polls).
    const page = await chromium.open('object=dress&kiosk=1&kioskAttract=5&kioskReset=600');
    const start = await buffer(page);
    expect(start.width).toBe(start.css);
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === true, undefined, { timeout: 45_000 });
    await page.waitForFunction(() => window.fadeatlas.stats().quality.scale < 1, undefined, { timeout: 90_000 });
    const moving = await buffer(page);
    expect(moving.scale).toBeLessThan(1);
    expect(moving.width).toBeLessThan(moving.css);
    const q = await page.evaluate(() => window.fadeatlas.stats().quality);
    expect(q.setting).toBe('auto');
    expect(q.budgetMs).toBeCloseTo(1000 / 60, 5);
    expect(q.medianFrameMs!).toBeGreaterThan(q.budgetMs);
    // A screenshot's frame is drawn at full resolution even while moving.
    // Read in the same task as frame() resolves: the attract loop's next (scaled) frame may be drawn
    // before a second evaluate reaches the page, which a loaded machine showed (544 px of 640).
    const stillWidth = await page.evaluate(async () => {
      await window.fadeatlas.frame();
      return (window.fadeatlas.debug().renderer as { getContext(): WebGL2RenderingContext }).getContext().drawingBufferWidth;
    });
    expect(stillWidth).toBe(moving.css);
    // Stop the loop: the still view is drawn once more at full resolution.
    await page.mouse.move(3, 3);
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === false, undefined, { timeout: 30_000, polling: 100 });
    await page.waitForFunction(
      () => (window.fadeatlas.debug().renderer as { getContext(): WebGL2RenderingContext }).getContext().drawingBufferWidth === (document.getElementById('canvas') as HTMLCanvasElement).clientWidth,
      undefined,
      { timeout: 30_000, polling: 100 },
    );
    await page.context().close();
  });

  it('?quality=full keeps full resolution while moving; a fixed scale is used as given', async () => {
    const page = await chromium.open('object=dress&kiosk=1&kioskAttract=1&kioskReset=600&quality=full');
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === true, undefined, { timeout: 45_000 });
    // Three of the 8-frame windows that take the adaptive page below full resolution.
    await page.waitForFunction(() => (window.fadeatlas.debug() as { renderer: { info: { render: { frame: number } } } }).renderer.info.render.frame > 24, undefined, { timeout: 90_000 });
    const b = await buffer(page);
    expect(b.scale).toBe(1);
    expect(b.width).toBe(b.css);
    await page.context().close();
    const fixed = await chromium.open('object=dress&quality=0.5');
    expect(await fixed.evaluate(() => window.fadeatlas.stats().quality)).toMatchObject({ setting: 0.5, scale: 0.5 });
    await fixed.context().close();
  });
});
