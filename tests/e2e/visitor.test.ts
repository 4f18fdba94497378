// The visitor experience in real Chromium: every mode on both demo objects changes the fugitive
// region's pixels and nothing outside it; diffuse-only differs from lit; the dress fades
// monotonically along the timeline; the compare wipe, URL state, keyboard walk, kiosk timers and
// WebGL context loss. Screenshots of every mode go to test-results/ for a person to look at.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { mkdirSync, writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { waitForReady, useChromium } from './chromium';
import { canvasRgba, changed, fugitiveRegionMask, pngOf } from './pixels';
import { GALLERY_ENVIRONMENT_MAX_LOD } from '../../src/render/galleryEnvironment';
import { truthGroundColourfulness } from '../../tools/demo/truthColourfulness';

const baseUrl = inject('baseUrl');
const VIEW = { width: 640, height: 480 };
const chromium = useChromium({ beforeAll, afterAll });
const outDir = new URL('../../test-results/', import.meta.url);

beforeAll(async () => {
  mkdirSync(outDir, { recursive: true });
});

interface Shot {
  data: Uint8Array;
  width: number;
  height: number;
}

/**
 * One page per demo object for the tests that only need it open: a page open costs about 6 s on
 * SwiftShader and each mode's shader variant another 1.4 s, so tests share it and each starts by
 * putting back the state it relies on (original mode, today, no compare, no focus; the light stays
 * as the last test set it, which none of them depends on). Tests that need their own URL (kiosk, a
 * share link) open their own page.
 */
const sharedPages = new Map<string, Promise<Page>>();
async function sharedPage(id: 'kimono' | 'dress'): Promise<Page> {
  if (!sharedPages.has(id)) sharedPages.set(id, open(`object=${id}`));
  const page = await sharedPages.get(id)!;
  await page.evaluate(() => {
    window.fadeatlas.setCompare(null);
    window.fadeatlas.setMode('original', { diffuseOnly: false, overlay: false });
    window.fadeatlas.setTime(0);
    (document.activeElement as HTMLElement | null)?.blur();
  });
  return page;
}
afterAll(async () => {
  for (const page of sharedPages.values()) await (await page).context().close();
});

