// GPU copies for the bake. An 8-bit image is encoded once as Basis Universal UASTC (full mip chain),
// then transcoded here, in Node, to the block formats GPUs sample directly (ASTC 4x4, which UASTC
// maps to losslessly, and BC7), each written as a plain KTX2 with zlib-supercompressed levels. So
// the browser needs no transcoder: three.js's Basis transcoder builds functions from strings
// (Emscripten embind), which the app's Content-Security-Policy (no 'unsafe-eval') forbids.
// RGBA transcodes of the UASTC let the bake measure what a copy costs in colour.
// Node only (tools/); the browser side is src/render/gpuTextures.ts.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname } from 'node:path';
import { compileFunction } from 'node:vm';
import { deflateSync } from 'node:zlib';
import { encodeToKTX2 } from 'ktx2-encoder';
import type { GpuCopies } from '../src/dataset';
import {
  createDefaultContainer,
  write,
  KHR_DF_MODEL_ASTC,
  KHR_DF_TRANSFER_LINEAR,
  KHR_DF_TRANSFER_SRGB,
  KHR_SUPERCOMPRESSION_ZLIB,
  VK_FORMAT_ASTC_4x4_SRGB_BLOCK,
  VK_FORMAT_ASTC_4x4_UNORM_BLOCK,
  VK_FORMAT_BC7_SRGB_BLOCK,
  VK_FORMAT_BC7_UNORM_BLOCK,
} from 'ktx-parse';

export interface Ktx2EncodeOptions {
  /** sRGB-encoded colour (atlas, diffuse, sRGB specular): sRGB transfer, perceptual error, sRGB mips. */
  srgb: boolean;
  /** Tangent-space normals: Basis's normal-map tuning (linear, per-channel error). */
  normalMap?: boolean;
  /** UASTC pack level, 0 (fastest) .. 4 (slowest, best); default 1. */
  level?: number;
}

/** UASTC + Zstandard KTX2 of an RGBA8 image (rows top-down, as glTF UVs expect), with every mip level. */
export async function encodeKtx2(rgba: Uint8Array, width: number, height: number, options: Ktx2EncodeOptions): Promise<Uint8Array> {
  if (rgba.length !== width * height * 4) throw new RangeError(`encodeKtx2: ${rgba.length} bytes for ${width} x ${height} RGBA`);
  const out = await encodeToKTX2(new Uint8Array(0), {
    isUASTC: true,
    enableDebug: false,
    generateMipmap: true,
    isYFlip: false,
    needSupercompression: true,
    isSetKTX2SRGBTransferFunc: options.srgb,
    isPerceptual: options.srgb,
    isNormalMap: options.normalMap ?? false,
    uastcLDRQualityLevel: options.level ?? 1,
    imageDecoder: async () => ({ width, height, data: rgba }),
  } as Parameters<typeof encodeToKTX2>[1]);
  return out;
}

interface BasisModule {
  initializeBasis(): void;
  KTX2File: new (bytes: Uint8Array) => {
    isValid(): boolean;
    getWidth(): number;
    getHeight(): number;
    getLevels(): number;
    getLayers(): number;
    getFaces(): number;
    isUASTC(): boolean;
    startTranscoding(): boolean;
    getImageTranscodedSizeInBytes(level: number, layer: number, face: number, format: number): number;
    transcodeImage(dst: Uint8Array, level: number, layer: number, face: number, format: number, getAlphaForOpaque: number, channel0: number, channel1: number): number;
    close(): void;
    delete(): void;
  };
}

let basis: Promise<BasisModule> | undefined;
function transcoder(): Promise<BasisModule> {
  basis ??= (async () => {
    const require = createRequire(import.meta.url);
    const js = require.resolve('three/examples/jsm/libs/basis/basis_transcoder.js');
    // An Emscripten UMD script in a package marked "type": "module", so it cannot be require()d:
    // run it as the CommonJS module it is.
    const module = { exports: {} as unknown };
    compileFunction(readFileSync(js, 'utf8'), ['module', 'exports', 'require', '__filename', '__dirname'], { filename: js })(module, module.exports, require, js, dirname(js));
    const factory = module.exports as (m: { wasmBinary: Uint8Array }) => Promise<BasisModule>;
    const basisModule = await factory({ wasmBinary: readFileSync(js.replace(/\.js$/, '.wasm')) });
    basisModule.initializeBasis();
    return basisModule;
  })();
  return basis;
}

/** Khronos Data Format colour model of BC7 blocks (ktx-parse names the others). */
const KHR_DF_MODEL_BC7 = 134;

