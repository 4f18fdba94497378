// readPng (native bounded inflate + our unfilter) against fast-png, the decoder it replaces on the
// load path: files written by libpng through sharp with every row filter, by fast-png, and the
// third-party PNGs of the Khronos samples in ../shared/data; plus a bomb and a truncated file.
import { describe, expect, it } from 'vitest';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { deflateSync, inflateSync } from 'node:zlib';
import { decode, encode } from 'fast-png';
import sharp from 'sharp';
import { readPng, readSegmentationPng, decodeSegmentationPng } from '../../../src/segmentation';
import { mulberry32 } from '../../support/prng';

function noiseImage(width: number, height: number, channels: number, depth: 8 | 16, seed: number): Uint8Array | Uint16Array {
  const r = mulberry32(seed);
  const data = depth === 8 ? new Uint8Array(width * height * channels) : new Uint16Array(width * height * channels);
  const max = depth === 8 ? 255 : 65535;
  // Smooth ramps plus noise: libpng's adaptive filtering then picks Sub, Up, Average and Paeth rows.
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      for (let c = 0; c < channels; c++) {
        const v = ((x * (c + 1) * 3 + y * 5) / (width + height)) * max * 0.6 + r() * max * 0.4;
        data[(y * width + x) * channels + c] = Math.min(max, Math.round(v));
      }
    }
  }
  return data;
}

async function expectSame(bytes: Uint8Array, what: string): Promise<void> {
  const ref = decode(bytes);
  const got = await readPng(bytes);
  expect([got.width, got.height, got.depth, got.channels], what).toEqual([ref.width, ref.height, ref.depth, ref.channels]);
  expect(got.data.constructor.name, what).toBe(ref.data instanceof Uint16Array ? 'Uint16Array' : 'Uint8Array');
  expect(Buffer.from(got.data.buffer, got.data.byteOffset, got.data.byteLength).equals(Buffer.from(ref.data.buffer, ref.data.byteOffset, ref.data.byteLength)), what).toBe(true);
}

