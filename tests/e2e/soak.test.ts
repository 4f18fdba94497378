// Soak: one page takes 400 random mode, time, light, compare and camera changes and 8 object
// reloads alternating kimono/dress, as a kiosk does all day. Afterwards the JS heap (after a
// forced GC) is within 5 MB of its baseline, and renderer.info's texture and geometry counts are
// exactly back to theirs — both measured after the same full cycle of both objects. Camera changes
// are OrbitControls drags and wheel turns dispatched on the canvas. Every 10th change waits for its
// frame: in SwiftShader on a shared 2-core machine one frame takes 0.1-0.5 s. The sizes are what
// proves the point in the test budget: an object's data kept per reload (textures' CPU copies, the
// spectral model: MBs) overruns 5 MB within a few reloads; 8 reloads catch a leak of 0.63 MB or
// more per reload. (50 reloads and 2,000 changes took 444 s of the suite's 20 minutes; 12 reloads and
// 600 changes 108 s on a slow day, 8 and 400 the rest.)
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import type { Page } from 'playwright-core';
import { openPage, waitForReady, type PageLog, useChromium } from './chromium';
import { mulberry32, intBelow, pick } from '../unit/fuzz/mutate';

const baseUrl = inject('baseUrl');
const CHANGES = 400;
const RELOADS = 8;
const FRAME_EVERY = 10;
const HEAP_TOLERANCE_BYTES = 5 * 1024 * 1024;
const MODES = ['original', 'mockup', 'spectral', 'reference', 'future'] as const;

const chromium = useChromium({ beforeAll, afterAll }, { args: ['--js-flags=--expose-gc', '--enable-precise-memory-info'] });
let page: Page;
let log: PageLog;

beforeAll(async () => {
  ({ page, log } = await openPage(chromium.browser, `${baseUrl}?object=kimono`, { width: 480, height: 320 }));
  await waitForReady(page);
});


interface Snapshot {
  heapBytes: number;
  textures: number;
  geometries: number;
  objectId: string | null;
}

/** Heap after repeated forced GCs (with turns of the event loop between, so finalizers run). */
async function measure(): Promise<Snapshot> {
  return page.evaluate(async () => {
    const w = window as unknown as { gc?: () => void };
    if (!w.gc) throw new Error('window.gc is missing: Chromium needs --js-flags=--expose-gc');
    for (let i = 0; i < 4; i++) {
      w.gc();
      await new Promise((ok) => setTimeout(ok, 100));
    }
    const memory = (performance as unknown as { memory: { usedJSHeapSize: number } }).memory;
    const s = window.fadeatlas.stats();
    return { heapBytes: memory.usedJSHeapSize, textures: s.textures, geometries: s.geometries, objectId: window.fadeatlas.getState().objectId };
  });
}

/** The same fixed cycle before the baseline and before the final measurement: both objects, every mode. */
async function fullCycle(): Promise<void> {
  for (const id of ['kimono', 'dress']) {
    await page.evaluate((x) => window.fadeatlas.loadObject(x), id);
    await page.evaluate(async (modes) => {
      for (const m of modes) {
        window.fadeatlas.setMode(m);
        await window.fadeatlas.frame();
        window.fadeatlas.setMode(m, { diffuseOnly: true });
        await window.fadeatlas.frame();
      }
      window.fadeatlas.setCompare({ mode: 'original' });
      await window.fadeatlas.frame();
      window.fadeatlas.setCompare(null);
      window.fadeatlas.setMode('original', { diffuseOnly: false });
      window.fadeatlas.setTime(0);
      window.fadeatlas.setLight({ kelvin: 3500 });
      await window.fadeatlas.frame();
    }, [...MODES]);
  }
}

type Op =
  | { kind: 'mode'; mode: (typeof MODES)[number]; diffuseOnly: boolean }
  | { kind: 'time'; years: number }
  | { kind: 'light'; kelvin: number; intensity: number }
  | { kind: 'compare'; on: boolean }
  | { kind: 'orbit'; dx: number; dy: number }
  | { kind: 'zoom'; deltaY: number };

function randomOps(seed: number, n: number): Op[] {
  const rng = mulberry32(seed);
  const ops: Op[] = [];
  for (let i = 0; i < n; i++) {
    const r = rng();
    if (r < 0.25) ops.push({ kind: 'mode', mode: pick(rng, MODES), diffuseOnly: rng() < 0.2 });
    else if (r < 0.47) ops.push({ kind: 'time', years: Math.round((rng() * 200 - 100) * 10) / 10 });
    else if (r < 0.69) ops.push({ kind: 'light', kelvin: 1800 + intBelow(rng, 8000), intensity: Math.round(rng() * 60) / 10 });
    else if (r < 0.72) ops.push({ kind: 'compare', on: rng() < 0.5 });
    else if (r < 0.9) ops.push({ kind: 'orbit', dx: intBelow(rng, 121) - 60, dy: intBelow(rng, 61) - 30 });
    else ops.push({ kind: 'zoom', deltaY: (rng() < 0.5 ? -1 : 1) * (40 + intBelow(rng, 160)) });
  }
  return ops;
}