/** Basis transcoder targets: uncompressed RGBA (4 bytes per texel), ASTC 4x4 and BC7 (16 bytes per 4 x 4 block). */
const RGBA32 = 13;
const ASTC_4x4 = 10;
const BC7 = 6;

/** The GPU-copy formats object.json names (`gpu.astc4x4`, `gpu.bc7`). */
export type GpuFormat = keyof GpuCopies;
export const GPU_FORMATS: readonly GpuFormat[] = ['astc4x4', 'bc7'];

/**
 * Transcodes every level of a UASTC KTX2 to `format` and writes it as a KTX2 of that block format
 * (vkFormat ASTC_4x4 / BC7, sRGB or UNORM), each level zlib-compressed.
 */
export async function gpuKtx2FromUastc(uastc: Uint8Array, format: GpuFormat, srgb: boolean): Promise<Uint8Array> {
  const { KTX2File } = await transcoder();
  const file = new KTX2File(uastc);
  try {
    if (!file.isValid() || !file.isUASTC() || !file.startTranscoding()) throw new Error('not a UASTC KTX2');
    const width = file.getWidth();
    const height = file.getHeight();
    const target = format === 'astc4x4' ? ASTC_4x4 : BC7;
    const container = createDefaultContainer();
    container.vkFormat = format === 'astc4x4'
      ? (srgb ? VK_FORMAT_ASTC_4x4_SRGB_BLOCK : VK_FORMAT_ASTC_4x4_UNORM_BLOCK)
      : (srgb ? VK_FORMAT_BC7_SRGB_BLOCK : VK_FORMAT_BC7_UNORM_BLOCK);
    container.typeSize = 1;
    container.pixelWidth = width;
    container.pixelHeight = height;
    container.pixelDepth = 0;
    container.layerCount = 0;
    container.faceCount = 1;
    container.supercompressionScheme = KHR_SUPERCOMPRESSION_ZLIB;
    const dfd = container.dataFormatDescriptor[0];
    dfd.colorModel = format === 'astc4x4' ? KHR_DF_MODEL_ASTC : KHR_DF_MODEL_BC7;
    dfd.transferFunction = srgb ? KHR_DF_TRANSFER_SRGB : KHR_DF_TRANSFER_LINEAR;
    dfd.texelBlockDimension = [3, 3, 0, 0];
    dfd.bytesPlane = [16, 0, 0, 0, 0, 0, 0, 0];
    dfd.samples = [{ bitOffset: 0, bitLength: 127, channelType: 0, samplePosition: [0, 0, 0, 0], sampleLower: 0, sampleUpper: 0xffffffff }];
    const levels = file.getLevels();
    container.levels = [];
    container.levelCount = levels;
    for (let level = 0; level < levels; level++) {
      const size = file.getImageTranscodedSizeInBytes(level, 0, 0, target);
      const blocks = new Uint8Array(size);
      if (!file.transcodeImage(blocks, level, 0, 0, target, 0, -1, -1)) throw new Error(`level ${level} did not transcode to ${format}`);
      container.levels.push({ levelData: new Uint8Array(deflateSync(blocks, { level: 9 })), uncompressedByteLength: size });
    }
    return write(container);
  } finally {
    file.close();
    file.delete();
  }
}

/** One mip level of a KTX2, transcoded to RGBA8 (what a GPU without compressed formats would get). */
export async function transcodeKtx2(bytes: Uint8Array, level = 0): Promise<{ width: number; height: number; levels: number; uastc: boolean; rgba: Uint8Array }> {
  const id = [0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a];
  if (bytes.length < 80 || id.some((b, i) => bytes[i] !== b)) throw new Error('not a valid KTX2 file (no KTX 20 identifier)');
  const { KTX2File } = await transcoder();
  const file = new KTX2File(bytes);
  try {
    if (!file.isValid()) throw new Error('not a valid KTX2 file');
    if (!file.startTranscoding()) throw new Error('the transcoder refused it');
    const levels = file.getLevels();
    if (level >= levels) throw new RangeError(`level ${level} of ${levels}`);
    const size = file.getImageTranscodedSizeInBytes(level, 0, 0, RGBA32);
    const rgba = new Uint8Array(size);
    if (!file.transcodeImage(rgba, level, 0, 0, RGBA32, 0, -1, -1)) throw new Error(`level ${level} did not transcode`);
    const width = Math.max(1, file.getWidth() >> level);
    const height = Math.max(1, file.getHeight() >> level);
    return { width, height, levels, uastc: file.isUASTC(), rgba };
  } finally {
    file.close();
    file.delete();
  }
}