async function open(query: string): Promise<Page> {
  const context = await chromium.browser.newContext({ viewport: VIEW, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${baseUrl}?${query}`);
  await waitForReady(page);
  (page as unknown as { errors: string[] }).errors = errors;
  return page;
}

async function shot(page: Page, name?: string): Promise<Shot> {
  const s = await canvasRgba(page);
  if (name) writeFileSync(new URL(`${name}.png`, outDir), pngOf(s));
  return s;
}

function dilate(mask: Uint8Array, w: number, h: number, r: number): Uint8Array {
  const out = new Uint8Array(mask.length);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      if (!mask[y * w + x]) continue;
      for (let dy = -r; dy <= r; dy++) {
        for (let dx = -r; dx <= r; dx++) {
          const xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < w && yy < h) out[yy * w + xx] = 1;
        }
      }
    }
  }
  return out;
}

const count = (m: Uint8Array): number => m.reduce((n, v) => n + v, 0);

const fugitiveMask = (page: Page): Promise<Uint8Array> => fugitiveRegionMask(page, shot);

describe.each(['kimono', 'dress'])('visitor modes on %s', (id) => {
  it('each mode changes the fugitive region and only it; diffuse-only differs from lit', async () => {
    const page = await sharedPage(id as 'kimono' | 'dress');
    const mask = await fugitiveMask(page);
    const { width, height } = VIEW;
    const region = count(mask);
    expect(region, 'fugitive region pixels on screen').toBeGreaterThan(0.03 * width * height);
    const allowed = dilate(mask, width, height, 2);

    const base = await shot(page, `${id}-original`);
    const modes: { mode: string; t: number; photo?: string }[] = [
      { mode: 'mockup', t: -100 },
      { mode: 'spectral', t: -100 },
      { mode: 'future', t: 30 },
    ];
    const photos = await page.evaluate(() =>
      (window.fadeatlas.debug().objectRoot ? [...document.querySelectorAll<HTMLButtonElement>('button[data-mode="reference"]')].map((b) => b.dataset.photo ?? '') : []),
    );
    for (const p of photos) modes.push({ mode: 'reference', t: 0, photo: p });
    for (const m of modes) {
      await page.evaluate(({ mode, t, photo }) => {
        window.fadeatlas.setMode(mode as 'mockup', { photoId: photo });
        window.fadeatlas.setTime(t);
      }, m);
      const s = await shot(page, `${id}-${m.mode}${m.photo ? '-' + m.photo : ''}`);
      const diff = changed(base, s);
      let inside = 0;
      let outside = 0;
      for (let i = 0; i < diff.length; i++) {
        if (!diff[i]) continue;
        if (allowed[i]) inside++;
        else outside++;
      }
      expect(inside / region, `${m.mode} ${m.photo ?? ''}: share of the region that changed`).toBeGreaterThan(0.2);
      expect(outside, `${m.mode} ${m.photo ?? ''}: pixels changed outside the fugitive region`).toBeLessThan(0.001 * width * height);
    }

    await page.evaluate(() => {
      window.fadeatlas.setMode('original', { diffuseOnly: false });
      window.fadeatlas.setTime(0);
    });
    const lit = await shot(page);
    await page.evaluate(() => window.fadeatlas.setMode('original', { diffuseOnly: true }));
    const flat = await shot(page, `${id}-diffuse-only`);
    expect(count(changed(lit, flat)), 'diffuse-only differs from lit over most of the region').toBeGreaterThan(0.5 * region);
    expect((page as unknown as { errors: string[] }).errors).toEqual([]);
  });
});

describe('timeline', () => {
  // The paper's Figure 12 trend (the restored past more colourful than the future) is not a law: the
  // demo dress's turquoise as made lies outside sRGB and clips, and its pixels drift apart as they
  // fade. The rendered colourfulness must follow the generator's world (its ground's atlas texels
  // under D65, tools/demo/truthColourfulness.ts) from made to today and from today to the far future.
  it('on the dress, colourfulness from the restored past to the future follows the world’s', async () => {
    const page = await sharedPage('dress');
    const span = await page.evaluate(() => {
      const input = document.getElementById('timeline') as HTMLInputElement;
      return { min: Number(input.min), max: Number(input.max) };
    });
    expect(span.min).toBeLessThan(0);
    expect(span.max).toBeGreaterThan(0);
    const at = (t: number) => page.evaluate(async (tt) => {
      window.fadeatlas.setMode('spectral');
      window.fadeatlas.setTime(tt);
      return (await window.fadeatlas.colourfulness()).object;
    }, t);
    const app = { made: await at(span.min), today: await at(0), far: await at(span.max) };
    const [made, today, far] = truthGroundColourfulness(new URL('../../generated/truth/dress/', import.meta.url).pathname, ['made', 0, span.max]);
    const ratios = { app: [app.made / app.today, app.far / app.today], truth: [made / today, far / today] };
    console.log(`[timeline] dress colourfulness, rendered made / today / +${span.max.toFixed(1)} y: ${[app.made, app.today, app.far].map((v) => v.toFixed(1)).join(' / ')}; the world's ground: ${[made, today, far].map((v) => v.toFixed(1)).join(' / ')}`);
    expect(Math.sign(app.made - app.today)).toBe(Math.sign(made - today));
    // Measured 2026-12-25: rendered 0.911 and 1.044, the world 0.917 and 1.057.
    for (let i = 0; i < 2; i++) expect(Math.abs(ratios.app[i] - ratios.truth[i]), JSON.stringify(ratios)).toBeLessThan(0.05);
  }, 120_000);
});