/**
 * Runs a batch of ops in the page, awaiting a frame after every FRAME_EVERY-th. Camera ops are
 * OrbitControls drags and wheel turns dispatched on the canvas (pointer 1, the mouse), so the
 * whole batch runs without a round trip per op. Returns how many camera ops moved the camera.
 */
async function runOps(ops: Op[], firstIndex: number): Promise<{ cameraOps: number; cameraMoved: number; drawn: number }> {
  return page.evaluate(async ({ batch, firstIndex, frameEvery }) => {
    const api = window.fadeatlas;
    const canvas = document.getElementById('canvas') as HTMLCanvasElement;
    const rect = canvas.getBoundingClientRect();
    const x = rect.left + rect.width / 2;
    const y = rect.top + rect.height / 2;
    let cameraOps = 0;
    let cameraMoved = 0;
    let drawn = 0;
    for (let k = 0; k < batch.length; k++) {
      const op = batch[k];
      if (op.kind === 'mode') api.setMode(op.mode, { diffuseOnly: op.diffuseOnly });
      else if (op.kind === 'time') api.setTime(op.years);
      else if (op.kind === 'light') api.setLight({ kelvin: op.kelvin, intensity: op.intensity });
      else if (op.kind === 'compare') api.setCompare(op.on ? { mode: 'original', split: 0.4 } : null);
      else {
        const before = api.getState().camera.position.join(',');
        if (op.kind === 'orbit') {
          canvas.dispatchEvent(new PointerEvent('pointerdown', { pointerId: 1, pointerType: 'mouse', isPrimary: true, button: 0, buttons: 1, clientX: x, clientY: y, bubbles: true }));
          canvas.dispatchEvent(new PointerEvent('pointermove', { pointerId: 1, pointerType: 'mouse', isPrimary: true, button: 0, buttons: 1, clientX: x + op.dx, clientY: y + op.dy, bubbles: true }));
          canvas.dispatchEvent(new PointerEvent('pointerup', { pointerId: 1, pointerType: 'mouse', isPrimary: true, button: 0, buttons: 0, clientX: x + op.dx, clientY: y + op.dy, bubbles: true }));
        } else {
          canvas.dispatchEvent(new WheelEvent('wheel', { deltaY: op.deltaY, clientX: x, clientY: y, bubbles: true, cancelable: true }));
        }
        cameraOps++;
        if (api.getState().camera.position.join(',') !== before) cameraMoved++;
      }
      if ((firstIndex + k) % frameEvery === frameEvery - 1) {
        await api.frame();
        drawn++;
      }
    }
    return { cameraOps, cameraMoved, drawn };
  }, { batch: ops, firstIndex, frameEvery: FRAME_EVERY });
}

describe('soak', () => {
  it(`${CHANGES} random changes and ${RELOADS} reloads return heap and GPU objects to their baseline`, async () => {
    const started = performance.now();
    await fullCycle();
    const baseline = await measure();
    expect(baseline.objectId).toBe('dress');
    expect(baseline.textures).toBeGreaterThan(0);
    expect(baseline.geometries).toBeGreaterThan(0);

    const ops = randomOps(0x50a4, CHANGES);
    const perReload = CHANGES / RELOADS;
    let cameraOps = 0;
    let cameraMoved = 0;
    let drawn = 0;
    for (let r = 0; r < RELOADS; r++) {
      const done = await runOps(ops.slice(r * perReload, (r + 1) * perReload), r * perReload);
      cameraOps += done.cameraOps;
      cameraMoved += done.cameraMoved;
      drawn += done.drawn;
      const id = r % 2 === 0 ? 'kimono' : 'dress';
      await page.evaluate((x) => window.fadeatlas.loadObject(x), id);
      const state = await page.evaluate(() => window.fadeatlas.getState());
      expect(state.state).toBe('ready');
      expect(state.objectId).toBe(id);
      if ((r + 1) % 4 === 0) console.log(`soak: ${(r + 1) * perReload} changes, ${r + 1} reloads, ${((performance.now() - started) / 1000).toFixed(0)} s`);
    }
    expect(drawn).toBe(CHANGES / FRAME_EVERY);
    expect(cameraOps).toBeGreaterThan(CHANGES * 0.2);
    expect(cameraMoved, 'orbit and zoom really move the camera').toBeGreaterThan(cameraOps * 0.8);

    await fullCycle();
    const end = await measure();
    const seconds = (performance.now() - started) / 1000;
    const mb = (b: number) => (b / 2 ** 20).toFixed(2);
     console.log(`soak: ${CHANGES} changes (${cameraOps} camera, ${drawn} awaited frames), ${RELOADS} reloads in ${seconds.toFixed(0)} s; heap ${mb(baseline.heapBytes)} -> ${mb(end.heapBytes)} MiB; textures ${baseline.textures} -> ${end.textures}; geometries ${baseline.geometries} -> ${end.geometries}`);
    expect(end.objectId).toBe(baseline.objectId);
    expect(Math.abs(end.heapBytes - baseline.heapBytes), `heap ${mb(baseline.heapBytes)} -> ${mb(end.heapBytes)} MiB`).toBeLessThan(HEAP_TOLERANCE_BYTES);
    expect({ textures: end.textures, geometries: end.geometries }).toEqual({ textures: baseline.textures, geometries: baseline.geometries });
    expect(log.errors).toEqual([]);
  }, 600_000);
});
