// The curator workbench end to end in Chromium on the demo dress: pick a colour on the model, narrow
// the rule, see the GPU preview follow within a frame, apply in the Worker, export the segmentation
// PNG and object.json and check them against the page's labels, eq. 1 run here, and the schema;
// then unmix the hyperspectral detail in workers and check the abundance maps.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { readFile, mkdir, writeFile } from 'node:fs/promises';
import { decode } from 'fast-png';
import type { Download, Page } from 'playwright-core';
import { openPage, waitForReady, useChromium } from './chromium';
import { segmentRegions, type RegionRule } from '../../src/segmentation';
import { validateObject } from '../../src/dataset';
import { encode } from 'fast-png';
import { truthGroundColourfulness } from '../../tools/demo/truthColourfulness';

function encodeSmallPng(): Uint8Array {
  return encode({ width: 4, height: 4, data: new Uint8Array(16), channels: 1, depth: 8 });
}

const baseUrl = inject('baseUrl');
const results = new URL('../../test-results/', import.meta.url);
const chromium = useChromium({ beforeAll, afterAll });

beforeAll(async () => {
  await mkdir(results, { recursive: true });
});

function fnv1a(bytes: Uint8Array): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < bytes.length; i++) {
    h ^= bytes[i];
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

async function downloadBytes(page: Page, buttonName: string): Promise<{ name: string; bytes: Uint8Array }> {
  const [download] = (await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: buttonName }).click()])) as [Download, void];
  const path = await download.path();
  return { name: download.suggestedFilename(), bytes: new Uint8Array(await readFile(path)) };
}

/** The lil-gui folder titled `title` (its title is a button directly inside it). */
function folder(page: Page, title: string) {
  return page.locator(`xpath=//div[contains(concat(' ', @class, ' '), ' lil-gui ')][button[contains(@class, 'lil-title') and normalize-space() = '${title}']]`);
}

/** Opens the folder `title` unless it is open already (its title button toggles it). */
async function openFolder(page: Page, title: string): Promise<void> {
  const f = folder(page, title).first();
  if (await f.evaluate((el) => el.classList.contains('lil-closed'))) await f.locator('xpath=./button').click();
}

