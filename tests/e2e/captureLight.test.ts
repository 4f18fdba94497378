// Issue 14 in the browser: the mockups white-balanced from their own capture light and relit through
// the region's spectra, so "Restored (mockup)" and "Restored (spectral)" show the same made state of
// the fugitive region (before, the dress's mockup was olive against a turquoise spectral made state).
// Region mean colour (CIELAB of the rendered pixels) in both modes at "made", under the daylight key.
// On the kimono the view shows the front, the region's most faded part: restored by the region's mean
// change it stayed lighter than the uniform mockup (9.4 in view); restored texel by texel along the
// fading curve (each texel's own dose) it comes back to the made colour like the rest of the region.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { writeFileSync } from 'node:fs';
import { encode } from 'fast-png';
import type { Page } from 'playwright-core';
import { deltaE2000, srgb8ToLab } from '../../src/colour';
import { useChromium } from './chromium';
import { canvasRgba, fugitiveRegionMask, type RgbaShot } from './pixels';

const chromium = useChromium({ beforeAll, afterAll }, { viewport: { width: 320, height: 240 } });

function meanLab(shot: RgbaShot, mask: Uint8Array): [number, number, number] {
  const sum = [0, 0, 0];
  let n = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const lab = srgb8ToLab([shot.data[i * 4], shot.data[i * 4 + 1], shot.data[i * 4 + 2]]);
    for (let c = 0; c < 3; c++) sum[c] += lab[c];
    n++;
  }
  return sum.map((v) => v / n) as [number, number, number];
}

async function madeIn(page: Page, mode: 'mockup' | 'spectral'): Promise<RgbaShot> {
  await page.evaluate((mode) => {
    window.fadeatlas.setLight({ kelvin: 6600 });
    window.fadeatlas.setMode(mode, { diffuseOnly: true });
    window.fadeatlas.setTime(-1000); // clamped to "made"
  }, mode);
  return canvasRgba(page);
}

describe.each(['dress', 'kimono'])('made state of %s by mockup and by spectral unmixing', (id) => {
  it('agree within 6 CIEDE2000 (region mean, diffuse colour)', async () => {
    const page = await chromium.open(`object=${id}`);
    const mask = await fugitiveRegionMask(page);
    const mockup = await madeIn(page, 'mockup');
    const spectral = await madeIn(page, 'spectral');
    const a = meanLab(mockup, mask), b = meanLab(spectral, mask);
    const de = deltaE2000(a, b);
    console.log(`${id}: made by mockup L*a*b* ${a.map((v) => v.toFixed(1))}, by spectral ${b.map((v) => v.toFixed(1))}: ΔE00 ${de.toFixed(2)}`);
    if (process.env.FADEATLAS_SHOTS) {
      for (const [name, s] of [['mockup', mockup], ['spectral', spectral]] as const) {
        writeFileSync(`${process.env.FADEATLAS_SHOTS}/${id}-${name}.png`, encode({ width: s.width, height: s.height, data: s.data, channels: 4 }));
      }
    }
    expect(mask.reduce((x, y) => x + y, 0)).toBeGreaterThan(500);
    expect(de).toBeLessThan(6);
    await page.context().close();
  }, 120_000);
});