describe('display conditions', () => {
  it('doubling the display illuminance halves the years back to "made" (same dose, read at twice the rate)', async () => {
    const page = await sharedPage('dress');
    // The object's own display conditions, put back afterwards for the tests sharing the page.
    const own = await page.evaluate(async () => (await (await fetch('datasets/dress/object.json')).json()).ageing.display);
    expect(own.illuminanceLux, 'the dress states 50 lx').toBe(50);
    const span = () => page.evaluate(() => Number((document.getElementById('timeline') as HTMLInputElement).min));
    try {
      const before = await span();
      // The timeline is rebuilt in slices: the call returns at once, the timeline following when it
      // resolves, and no task holds the page meanwhile (in one piece it was one task of 1.2-1.5 s here).
      type Pending = { pendingDisplay: Promise<void>; longTasks: number[]; longObserver: PerformanceObserver };
      const during = await page.evaluate((d) => {
        const w = window as unknown as Pending;
        w.longTasks = [];
        w.longObserver = new PerformanceObserver((l) => {
          for (const e of l.getEntries()) w.longTasks.push(e.duration);
        });
        w.longObserver.observe({ type: 'longtask' });
        w.pendingDisplay = window.fadeatlas.setDisplay({ ...d, illuminanceLux: 2 * d.illuminanceLux });
        return Number((document.getElementById('timeline') as HTMLInputElement).min);
      }, own);
      expect(during).toBe(before);
      const longest = await page.evaluate(async () => {
        const w = window as unknown as Pending;
        await w.pendingDisplay;
        await new Promise((ok) => setTimeout(ok, 100)); // the observer reports after the task
        w.longObserver.disconnect();
        return Math.max(0, ...w.longTasks);
      });
      console.log(`[display] the longest task while the timeline was rebuilt: ${longest.toFixed(0)} ms`);
      expect(longest).toBeLessThan(400);
      const after = await span();
      expect(after / before).toBeCloseTo(0.5, 1);
      const bad = await page.evaluate(() => {
        try {
          window.fadeatlas.setDisplay({ illuminanceLux: -5, hoursPerDay: 8, daysPerYear: 300 });
          return '';
        } catch (e) {
          return String((e as Error).message);
        }
      });
      expect(bad).toContain('illuminanceLux');
    } finally {
      await page.evaluate((d) => window.fadeatlas.setDisplay(d), own);
    }
  });
});

