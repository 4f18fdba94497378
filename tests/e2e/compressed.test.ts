// Compressed glTF in the browser: the dress re-encoded with Draco and with meshopt, opened from the
// user's files, decodes with decoders from the app's own origin (CSP intact) and renders as the
// uncompressed dress does: same triangles, nearly the same pixels from the same camera.
import { afterAll, beforeAll, describe, expect, it, inject } from 'vitest';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { decode } from 'fast-png';
import { canvasRgba, drawnFraction, pngOf } from './pixels';
import { openPage, waitForReady, useChromium } from './chromium';
import { COMPRESSION_EXTENSION, compressGlb, type GlbCompression } from './fixtures/compressGlb';

const baseUrl = inject('baseUrl');
const datasets = new URL('../../public/datasets/', import.meta.url);
const resultsDir = new URL('../../test-results/', import.meta.url);
const dracoDecoderFiles = ['draco_wasm_wrapper.js', 'draco_decoder.wasm'];
const chromium = useChromium({ beforeAll, afterAll });
let temp: string;

beforeAll(async () => {
  temp = mkdtempSync(join(tmpdir(), 'fadeatlas-compressed-'));
  mkdirSync(resultsDir, { recursive: true });
});
afterAll(async () => {
  if (temp) rmSync(temp, { recursive: true, force: true });
});

/** The GLB's JSON chunk, read by hand (not through glTF-Transform, which wrote it). */
function glbJson(glb: Uint8Array): { extensionsUsed?: string[]; extensionsRequired?: string[] } {
  const view = new DataView(glb.buffer, glb.byteOffset, glb.byteLength);
  expect(view.getUint32(0, true)).toBe(0x46546c67); // 'glTF'
  expect(view.getUint32(16, true)).toBe(0x4e4f534a); // first chunk is 'JSON'
  return JSON.parse(new TextDecoder().decode(glb.subarray(20, 20 + view.getUint32(12, true))));
}

/** A copy of the dress folder with its model replaced by the compressed one and its own id. */
async function compressedDress(method: GlbCompression): Promise<{ folder: string; id: string; bytes: number }> {
  const id = `dress-${method}`;
  const folder = join(temp, id);
  cpSync(new URL('dress', datasets), folder, { recursive: true });
  const manifestFile = join(folder, 'object.json');
  const manifest = JSON.parse(readFileSync(manifestFile, 'utf8')) as { id: string; model: { gltf: string } };
  manifest.id = id;
  writeFileSync(manifestFile, JSON.stringify(manifest));
  const modelFile = join(folder, manifest.model.gltf);
  writeFileSync(modelFile, await compressGlb(new Uint8Array(readFileSync(modelFile)), method));
  return { folder, id, bytes: statSync(modelFile).size };
}

async function canvasShot(page: Page, name: string): Promise<{ data: Uint8Array; width: number; height: number; channels: number }> {
  const img = await canvasRgba(page);
  writeFileSync(new URL(`compressed-${name}.png`, resultsDir), pngOf(img));
  return img;
}

type Shot = Awaited<ReturnType<typeof canvasShot>>;

/** Mean absolute difference per RGB channel (0..255), and the share of pixels off by more than 32 in any channel. */
function difference(a: Shot, b: Shot): { meanAbs: number; farShare: number } {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  let sum = 0;
  let far = 0;
  for (let k = 0; k < a.width * a.height * a.channels; k += a.channels) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const dc = Math.abs(a.data[k + c] - b.data[k + c]);
      sum += dc;
      worst = Math.max(worst, dc);
    }
    if (worst > 32) far++;
  }
  const pixels = a.width * a.height;
  return { meanAbs: sum / (pixels * 3), farShare: far / pixels };
}

