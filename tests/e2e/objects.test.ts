// Objects in the browser: each demo object loads and renders; an object opened from the user's
// files (the "bring your own object" path) renders too; a broken manifest lists its problems in the
// alert element and leaves the object that was open on screen.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cpSync, mkdtempSync, readFileSync, writeFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { decode } from 'fast-png';
import { canvasRgba } from './pixels';
import { DataTexture, FloatType, RGBAFormat } from 'three';
import { EXRExporter } from 'three/addons/exporters/EXRExporter.js';
import { srgbToLinear } from '../../src/colour';
import { useChromium, useSharedPage } from './chromium';

const datasets = new URL('../../public/datasets/', import.meta.url);
const chromium = useChromium({ beforeAll, afterAll });
const temp: string[] = [];

afterAll(async () => {
  for (const t of temp) rmSync(t, { recursive: true, force: true });
});

// One page for the file: each test asks for the object it starts from (loadObject switches it).
const shared = useSharedPage(chromium, { afterAll }, { viewport: { width: 640, height: 480 } });

/** Share of canvas pixels that differ from the top-left (background) pixel, from a screenshot. */
async function drawn(page: Page): Promise<number> {
  const img = await canvasRgba(page);
  const d = img.data;
  const ch = img.channels;
  let n = 0;
  for (let i = 0; i < img.width * img.height; i++) {
    const k = i * ch;
    if (Math.abs(d[k] - d[0]) + Math.abs(d[k + 1] - d[1]) + Math.abs(d[k + 2] - d[2]) > 12) n++;
  }
  return n / (img.width * img.height);
}

function copyObject(id: string, edit?: (json: Record<string, unknown>) => void): string {
  const dir = mkdtempSync(join(tmpdir(), `fadeatlas-${id}-`));
  temp.push(dir);
  const folder = join(dir, id);
  cpSync(new URL(id, datasets), folder, { recursive: true });
  if (edit) {
    const file = join(folder, 'object.json');
    const json = JSON.parse(readFileSync(file, 'utf8')) as Record<string, unknown>;
    edit(json);
    writeFileSync(file, JSON.stringify(json));
  }
  return folder;
}

/**
 * A PNG's pixels as the floats an EXR holds, rows bottom-up (GL order, as EXRExporter expects):
 * EXR is linear, so sRGB-encoded colour channels are decoded (alpha is data and stays).
 */
function pngToFloatRgbaBottomUp(png: Uint8Array, srgbColour: boolean): { data: Float32Array; width: number; height: number } {
  const img = decode(png);
  const src = img.data as Uint8Array | Uint16Array;
  const max = img.depth === 16 ? 65535 : 255;
  const data = new Float32Array(img.width * img.height * 4);
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      const s = (y * img.width + x) * img.channels;
      const o = ((img.height - 1 - y) * img.width + x) * 4;
      for (let c = 0; c < 4; c++) {
        const v = c < img.channels ? src[s + c] / max : 1;
        data[o + c] = srgbColour && c < 3 ? srgbToLinear(v) : v;
      }
    }
  }
  return { data, width: img.width, height: img.height };
}

/** A minimal Radiance HDR (RGBE, flat scanlines) writer: the reader under test is three's HDRLoader. */
function writeRgbe(png: Uint8Array): Uint8Array {
  const img = decode(png);
  const src = img.data as Uint8Array;
  const header = new TextEncoder().encode(`#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y ${img.height} +X ${img.width}\n`);
  const out = new Uint8Array(header.length + img.width * img.height * 4);
  out.set(header);
  for (let i = 0; i < img.width * img.height; i++) {
    const rgb = [0, 1, 2].map((c) => src[i * img.channels + c] / 255);
    const v = Math.max(...rgb);
    const o = header.length + i * 4;
    if (v < 1e-32) continue;
    const e = Math.ceil(Math.log2(v) + 1e-9);
    const scale = 256 / 2 ** e;
    for (let c = 0; c < 3; c++) out[o + c] = Math.min(255, Math.floor(rgb[c] * scale));
    out[o + 3] = e + 128;
  }
  return out;
}

