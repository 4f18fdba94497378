// Issue 14: the CIELAB statistics of an image region after a linear-RGB 3x3 (its relighting
// through the region's spectra for a light), measured on an even sample of the region's texels
// kept at load: a light change (a kelvin slider) re-measures a few thousand texels, not the map.
// The keep-pattern mockup variant takes its target statistics this way (a mockup map relit from
// its capture light to the key light).
import { labCompand, SRGB_TO_XYZ_MATRIX, srgbToLinear, WHITE_D65_XYZ } from '../colour';
import type { LabStats } from './colourTransfer';

/** Texels kept per region: the mean's sampling error is well under 0.1 CIELAB unit for a textile's spread. */
export const REGION_SAMPLE_TEXELS = 8192;

const SRGB8_TO_LINEAR = new Float64Array(256);
for (let i = 0; i < 256; i++) SRGB8_TO_LINEAR[i] = srgbToLinear(i / 255);

/**
 * For each label 1..regionCount, up to `perRegion` texels taken evenly through the image (every
 * k-th texel of that label in raster order), white-balanced by `balance` (column-major, as
 * three.js's Matrix3.elements) and clamped to 0..1 as the balanced statistics are: linear RGB,
 * 3 floats a texel. Index 0 and labels without texels: null. Texels with alpha 0 are skipped.
 */
export function regionSamples(
  rgbaSrgb8: Uint8Array | Uint8ClampedArray,
  labels: Uint8Array,
  regionCount: number,
  balance: ArrayLike<number>,
  perRegion = REGION_SAMPLE_TEXELS,
): (Float32Array | null)[] {
  const counts = new Float64Array(regionCount + 1);
  for (let i = 0; i < labels.length; i++) {
    const l = labels[i];
    if (l >= 1 && l <= regionCount && rgbaSrgb8[i * 4 + 3] !== 0) counts[l]++;
  }
  const step = Array.from(counts, (c) => Math.max(1, Math.ceil(c / perRegion)));
  const out: (Float32Array | null)[] = Array.from(counts, (c, l) => (l === 0 || c === 0 ? null : new Float32Array(3 * Math.ceil(c / step[l]))));
  const seen = new Float64Array(regionCount + 1);
  const kept = new Uint32Array(regionCount + 1);
  const m = balance;
  for (let i = 0; i < labels.length; i++) {
    const l = labels[i];
    if (l < 1 || l > regionCount || rgbaSrgb8[i * 4 + 3] === 0) continue;
    if (seen[l]++ % step[l] !== 0) continue;
    const o = i * 4;
    const r = SRGB8_TO_LINEAR[rgbaSrgb8[o]], g = SRGB8_TO_LINEAR[rgbaSrgb8[o + 1]], b = SRGB8_TO_LINEAR[rgbaSrgb8[o + 2]];
    const s = out[l]!;
    const k = kept[l]++ * 3;
    s[k] = clamp01(m[0] * r + m[3] * g + m[6] * b);
    s[k + 1] = clamp01(m[1] * r + m[4] * g + m[7] * b);
    s[k + 2] = clamp01(m[2] * r + m[5] * g + m[8] * b);
  }
  return out;
}

function clamp01(v: number): number {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

const M = SRGB_TO_XYZ_MATRIX;
const WX = WHITE_D65_XYZ[0] / 100, WY = WHITE_D65_XYZ[1] / 100, WZ = WHITE_D65_XYZ[2] / 100;

/** CIELAB (D65) mean and population standard deviation of the sample after the row-major 3x3 `rowMajor` (not clamped, as the shader's relit albedo is not). */
export function relitLabStats(sample: Float32Array, rowMajor: ArrayLike<number>): LabStats {
  const n = sample.length / 3;
  const sum = [0, 0, 0], sq = [0, 0, 0];
  const a = rowMajor;
  for (let k = 0; k < sample.length; k += 3) {
    const r0 = sample[k], g0 = sample[k + 1], b0 = sample[k + 2];
    const r = a[0] * r0 + a[1] * g0 + a[2] * b0, g = a[3] * r0 + a[4] * g0 + a[5] * b0, b = a[6] * r0 + a[7] * g0 + a[8] * b0;
    const fx = labCompand((M[0] * r + M[1] * g + M[2] * b) / WX);
    const fy = labCompand((M[3] * r + M[4] * g + M[5] * b) / WY);
    const fz = labCompand((M[6] * r + M[7] * g + M[8] * b) / WZ);
    const L = 116 * fy - 16, A = 500 * (fx - fy), B = 200 * (fy - fz);
    sum[0] += L; sum[1] += A; sum[2] += B;
    sq[0] += L * L; sq[1] += A * A; sq[2] += B * B;
  }
  const meanLab: [number, number, number] = [0, 0, 0], sdLab: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    meanLab[c] = n > 0 ? sum[c] / n : 0;
    sdLab[c] = n > 0 ? Math.sqrt(Math.max(0, sq[c] / n - meanLab[c] * meanLab[c])) : 0;
  }
  return { meanLab, sdLab };
}