describe('compare, URL and keyboard', () => {
  it('the split wipe shows two different states either side, each equal to its own full render', async () => {
    const page = await sharedPage('dress');
    const { width } = VIEW;
    await page.evaluate(() => {
      window.fadeatlas.setMode('mockup');
      window.fadeatlas.setTime(-100);
    });
    const left = await shot(page);
    await page.evaluate(() => {
      window.fadeatlas.setMode('original');
      window.fadeatlas.setTime(0);
    });
    const right = await shot(page);
    await page.evaluate(() => {
      window.fadeatlas.setMode('mockup');
      window.fadeatlas.setTime(-100);
      window.fadeatlas.setCompare({ mode: 'original', timeYears: 0, split: 0.5 });
    });
    const split = await shot(page, 'dress-compare');
    const cut = Math.round(width * 0.5);
    let leftDiff = 0;
    let rightDiff = 0;
    let sidesDiffer = 0;
    // Rows under the two state labels at the top are skipped: the labels are drawn over the canvas.
    for (let y = 48; y < split.height; y++) {
      for (let x = 0; x < width; x++) {
        const i = (y * width + x) * 4;
        const d = (a: Shot) => Math.abs(split.data[i] - a.data[i]) + Math.abs(split.data[i + 1] - a.data[i + 1]) + Math.abs(split.data[i + 2] - a.data[i + 2]);
        if (x < cut - 24 && d(left) > 6) leftDiff++;
        if (x > cut + 24 && d(right) > 6) rightDiff++;
        if (Math.abs(left.data[i] - right.data[i]) + Math.abs(left.data[i + 1] - right.data[i + 1]) > 12) sidesDiffer++;
      }
    }
    expect(sidesDiffer, 'the two states differ').toBeGreaterThan(1000);
    expect(leftDiff, 'left of the wipe = the current state').toBeLessThan(50);
    // The handle (a 44 px strip with its label) sits on the wipe; the right side beyond it is the compare state.
    expect(rightDiff, 'right of the wipe = the compared state').toBeLessThan(400);
  });

  it('the shareable link reopens the same state', async () => {
    const page = await sharedPage('kimono');
    await page.evaluate(() => {
      window.fadeatlas.setMode('mockup');
      window.fadeatlas.setTime(-12.5);
      window.fadeatlas.setLight({ kelvin: 4200 });
      window.fadeatlas.setCompare({ mode: 'original', timeYears: 0, split: 0.4 });
    });
    const before = await page.evaluate(() => window.fadeatlas.getState());
    const link = await page.evaluate(() => window.fadeatlas.shareUrl());
    expect(link).toContain('object=kimono');
    const page2 = await open(link.split('?')[1]);
    const after = await page2.evaluate(() => window.fadeatlas.getState());
    expect(after.objectId).toBe('kimono');
    expect(after.mode).toBe(before.mode);
    expect(after.timeYears).toBeCloseTo(before.timeYears, 2);
    expect(after.light.kelvin).toBe(before.light.kelvin);
    for (let k = 0; k < 3; k++) {
      expect(after.camera.position[k]).toBeCloseTo(before.camera.position[k], 2);
      expect(after.camera.target[k]).toBeCloseTo(before.camera.target[k], 2);
    }
    await page2.context().close();
  });

  it('every visitor control is reachable by keyboard, with visible focus; arrows move the timeline', async () => {
    const page = await sharedPage('dress');
    const reached = new Set<string>();
    for (let i = 0; i < 40; i++) {
      await page.keyboard.press('Tab');
      const f = await page.evaluate(() => {
        const a = document.activeElement as HTMLElement | null;
        if (!a || a === document.body) return null;
        const style = getComputedStyle(a);
        return {
          key: a.id || a.dataset.mode || a.dataset.kelvin || a.textContent?.trim() || `${a.tagName}.${a.className}`,
          outline: style.outlineStyle !== 'none' && style.outlineWidth !== '0px',
        };
      });
      if (!f) continue;
      if (reached.has(f.key) && reached.size > 3) break; // one full round of the page
      reached.add(f.key);
      expect(f.outline, `focus is visible on ${f.key}`).toBe(true);
    }
    for (const want of ['object-picker', 'original', 'mockup', 'spectral', 'reference', 'future', 'timeline', 'kelvin', 'compare', 'reset-view', 'diffuse-only']) {
      expect([...reached], `Tab reaches ${want}`).toContain(want);
    }
    await page.focus('#timeline');
    const t0 = await page.evaluate(() => window.fadeatlas.getState().timeYears);
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    const t1 = await page.evaluate(() => window.fadeatlas.getState().timeYears);
    expect(t1).toBeGreaterThan(t0);
  });
});