describe('objects in the browser', () => {
  it.each(['kimono', 'dress'])('%s loads and renders', async (id) => {
    const page = await shared.get(id);
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.objectId).toBe(id);
    expect(await drawn(page)).toBeGreaterThan(0.05);
    const stats = await page.evaluate(() => window.fadeatlas.stats());
    expect(stats.triangles).toBeGreaterThan(20_000);
  });

  it('opens an object folder from the user\'s files', async () => {
    const page = await shared.get('kimono');
    const folder = copyObject('dress', (j) => {
      j.id = 'my-dress';
      j.title = 'A museum\'s own dress';
    });
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => window.fadeatlas.getState().objectId === 'my-dress' && window.fadeatlas.getState().state === 'ready', undefined, { timeout: 60_000 });
    expect(await page.locator('#object-picker').evaluate((s: HTMLSelectElement) => s.selectedOptions[0].textContent)).toContain('A museum\'s own dress');
    expect(await drawn(page)).toBeGreaterThan(0.05);
  });

  it('reads mockup maps in JPEG, WebP, OpenEXR and Radiance HDR as it reads PNG', async () => {
    const page = await shared.get('dress');
    const show = async (folder: string, id: string) => {
      await page.setInputFiles('#open-files', folder);
      await page.waitForFunction((i) => window.fadeatlas.getState().objectId === i && window.fadeatlas.getState().state === 'ready', id, { timeout: 60_000 });
      await page.evaluate(() => {
        window.fadeatlas.setMode('mockup', { mockupVariant: 'replace' });
        window.fadeatlas.setTime(-1000); // the unaged mockup, mockups[0]
      });
      return canvasRgba(page);
    };
    const reference = await show(copyObject('dress', (j) => (j.id = 'png-dress')), 'png-dress');
    let converted = '';
    let specularSrgb = true;
    const folder = copyObject('dress', (j) => {
      j.id = 'formats-dress';
      const maps = (j.mockups as { maps: Record<string, { path: string }> }[])[0].maps;
      const rename = (role: string, ext: string) => (maps[role].path = maps[role].path.replace(/\.png$/, ext));
      converted = maps.diffuse.path;
      specularSrgb = (maps.specular as { colourSpace?: string }).colourSpace !== 'linear';
      // Specular (F0) and roughness (sin 2θ of the doubled-angle axis) keep data in alpha, which JPEG
      // and Radiance HDR cannot hold (the validator refuses them): they take EXR and WebP.
      rename('diffuse', '.jpg');
      rename('normal', '.hdr');
      rename('specular', '.exr');
      rename('roughness', '.webp');
    });
    const mapDir = join(folder, converted.slice(0, converted.lastIndexOf('/')));
    const png = (name: string) => new Uint8Array(readFileSync(join(mapDir, `${name}.png`)));
    // JPEG and WebP come from the browser's own encoder; EXR from three's exporter; HDR from the writer above.
    for (const [name, type] of [['diffuse', 'image/jpeg'], ['roughness', 'image/webp']] as const) {
      const b64 = await page.evaluate(async ({ bytes, mime }) => {
        const bitmap = await createImageBitmap(new Blob([Uint8Array.from(atob(bytes), (c) => c.charCodeAt(0))], { type: 'image/png' }));
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        canvas.getContext('2d')!.drawImage(bitmap, 0, 0);
        const blob = await canvas.convertToBlob({ type: mime, quality: 0.98 });
        const u8 = new Uint8Array(await blob.arrayBuffer());
        let s = '';
        for (const v of u8) s += String.fromCharCode(v);
        return btoa(s);
      }, { bytes: Buffer.from(png(name)).toString('base64'), mime: type });
      writeFileSync(join(mapDir, `${name}.${type === 'image/jpeg' ? 'jpg' : 'webp'}`), Buffer.from(b64, 'base64'));
    }
    const spec = pngToFloatRgbaBottomUp(png('specular'), specularSrgb);
    const exr = await new EXRExporter().parse(new DataTexture(spec.data, spec.width, spec.height, RGBAFormat, FloatType), { type: FloatType });
    writeFileSync(join(mapDir, 'specular.exr'), exr);
    writeFileSync(join(mapDir, 'normal.hdr'), writeRgbe(png('normal')));
    const formats = await show(folder, 'formats-dress');
    await page.evaluate(() => window.fadeatlas.setMode('original'));
    const today = await canvasRgba(page);
    let diffRef = 0;
    let diffToday = 0;
    const n = reference.width * reference.height;
    for (let i = 0; i < n; i++) {
      for (let c = 0; c < 3; c++) {
        diffRef += Math.abs((formats.data as Uint8Array)[i * formats.channels + c] - (reference.data as Uint8Array)[i * reference.channels + c]);
        diffToday += Math.abs((formats.data as Uint8Array)[i * formats.channels + c] - (today.data as Uint8Array)[i * today.channels + c]);
      }
    }
    console.log(`mockup maps from JPEG/WebP/EXR/HDR vs PNG: mean diff ${(diffRef / (3 * n)).toFixed(3)}, vs today ${(diffToday / (3 * n)).toFixed(3)}`);
    // The same look as from PNG (lossy JPEG/WebP and 8-bit RGBE mantissas differ by a level or two)…
    expect(diffRef / (3 * n), 'mean |formats - png| per channel').toBeLessThan(0.5);
    // …and the mockup really was applied (far from today's look).
    expect(diffToday / (3 * n)).toBeGreaterThan(3 * (diffRef / (3 * n)) + 1);
  });

  it('a broken manifest lists its problems and keeps the object that was open', async () => {
    const page = await shared.get('kimono');
    const before = await drawn(page);
    const folder = copyObject('dress', (j) => {
      j.format = 'fadeatlas/9';
      (j.model as Record<string, unknown>).metresPerUnit = -1;
      (j.regions as { rule: { boxes: { h: number[] }[] } }[])[0].rule.boxes[0].h = [10, 400];
    });
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => !(document.getElementById('alert') as HTMLElement).hidden, undefined, { timeout: 30_000 });
    const alert = await page.locator('[role="alert"]').textContent();
    expect(alert).toContain('format');
    expect(alert).toContain('model.metresPerUnit');
    expect(alert).toContain('regions[0].rule.boxes[0].h[1]');
    expect(alert).toContain('still shown');
    const state = await page.evaluate(() => window.fadeatlas.getState());
    expect(state.state).toBe('ready');
    expect(state.objectId).toBe('kimono');
    expect(Math.abs((await drawn(page)) - before)).toBeLessThan(0.01);
  });

  it('a missing or undecodable asset is named, and the previous object stays', async () => {
    const page = await shared.get('dress');
    const folder = copyObject('kimono');
    writeFileSync(join(folder, 'atlas.png'), 'not a png');
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => !(document.getElementById('alert') as HTMLElement).hidden, undefined, { timeout: 30_000 });
    expect(await page.locator('[role="alert"]').textContent()).toContain('atlas.png');
    expect(await page.evaluate(() => window.fadeatlas.getState().objectId)).toBe('dress');
  });
});
