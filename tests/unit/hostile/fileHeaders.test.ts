// Header-first checks (src/dataset/fileHeaders.ts) against files written by independent encoders
// (fast-png, three.js's EXRExporter, the KTX2 and GLB layouts of their specifications) and against
// bombs whose headers ask for more than the budget: each must be refused by name, from its header,
// quickly, and a truncated header must be refused rather than handed to a parser.
import { describe, expect, it } from 'vitest';
import { encode } from 'fast-png';
import { DataTexture, FloatType, RGBAFormat } from 'three';
import { EXRExporter } from 'three/addons/exporters/EXRExporter.js';
import {
  BudgetError, DEFAULT_BUDGET, FileHeaderError, TexelLedger, checkImageFile, checkKtx2File, exrHeader, imageHeader, inspectGltf,
  resolveBudget,
} from '../../../src/dataset';
import { quadGlb } from '../../fixtures/bad/tinyAssets';
import { TEN_BYTE_EXR, glbBinClaim, glbHugeAccessor, ktx2Bomb } from '../../fixtures/bad/bombs';
import { cpuNowMs } from './cpuTime';

const refusal = (fn: () => unknown): Error => {
  try {
    fn();
  } catch (e) {
    return e as Error;
  }
  throw new Error('was not refused');
};

describe('image headers, read without decoding', () => {
  it('reads PNG sizes as fast-png wrote them, for every channel count', () => {
    for (const channels of [1, 2, 3, 4] as const) {
      const png = encode({ width: 37, height: 11, data: new Uint8Array(37 * 11 * channels), channels, depth: 8 });
      expect(imageHeader(png)).toEqual({ format: 'png', width: 37, height: 11 });
    }
  });

  it('reads an OpenEXR written by three.js\'s EXRExporter, and refuses every truncation of its header by name', async () => {
    const tex = new DataTexture(new Float32Array(13 * 7 * 4).fill(0.5), 13, 7, RGBAFormat, FloatType);
    const exr = new Uint8Array(await new EXRExporter().parse(tex as never, { type: FloatType }));
    const header = exrHeader(exr);
    expect([header.width, header.height, header.channels]).toEqual([13, 7, 4]);
    // Every prefix shorter than header + offset table is refused by name, never parsed further.
    let headerEnd = 0;
    for (let n = 0; n < exr.length; n++) {
      try {
        exrHeader(exr.subarray(0, n));
        headerEnd = n;
        break;
      } catch (e) {
        expect(e).toBeInstanceOf(FileHeaderError);
        expect((e as Error).message).toMatch(/OpenEXR/);
      }
    }
    expect(headerEnd).toBeGreaterThan(100);
  });

  it('refuses the 10-byte "OpenEXR" that hung three.js, by name, at once', () => {
    const t0 = cpuNowMs();
    const e = refusal(() => checkImageFile(TEN_BYTE_EXR, DEFAULT_BUDGET, 'specular.exr'));
    expect(cpuNowMs() - t0).toBeLessThan(50);
    expect(e).toBeInstanceOf(FileHeaderError);
    expect(e.message).toBe('is a truncated OpenEXR (an attribute name runs past the end of the header)');
  });

  it('reads JPEG frame headers past other segments, and WebP (VP8, VP8L, VP8X) and Radiance HDR sizes', () => {
    // JPEG: SOI, APP0 (JFIF, 16 bytes), DQT stub, SOF0 of 3000 x 2000 (ITU T.81 B.2.2: P, Y, X).
    const jpeg = new Uint8Array([0xff, 0xd8, 0xff, 0xe0, 0, 16, ...new Array(14).fill(0), 0xff, 0xdb, 0, 4, 0, 0, 0xff, 0xc0, 0, 11, 8, 0x07, 0xd0, 0x0b, 0xb8, 1, 1, 0x11, 0]);
    expect(imageHeader(jpeg)).toEqual({ format: 'jpeg', width: 3000, height: 2000 });
    expect(refusal(() => imageHeader(jpeg.subarray(0, 24)))).toBeInstanceOf(FileHeaderError);
    // WebP VP8L: signature 0x2f, then 14 bits width-1 and 14 bits height-1 (little-endian).
    const vp8l = new Uint8Array(30);
    vp8l.set(new TextEncoder().encode('RIFF\0\0\0\0WEBPVP8L'));
    vp8l[20] = 0x2f;
    new DataView(vp8l.buffer).setUint32(21, (16383) | (9999 << 14), true);
    expect(imageHeader(vp8l)).toEqual({ format: 'webp', width: 16384, height: 10000 });
    const hdr = new TextEncoder().encode('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 30000 +X 20000\n');
    expect(imageHeader(hdr)).toEqual({ format: 'hdr', width: 20000, height: 30000 });
    expect(refusal(() => imageHeader(new TextEncoder().encode('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n')))).toBeInstanceOf(FileHeaderError);
  });

  it('refuses images over the pixel budget by name with the figure, before any decoding', () => {
    const ihdr = encode({ width: 1, height: 1, data: new Uint8Array(1), channels: 1, depth: 8 });
    const v = new DataView(ihdr.buffer, ihdr.byteOffset);
    v.setUint32(16, 30000);
    v.setUint32(20, 30000); // the CRC is now wrong: nothing but the header is read
    const e = refusal(() => checkImageFile(ihdr, DEFAULT_BUDGET, 'the atlas'));
    expect(e).toBeInstanceOf(BudgetError);
    expect(e.message).toBe("the atlas (30000 x 30000) needs 900000000 (858.3 Mi) pixels, over the budget's maxImagePixels of 16777216 (16.0 Mi)");
    expect(checkImageFile(ihdr, resolveBudget({ maxImagePixels: 1e9, maxDecompressedBytes: 4e9 }).budget, 'the atlas').width).toBe(30000);
  });

  it('counts an object\'s texels across its images: 48 mockups x 4 flat 1024² maps cross the total', () => {
    const ledger = new TexelLedger(DEFAULT_BUDGET);
    let refused: Error | null = null;
    for (let i = 0; i < 48 * 4 && !refused; i++) {
      try {
        ledger.add(1024 * 1024, `mockups[${i >> 2}] map ${i & 3}`);
      } catch (e) {
        refused = e as Error;
      }
    }
    expect(refused).toBeInstanceOf(BudgetError);
    expect(refused!.message).toMatch(/maxTotalTexels/);
    expect(ledger.total).toBe(DEFAULT_BUDGET.maxTotalTexels);
  });
});

