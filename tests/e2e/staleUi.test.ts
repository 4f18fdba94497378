// Regression tests for two stale-UI bugs of the hand-synchronised app (before the store): the kiosk
// attract loop switched to a spectral mode without marking its mode button, and the before/after
// wipe's labels kept showing the time they were made at while the sweep moved the timeline. With
// one state and one view-sync subscriber, what the page shows follows the state whoever changed it.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { useChromium } from './chromium';

const chromium = useChromium({ beforeAll, afterAll });

async function pressedMode(page: Page): Promise<string[]> {
  return page.evaluate(() => [...document.querySelectorAll('.modes button[aria-pressed="true"]')].map((b) => (b as HTMLElement).dataset.mode ?? ''));
}

describe('the page follows the state, whoever changed it', () => {
  it('the kiosk attract loop marks the mode it switches to', async () => {
    const page = await chromium.open('object=dress&kiosk=1&kioskAttract=1&kioskReset=600');
    expect(await pressedMode(page)).toEqual(['original']);
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === true, undefined, { timeout: 45_000 });
    await page.waitForFunction(() => window.fadeatlas.getState().mode !== 'original', undefined, { timeout: 45_000 });
    const mode = await page.evaluate(() => window.fadeatlas.getState().mode);
    expect(mode).toBe('spectral');
    expect(await pressedMode(page)).toEqual([mode]);
    // The live summary for screen readers names the mode too.
    const summary = await page.evaluate(() => document.getElementById('scene-summary')?.textContent ?? '');
    expect(summary).toContain('Restored (spectral)');
    await page.context().close();
  });

  it("the wipe's labels show the time the sweep has reached", async () => {
    const page = await chromium.open('object=dress&kiosk=1&kioskAttract=1&kioskReset=600');
    await page.evaluate(() => window.fadeatlas.setCompare({ mode: 'original', timeYears: 0 }));
    const before = await page.evaluate(() => document.querySelector('.compare-label.left')?.textContent ?? '');
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === true, undefined, { timeout: 45_000 });
    // Wait until the sweep has moved the time by a visible step.
    await page.waitForFunction(() => Math.abs(window.fadeatlas.getState().timeYears) > 0.5, undefined, { timeout: 30_000 });
    // Freeze the sweep (any input stops the attract loop) and compare the label with the slider's own text.
    await page.mouse.move(5, 5);
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === false, undefined, { timeout: 30_000 });
    await page.evaluate(() => window.fadeatlas.frame());
    const { left, slider } = await page.evaluate(() => ({
      left: document.querySelector('.compare-label.left')?.textContent ?? '',
      slider: document.querySelector('.timeline output.value')?.textContent ?? '',
    }));
    expect(slider).not.toBe('today');
    expect(left).not.toBe(before);
    expect(left.endsWith(`· ${slider}`)).toBe(true);
    await page.context().close();
  });
});
