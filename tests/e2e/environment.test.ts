// Issue 16: the gallery room ships prefiltered (src/render/assets/galleryRoom128.pmrem) instead of
// being prefiltered on every page open. Checked here: the file is what this three.js prefilters in
// this browser (read back from the GL textures, so orientation and mip order count), and a page whose
// file is damaged prefilters the room itself, says why in the console, and shows the same picture.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openPage, useChromium, waitForReady } from './chromium';
import type { CubeLevels } from './pages/environment';

const chromium = useChromium({ beforeAll, afterAll });

/** Per level: mean |a - b| over the mean of b, and max |a - b| over the level's largest value. */
function compare(a: CubeLevels, b: CubeLevels): { meanRel: number; maxRel: number }[] {
  return b.levels.map((faces, l) => {
    let diff = 0, sum = 0, maxDiff = 0, maxValue = 0;
    faces.forEach((rgb, f) => {
      const other = a.levels[l][f];
      for (let i = 0; i < rgb.length; i++) {
        const d = Math.abs(other[i] - rgb[i]);
        diff += d;
        sum += Math.abs(rgb[i]);
        maxDiff = Math.max(maxDiff, d);
        maxValue = Math.max(maxValue, Math.abs(rgb[i]));
      }
    });
    return { meanRel: diff / Math.max(sum, 1e-12), maxRel: maxDiff / Math.max(maxValue, 1e-12) };
  });
}

describe('gallery environment file', () => {
  it('holds the room as this three.js prefilters it here, level by level, face by face', async () => {
    const { page, log } = await openPage(chromium.browser, `${chromium.baseUrl}tests/e2e/pages/environment.html`, { width: 200, height: 200 });
    try {
      await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading');
      const prefiltered = (await page.evaluate('window.environmentTest.prefiltered()')) as CubeLevels;
      const file = (await page.evaluate('window.environmentTest.file()')) as CubeLevels;
      const perLevel = compare(file, prefiltered);
      console.log(`[environment] prefiltered in the page ${prefiltered.ms.toFixed(0)} ms, read from the file ${file.ms.toFixed(0)} ms (to the texture on the GPU); per level mean / max relative difference: ${perLevel.map((d) => `${(100 * d.meanRel).toFixed(3)} % / ${(100 * d.maxRel).toFixed(3)} %`).join(', ')}`);
      expect(file.source).toBe('file');
      expect(prefiltered.source).toBe('prefiltered');
      expect(file.maxLod).toBe(prefiltered.maxLod);
      expect(file.levels.map((l) => l.map((f) => f.length))).toEqual(prefiltered.levels.map((l) => l.map((f) => f.length)));
      // Measured here: 0 (the file is this browser's own prefiltering, as half floats). Another
      // rasteriser's rounding stays far inside this; a changed room or prefiltering does not.
      for (const d of perLevel) {
        expect(d.meanRel).toBeLessThan(0.005);
        expect(d.maxRel).toBeLessThan(0.03);
      }
      // What these tolerances can tell apart: the room is not uniform (the ceiling's light panels),
      // so a file with its faces in another order, or its levels, would fail above by far.
      const mean = (rgb: number[]): number => rgb.reduce((s, v) => s + v, 0) / rgb.length;
      const [up, down] = [mean(prefiltered.levels[0][2]), mean(prefiltered.levels[0][3])];
      expect(Math.abs(up - down) / Math.max(up, down)).toBeGreaterThan(0.1);
      const swapped = { ...file, levels: file.levels.map((faces) => [faces[0], faces[1], faces[3], faces[2], faces[4], faces[5]]) };
      expect(compare(swapped, prefiltered)[0].meanRel).toBeGreaterThan(0.05);
      // Level 1 (GGX, 64 px) replaced by level 2 (32 px, rougher) drawn at 64 px: another roughness.
      const upsampled = file.levels[2].map((rgb) => {
        const out: number[] = [];
        for (let j = 0; j < 64; j++) for (let i = 0; i < 64; i++) for (let c = 0; c < 3; c++) out.push(rgb[((j >> 1) * 32 + (i >> 1)) * 3 + c]);
        return out;
      });
      const rougher = { ...file, levels: [file.levels[0], upsampled, ...file.levels.slice(2)] };
      expect(compare(rougher, prefiltered)[1].meanRel).toBeGreaterThan(0.02);
      // And a file that is not one is named as such.
      const bad = await page.evaluate(async () => {
        const url = URL.createObjectURL(new Blob([new TextEncoder().encode('not an environment')]));
        try {
          await window.environmentTest!.file(url);
          return 'read';
        } catch (e) {
          return String((e as Error).message);
        }
      });
      expect(bad).toMatch(/not a gzip stream/);
      expect(log.errors).toEqual([]);
    } finally {
      await page.context().close();
    }
  });

  it('a page whose file is damaged prefilters the room itself, says why, and shows the same picture', async () => {
    const shoot = async (damaged: boolean) => {
      const context = await chromium.browser.newContext({ viewport: { width: 480, height: 360 }, deviceScaleFactor: 1 });
      const page = await context.newPage();
      const warnings: string[] = [];
      const pmrems: string[] = [];
      page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
      page.on('request', (r) => r.url().endsWith('.pmrem') && pmrems.push(r.url()));
      if (damaged) await context.route('**/*.pmrem', (route) => route.fulfill({ status: 200, contentType: 'application/octet-stream', body: Buffer.from('FAPMREM1 but cut short') }));
      try {
        await page.goto(`${chromium.baseUrl}?object=dress&quality=full`, { waitUntil: 'commit' });
        await waitForReady(page);
        const r = await page.evaluate(async () => {
          await window.fadeatlas.frame();
          return { environment: window.fadeatlas.stats().environment, rgba: (await window.fadeatlas.debug.pixels()).rgbaBase64, alert: document.getElementById('alert')?.hidden ?? true };
        });
        return { ...r, warnings, pmrems };
      } finally {
        await context.close();
      }
    };
    const good = await shoot(false);
    const damaged = await shoot(true);
    expect(good.pmrems.length).toBe(1);
    expect(good.environment).toBe('file');
    expect(good.warnings.filter((w) => w.includes('gallery environment'))).toEqual([]);
    expect(damaged.environment).toBe('prefiltered');
    expect(damaged.warnings.join('\n')).toMatch(/gallery environment: .*galleryRoom128.*\.pmrem could not be read \(not a gzip stream/);
    const a = Buffer.from(good.rgba, 'base64');
    const b = Buffer.from(damaged.rgba, 'base64');
    expect(a.length).toBe(b.length);
    let differing = 0, largest = 0;
    for (let i = 0; i < a.length; i += 4) {
      const d = Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]);
      if (d > 0) differing++;
      largest = Math.max(largest, d);
    }
    console.log(`[environment] dress with the file against prefiltered in the page: ${(100 * differing / (a.length / 4)).toFixed(3)} % of pixels differ, by at most ${largest} (sum over RGB)`);
    expect(differing / (a.length / 4)).toBeLessThan(0.01);
    expect(largest).toBeLessThanOrEqual(6);
  });
});
