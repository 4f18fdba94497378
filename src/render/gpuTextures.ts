// GPU-side texture helpers: an object's GPU copies (block-compressed KTX2 files the bake writes, see
// tools/ktx2.ts), array textures assembled from one such file per layer, and dropping a texture's
// CPU-side pixels once they are on the GPU (three.js would otherwise keep every decoded image for
// as long as the texture lives). The copies are ASTC 4x4 or BC7 blocks the GPU samples as stored:
// no transcoder, no WASM, no worker; levels are zlib-inflated by the browser's DecompressionStream (bounded).
import {
  CompressedTexture,
  CompressedArrayTexture,
  LinearFilter,
  LinearMipmapLinearFilter,
  NoColorSpace,
  RGBA_ASTC_4x4_Format,
  RGBA_BPTC_Format,
  SRGBColorSpace,
  UnsignedByteType,
  type CompressedPixelFormat,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { checkKtx2File, type GpuCopies } from '../dataset';
import { inflateBounded } from '../segmentation';
import { activeBudget } from './budgetState';
import { fetchBytes } from './imagePixels';
import { textureBytes } from './stats';
import { softwareRendererName } from './softwareRenderer';

export type GpuFormat = keyof GpuCopies;

/** vkFormat codes (sRGB, UNORM) of each copy, and the WebGL extension that samples it. */
const FORMATS: Record<GpuFormat, { srgb: number; unorm: number; extension: string; three: CompressedPixelFormat }> = {
  astc4x4: { srgb: 158, unorm: 157, extension: 'WEBGL_compressed_texture_astc', three: RGBA_ASTC_4x4_Format },
  bc7: { srgb: 146, unorm: 145, extension: 'EXT_texture_compression_bptc', three: RGBA_BPTC_Format },
};
const KHR_SUPERCOMPRESSION_NONE = 0;
const KHR_SUPERCOMPRESSION_ZLIB = 3;

/** Which GPU copies to use: the best this GPU samples, none, or only one format (tests, diagnosis). */
export type GpuCopyPreference = 'auto' | 'off' | GpuFormat;

/**
 * The GPU-copy formats this renderer samples under `preference`, best first (ASTC: UASTC maps to it
 * losslessly). 'auto' takes none on a software rasteriser: it decodes every block on the CPU at
 * upload (SwiftShader: the dress's first frame 8.8 s with its ASTC copies, 1.1 s with its images)
 * and its "GPU memory" is system memory, so there the copies cost seconds and save little. Asking
 * for a format by name still gets it there (diagnosis, tests).
 */
function usableFormats(renderer: WebGLRenderer, preference: GpuCopyPreference): GpuFormat[] {
  if (preference === 'off') return [];
  if (preference === 'auto' && softwareRendererName(renderer)) return [];
  const wanted: GpuFormat[] = preference === 'auto' ? ['astc4x4', 'bc7'] : [preference];
  return wanted.filter((f) => renderer.extensions.has(FORMATS[f].extension));
}

/** The copy this renderer can sample, or null. */
export function pickGpuCopy(copies: GpuCopies | undefined, renderer: WebGLRenderer, preference: GpuCopyPreference = 'auto'): { format: GpuFormat; path: string } | null {
  const format = usableFormats(renderer, preference).find((f) => copies?.[f]);
  return format ? { format, path: copies![format]! } : null;
}

/** The GPU-copy format this renderer samples first under `preference`, or null (then images are sampled). */
export function supportedGpuFormat(renderer: WebGLRenderer, preference: GpuCopyPreference = 'auto'): GpuFormat | null {
  return usableFormats(renderer, preference)[0] ?? null;
}

/**
 * Fetches one GPU copy and makes a CompressedTexture of it: every level, checked against the block
 * size it must have. Rejects with the reason (not a KTX2, another format, a truncated level).
 */
export async function loadGpuCopy(url: string, format: GpuFormat): Promise<CompressedTexture> {
  const bytes = await fetchBytes(url);
  // Header and level index first: size, and each level inside the file and within the budget.
  checkKtx2File(bytes, activeBudget(), 'the KTX2');
  const { read } = await import('ktx-parse');
  let container: ReturnType<typeof read>;
  try {
    container = read(bytes);
  } catch (e) {
    throw new Error(`is not a readable KTX2 file (${(e as Error).message})`);
  }
  const spec = FORMATS[format];
  if (container.vkFormat !== spec.srgb && container.vkFormat !== spec.unorm) {
    throw new Error(`holds vkFormat ${container.vkFormat}, not ${format === 'astc4x4' ? 'ASTC 4x4' : 'BC7'} blocks`);
  }
  if (container.layerCount > 1 || container.faceCount !== 1 || container.pixelDepth > 1) throw new Error('must hold one 2D image (not an array, cube map or volume)');
  if (container.supercompressionScheme !== KHR_SUPERCOMPRESSION_NONE && container.supercompressionScheme !== KHR_SUPERCOMPRESSION_ZLIB) {
    throw new Error(`uses supercompression scheme ${container.supercompressionScheme}; only none and zlib are read`);
  }
  const width = container.pixelWidth;
  const height = container.pixelHeight;
  const mipmaps = await Promise.all(
    container.levels.map(async (level, i) => {
      const w = Math.max(1, width >> i);
      const h = Math.max(1, height >> i);
      const expected = Math.ceil(w / 4) * Math.ceil(h / 4) * 16;
      const data = container.supercompressionScheme === KHR_SUPERCOMPRESSION_ZLIB ? await inflateBounded(level.levelData, expected, `level ${i}`) : level.levelData;
      if (data.byteLength !== expected) throw new Error(`level ${i} holds ${data.byteLength} bytes, a ${w} x ${h} level needs ${expected}`);
      return { data, width: w, height: h };
    }),
  );
  const fullChain = Math.floor(Math.log2(Math.max(width, height))) + 1;
  if (mipmaps.length !== fullChain) throw new Error(`has ${mipmaps.length} mip levels; a ${width} x ${height} image needs all ${fullChain}`);
  const texture = new CompressedTexture(mipmaps, width, height, spec.three, UnsignedByteType);
  texture.colorSpace = container.vkFormat === spec.srgb ? SRGBColorSpace : NoColorSpace;
  texture.generateMipmaps = false;
  texture.minFilter = LinearMipmapLinearFilter;
  texture.magFilter = LinearFilter;
  texture.needsUpdate = true;
  return texture;
}

/** Width, height and mip count of a 2D compressed texture. */
function shape(t: CompressedTexture): { width: number; height: number; levels: number } {
  return { width: t.image.width, height: t.image.height, levels: t.mipmaps?.length ?? 0 };
}

/**
 * One CompressedArrayTexture from same-sized, same-format 2D layers (layer k = layers[k]): each
 * mip level's blocks are the layers' blocks one after another, as compressedTexImage3D expects.
 * Throws a RangeError naming the first layer that differs.
 */
export function compressedArrayFromLayers(layers: readonly CompressedTexture[]): CompressedArrayTexture {
  if (!layers.length) throw new RangeError('no layers');
  const first = layers[0];
  const s0 = shape(first);
  layers.forEach((t, k) => {
    const s = shape(t);
    if (s.width !== s0.width || s.height !== s0.height || s.levels !== s0.levels) {
      throw new RangeError(`layer ${k} is ${s.width} x ${s.height} px with ${s.levels} mip levels, layer 0 is ${s0.width} x ${s0.height} with ${s0.levels}: every layer must match`);
    }
    if (t.format !== first.format || t.type !== first.type) throw new RangeError(`layer ${k} was transcoded to another GPU format than layer 0`);
  });
  const mipmaps = first.mipmaps.map((m0: { width: number; height: number; data: ArrayBufferView }, level: number) => {
    const per = m0.data.byteLength;
    const data = new Uint8Array(per * layers.length);
    layers.forEach((t, k) => {
      const d = t.mipmaps[level].data as ArrayBufferView;
      data.set(new Uint8Array(d.buffer, d.byteOffset, d.byteLength), k * per);
    });
    return { data, width: m0.width, height: m0.height };
  });
  const array = new CompressedArrayTexture(mipmaps, s0.width, s0.height, layers.length, first.format, first.type);
  array.generateMipmaps = false;
  array.minFilter = first.minFilter;
  array.magFilter = first.magFilter;
  array.needsUpdate = true;
  return array;
}

/**
 * Uploads `texture` now (or, with `now` false, at its first use or the next uploadAndRelease) and
 * then drops its CPU-side pixels (a DataTexture's data, a compressed texture's mip data, an
 * ImageBitmap), keeping its estimated GPU size in userData.gpuBytes. The texture must not be
 * re-uploaded until its pixels are put back (see restorePixels).
 */
export function uploadAndRelease(texture: Texture, renderer: WebGLRenderer, now = true): void {
  if (texture.userData.released) return;
  const bytes = textureBytes(texture);
  texture.onUpdate = () => {
    texture.userData.gpuBytes = bytes;
    const image = texture.image as { data?: unknown; close?: () => void } | null;
    if ((texture as CompressedTexture).isCompressedTexture) {
      texture.mipmaps = [];
    } else if (image && 'data' in image) {
      image.data = null;
    } else if (typeof ImageBitmap !== 'undefined' && image instanceof ImageBitmap) {
      image.close();
    }
    texture.userData.released = true;
  };
  if (now) renderer.initTexture(texture);
}

/** Puts pixels back into a released texture (after a lost WebGL context) and uploads it again. */
export function restorePixels(texture: Texture, from: Texture | ImageBitmap | ArrayBufferView, renderer: WebGLRenderer): void {
  if ((texture as CompressedTexture).isCompressedTexture) {
    texture.mipmaps = (from as Texture).mipmaps;
  } else if (ArrayBuffer.isView(from)) {
    (texture.image as { data: ArrayBufferView }).data = from;
  } else if ((from as Texture).isTexture) {
    (texture.image as { data: unknown }).data = ((from as Texture).image as { data: unknown }).data;
  } else {
    texture.image = from;
  }
  texture.userData.released = false;
  texture.needsUpdate = true;
  uploadAndRelease(texture, renderer);
}
