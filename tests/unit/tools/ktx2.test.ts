// The bake's KTX2 GPU copies: UASTC encoded with a full mip chain, transcoded back by the same Basis
// transcoder the app runs, and close in CIEDE2000 (computed with src/colour, checked against
// Sharma's pairs) to the image they copy. Also checks the copies the demo objects ship.
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { decode } from 'fast-png';
import { inflateSync } from 'node:zlib';
import { read } from 'ktx-parse';
import { encodeKtx2, gpuKtx2FromUastc, transcodeKtx2 } from '../../../tools/ktx2';
import { compareRgba } from '../../../tools/bakeGpuTextures';
import type { GpuCopies, ObjectManifest } from '../../../src/dataset';

function testImage(w: number, h: number): Uint8Array {
  const out = new Uint8Array(w * h * 4);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const o = (y * w + x) * 4;
      const checker = ((x >> 3) + (y >> 3)) & 1;
      out[o] = Math.round(40 + (180 * x) / (w - 1));
      out[o + 1] = Math.round(60 + (150 * y) / (h - 1)) - 20 * checker;
      out[o + 2] = 90 + 40 * checker;
      out[o + 3] = 255;
    }
  }
  return out;
}

function rgbaOf(file: string): { rgba: Uint8Array; width: number; height: number } {
  const png = decode(readFileSync(file));
  const n = png.width * png.height;
  const rgba = new Uint8Array(n * 4);
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) rgba[i * 4 + c] = (png.data as Uint8Array)[i * png.channels + (png.channels >= 3 ? c : 0)];
    rgba[i * 4 + 3] = png.channels === 4 ? (png.data as Uint8Array)[i * 4 + 3] : 255;
  }
  return { rgba, width: png.width, height: png.height };
}