describe('readPng', () => {
  it('equals fast-png on libpng files (every colour type, 8 and 16 bit, adaptive filters, odd sizes)', async () => {
    let filtersSeen = new Set<number>();
    for (const [channels, depth] of [[1, 8], [2, 8], [3, 8], [4, 8], [1, 16], [3, 16], [4, 16]] as const) {
      const width = 37, height = 23;
      const raw = noiseImage(width, height, channels, depth, channels * 100 + depth);
      const input = depth === 16 ? Buffer.from(new Uint16Array(raw).buffer) : Buffer.from(raw);
      // sharp takes 16-bit raw in machine order and writes the PNG big-endian.
      const png = await sharp(input, { raw: { width, height, channels: channels as 1 | 2 | 3 | 4, ...(depth === 16 ? { depth: 'ushort' } : {}) } as never })
        .toColourspace(channels <= 2 ? (depth === 16 ? 'grey16' : 'b-w') : depth === 16 ? 'rgb16' : 'srgb')
        .png({ adaptiveFiltering: true, compressionLevel: 6, force: true })
        .toBuffer();
      const bytes = new Uint8Array(png);
      expect([bytes[24], bytes[25]], `sharp wrote ${channels} channels at ${depth} bit`).toEqual([depth, { 1: 0, 2: 4, 3: 2, 4: 6 }[channels]]);
      filtersSeen = new Set([...filtersSeen, ...rowFilters(bytes)]);
      await expectSame(bytes, `${channels} channels, ${depth} bit`);
    }
    // The test means something only if the files used the filters the decoder reverses.
    expect([...filtersSeen].sort()).toEqual([0, 1, 2, 3, 4].filter((f) => filtersSeen.has(f)));
    expect(filtersSeen.size).toBeGreaterThanOrEqual(4);
  });

  it('equals fast-png on fast-png files and on the Khronos samples\' own PNGs (../shared/data)', async () => {
    await expectSame(encode({ width: 5, height: 3, channels: 3, depth: 8, data: noiseImage(5, 3, 3, 8, 1) }), 'fast-png RGB');
    const shared = resolve(import.meta.dirname, '../../../../shared/data');
    if (!existsSync(shared)) {
      console.warn(`readPng: ${shared} is absent, so the third-party PNGs are not compared (CI has it)`);
      return;
    }
    let compared = 0;
    for (const dir of readdirSync(shared).filter((d) => d.startsWith('gltf-'))) {
      for (const f of readdirSync(join(shared, dir)).filter((n) => n.endsWith('.png'))) {
        await expectSame(new Uint8Array(readFileSync(join(shared, dir, f))), `${dir}/${f}`);
        compared++;
      }
    }
    expect(compared).toBeGreaterThanOrEqual(5);
  });

  it('falls back to fast-png for palette and low bit depths, with the same result and the same label ids', async () => {
    // A label image with 5 grey levels, written by libpng as a palette PNG (as image editors do).
    const w = 16, h = 9, grey = new Uint8Array(w * h * 3);
    for (let i = 0; i < w * h; i++) grey[i * 3] = grey[i * 3 + 1] = grey[i * 3 + 2] = (i * 7) % 5;
    const bytes = new Uint8Array(await sharp(Buffer.from(grey), { raw: { width: w, height: h, channels: 3 } }).png({ palette: true, colours: 8 }).toBuffer());
    expect(bytes[25]).toBe(3);
    await expectSame(bytes, 'palette');
    const viaFastPng = decodeSegmentationPng(bytes);
    const viaReadPng = await readSegmentationPng(bytes);
    expect(viaReadPng).toEqual(viaFastPng);
    expect(new Set(viaReadPng.labels).size).toBe(5);
    const oneBit = encode({ width: 9, height: 4, channels: 1, depth: 1, data: new Uint8Array([0b10110000, 0, 0b01000000, 0, 0xff, 0x80, 0, 0]) });
    await expectSame(oneBit, '1-bit grey');
  });

  it('stops a bomb at the size its header declares, and names a truncated file', async () => {
    // A 64 x 64 grey PNG whose IDAT inflates to 4 MiB: 16 k times what IHDR allows.
    const ihdr = Buffer.alloc(13);
    ihdr.writeUInt32BE(64, 0); ihdr.writeUInt32BE(64, 4); ihdr[8] = 8; ihdr[9] = 0;
    const chunk = (type: string, data: Buffer) => {
      const len = Buffer.alloc(4); len.writeUInt32BE(data.length);
      return Buffer.concat([len, Buffer.from(type, 'ascii'), data, Buffer.alloc(4)]);
    };
    const sig = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    const bomb = Buffer.concat([sig, chunk('IHDR', ihdr), chunk('IDAT', deflateSync(Buffer.alloc(4 << 20))), chunk('IEND', Buffer.alloc(0))]);
    await expect(readPng(new Uint8Array(bomb))).rejects.toThrow(/inflates to more than the 4160 bytes/);
    const short = Buffer.concat([sig, chunk('IHDR', ihdr), chunk('IDAT', deflateSync(Buffer.alloc(100))), chunk('IEND', Buffer.alloc(0))]);
    await expect(readPng(new Uint8Array(short))).rejects.toThrow(/truncated: its image data holds 100 of 4160 bytes/);
  });
});

/** The filter byte of every row of a non-interlaced PNG (inflated with Node's zlib, independently). */
function rowFilters(bytes: Uint8Array): number[] {
  const png = decode(bytes);
  const idat: Buffer[] = [];
  for (let at = 8; at < bytes.length; ) {
    const len = (bytes[at] << 24) | (bytes[at + 1] << 16) | (bytes[at + 2] << 8) | bytes[at + 3];
    const type = String.fromCharCode(...bytes.subarray(at + 4, at + 8));
    if (type === 'IDAT') idat.push(Buffer.from(bytes.subarray(at + 8, at + 8 + len)));
    at += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const rowBytes = Math.ceil((png.width * png.channels * png.depth) / 8);
  return Array.from({ length: png.height }, (_, y) => raw[y * (rowBytes + 1)]);
}