describe('kiosk', () => {
  it('starts the attract loop when idle and resets to the start state', async () => {
    const page = await open('object=dress&kiosk=1&kioskAttract=1&kioskReset=3');
    expect(await page.evaluate(() => document.documentElement.classList.contains('kiosk'))).toBe(true);
    await page.evaluate(() => window.fadeatlas.setMode('mockup'));
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === true, undefined, { timeout: 45_000 });
    const t1 = await page.evaluate(() => window.fadeatlas.getState().timeYears);
    // The sweep moves the timeline every frame (frames are slow on a loaded software renderer).
    await page.waitForFunction((t) => Math.abs(window.fadeatlas.getState().timeYears - t) > 0.01, t1, { timeout: 45_000 });
    await page.waitForFunction(() => (window.fadeatlas.kiosk()?.resets ?? 0) >= 1, undefined, { timeout: 20_000 });
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.objectId).toBe('dress');
    await page.mouse.move(10, 10);
    await page.waitForFunction(() => window.fadeatlas.kiosk()?.attracting === false, undefined, { timeout: 30_000 });
    const contextMenuBlocked = await page.evaluate(() => !window.dispatchEvent(new MouseEvent('contextmenu', { cancelable: true })));
    expect(contextMenuBlocked).toBe(true);
    await page.context().close();
  });

  it('recovers from WebGL context loss and draws again', async () => {
    const page = await sharedPage('kimono');
    // Mockup mode samples every texture: the atlas, the labels and the four mockup arrays.
    await page.evaluate(() => window.fadeatlas.setMode('mockup'));
    const before = await shot(page);
    // Issue 18: the gallery environment is lit in every material (issue 16: from its file, its CPU texels dropped once uploaded).
    const environments = (): Promise<{ maxLod: number; map: string | null }[]> => page.evaluate(() => {
      const out: { maxLod: number; map: string | null }[] = [];
      (window.fadeatlas.debug().objectRoot as { traverse(fn: (o: { material?: unknown }) => void): void }).traverse((o) => {
        const m = o.material as { isFugitiveMaterial?: boolean; features: { environmentMaxLod: number }; uniforms: { envMap: { value: { uuid: string } | null } } } | undefined;
        if (m?.isFugitiveMaterial) out.push({ maxLod: m.features.environmentMaxLod, map: m.uniforms.envMap.value?.uuid ?? null });
      });
      return out;
    });
    const envBefore = await environments();
    expect(envBefore.length).toBeGreaterThan(0);
    expect(envBefore.every((e) => e.maxLod > 0 && e.map), 'the default light has the gallery environment').toBe(true);
    // 128 px faces: levels 128, 64, 32, 16 and 8 px (not three.js's 256 px floor, which costs 2.5x to prefilter).
    expect(envBefore.map((e) => e.maxLod), 'the PMREM chain of a 128 px cube').toEqual(envBefore.map(() => GALLERY_ENVIRONMENT_MAX_LOD));
    await page.evaluate(async () => {
      const gl = (window.fadeatlas.debug().renderer as { getContext(): WebGL2RenderingContext }).getContext();
      const ext = gl.getExtension('WEBGL_lose_context')!;
      ext.loseContext();
      await new Promise((r) => setTimeout(r, 300));
      ext.restoreContext();
    });
    await page.waitForFunction(() => window.fadeatlas.debug().contextLosses === 1);
    // The textures dropped their CPU copies after upload: the object reads them again, then draws.
    await page.waitForFunction(() => window.fadeatlas.debug().contextRestores === 1, undefined, { timeout: 20_000 });
    // The environment's texels are read again from its file into the same texture, and every material
    // samples it (it once came back switched off, with the ambient term it replaces still left out: lit
    // by the spot alone). The frame below shows it was uploaded again: without it the silk goes flat.
    const envAfter = await environments();
    expect(envAfter.map((e) => e.maxLod), 'the environment is on again after the restore').toEqual(envBefore.map((e) => e.maxLod));
    expect(envAfter.every((e) => e.map && e.map === envBefore[0].map), 'the file\'s texture, read again').toBe(true);
    expect(await page.evaluate(() => window.fadeatlas.stats().environment)).toBe('file');
    const after = await shot(page, 'kimono-after-context-loss');
    const diff = count(changed(before, after, 12));
    expect(diff, 'the restored frame matches the one before the loss').toBeLessThan(0.01 * VIEW.width * VIEW.height);
    const gpu = await page.evaluate(() => window.fadeatlas.stats().gpuBytesEstimate);
    expect(gpu, 'the released textures keep their GPU size estimate').toBeGreaterThan(10e6);
  });
});
