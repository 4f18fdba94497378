// At "today" the spectral mode is the scan: the spectral modes move today's atlas region by the
// modelled change (the detail at t against the detail today), so at t = 0 the region must draw as
// in the original mode, under any light. Measured on both demo objects at 3500 K and 6600 K: the
// CIEDE2000 between the region's mean colour in the two renders.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { useChromium } from './chromium';
import { canvasRgba, compareRegion as compare, erodeMask as erode, fugitiveRegionMask, type RgbaShot } from './pixels';

const chromium = useChromium({ beforeAll, afterAll });

async function render(page: Page, mode: 'original' | 'spectral', light: number | string): Promise<RgbaShot> {
  await page.evaluate(
    ({ mode, light }) => {
      window.fadeatlas.setLight(typeof light === 'number' ? { kelvin: light } : { spd: light });
      window.fadeatlas.setMode(mode);
      window.fadeatlas.setTime(0);
    },
    { mode, light },
  );
  return canvasRgba(page);
}

describe.each(['kimono', 'dress'])('spectral mode today on %s', (id) => {
  // Issue 14: the original mode relights the region through its spectra (RELIGHT_SCAN), and the
  // spectral mode moves that relit scan, so the two still agree under a warm light and an LED.
  it('draws the region as the scan (within 0.5 CIEDE2000) at 3500 K, 6600 K and under LED-B2', async () => {
    const page = await chromium.open(`object=${id}`);
    const view = page.viewportSize()!;
    const mask = erode(await fugitiveRegionMask(page), view.width, view.height, 2);
    const results: string[] = [];
    for (const light of [3500, 6600, 'LED-B2']) {
      const original = await render(page, 'original', light);
      const spectral = await render(page, 'spectral', light);
      const r = compare(original, spectral, mask);
      results.push(`${typeof light === 'number' ? `${light} K` : light}: region mean ΔE00 ${r.meanDe.toFixed(2)}, per-pixel p95 ${r.p95De.toFixed(2)} over ${r.pixels} px`);
      expect(r.pixels).toBeGreaterThan(1000);
      expect(r.meanDe, results.join('; ')).toBeLessThan(0.5);
    }
    // And the model still moves it: the restored past differs from today.
    const today = await render(page, 'original', 3500);
    await page.evaluate(() => {
      window.fadeatlas.setMode('spectral');
      window.fadeatlas.setTime(-1000); // clamped by the model to "made"
    });
    const restored = compare(today, await canvasRgba(page), mask);
    console.log(`${id}: ${results.join('; ')}; restored past vs today ΔE00 ${restored.meanDe.toFixed(2)}`);
    expect(restored.meanDe).toBeGreaterThan(2);
    await page.context().close();
  });
});
