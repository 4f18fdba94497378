// Reads an object's atlas for the CLI as the app reads it: PNG (fast-png, 8-bit), JPEG and WebP
// (sharp, as init's texture decoder), OpenEXR and Radiance HDR (the app's own float decoder,
// src/render/floatImage.ts: three.js's loaders, clamped to 0..1 and sRGB-encoded, as the app packs a
// colour map; in a child process with a time limit, tools/floatDecode.ts, as the page runs it in a
// worker with one). The header is read first: size against object.json and the budget, before any decoder.
import { decode } from 'fast-png';
import {
  BudgetError, DEFAULT_BUDGET, checkImageFile, checkBudget, pngDecodedBytes, type ImageFormat, type ObjectManifest, type ResourceBudget,
} from '../src/dataset';
import { decodeFloatImageLimited } from './floatDecode';
import { decodeImage } from './init/decodeImage';
import { rgba8OfPng } from './pngRgba';
import type { ObjectFolder } from './objectFolder';

/** A problem with the atlas; the message starts with the object.json field. */
export class AtlasReadError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'AtlasReadError';
  }
}

export interface AtlasPixels {
  rgba: Uint8Array;
  width: number;
  height: number;
  format: ImageFormat;
}

const FORMAT_NAME: Record<ImageFormat, string> = { png: 'PNG', jpeg: 'JPEG', webp: 'WebP', exr: 'OpenEXR', hdr: 'Radiance HDR' };

/** RGBA8 of the atlas bytes (already header-checked), in the app's interpretation of each format. */
async function decodeAtlas(bytes: Uint8Array, format: ImageFormat, path: string, floatTimeoutMs?: number): Promise<{ rgba: Uint8Array; width: number; height: number }> {
  const fail = (reason: string): never => {
    throw new AtlasReadError(`model.atlas.path: ${path} is not a readable ${FORMAT_NAME[format]} (${reason})`);
  };
  if (format === 'png') {
    let png;
    try {
      png = decode(bytes);
    } catch (e) {
      return fail((e as Error).message);
    }
    const rgba = rgba8OfPng(png);
    if (!rgba) throw new AtlasReadError(`model.atlas.path: ${path} is a ${png.depth}-bit PNG; an 8-bit sRGB atlas is needed`);
    return { rgba, width: png.width, height: png.height };
  }
  if (format === 'jpeg' || format === 'webp') {
    try {
      const img = await decodeImage(bytes, path);
      return { rgba: img.data, width: img.width, height: img.height };
    } catch (e) {
      return fail((e as Error).message);
    }
  }
  try {
    const { data, width, height } = await decodeFloatImageLimited(format, bytes, floatTimeoutMs);
    return { rgba: data, width, height };
  } catch (e) {
    throw new AtlasReadError(`model.atlas.path: ${path} ${(e as Error).message}`);
  }
}

export async function readAtlasRgba(
  folder: ObjectFolder, manifest: ObjectManifest, budget: Readonly<ResourceBudget> = DEFAULT_BUDGET,
  /** The OpenEXR / HDR decode's time limit (tools/floatDecode.ts; default CLI_FLOAT_DECODE_TIMEOUT_MS). */
  floatTimeoutMs?: number,
): Promise<AtlasPixels> {
  const path = manifest.model.atlas.path;
  const bytes = await folder.read(path, 'model.atlas.path');
  const { widthPx, heightPx } = manifest.model.atlas;
  const sizeProblem = (w: number, h: number): AtlasReadError =>
    new AtlasReadError(`model.atlas: ${path} is ${w} x ${h} px but object.json says ${widthPx} x ${heightPx}`);
  // The header first, as the app does: size against the budget and object.json before decoding.
  let format: ImageFormat;
  try {
    const header = checkImageFile(bytes, budget, `the atlas ${path}`);
    format = header.format;
    if (header.width !== widthPx || header.height !== heightPx) throw sizeProblem(header.width, header.height);
    if (format === 'png') checkBudget(budget, 'maxDecompressedBytes', pngDecodedBytes(bytes), `the atlas ${path} decoded`);
  } catch (e) {
    if (e instanceof AtlasReadError) throw e;
    throw new AtlasReadError(`model.atlas.path: ${path} ${e instanceof BudgetError ? `refused: ${e.message}` : (e as Error).message}`);
  }
  const decoded = await decodeAtlas(bytes, format, path, floatTimeoutMs);
  if (decoded.width !== widthPx || decoded.height !== heightPx) throw sizeProblem(decoded.width, decoded.height);
  return { ...decoded, format };
}
