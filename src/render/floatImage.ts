// OpenEXR and Radiance HDR maps to 8-bit RGBA, as the app shows them: three.js's loaders parse the
// file to linear floats, which are clamped to 0..1 and stored sRGB-encoded where `srgbStorage` (the
// map's texture is decoded as sRGB by the GPU), linearly otherwise; alpha is data, never encoded.
// The page runs it in a worker (floatImage.worker.ts, with a timeout); the CLI's bake calls it
// directly (tools/atlasImage.ts), so a float atlas bakes to the colours the app would show.
import { FloatType, RGFormat, RedFormat } from 'three';
import { linearToSrgb } from '../colour';

export interface FloatImageJob {
  kind: 'exr' | 'hdr';
  bytes: ArrayBuffer;
  srgbStorage: boolean;
}

export interface FloatImageResult {
  width: number;
  height: number;
  data: Uint8Array;
}

/** Decodes an OpenEXR or Radiance HDR file and packs it to RGBA8 (top row first, like PNG). Throws a plain reason. */
export async function decodeFloatImage({ kind, bytes, srgbStorage }: FloatImageJob): Promise<FloatImageResult> {
  let tex: { width: number; height: number; data: ArrayLike<number>; format?: number };
  try {
    const parsed =
      kind === 'exr'
        ? new (await import('three/addons/loaders/EXRLoader.js')).EXRLoader().setDataType(FloatType).parse(bytes)
        : new (await import('three/addons/loaders/HDRLoader.js')).HDRLoader().setDataType(FloatType).parse(bytes);
    tex = parsed as unknown as typeof tex;
  } catch (e) {
    throw new Error(`is not a readable ${kind === 'exr' ? 'OpenEXR' : 'Radiance HDR'} file (${(e as Error).message})`);
  }
  const channels = tex.format === RedFormat ? 1 : tex.format === RGFormat ? 2 : 4; // RGBAFormat (or unset): 4
  const { width, height } = tex;
  const out = new Uint8Array(width * height * 4);
  const q = (v: number, colour: boolean): number => {
    const c = Math.min(1, Math.max(0, Number.isFinite(v) ? v : 0));
    return Math.round(255 * (colour && srgbStorage ? linearToSrgb(c) : c));
  };
  for (let y = 0; y < height; y++) {
    // three's EXRLoader returns rows bottom-up (GL order); our maps are top-down like PNG.
    const sy = kind === 'exr' ? height - 1 - y : y;
    for (let x = 0; x < width; x++) {
      const s = (sy * width + x) * channels;
      const o = (y * width + x) * 4;
      const r = tex.data[s];
      out[o] = q(r, true);
      out[o + 1] = q(channels > 1 ? tex.data[s + 1] : r, true);
      out[o + 2] = q(channels > 2 ? tex.data[s + 2] : r, true);
      // Alpha carries data (F0 in the specular map): never colour-encoded.
      out[o + 3] = channels === 4 ? q(tex.data[s + 3], false) : 255;
    }
  }
  return { width, height, data: out };
}
