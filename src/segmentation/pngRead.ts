// Exact PNG decoding with the platform's own zlib (DecompressionStream, in browsers and Node >= 18):
// label ids and material maps are data, so no colour management, and the inflate is native and
// bounded by what the header declares (a bomb stops at the first byte past it, not after).
// Non-interlaced 8/16-bit grey, grey+alpha, RGB and RGBA are decoded here; the rarer layouts
// (Adam7 interlace, palette, 1/2/4-bit) go to fast-png once the bounded inflate has passed.
import { decode } from 'fast-png';

/** A decoded PNG in fast-png's shape (the fields this project reads). */
export interface PngImage {
  width: number;
  height: number;
  depth: number;
  channels: number;
  data: Uint8Array | Uint16Array;
  palette?: number[][];
  /** tRNS of a palette or grey/RGB image, as fast-png gives it. */
  transparency?: Uint16Array;
}

const CHANNELS: Record<number, number> = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 };

/**
 * Inflates zlib data, stopping as soon as it passes `limit` bytes: a header may claim a small
 * image and inflate to gigabytes, so the output is bounded while it streams, not after.
 */
export async function inflateBounded(data: Uint8Array, limit: number, what: string): Promise<Uint8Array> {
  const reader = new Blob([data as BlobPart]).stream().pipeThrough(new DecompressionStream('deflate')).getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.byteLength;
      if (total > limit) {
        await reader.cancel();
        throw new Error(`${what} inflates to more than the ${limit} bytes it must hold`);
      }
      chunks.push(value);
    }
  } catch (e) {
    if ((e as Error).message.startsWith(what)) throw e;
    throw new Error(`${what} is not valid zlib data (${(e as Error).message})`);
  }
  if (chunks.length === 1) return chunks[0];
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.byteLength;
  }
  return out;
}

function u32(b: Uint8Array, at: number): number {
  return ((b[at] << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3]) >>> 0;
}

/** Decodes a PNG exactly (no gamma, no colour profile, no premultiplication). Throws a plain reason. */
export async function readPng(bytes: Uint8Array): Promise<PngImage> {
  const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  if (bytes.length < 33 || signature.some((v, i) => bytes[i] !== v)) throw new Error('does not start with the PNG signature');
  if (String.fromCharCode(bytes[12], bytes[13], bytes[14], bytes[15]) !== 'IHDR') throw new Error('has no IHDR chunk first');
  const width = u32(bytes, 16), height = u32(bytes, 20);
  const depth = bytes[24], colourType = bytes[25], interlace = bytes[28];
  const channels = CHANNELS[colourType];
  if (!channels) throw new Error(`has colour type ${colourType}, which PNG does not define`);
  if (![1, 2, 4, 8, 16].includes(depth)) throw new Error(`has bit depth ${depth}, which PNG does not define`);
  if (width === 0 || height === 0) throw new Error(`is ${width} x ${height} px`);

  // The IDAT chunks, in order, joined (they are one zlib stream cut anywhere).
  const parts: Uint8Array[] = [];
  let idatBytes = 0;
  for (let at = 8; at + 8 <= bytes.length; ) {
    const length = u32(bytes, at);
    const type = String.fromCharCode(bytes[at + 4], bytes[at + 5], bytes[at + 6], bytes[at + 7]);
    if (at + 12 + length > bytes.length) throw new Error(`is truncated inside its ${type} chunk`);
    if (type === 'IDAT') {
      parts.push(bytes.subarray(at + 8, at + 8 + length));
      idatBytes += length;
    }
    if (type === 'IEND') break;
    at += 12 + length;
  }
  if (!parts.length) throw new Error('has no image data (IDAT)');
  const zlib = parts.length === 1 ? parts[0] : new Uint8Array(idatBytes);
  if (parts.length > 1) {
    let at = 0;
    for (const p of parts) {
      zlib.set(p, at);
      at += p.byteLength;
    }
  }

  const bitsPerPixel = channels * depth;
  const rowBytes = Math.ceil((width * bitsPerPixel) / 8);
  // Adam7 passes add at most one filter byte per pass row: 15 rows' worth covers every layout.
  const expected = interlace ? (rowBytes + 1) * height + 15 * (rowBytes + 1) : (rowBytes + 1) * height;
  const raw = await inflateBounded(zlib, expected, 'its image data');

  if (interlace || colourType === 3 || depth < 8) {
    // Rare layouts: fast-png knows them; its inflate now runs on data proven to be within bounds.
    const png = decode(bytes);
    return { width: png.width, height: png.height, depth: png.depth, channels: png.channels, data: png.data as Uint8Array | Uint16Array, palette: png.palette, transparency: png.transparency };
  }
  if (raw.length < expected) throw new Error(`is truncated: its image data holds ${raw.length} of ${expected} bytes`);

  const bpp = bitsPerPixel >> 3;
  const out = new Uint8Array(rowBytes * height);
  unfilter(raw, out, rowBytes, height, bpp);
  if (depth === 8) return { width, height, depth, channels, data: out };
  // 16-bit samples are big-endian in the file.
  const wide = new Uint16Array(out.length >> 1);
  for (let i = 0, j = 0; i < wide.length; i++, j += 2) wide[i] = (out[j] << 8) | out[j + 1];
  return { width, height, depth, channels, data: wide };
}

/** Reverses the five PNG row filters from `raw` (a filter byte before each row) into `out`. */
function unfilter(raw: Uint8Array, out: Uint8Array, rowBytes: number, height: number, bpp: number): void {
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (rowBytes + 1)];
    const src = y * (rowBytes + 1) + 1;
    const dst = y * rowBytes;
    const up = dst - rowBytes; // the previous output row (y > 0)
    switch (filter) {
      case 0:
        out.set(raw.subarray(src, src + rowBytes), dst);
        break;
      case 1:
        for (let i = 0; i < rowBytes; i++) out[dst + i] = (raw[src + i] + (i >= bpp ? out[dst + i - bpp] : 0)) & 255;
        break;
      case 2:
        if (y === 0) out.set(raw.subarray(src, src + rowBytes), dst);
        else for (let i = 0; i < rowBytes; i++) out[dst + i] = (raw[src + i] + out[up + i]) & 255;
        break;
      case 3:
        for (let i = 0; i < rowBytes; i++) {
          const left = i >= bpp ? out[dst + i - bpp] : 0;
          const above = y > 0 ? out[up + i] : 0;
          out[dst + i] = (raw[src + i] + ((left + above) >> 1)) & 255;
        }
        break;
      case 4:
        for (let i = 0; i < rowBytes; i++) {
          const a = i >= bpp ? out[dst + i - bpp] : 0;
          const b = y > 0 ? out[up + i] : 0;
          const c = i >= bpp && y > 0 ? out[up + i - bpp] : 0;
          const p = a + b - c;
          const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          out[dst + i] = (raw[src + i] + (pa <= pb && pa <= pc ? a : pb <= pc ? b : c)) & 255;
        }
        break;
      default:
        throw new Error(`has an unknown row filter ${filter} in row ${y}`);
    }
  }
}