describe('KTX2 (UASTC) GPU copies', () => {
  it('round-trips an sRGB image through encode and the app transcoder: same size, full mip chain, ΔE00 below a just-noticeable difference', async () => {
    const w = 128, h = 64;
    const src = testImage(w, h);
    const ktx2 = await encodeKtx2(src, w, h, { srgb: true });
    // KTX2 identifier: «KTX 20»\r\n\x1A\n
    expect(Array.from(ktx2.subarray(0, 12))).toEqual([0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a]);
    const back = await transcodeKtx2(ktx2);
    expect(back.uastc).toBe(true);
    expect([back.width, back.height]).toEqual([w, h]);
    expect(back.levels).toBe(8); // 128 x 64 down to 1 x 1
    const q = compareRgba(src, back.rgba, 'colour').deltaE!;
    expect(q.mean).toBeLessThan(0.5);
    expect(q.p99).toBeLessThan(1.5);
    // A wrong image (another one's blocks) is far off: the comparison can fail.
    const other = testImage(w, h).map((v, i) => (i % 4 === 3 ? v : 255 - v));
    expect(compareRgba(other, back.rgba, 'colour').deltaE!.mean).toBeGreaterThan(10);
  });

  it('stores real mip levels: level 1 is the 2 x 2 average of level 0 within a few levels', async () => {
    const w = 64, h = 64;
    const src = testImage(w, h);
    const ktx2 = await encodeKtx2(src, w, h, { srgb: false });
    const l1 = await transcodeKtx2(ktx2, 1);
    expect([l1.width, l1.height]).toEqual([32, 32]);
    let err = 0;
    for (let y = 0; y < 32; y++) {
      for (let x = 0; x < 32; x++) {
        for (let c = 0; c < 3; c++) {
          const at = (xx: number, yy: number) => src[(yy * w + xx) * 4 + c];
          const avg = (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1)) / 4;
          err += Math.abs(l1.rgba[(y * 32 + x) * 4 + c] - avg);
        }
      }
    }
    expect(err / (32 * 32 * 3)).toBeLessThan(3);
  });

  it('writes ASTC 4x4 and BC7 KTX2s from the UASTC: right vkFormat per colour space, every level one 16-byte block per 4 x 4 texels, zlib levels', async () => {
    const w = 64, h = 32;
    const uastc = await encodeKtx2(testImage(w, h), w, h, { srgb: true });
    const levelsOf = async (format: 'astc4x4' | 'bc7', srgb: boolean) => {
      const c = read(await gpuKtx2FromUastc(uastc, format, srgb));
      expect([c.pixelWidth, c.pixelHeight, c.levelCount, c.supercompressionScheme]).toEqual([w, h, 7, 3]);
      return { vkFormat: c.vkFormat, levels: c.levels.map((l) => new Uint8Array(inflateSync(l.levelData))) };
    };
    const astc = await levelsOf('astc4x4', true);
    const bc7 = await levelsOf('bc7', true);
    expect(astc.vkFormat).toBe(158); // VK_FORMAT_ASTC_4x4_SRGB_BLOCK
    expect(bc7.vkFormat).toBe(146); // VK_FORMAT_BC7_SRGB_BLOCK
    expect((await levelsOf('astc4x4', false)).vkFormat).toBe(157);
    expect((await levelsOf('bc7', false)).vkFormat).toBe(145);
    astc.levels.forEach((data, i) => {
      const lw = Math.max(1, w >> i), lh = Math.max(1, h >> i);
      expect(data.length, `level ${i}`).toBe(Math.ceil(lw / 4) * Math.ceil(lh / 4) * 16);
      expect(bc7.levels[i].length).toBe(data.length);
    });
    // Two encodings of the same blocks, not one file twice.
    expect(Buffer.from(astc.levels[0]).equals(Buffer.from(bc7.levels[0]))).toBe(false);
  });

  it('compares colour with CIEDE2000 and reports alpha (F0) separately; data maps by channel', () => {
    const a = new Uint8Array([200, 100, 50, 255, 10, 20, 30, 40]);
    const b = new Uint8Array([200, 100, 50, 246, 10, 20, 30, 40]);
    const q = compareRgba(a, b, 'colour');
    expect(q.deltaE!.max).toBe(0);
    expect(q.maxAlpha).toBe(9);
    expect(compareRgba(a, b, 'data').maxChannel).toBe(9);
  });

  it('rejects bytes that are not KTX2', async () => {
    await expect(transcodeKtx2(new Uint8Array(64))).rejects.toThrow(/not a valid KTX2/);
    await expect(encodeKtx2(new Uint8Array(10), 4, 4, { srgb: true })).rejects.toThrow(/10 bytes for 4 x 4/);
  });

  const datasets = resolve(import.meta.dirname, '../../../public/datasets');
  for (const id of ['kimono', 'dress']) {
    // What the copies look like on a GPU is checked in the browser (tests/e2e/gpuCopies.test.ts).
    it(`the baked ${id} names ASTC and BC7 copies of its atlas and its diffuse, specular and roughness maps, each the size and mip chain of its image`, async () => {
      const folder = join(datasets, id);
      expect(existsSync(join(folder, 'object.json')), 'npm run demo makes the demo objects').toBe(true);
      const manifest = JSON.parse(readFileSync(join(folder, 'object.json'), 'utf8')) as ObjectManifest;
      type Pair = { png: string; gpu: GpuCopies | undefined; kind: 'colour' | 'data' };
      const pairs: Pair[] = [{ png: manifest.model.atlas.path, gpu: manifest.model.atlas.gpu, kind: 'colour' }];
      for (const m of manifest.mockups ?? []) {
        pairs.push({ png: m.maps.diffuse.path, gpu: m.maps.diffuse.gpu, kind: 'colour' });
        pairs.push({ png: m.maps.specular.path, gpu: m.maps.specular.gpu, kind: m.maps.specular.colourSpace === 'linear' ? 'data' : 'colour' });
        pairs.push({ png: m.maps.roughness.path, gpu: m.maps.roughness.gpu, kind: 'data' });
        expect(m.maps.normal.gpu, 'normal maps stay uncompressed').toBeUndefined();
      }
      for (const p of pairs) {
        expect(p.gpu?.astc4x4, `${p.png} has an ASTC copy`).toBeTruthy();
        expect(p.gpu?.bc7, `${p.png} has a BC7 copy`).toBeTruthy();
        const img = rgbaOf(join(folder, p.png));
        for (const file of [p.gpu!.astc4x4!, p.gpu!.bc7!]) {
          const c = read(new Uint8Array(readFileSync(join(folder, file))));
          expect([c.pixelWidth, c.pixelHeight], file).toEqual([img.width, img.height]);
          expect(c.levelCount, file).toBe(Math.log2(Math.max(img.width, img.height)) + 1);
          expect([158, 146].includes(c.vkFormat), `${file} is sRGB`).toBe(p.kind === 'colour');
        }
      }
    });
  }
});
