// Pixel measures the browser tests share.
import { decode, encode } from 'fast-png';
import { deltaE2000, srgb8ToLab } from '../../src/colour';
import type { Page } from 'playwright-core';

export interface DecodedShot {
  data: ArrayLike<number>;
  width: number;
  height: number;
  channels: number;
}

/**
 * Fraction of pixels that differ from the top-left pixel (a corner is background) by more than a
 * few levels summed over R, G and B: how much of the frame something was drawn on.
 */
export function drawnFraction(shot: DecodedShot | Uint8Array): number {
  const img = shot instanceof Uint8Array ? (decode(shot) as unknown as DecodedShot) : shot;
  const { data: d, channels: ch } = img;
  let drawn = 0;
  for (let i = 0; i < img.width * img.height; i++) {
    const k = i * ch;
    if (Math.abs(d[k] - d[0]) + Math.abs(d[k + 1] - d[1]) + Math.abs(d[k + 2] - d[2]) > 12) drawn++;
  }
  return drawn / (img.width * img.height);
}

export interface RgbaShot {
  data: Uint8Array;
  width: number;
  height: number;
}

/**
 * The next frame, drawn at full resolution and read from the drawing buffer in the same task
 * (window.fadeatlas.debug.pixels()): RGBA, rows from the top, alpha forced to 255 as a
 * screenshot of the opaque canvas has it. A Playwright screenshot of the canvas costs about one
 * more frame on SwiftShader (it composites the page again); tests that check what the page
 * composites (shell, offline) still take real screenshots.
 */
export async function canvasRgba(page: Page): Promise<RgbaShot & { channels: 4 }> {
  const { width, height, rgbaBase64 } = await page.evaluate(() => window.fadeatlas.debug.pixels());
  const data = new Uint8Array(Buffer.from(rgbaBase64, 'base64'));
  for (let i = 3; i < data.length; i += 4) data[i] = 255;
  return { data, width, height, channels: 4 };
}

/** A shot as PNG bytes, for test-results/ where a person looks. */
export function pngOf(shot: RgbaShot): Uint8Array {
  return encode({ width: shot.width, height: shot.height, data: shot.data, channels: 4, depth: 8 });
}

/** Pixels whose R+G+B differ by more than `threshold` levels between two shots of the same size. */
export function changed(a: RgbaShot, b: RgbaShot, threshold = 6): Uint8Array {
  const m = new Uint8Array(a.width * a.height);
  for (let i = 0; i < m.length; i++) {
    const d = Math.abs(a.data[i * 4] - b.data[i * 4]) + Math.abs(a.data[i * 4 + 1] - b.data[i * 4 + 1]) + Math.abs(a.data[i * 4 + 2] - b.data[i * 4 + 2]);
    m[i] = d > threshold ? 1 : 0;
  }
  return m;
}

/**
 * The fugitive region's screen mask: two overlay renders that differ only in slot 0's tint (the
 * fugitive ground takes slot 0); the pixels that change are exactly that region's. Leaves the page
 * in the original mode without overlay.
 */
export async function fugitiveRegionMask(page: Page, shot: (page: Page) => Promise<RgbaShot> = canvasRgba): Promise<Uint8Array> {
  const setTint = (rgb: number[]) =>
    page.evaluate((c) => {
      const root = window.fadeatlas.debug().objectRoot as { traverse(fn: (o: unknown) => void): void };
      root.traverse((o) => {
        const mat = (o as { material?: { uniforms?: Record<string, { value: Float32Array }> } }).material;
        const u = mat?.uniforms?.regionOverlayColour;
        if (u) u.value.set(c, 0);
      });
    }, rgb);
  await page.evaluate(() => window.fadeatlas.setMode('original', { overlay: true, diffuseOnly: true }));
  await setTint([1, 0, 0]);
  const red = await shot(page);
  await setTint([0, 0, 1]);
  const blue = await shot(page);
  await setTint([1, 0.2, 0.6]);
  await page.evaluate(() => window.fadeatlas.setMode('original', { overlay: false, diffuseOnly: false }));
  return changed(red, blue, 30);
}

/** The mask shrunk by r pixels (a square window), so a region's edge pixels do not count. */
export function erodeMask(mask: Uint8Array, w: number, h: number, r: number): Uint8Array {
  const out = new Uint8Array(mask.length);
  for (let y = r; y < h - r; y++) {
    for (let x = r; x < w - r; x++) {
      let all = 1;
      for (let dy = -r; dy <= r && all; dy++) for (let dx = -r; dx <= r && all; dx++) all = mask[(y + dy) * w + x + dx];
      out[y * w + x] = all;
    }
  }
  return out;
}

/** CIEDE2000 between the masked pixels' mean CIELAB in a and b, and the 95th percentile per pixel. */
export function compareRegion(a: RgbaShot, b: RgbaShot, mask: Uint8Array): { meanDe: number; p95De: number; pixels: number } {
  const sumA = [0, 0, 0];
  const sumB = [0, 0, 0];
  const des: number[] = [];
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const la = srgb8ToLab([a.data[i * 4], a.data[i * 4 + 1], a.data[i * 4 + 2]]);
    const lb = srgb8ToLab([b.data[i * 4], b.data[i * 4 + 1], b.data[i * 4 + 2]]);
    for (let c = 0; c < 3; c++) {
      sumA[c] += la[c];
      sumB[c] += lb[c];
    }
    des.push(deltaE2000(la, lb));
  }
  const n = des.length;
  des.sort((x, y) => x - y);
  const meanA = sumA.map((v) => v / n) as [number, number, number];
  const meanB = sumB.map((v) => v / n) as [number, number, number];
  return { meanDe: deltaE2000(meanA, meanB), p95De: des[Math.floor(0.95 * (n - 1))], pixels: n };
}
