// A texture as the GPU samples it, in linear light: a box-filtered mip chain and a trilinear,
// bilinear-per-level lookup with glTF's wrap modes, so a tiled 30x texture baked into a small atlas
// averages as it does on screen instead of aliasing. Lookups allocate nothing (they write into `out`).
import { srgbToLinear } from '../colour';
import type { Rgba8Image } from './image';

export const WRAP_REPEAT = 10497;
export const WRAP_CLAMP = 33071;
export const WRAP_MIRROR = 33648;

export interface MipLevel {
  width: number;
  height: number;
  /** Linear RGB + alpha, 4 floats per texel. */
  data: Float32Array;
}

export interface MipChain {
  levels: MipLevel[];
}

const SRGB_TO_LINEAR = new Float32Array(256).map((_, i) => srgbToLinear(i / 255));

/** Level 0 decoded from sRGB8 (colour textures are sRGB in glTF and OBJ), then 2x2 box means down to 1x1. */
export function buildMipChain(image: Rgba8Image): MipChain {
  const { width, height, data } = image;
  const base = new Float32Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    base[4 * i] = SRGB_TO_LINEAR[data[4 * i]];
    base[4 * i + 1] = SRGB_TO_LINEAR[data[4 * i + 1]];
    base[4 * i + 2] = SRGB_TO_LINEAR[data[4 * i + 2]];
    base[4 * i + 3] = data[4 * i + 3] / 255;
  }
  const levels: MipLevel[] = [{ width, height, data: base }];
  let cur = levels[0];
  while (cur.width > 1 || cur.height > 1) {
    const w = Math.max(1, cur.width >> 1);
    const h = Math.max(1, cur.height >> 1);
    const out = new Float32Array(w * h * 4);
    for (let y = 0; y < h; y++) {
      const y0 = Math.min(cur.height - 1, 2 * y), y1 = Math.min(cur.height - 1, 2 * y + 1);
      for (let x = 0; x < w; x++) {
        const x0 = Math.min(cur.width - 1, 2 * x), x1 = Math.min(cur.width - 1, 2 * x + 1);
        for (let c = 0; c < 4; c++) {
          out[4 * (y * w + x) + c] = 0.25 * (
            cur.data[4 * (y0 * cur.width + x0) + c] + cur.data[4 * (y0 * cur.width + x1) + c] +
            cur.data[4 * (y1 * cur.width + x0) + c] + cur.data[4 * (y1 * cur.width + x1) + c]);
        }
      }
    }
    cur = { width: w, height: h, data: out };
    levels.push(cur);
  }
  return { levels };
}

function wrapIndex(i: number, n: number, mode: number): number {
  if (mode === WRAP_CLAMP) return i < 0 ? 0 : i >= n ? n - 1 : i;
  if (mode === WRAP_MIRROR) {
    const period = 2 * n;
    let k = i % period;
    if (k < 0) k += period;
    return k < n ? k : period - 1 - k;
  }
  let k = i % n;
  if (k < 0) k += n;
  return k;
}

function bilinear(level: MipLevel, u: number, v: number, wrapS: number, wrapT: number, weight: number, out: Float64Array): void {
  const { width: w, height: h, data } = level;
  const x = u * w - 0.5;
  const y = v * h - 0.5;
  const xf = Math.floor(x), yf = Math.floor(y);
  const fx = x - xf, fy = y - yf;
  const x0 = wrapIndex(xf, w, wrapS), x1 = wrapIndex(xf + 1, w, wrapS);
  const y0 = wrapIndex(yf, h, wrapT), y1 = wrapIndex(yf + 1, h, wrapT);
  const w00 = (1 - fx) * (1 - fy) * weight, w10 = fx * (1 - fy) * weight, w01 = (1 - fx) * fy * weight, w11 = fx * fy * weight;
  const i00 = 4 * (y0 * w + x0), i10 = 4 * (y0 * w + x1), i01 = 4 * (y1 * w + x0), i11 = 4 * (y1 * w + x1);
  for (let c = 0; c < 4; c++) out[c] += w00 * data[i00 + c] + w10 * data[i10 + c] + w01 * data[i01 + c] + w11 * data[i11 + c];
}

/** Trilinear sample at texture coordinate (u, v) and level of detail `lod` (log2 texels per atlas texel), into out[0..3]. */
export function sampleTrilinear(chain: MipChain, u: number, v: number, lod: number, wrapS: number, wrapT: number, out: Float64Array): void {
  out[0] = out[1] = out[2] = out[3] = 0;
  const top = chain.levels.length - 1;
  const l = lod <= 0 ? 0 : lod >= top ? top : lod;
  const l0 = Math.floor(l);
  const f = l - l0;
  bilinear(chain.levels[l0], u, v, wrapS, wrapT, 1 - f, out);
  if (f > 0 && l0 < top) bilinear(chain.levels[l0 + 1], u, v, wrapS, wrapT, f, out);
}
