// Issue 15, item 6, in the curator: the workbench shows the plausibility warnings for the open
// object, computed in the browser from what it loaded (src/ui/curator/plausibilityPanel.ts, the
// same checks as `fadeatlas validate`). The dress served with metresPerUnit 0.01 (a 1.5 m dress
// read as 1.5 cm) must warn with the size found; served with the kimono's hyperspectral detail (a
// cube of another object) it must flag the detail's colour; the dress as it is must not warn.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { decode } from 'fast-png';
import { DataTexture, FloatType, RGBAFormat } from 'three';
import { EXRExporter } from 'three/addons/exporters/EXRExporter.js';
import { openPage, useChromium, waitForReady } from './chromium';
import { srgbToLinear } from '../../src/colour';

const chromium = useChromium({ beforeAll, afterAll });

async function plausibilityText(metresPerUnit: number | null, kimonoDetail = false): Promise<string> {
  const { page, log } = await openPage(chromium.browser, 'about:blank', { width: 900, height: 600 });
  if (kimonoDetail) {
    await page.route('**/datasets/dress/hsi/detail.*', async (route) => {
      const name = new URL(route.request().url()).pathname.split('/').pop()!;
      await route.fulfill({ body: readFileSync(new URL(`../../public/datasets/kimono/hsi/${name}`, import.meta.url)), contentType: 'application/octet-stream' });
    });
  }
  if (metresPerUnit !== null) {
    await page.route('**/datasets/dress/object.json', async (route) => {
      const json = (await (await route.fetch()).json()) as { model: { metresPerUnit?: number } };
      json.model.metresPerUnit = metresPerUnit;
      await route.fulfill({ contentType: 'application/json', body: JSON.stringify(json) });
    });
  }
  await page.goto(`${chromium.baseUrl}?object=dress&curator=1`);
  await waitForReady(page);
  const t0 = Date.now();
  // The size and UV findings show at once; the detail's colour once the panel has read its cube.
  await page.waitForFunction(() => !/^$|checking the hyperspectral detail/.test(document.querySelector('.curator-plausibility')?.textContent ?? ''), undefined, { timeout: 120_000 }).catch(async (e: Error) => {
    throw new Error(`${e.message}; page errors: ${log.errors.join(' | ')}; alert: ${await page.evaluate(() => document.getElementById('alert')?.textContent ?? '')}; curator: ${await page.evaluate(() => document.querySelector('.curator')?.textContent?.slice(0, 300) ?? 'none')}`);
  });
  const text = await page.evaluate(() => document.querySelector('.curator-plausibility')?.textContent ?? '');
  console.log(`after ${((Date.now() - t0) / 1000).toFixed(1)} s, metresPerUnit ${metresPerUnit ?? 'as is'}${kimonoDetail ? ', the kimono\'s detail' : ''}: ${text} | ${await page.evaluate(() => [...document.querySelectorAll('.curator-plausibility-figures div')].map((d) => d.textContent).join('; '))}`);
  expect(log.errors).toEqual([]);
  await page.context().close();
  return text;
}

describe('the curator shows plausibility warnings', () => {
  it('an implausible metresPerUnit and a detail of another object warn; the dress as it is does not', async () => {
    const scaled = await plausibilityText(0.01);
    expect(scaled).toMatch(/warning: model\.metresPerUnit: the model is 0\.0\d+ m across \([\d.]+ file units x metresPerUnit 0\.01\); a garment is 0\.2-3 m/);
    const swapped = await plausibilityText(null, true);
    expect(swapped).toMatch(/warning: hyperspectral\[0\]: the detail "detail" today .* differs from its region "ground" in the atlas .* by CIEDE2000 [\d.]+, more than 10/);
    expect(swapped).not.toContain('model.metresPerUnit');
    const plain = await plausibilityText(null);
    expect(plain).toBe('no plausibility warnings');
  }, 300_000); // three curator page opens, each reading the dress's cube again: 160 s measured on 2 busy cores
});

// Also here, as this file's other half of issue 15 (item 2, "the CLI reads what the app reads"): the
// app opens an OpenEXR atlas through the decoder bake uses (src/render/floatImage.ts), where it used
// to refuse one. The dress's atlas as 32-bit linear floats must render as its PNG does.
describe('the app opens an OpenEXR atlas', () => {
  async function dressFrame(exr: Uint8Array | null): Promise<{ data: Uint8Array; channels: number }> {
    const { page, log } = await openPage(chromium.browser, 'about:blank', { width: 480, height: 360 });
    await page.route('**/datasets/dress/object.json', async (route) => {
      const json = (await (await route.fetch()).json()) as { model: { atlas: { path: string; gpu?: unknown } } };
      delete json.model.atlas.gpu; // the image itself, not a GPU copy
      if (exr) json.model.atlas.path = 'atlas.exr';
      await route.fulfill({ contentType: 'application/json', body: JSON.stringify(json) });
    });
    if (exr) await page.route('**/datasets/dress/atlas.exr', (route) => route.fulfill({ body: Buffer.from(exr), contentType: 'image/x-exr' }));
    await page.goto(`${chromium.baseUrl}?object=dress`);
    await waitForReady(page as Page);
    await page.evaluate(() => window.fadeatlas.frame());
    const img = decode(new Uint8Array(await page.locator('#canvas').screenshot()));
    expect(log.errors).toEqual([]);
    await page.context().close();
    return { data: img.data as Uint8Array, channels: img.channels };
  }

  it('renders the dress from atlas.exr (linear floats of atlas.png) as from atlas.png', async () => {
    const png = decode(readFileSync(new URL('../../public/datasets/dress/atlas.png', import.meta.url)));
    const { width: w, height: h, channels: c } = png;
    const src = png.data as Uint8Array;
    // Rows bottom-up: three's EXR exporter and loader keep GL order (the app flips on decode).
    const lin = new Float32Array(w * h * 4);
    for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) {
      const s = (y * w + x) * c, o = ((h - 1 - y) * w + x) * 4;
      for (let k = 0; k < 3; k++) lin[o + k] = srgbToLinear(src[s + k] / 255);
      lin[o + 3] = c === 4 ? src[s + 3] / 255 : 1;
    }
    const exr = await new EXRExporter().parse(new DataTexture(lin, w, h, RGBAFormat, FloatType), { type: FloatType });
    const a = await dressFrame(null);
    const b = await dressFrame(exr);
    let sum = 0, max = 0, n = 0;
    for (let i = 0; i < a.data.length; i += a.channels) for (let k = 0; k < 3; k++) {
      const d = Math.abs(a.data[i + k] - b.data[i + k]);
      sum += d;
      max = Math.max(max, d);
      n++;
    }
    console.log(`EXR atlas against PNG atlas, rendered: mean |Δ| ${(sum / n).toFixed(3)}/255, max ${max}/255`);
    expect(sum / n).toBeLessThan(0.05);
    expect(max).toBeLessThanOrEqual(2);
  }, 300_000); // a 2048² float EXR (64 MB) written here and decoded on a software rasteriser's machine: 2.6 min measured on 2 busy cores
});