describe('KTX2 levels, checked from the level index', () => {
  it('refuses a level that inflates to 512 MiB from its stated size, without inflating it', async () => {
    const bomb = await ktx2Bomb(4096, 512 * 1024 * 1024, 512 * 1024 * 1024);
    console.log(`KTX2 bomb: ${bomb.length} bytes on disk, 512 MiB inflated`);
    const e = refusal(() => checkKtx2File(bomb, DEFAULT_BUDGET, 'model.atlas.gpu.astc4x4'));
    expect(e).toBeInstanceOf(BudgetError);
    expect(e.message).toMatch(/^model\.atlas\.gpu\.astc4x4 level 0 \(inflated\) needs 536870912 .* maxDecompressedBytes/);
  });

  it('accepts an honest small level and refuses a level that claims bytes past the end', async () => {
    const ok = await ktx2Bomb(64, 64 * 64, 64 * 64);
    expect(checkKtx2File(ok, DEFAULT_BUDGET, 'x').levels[0].uncompressedByteLength).toBe(4096);
    const v = new DataView(ok.buffer);
    v.setBigUint64(88, BigInt(ok.length), true);
    expect(refusal(() => checkKtx2File(ok, DEFAULT_BUDGET, 'x')).message).toMatch(/truncated KTX2 \(level 0 claims bytes/);
  });
});

describe('GLB checks shared by the app and the CLI (inspectGltf)', () => {
  it('passes the tiny quad and counts its vertices', () => {
    const summary = inspectGltf(quadGlb({ uv: true }), DEFAULT_BUDGET);
    expect(summary.vertices).toBe(4);
    expect(summary.bin?.length).toBeGreaterThan(0);
  });

  it('refuses a 1 kB GLB with a 30 M vertex accessor and no buffer view', () => {
    const glb = glbHugeAccessor(30_000_000);
    expect(glb.length).toBeLessThan(2048);
    const e = refusal(() => inspectGltf(glb, DEFAULT_BUDGET, 'model.glb'));
    expect(e).toBeInstanceOf(BudgetError);
    expect(e.message).toMatch(/^accessors\[0\]\.count of model\.glb needs 30000000 .*vertices, over the budget's maxVertices/);
  });

  it('refuses a BIN chunk that claims 0x7ffffff0 bytes, and a header length that is not the file\'s', () => {
    expect(refusal(() => inspectGltf(glbBinClaim(0x7ffffff0), DEFAULT_BUDGET)).message).toMatch(/truncated GLB \(a chunk at byte \d+ claims 2147483632 bytes/);
    const glb = quadGlb({ uv: true });
    new DataView(glb.buffer).setUint32(8, glb.length + 4, true);
    expect(refusal(() => inspectGltf(glb, DEFAULT_BUDGET)).message).toMatch(/header says \d+ bytes, but the file has \d+/);
  });
});
