// Issue 13 (b) in the browser: the demo kimono with its spectral evidence replaced by the rich world's
// (tools/demo/richWorld.ts: two-constant Kubelka-Munk threads, a coloured photoproduct, folds,
// per-pixel rates; the same file names, so object.json is the demo's own), opened from a folder as a
// curator would. The app must choose Kubelka-Munk mixing and say so under "about the model", the
// spectral mode at today must still be the scan (within 0.5 CIEDE2000 under a warm and a cool light),
// and the restored past must differ from today.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cpSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { buildRichObject, installRichSpectra, kimonoRichSpec, RICH_PIXEL_MM, RichWorld, writeRichObject } from '../../tools/demo/richWorld';
import { useChromium } from './chromium';
import { canvasRgba, compareRegion, erodeMask, fugitiveRegionMask, type RgbaShot } from './pixels';

const chromium = useChromium({ beforeAll, afterAll });
const datasets = new URL('../../public/datasets/', import.meta.url);
let temp: string;
let folder: string;

beforeAll(() => {
  temp = mkdtempSync(join(tmpdir(), 'fadeatlas-rich-e2e-'));
  folder = join(temp, 'kimono-rich');
  cpSync(new URL('kimono', datasets), folder, { recursive: true });
  const rich = join(temp, 'rich');
  writeRichObject(buildRichObject(new RichWorld(kimonoRichSpec()), RICH_PIXEL_MM), rich);
  installRichSpectra(folder, rich, 'kimono-rich');
});
afterAll(() => {
  if (temp) rmSync(temp, { recursive: true, force: true });
});

async function render(page: Page, mode: 'original' | 'spectral', kelvin: number, years = 0): Promise<RgbaShot> {
  await page.evaluate(
    ({ mode, kelvin, years }) => {
      window.fadeatlas.setLight({ kelvin });
      window.fadeatlas.setMode(mode);
      window.fadeatlas.setTime(years);
    },
    { mode, kelvin, years },
  );
  return canvasRgba(page);
}

describe('a rich-world object in the browser (Kubelka-Munk timeline)', () => {
  it('chooses Kubelka-Munk mixing, names it under "about the model", and at today the spectral mode is the scan', async () => {
    const page = await chromium.open('object=dress');
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => window.fadeatlas.getState().objectId === 'kimono-rich' && window.fadeatlas.getState().state === 'ready', undefined, { timeout: 120_000 });
    await page.waitForFunction(() => document.querySelectorAll('.about .model-note').length > 3, undefined, { timeout: 120_000 });
    const about = await page.evaluate(() => [...document.querySelectorAll('.about .model-note')].map((p) => p.textContent ?? ''));
    const mixing = about.find((t) => /Kubelka-Munk/.test(t)) ?? '';
    console.log(`[rich e2e] about: ${mixing}`);
    expect(mixing).toMatch(/concentrations inside the fibre/);
    expect(mixing).toMatch(/coloured product of fading/);
    expect(about.join(' ')).toMatch(/yellow: (first-order|stretched|power)/);

    const view = page.viewportSize()!;
    const mask = erodeMask(await fugitiveRegionMask(page), view.width, view.height, 2);
    const rows: string[] = [];
    for (const kelvin of [3500, 6600]) {
      const original = await render(page, 'original', kelvin);
      const spectral = await render(page, 'spectral', kelvin);
      const r = compareRegion(original, spectral, mask);
      rows.push(`${kelvin} K: region mean ΔE00 ${r.meanDe.toFixed(2)} (p95 ${r.p95De.toFixed(2)}, ${r.pixels} px)`);
      expect(r.pixels).toBeGreaterThan(1000);
      expect(r.meanDe, rows.join('; ')).toBeLessThan(0.5);
    }
    // The model still moves it: the restored past is not today.
    const today = await render(page, 'original', 3500);
    const made = await render(page, 'spectral', 3500, -1000);
    const past = compareRegion(today, made, mask);
    rows.push(`made vs today at 3500 K: ${past.meanDe.toFixed(2)}`);
    console.log(`[rich e2e] ${rows.join('; ')}`);
    expect(past.meanDe).toBeGreaterThan(1);
  }, 240_000);
});