describe('curator workbench', () => {
  it('picks, previews within a frame, applies, exports and re-validates the segmentation of the dress', async () => {
    const { page, log } = await openPage(chromium.browser, `${baseUrl}?object=dress&curator=1`, { width: 800, height: 600 });
    await waitForReady(page);
    await page.waitForFunction(() => !!window.fadeatlasCurator);
    await page.evaluate(() => window.fadeatlas.frame());

    // Ground texels on screen (left of the docked panel), found by raycasting a grid.
    const gridTexels = () => page.evaluate(() => {
      const out: { x: number; y: number; tx: number; ty: number; hsv: [number, number, number]; label: number }[] = [];
      const h = document.querySelector('#canvas')!.clientHeight;
      for (let y = 4; y < h - 4; y += 5) {
        for (let x = 100; x < 470; x += 6) {
          const t = window.fadeatlasCurator!.texelAt(x, y);
          if (t) out.push({ x, y, tx: t.x, ty: t.y, hsv: t.hsv, label: t.label });
        }
      }
      return out;
    });
    const candidates = await gridTexels();
    const ground = candidates.filter((c) => c.label === 1);
    console.log(`${candidates.length} texels under the grid, ${ground.length} ground`);
    expect(ground.length, 'ground texels visible on the model').toBeGreaterThan(20);
    const pick = ground[Math.floor(ground.length / 2)];
    const canvasBox = (await page.locator('#canvas').boundingBox())!;

    // Pick a colour by clicking the model.
    const before = await page.evaluate(() => window.fadeatlasCurator!.regions()[0].boxes.length);
    await page.getByRole('button', { name: /pick a colour/ }).click();
    await page.mouse.click(canvasBox.x + pick.x + 0.5, canvasBox.y + pick.y + 0.5);
    const boxes = await page.evaluate(() => window.fadeatlasCurator!.regions()[0].boxes);
    expect(boxes.length).toBe(before + 1);
    const picked = boxes[boxes.length - 1];
    // The default tolerance is ±15°, ±0.15, ±0.2 around the picked texel's HSV (rgbToHsv of its bytes).
    expect(picked.h[0]).toBeCloseTo((pick.hsv[0] - 15 + 360) % 360, 6);
    expect(picked.h[1]).toBeCloseTo((pick.hsv[0] + 15) % 360, 6);
    expect(picked.s[0]).toBeCloseTo(Math.max(0, pick.hsv[1] - 0.15), 6);
    expect(picked.v[1]).toBeCloseTo(Math.min(1, pick.hsv[2] + 0.2), 6);

    // Remove the ground's original box through the panel: only the picked one is left.
    const groundFolder = folder(page, '1. Turquoise ground');
    await groundFolder.locator('xpath=./div/div/button[normalize-space() = "box 1"]').click();
    await groundFolder.locator('xpath=./div/div[button[normalize-space() = "box 1"]]').getByRole('button', { name: 'remove box' }).click();
    const after = await page.evaluate(() => window.fadeatlasCurator!.regions()[0].boxes);
    expect(after).toEqual([picked]);
    await page.evaluate(() => window.fadeatlas.frame());
    await page.screenshot({ path: new URL('curator-picked.png', results).pathname });

    // A ground texel inside the default box but outside a narrow one: narrowing must un-tint it at once.
    const narrow = { hDeg: 2, s: 0.02, v: 0.02 };
    // Found again now: the page's layout (and so the view) may have shifted since the first grid.
    const groundNow = (await gridTexels()).filter((c) => c.label === 1);
    const background = await page.evaluate(() => window.fadeatlasCurator!.pixelAt(2, 2));
    const inEdge = (c: (typeof groundNow)[number]): boolean => {
      const dh = Math.min(Math.abs(c.hsv[0] - pick.hsv[0]), 360 - Math.abs(c.hsv[0] - pick.hsv[0]));
      // With margins on both sides, so float32 bounds on the GPU cannot tip the decision.
      const inside = dh <= 12 && Math.abs(c.hsv[1] - pick.hsv[1]) <= 0.12 && Math.abs(c.hsv[2] - pick.hsv[2]) <= 0.17;
      const outside = dh > 4 || Math.abs(c.hsv[1] - pick.hsv[1]) > 0.05 || Math.abs(c.hsv[2] - pick.hsv[2]) > 0.05;
      return inside && outside;
    };
    let edge: (typeof groundNow)[number] | undefined;
    for (const c of groundNow.filter(inEdge)) {
      // The rendered pixel must be the model: a raycast can hit a triangle edge-on where nothing is drawn.
      const p = await page.evaluate(([x, y]) => window.fadeatlasCurator!.pixelAt(x, y), [c.x, c.y] as const);
      if (Math.abs(p[0] - background[0]) + Math.abs(p[1] - background[1]) + Math.abs(p[2] - background[2]) > 30) {
        edge = c;
        break;
      }
    }
    expect(edge, 'a ground texel the narrow box drops').toBeTruthy();
    const latency = await page.evaluate(([x, y, t]) => window.fadeatlasCurator!.measurePreviewLatency(x, y, t), [edge!.x, edge!.y, narrow] as const);
    console.log(`GPU preview: overlay updated ${latency.frames} frame(s) after the slider change (pixel ${latency.before} -> ${latency.after})`);
    expect(latency.frames, 'frames from slider change to updated overlay').toBe(1);
    await page.screenshot({ path: new URL('curator-narrow.png', results).pathname });

    // A moderate tolerance by typing into the slider's number field, as a curator would.
    await page.evaluate(() => window.fadeatlasCurator!.setTolerance({ hDeg: 20, s: 0.35, v: 0.45 }));
    const hueInput = folder(page, 'pick tolerance').locator('.lil-controller').filter({ hasText: '± hue' }).locator('input');
    await hueInput.fill('25');
    await hueInput.press('Enter');
    const edited = await page.evaluate(() => window.fadeatlasCurator!.regions()[0].boxes[0]);
    expect(edited.h[0]).toBeCloseTo((pick.hsv[0] - 25 + 360) % 360, 6);

    // Apply: the segmentation Worker with clean-up; progress shows, then the overlay shows the mask.
    await page.getByRole('button', { name: 'apply rules (segment in a Worker)' }).click();
    await page.waitForFunction(() => window.fadeatlasCurator!.applying() !== null);
    await page.evaluate(() => window.fadeatlasCurator!.applying());
    await expect.poll(() => page.locator('.curator-progress-text').first().textContent()).toContain('Applied');
    await page.evaluate(() => window.fadeatlas.frame());
    await page.screenshot({ path: new URL('curator-applied.png', results).pathname });
    const digest = await page.evaluate(() => window.fadeatlasCurator!.labelsDigest());

    // Export the segmentation PNG: the very labels the page holds.
    await openFolder(page, 'Import / export');
    const png = await downloadBytes(page, 'export segmentation PNG');
    expect(png.name).toBe('dress-segmentation.png');
    await writeFile(new URL('curator-segmentation.png', results), png.bytes);
    const img = decode(png.bytes);
    expect([img.width, img.height, img.channels, img.depth]).toEqual([2048, 2048, 1, 8]);
    const labels = img.data as Uint8Array;
    expect(fnv1a(labels)).toBe(digest.hash);
    const counts = [0, 0, 0, 0];
    for (let i = 0; i < labels.length; i++) counts[labels[i]]++;
    expect(counts).toEqual(digest.counts);
    expect(labels[pick.ty * 2048 + pick.tx], 'the picked texel is ground').toBe(1);

    // Export object.json: it validates and carries the edited rule.
    const json = await downloadBytes(page, 'export rules (object.json)');
    expect(json.name).toBe('object.json');
    const manifest = JSON.parse(new TextDecoder().decode(json.bytes));
    const valid = validateObject(manifest);
    expect(valid.ok, JSON.stringify(!valid.ok && valid.problems)).toBe(true);
    expect(manifest.regions[0].rule.boxes).toEqual([edited]);

    // Independently: eq. 1 with the exported rules on the atlas, here in Node, against the mask.
    const atlas = decode(new Uint8Array(await readFile(new URL('../../public/datasets/dress/atlas.png', import.meta.url))));
    const n = atlas.width * atlas.height;
    const rgba = new Uint8Array(n * 4);
    for (let i = 0; i < n; i++) {
      for (let c = 0; c < 3; c++) rgba[i * 4 + c] = (atlas.data as Uint8Array)[i * atlas.channels + c];
      rgba[i * 4 + 3] = atlas.channels === 4 ? (atlas.data as Uint8Array)[i * 4 + 3] : 255;
    }
    const rules: RegionRule[] = manifest.regions.map((r: { id: string; priority?: number; rule: { boxes: RegionRule['boxes'] } }) => ({ id: r.id, priority: r.priority ?? 0, boxes: r.rule.boxes }));
    const eq1 = segmentRegions(rgba, atlas.width, atlas.height, rules);
    let both = 0;
    let eq1Ground = 0;
    for (let i = 0; i < n; i++) {
      if (eq1[i] === 1) {
        eq1Ground++;
        if (labels[i] === 1) both++;
      }
    }
    console.log(`eq. 1 ground texels ${eq1Ground}, mask ground ${counts[1]}, both ${both}`);
    expect(both / eq1Ground, 'share of eq. 1 ground kept by the clean-up').toBeGreaterThan(0.9);

    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('unmixes the hyperspectral detail in workers into abundance maps that sum to 1', async () => {
    const { page, log } = await openPage(chromium.browser, `${baseUrl}?object=dress&curator=1`, { width: 800, height: 600 });
    await waitForReady(page);
    await page.waitForFunction(() => !!window.fadeatlasCurator);
    await openFolder(page, 'Spectral endmembers and unmixing');
    await page.getByRole('button', { name: 'load and unmix' }).click();
    await page.waitForFunction(() => window.fadeatlasCurator!.unmix() !== null, undefined, { timeout: 120_000 });
    const s = (await page.evaluate(() => window.fadeatlasCurator!.unmix()))!;
    console.log(`unmixing: ${s.width} x ${s.height}, ${s.endmembers.length} endmembers, ${s.workers} workers, ${s.seconds.toFixed(2)} s, sums ${s.sumMin}..${s.sumMax}, mean RMSE ${s.meanRmse}`);
    expect(s.endmembers).toEqual(['cotton', 'turquoise', 'red', 'brown']);
    expect(s.workers).toBeGreaterThanOrEqual(1);
    expect(s.workers).toBeLessThanOrEqual(4);
    expect(Math.abs(s.sumMin - 1)).toBeLessThan(1e-3);
    expect(Math.abs(s.sumMax - 1)).toBeLessThan(1e-3);
    expect(s.meanRmse).toBeGreaterThan(0);
    expect(s.meanRmse).toBeLessThan(0.05);
    // One canvas per endmember and the RMSE map, each with a legend.
    await expect.poll(() => page.locator('.curator-map').count()).toBe(5);
    await page.locator('.curator').screenshot({ path: new URL('curator-unmixing.png', results).pathname });

    // Endmembers extracted from the cube itself (N-FINDR, k = 4): pixels of the cube, sums still 1.
    const unmixFolder = folder(page, 'Spectral endmembers and unmixing');
    await unmixFolder.locator('.lil-controller').filter({ hasText: 'endmembers' }).locator('select').selectOption('N-FINDR (from the cube)');
    await page.getByRole('button', { name: 'load and unmix' }).click();
    await page.waitForFunction(() => window.fadeatlasCurator!.unmix()?.endmembers[0].startsWith('pixel'), undefined, { timeout: 120_000 });
    const e = (await page.evaluate(() => window.fadeatlasCurator!.unmix()))!;
    console.log(`N-FINDR endmembers ${e.endmembers.join(', ')}; sums ${e.sumMin}..${e.sumMax}, mean RMSE ${e.meanRmse}`);
    expect(e.endmembers).toHaveLength(4);
    expect(Math.abs(e.sumMin - 1)).toBeLessThan(1e-3);
    expect(Math.abs(e.sumMax - 1)).toBeLessThan(1e-3);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('charts colourfulness over time, restores the state, exports CSV, a named screenshot and a link, and rejects bad imports', async () => {
    const { page, log } = await openPage(chromium.browser, `${baseUrl}?object=dress&curator=1`, { width: 800, height: 600 });
    await waitForReady(page);
    await page.waitForFunction(() => !!window.fadeatlasCurator);
    await page.evaluate(() => window.fadeatlas.setTime(0));
    const stateBefore = await page.evaluate(() => window.fadeatlas.getState());

    // The chart: 3 steps per mode, then the app is back where it was.
    const chart = folder(page, 'Colourfulness over time (Fig. 12)');
    await openFolder(page, 'Colourfulness over time (Fig. 12)');
    const steps = chart.locator('.lil-controller').filter({ hasText: 'steps' }).locator('input');
    await steps.fill('3');
    await steps.press('Enter');
    await page.getByRole('button', { name: 'render the chart' }).click();
    await expect.poll(() => chart.locator('.curator-progress-text').textContent(), { timeout: 120_000 }).toMatch(/at 3 steps/);
    const stateAfter = await page.evaluate(() => window.fadeatlas.getState());
    expect({ mode: stateAfter.mode, t: stateAfter.timeYears, k: stateAfter.light.kelvin }).toEqual({ mode: stateBefore.mode, t: stateBefore.timeYears, k: stateBefore.light.kelvin });
    const csv = new TextDecoder().decode((await downloadBytes(page, 'export CSV')).bytes);
    const rows = csv.trim().split('\n');
    expect(rows[0]).toBe('years,mockup,spectral');
    expect(rows).toHaveLength(4);
    const values = rows.slice(1).flatMap((r) => r.split(',').slice(1).map(Number));
    expect(values.every((v) => Number.isFinite(v) && v > 0 && v < 200), csv).toBe(true);
    // From the restored past to the future the chart moves the way the generator's world does (the
    // paper's Figure 12 trend, the past more colourful, is not a law: the dress's turquoise as made
    // lies outside sRGB and clips; tools/demo/truthColourfulness.ts).
    const spectral = rows.slice(1).map((r) => Number(r.split(',')[2]));
    const years = rows.slice(1).map((r) => Number(r.split(',')[0]));
    const [made, far] = truthGroundColourfulness(new URL('../../generated/truth/dress/', import.meta.url).pathname, ['made', years[2]]);
    console.log(`[curator] chart: spectral ${spectral.map((v) => v.toFixed(1)).join(' / ')} at ${years.join(' / ')} y; the world's ground made ${made.toFixed(1)}, at ${years[2]} y ${far.toFixed(1)}`);
    expect(Math.sign(spectral[2] - spectral[0])).toBe(Math.sign(far - made));
    await page.locator('.curator').screenshot({ path: new URL('curator-chart.png', results).pathname });

    // Screenshot named after the state; the link reopens it.
    await openFolder(page, 'Export the view');
    const shot = await downloadBytes(page, 'save screenshot (PNG)');
    expect(shot.name).toBe(`dress-${stateAfter.mode}-${stateAfter.timeYears.toFixed(1)}y-${Math.round(stateAfter.light.kelvin)}K.png`);
    const shotImg = decode(shot.bytes);
    expect(shotImg.width).toBeGreaterThan(100);
    await page.getByRole('button', { name: 'copy shareable link' }).click();
    await expect.poll(() => page.locator('.curator-link').inputValue()).toContain('object=dress');

    // Imports: a PNG of the wrong size and an invalid object.json are refused with a reason.
    await openFolder(page, 'Import / export');
    const small = encodeSmallPng();
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'import segmentation PNG…' }).click()]);
    await chooser.setFiles({ name: 'small.png', mimeType: 'image/png', buffer: Buffer.from(small) });
    await expect.poll(() => page.locator('#alert').textContent()).toContain('is 4 x 4 px but the atlas is 2048 x 2048');
    const [chooser2] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'import rules (object.json)…' }).click()]);
    await chooser2.setFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify({ format: 'fadeatlas/1', id: 'dress' })) });
    await expect.poll(() => page.locator('#alert').textContent()).toContain('bad.json is not a valid object.json');
    expect(await page.locator('#alert').textContent()).toMatch(/title|model/);

    // Readouts: colourfulness of object and frame, and a ΔE00 line per region.
    await openFolder(page, 'Readouts');
    await page.getByRole('button', { name: 'measure now' }).click();
    await expect.poll(() => folder(page, 'Readouts').locator('.curator-readout').textContent()).toMatch(/object \d+\.\d, frame \d+\.\d/);
    expect(await folder(page, 'Readouts').locator('.curator-readout').textContent()).toContain('ΔE00');
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('cancels a running apply without touching the labels, and isolates or hides a region in the overlay', async () => {
    const { page, log } = await openPage(chromium.browser, `${baseUrl}?object=dress&curator=1`, { width: 800, height: 600 });
    await waitForReady(page);
    await page.waitForFunction(() => !!window.fadeatlasCurator);
    const before = await page.evaluate(() => window.fadeatlasCurator!.labelsDigest());

    // Keyboard pick on the atlas view: arrows move the cross-hair, Enter picks that texel.
    const boxesBefore = await page.evaluate(() => window.fadeatlasCurator!.regions()[0].boxes.length);
    await page.locator('.curator-atlas').focus();
    for (let i = 0; i < 4; i++) await page.keyboard.press('Shift+ArrowUp');
    await page.keyboard.press('Enter');
    const boxesAfter = await page.evaluate(() => window.fadeatlasCurator!.regions()[0].boxes);
    expect(boxesAfter).toHaveLength(boxesBefore + 1);
    expect(await page.locator('.curator-note').first().textContent()).toMatch(/Picked texel \(1024, 512\)/);

    await page.getByRole('button', { name: 'apply rules (segment in a Worker)' }).click();
    await page.getByRole('button', { name: 'Cancel' }).first().click();
    await expect.poll(() => page.locator('.curator-progress-text').first().textContent()).toContain('Cancelled');
    expect((await page.evaluate(() => window.fadeatlasCurator!.labelsDigest())).hash).toBe(before.hash);

    // A ground pixel on screen: tinted when shown, dimmed (not tinted) when another region is isolated.
    const spot = await page.evaluate(() => {
      const h = document.querySelector('#canvas')!.clientHeight;
      for (let y = 4; y < h - 4; y += 5) for (let x = 100; x < 470; x += 6) {
        // Well inside the ground: its neighbours 4 px away are ground too (no emblem or edge blends in).
        const ground = (px: number, py: number) => window.fadeatlasCurator!.texelAt(px, py)?.label === 1;
        if (ground(x, y) && ground(x - 4, y) && ground(x + 4, y) && ground(x, y - 4) && ground(x, y + 4)) return { x, y };
      }
      return null;
    });
    expect(spot).toBeTruthy();
    // The applied mask (not the live rules, which the keyboard pick above changed) under the spot.
    await folder(page, 'Segmentation rules').locator('.lil-controller').filter({ hasText: 'overlay' }).first().locator('select').selectOption('applied mask');
    const vis = (name: string) => folder(page, 'show / isolate / hide').locator('.lil-controller').filter({ hasText: name }).locator('select');
    const measure = async () => (await page.evaluate(([x, y]) => window.fadeatlasCurator!.measurePreviewLatency(x, y, {}), [spot!.x, spot!.y] as const)).before;
    const shown = await measure();
    await vis('2. Red emblems').selectOption('isolate');
    const isolatedOther = await measure();
    await vis('2. Red emblems').selectOption('show');
    await vis('1. Turquoise ground').selectOption('hide');
    const hidden = await measure();
    console.log(`ground pixel shown ${shown}, another region isolated ${isolatedOther}, hidden ${hidden}`);
    // Isolating another region dims the untinted ground to 0.3 of its colour (an antialiased pixel
    // may blend in a few samples of a neighbouring, tinted emblem, so with some slack upwards).
    for (let c = 0; c < 3; c++) {
      expect(isolatedOther[c]).toBeGreaterThanOrEqual(0.3 * hidden[c] - 2);
      expect(isolatedOther[c]).toBeLessThan(0.5 * hidden[c]);
    }
    expect(shown.slice(0, 3)).not.toEqual(hidden.slice(0, 3));
    expect(log.errors).toEqual([]);
    await page.close();
  });
});
