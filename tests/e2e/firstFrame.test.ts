// Issue 16 item 4: the mesh and the atlas first, the evidence after. The page's first object is on
// screen (window.fadeatlas.firstFrame) while its spectral model still loads: the page is still
// 'loading' then, the frame shows the object (not an empty stage), and it is the original mode as the
// page shows it once 'ready' comes (same light, same relit scan), so nothing jumps when it does. The spectral model, one main-thread piece, is built only after that frame.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { useChromium } from './chromium';

const chromium = useChromium({ beforeAll, afterAll });

describe('first frame before the evidence', () => {
  it('shows the kimono from its mesh and atlas while its spectral model loads', async () => {
    const context = await chromium.browser.newContext({ viewport: { width: 640, height: 480 }, deviceScaleFactor: 1 });
    try {
      const page = await context.newPage();
      await page.goto(`${chromium.baseUrl}?object=kimono`, { waitUntil: 'commit' });
      await page.waitForFunction(() => !!window.fadeatlas, undefined, { timeout: 120_000 });
      const r = await page.evaluate(async () => {
        const first = await window.fadeatlas.firstFrame;
        const stateAtFirst = window.fadeatlas.getState().state;
        // The next frame, still before the evidence if the page is still loading: how much of it is object.
        const shot = await window.fadeatlas.debug.pixels();
        const stateAtShot = window.fadeatlas.getState().state;
        const bytes = Uint8Array.from(atob(shot.rgbaBase64), (c) => c.charCodeAt(0));
        const bg = [bytes[0], bytes[1], bytes[2]];
        let object = 0;
        for (let i = 0; i < bytes.length; i += 4) {
          if (Math.abs(bytes[i] - bg[0]) + Math.abs(bytes[i + 1] - bg[1]) + Math.abs(bytes[i + 2] - bg[2]) > 30) object++;
        }
        await window.fadeatlas.ready;
        const readyAt = performance.now();
        const after = Uint8Array.from(atob((await window.fadeatlas.debug.pixels()).rgbaBase64), (c) => c.charCodeAt(0));
        let differing = 0;
        let largest = 0;
        for (let i = 0; i < bytes.length; i += 4) {
          const d = Math.abs(bytes[i] - after[i]) + Math.abs(bytes[i + 1] - after[i + 1]) + Math.abs(bytes[i + 2] - after[i + 2]);
          if (d > 0) differing++;
          if (d > largest) largest = d;
        }
        // The spectral model (one main-thread piece) is built only once the first frame is on screen.
        const model = performance.getEntriesByName('fadeatlas:spectral-model', 'measure')[0];
        return { first, readyAt, stateAtFirst, stateAtShot, objectShare: object / (bytes.length / 4), differingShare: differing / (bytes.length / 4), largest, modelStart: model?.startTime ?? null, modelMs: model?.duration ?? null };
      });
      console.log(`[firstFrame] kimono: first frame at ${r.first.toFixed(0)} ms (page ${r.stateAtFirst}), ready at ${r.readyAt.toFixed(0)} ms; ${(100 * r.objectShare).toFixed(1)} % of the frame (page ${r.stateAtShot}) differs from the background; against the frame once ready ${(100 * r.differingShare).toFixed(2)} % of pixels differ, by at most ${r.largest} (sum over RGB)`);
      expect(r.first).toBeGreaterThan(0);
      console.log(`[firstFrame] kimono: spectral model built from ${r.modelStart?.toFixed(0)} ms for ${r.modelMs?.toFixed(0)} ms`);
      expect(r.modelStart).not.toBeNull();
      expect(r.modelStart!).toBeGreaterThanOrEqual(r.first);
      expect(r.stateAtFirst).toBe('loading');
      // The kimono's spectral model and timeline take well over 0.2 s after its scene has loaded.
      expect(r.readyAt - r.first).toBeGreaterThan(200);
      // The mannequin and its garment, not an empty stage (the plinth alone is a few per cent).
      expect(r.objectShare).toBeGreaterThan(0.1);
      // The same picture once everything has loaded (measured: 0.7 % of pixels, by at most 3).
      expect(r.differingShare).toBeLessThan(0.05);
      expect(r.largest).toBeLessThanOrEqual(12);
      expect(await page.evaluate(() => window.fadeatlas.getState().state)).toBe('ready');
      // An object that replaces an open one gets no preview: the kimono stays the open object (and on
      // screen) until the dress has loaded whole, and firstFrame stays the page's first object's.
      const states = await page.evaluate(async () => {
        const seen: (string | null)[] = [];
        const loading = window.fadeatlas.loadObject('dress');
        await new Promise((ok) => setTimeout(ok, 50));
        seen.push(window.fadeatlas.getState().objectId);
        await loading;
        seen.push(window.fadeatlas.getState().objectId);
        return seen;
      });
      expect(states).toEqual(['kimono', 'dress']);
      expect(await page.evaluate(() => window.fadeatlas.firstFrame)).toBe(r.first);
    } finally {
      await context.close();
    }
  });

  it('a second object asked for while the first is previewed replaces it: one object on the stage', async () => {
    const countFugitiveMeshes = (): number => {
      let n = 0;
      (window.fadeatlas.debug().scene as { traverse(f: (o: { isMesh?: boolean; material?: { name?: string } }) => void): void }).traverse((o) => {
        if (o.isMesh && o.material?.name === 'FugitiveMaterial') n++;
      });
      return n;
    };
    const context = await chromium.browser.newContext({ viewport: { width: 640, height: 480 }, deviceScaleFactor: 1 });
    try {
      const page = await context.newPage();
      await page.goto(`${chromium.baseUrl}?object=kimono`, { waitUntil: 'commit' });
      await page.waitForFunction(() => !!window.fadeatlas, undefined, { timeout: 120_000 });
      const r = await page.evaluate(async (count) => {
        const meshes = new Function(`return (${count})()`) as () => number;
        await window.fadeatlas.firstFrame;
        const during = window.fadeatlas.getState().state;
        await window.fadeatlas.loadObject('dress');
        const onceOpen = meshes();
        // Let the kimono's own load finish too (it lost: it is dropped, not shown).
        await new Promise((ok) => setTimeout(ok, 3000));
        // The open object's own meshes (all drawn with FugitiveMaterial): what the stage should hold.
        const expected = window.fadeatlas.debug.meshMaterials().filter((m) => m.drawn === 'FugitiveMaterial').length;
        return { during, onceOpen, expected, objectId: window.fadeatlas.getState().objectId };
      }, countFugitiveMeshes.toString());
      expect(r.during).toBe('loading');
      expect(r.objectId).toBe('dress');
      expect(r.expected).toBeGreaterThan(0);
      // The moment the dress is open the kimono's preview is off the stage, and stays off.
      expect(r.onceOpen).toBe(r.expected);
      expect(await page.evaluate(countFugitiveMeshes)).toBe(r.expected);
    } finally {
      await context.close();
    }
  });
});
