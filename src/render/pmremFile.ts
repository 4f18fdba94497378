// Issue 16: the gallery room's prefiltered environment (PMREMGenerator's cube mip chain) as a file,
// so a page uploads it instead of prefiltering the same static room on every open (on a software
// rasteriser that was a third of the first frame). No three.js and no DOM here: the bake tool writes
// it under Node, the page reads it, the unit tests check both.
//
// Layout, gzip-compressed as a whole:
//   "FAPMREM1"                       8 bytes, ASCII
//   size, levels, channels           3 x uint32 LE (channels is 3: RGB; alpha is 1 and not stored)
//   for level 0 .. levels-1 (size >> level px), face 0 .. 5 (+x -x +y -y +z -z, GL order),
//   row 0 .. n-1 from t = 0 (readPixels / texImage2D order), texel 0 .. n-1: RGB half floats,
//   stored as two byte planes (all low bytes, then all high bytes) so that gzip finds the
//   slowly varying high bytes of a smooth room.

export const PMREM_MAGIC = 'FAPMREM1';
const HEADER_BYTES = 8 + 12;
/** three.js's PMREMGenerator keeps levels down to 8 px (LOD_MIN = 3). */
const SMALLEST_FACE = 8;
const HALF_ONE = 0x3c00;

export class PmremFileError extends Error {}

/** How many mip levels a PMREM of `size` px faces has (down to 8 px). */
export function pmremLevelCount(size: number): number {
  return Math.log2(size / SMALLEST_FACE) + 1;
}

/** A PMREM's texels: faces[level][face] holds (size >> level)^2 RGBA half floats, rows from t = 0. */
export interface PmremTexels {
  size: number;
  faces: Uint16Array[][];
}

function texelCount(size: number, levels: number): number {
  let n = 0;
  for (let l = 0; l < levels; l++) n += 6 * (size >> l) * (size >> l);
  return n;
}

/** The uncompressed file (gzip it to ship it); `faces` as PmremTexels (RGBA, alpha dropped). */
export function encodePmrem(texels: PmremTexels): Uint8Array {
  const { size, faces } = texels;
  const levels = pmremLevelCount(size);
  if (!Number.isInteger(levels) || levels < 1 || faces.length !== levels) throw new PmremFileError(`a ${size} px PMREM has ${levels} levels, not ${faces.length}`);
  const n = texelCount(size, levels) * 3;
  const out = new Uint8Array(HEADER_BYTES + 2 * n);
  for (let i = 0; i < 8; i++) out[i] = PMREM_MAGIC.charCodeAt(i);
  const view = new DataView(out.buffer);
  view.setUint32(8, size, true);
  view.setUint32(12, levels, true);
  view.setUint32(16, 3, true);
  let k = 0;
  for (let l = 0; l < levels; l++) {
    const s = size >> l;
    if (faces[l].length !== 6) throw new PmremFileError(`level ${l} has ${faces[l].length} faces, not 6`);
    for (let f = 0; f < 6; f++) {
      const src = faces[l][f];
      if (src.length !== s * s * 4) throw new PmremFileError(`level ${l} face ${f} has ${src.length / 4} texels, not ${s * s}`);
      for (let t = 0; t < s * s; t++) {
        for (let c = 0; c < 3; c++, k++) {
          const h = src[t * 4 + c];
          out[HEADER_BYTES + k] = h & 0xff;
          out[HEADER_BYTES + n + k] = h >> 8;
        }
      }
    }
  }
  return out;
}

/** Reads an uncompressed file; throws PmremFileError naming what is wrong. */
export function decodePmrem(bytes: Uint8Array): PmremTexels {
  if (bytes.length < HEADER_BYTES) throw new PmremFileError(`${bytes.length} bytes, shorter than the ${HEADER_BYTES}-byte header`);
  const magic = String.fromCharCode(...bytes.subarray(0, 8));
  if (magic !== PMREM_MAGIC) throw new PmremFileError(`it starts with ${JSON.stringify(magic)}, not ${PMREM_MAGIC}`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const size = view.getUint32(8, true);
  const levels = view.getUint32(12, true);
  const channels = view.getUint32(16, true);
  if (!(size >= SMALLEST_FACE && size <= 2048 && (size & (size - 1)) === 0)) throw new PmremFileError(`face size ${size} is not a power of two from ${SMALLEST_FACE} to 2048`);
  if (levels !== pmremLevelCount(size)) throw new PmremFileError(`${levels} levels for ${size} px faces, not ${pmremLevelCount(size)}`);
  if (channels !== 3) throw new PmremFileError(`${channels} channels, not 3`);
  const n = texelCount(size, levels) * 3;
  if (bytes.length !== HEADER_BYTES + 2 * n) throw new PmremFileError(`${bytes.length} bytes, not the ${HEADER_BYTES + 2 * n} of ${levels} levels of ${size} px faces`);
  const faces: Uint16Array[][] = [];
  let k = 0;
  for (let l = 0; l < levels; l++) {
    const s = size >> l;
    const level: Uint16Array[] = [];
    for (let f = 0; f < 6; f++) {
      const texels = new Uint16Array(s * s * 4);
      for (let t = 0; t < s * s; t++) {
        for (let c = 0; c < 3; c++, k++) texels[t * 4 + c] = bytes[HEADER_BYTES + k] | (bytes[HEADER_BYTES + n + k] << 8);
        texels[t * 4 + 3] = HALF_ONE;
      }
      level.push(texels);
    }
    faces.push(level);
  }
  return { size, faces };
}

/** Gunzips with the platform's DecompressionStream (browsers, Node 18+): no library. */
export async function gunzip(bytes: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('gzip'));
  try {
    return new Uint8Array(await new Response(stream).arrayBuffer());
  } catch (e) {
    throw new PmremFileError(`not a gzip stream (${(e as Error)?.message ?? e})`);
  }
}