describe('compressed glTF', () => {
  it.each(['draco', 'meshopt'] as const)('a %s-compressed dress decodes from our own origin and renders as the uncompressed one', async (method) => {
    const original = readFileSync(new URL('dress/model.glb', datasets));
    expect(glbJson(new Uint8Array(original)).extensionsUsed ?? []).not.toContain(COMPRESSION_EXTENSION[method]);
    const { folder, id, bytes } = await compressedDress(method);
    const json = glbJson(new Uint8Array(readFileSync(join(folder, 'model.glb'))));
    expect(json.extensionsUsed).toContain(COMPRESSION_EXTENSION[method]);
    expect(json.extensionsRequired).toContain(COMPRESSION_EXTENSION[method]);
    expect(bytes).toBeLessThan(original.length * 0.5);

    const { page, log } = await openPage(chromium.browser, `${baseUrl}?object=dress`, { width: 640, height: 480 });
    await waitForReady(page);
    const reference = await page.evaluate(() => ({ state: window.fadeatlas.getState(), stats: window.fadeatlas.stats() }));
    expect(reference.state.objectId).toBe('dress');
    const referenceShot = await canvasShot(page, `reference-${method}`);
    const beforeOpen = log.requests.length;

    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(
      (i) => window.fadeatlas.getState().objectId === i && ['ready', 'error'].includes(window.fadeatlas.getState().state),
      id,
      { timeout: 60_000 },
    );
    const after = await page.evaluate(() => ({ state: window.fadeatlas.getState(), stats: window.fadeatlas.stats() }));
    expect(after.state.state, `alert: ${await page.locator('[role="alert"]').first().textContent().catch(() => '')}`).toBe('ready');
    expect(after.state.camera).toEqual(reference.state.camera);
    expect(after.state.mode).toBe(reference.state.mode);
    expect(after.state.timeYears).toBe(reference.state.timeYears);
    const shot = await canvasShot(page, method);

    expect(drawnFraction(shot)).toBeGreaterThan(0.05);
    expect(after.stats.triangles).toBe(reference.stats.triangles);
    const diff = difference(referenceShot, shot);
    console.log(
      `${method}: model ${bytes} B (uncompressed ${original.length} B), triangles ${after.stats.triangles}, ` +
        `mean |Δ| ${diff.meanAbs.toFixed(3)}/255 per channel, pixels off by >32: ${(diff.farShare * 100).toFixed(3)}%`,
    );
    // Limits sit between what quantisation moves (~0.03/255, ~0.005 %) and what a 5 cm camera move
    // does (~0.5/255, ~0.3 %), which is checked below to show the measure can fail.
    const maxMeanAbs = 0.15;
    const maxFarShare = 0.001;
    expect(diff.meanAbs).toBeLessThan(maxMeanAbs);
    expect(diff.farShare).toBeLessThan(maxFarShare);
    // The measure sees a small real change: the same model from a camera moved 5 cm sideways.
    await page.evaluate(() => {
      const { camera, controls } = window.fadeatlas.debug() as {
        camera: { position: { x: number } };
        controls: { update(): void };
      };
      camera.position.x += 0.05;
      controls.update();
    });
    const moved = difference(shot, await canvasShot(page, `${method}-moved`));
    console.log(`${method}: camera moved 5 cm: mean |Δ| ${moved.meanAbs.toFixed(3)}/255, pixels off by >32: ${(moved.farShare * 100).toFixed(3)}%`);
    expect(moved.meanAbs).toBeGreaterThan(maxMeanAbs);
    expect(moved.farShare).toBeGreaterThan(maxFarShare);

    expect(log.errors).toEqual([]);
    // The decoders ran under the shipped policy (the build's meta tag), which allows WASM but no eval.
    const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    expect(csp).toContain("'wasm-unsafe-eval'");
    expect(csp).not.toMatch(/'unsafe-eval'/);
    const origin = new URL(baseUrl).origin;
    for (const url of log.requests) {
      if (url.startsWith('data:')) continue;
      expect(new URL(url.replace(/^blob:/, '')).origin, url).toBe(origin);
    }
    const opened = log.requests.slice(beforeOpen);
    const dracoRequests = opened.filter((u) => u.includes('decoders/draco/'));
    if (method === 'draco') {
      for (const f of dracoDecoderFiles) expect(opened, f).toContain(`${baseUrl}decoders/draco/${f}`);
    } else {
      // meshopt's decoder is bundled: opening the meshopt model fetches no Draco decoder.
      expect(dracoRequests).toEqual([]);
    }
    await page.context().close();
  });
});
