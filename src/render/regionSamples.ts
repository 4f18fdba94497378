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

/** A region's texels under a hyperspectral detail: its label and the detail's atlasRect [u0, v0, du, dv] (0..1, v down the image). */
export interface DetailRect {
  label: number;
  rect: readonly [number, number, number, number];
}

/**
 * Per label 1..regionCount, an even sample (up to `perRegion`) of the region's texels inside the
 * atlas rectangle of its hyperspectral detail (the first detail named for that region), balanced
 * and clamped as regionSamples does. They are the same cloth as the detail: the renderer checks
 * that the fading curve reads them at the detail's own dose before it restores texel by texel.
 */
export function detailSamples(
  rgbaSrgb8: Uint8Array | Uint8ClampedArray,
  labels: Uint8Array,
  width: number,
  height: number,
  regionCount: number,
  rects: readonly DetailRect[],
  balance: ArrayLike<number>,
  perRegion = REGION_SAMPLE_TEXELS,
): (Float32Array | null)[] {
  const out: (Float32Array | null)[] = new Array(regionCount + 1).fill(null);
  const m = balance;
  for (const { label, rect } of rects) {
    if (!(label >= 1 && label <= regionCount) || out[label]) continue;
    const x0 = Math.max(0, Math.ceil(rect[0] * width - 0.5)), x1 = Math.min(width, Math.ceil((rect[0] + rect[2]) * width - 0.5));
    const y0 = Math.max(0, Math.ceil(rect[1] * height - 0.5)), y1 = Math.min(height, Math.ceil((rect[1] + rect[3]) * height - 0.5));
    let count = 0;
    for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) if (labels[y * width + x] === label && rgbaSrgb8[(y * width + x) * 4 + 3] !== 0) count++;
    if (count === 0) continue;
    const step = Math.max(1, Math.ceil(count / perRegion));
    const s = new Float32Array(3 * Math.ceil(count / step));
    let seen = 0, k = 0;
    for (let y = y0; y < y1; y++) {
      for (let x = x0; x < x1; x++) {
        const i = y * width + x;
        if (labels[i] !== label || rgbaSrgb8[i * 4 + 3] === 0 || seen++ % step !== 0) continue;
        const o = i * 4;
        const r = SRGB8_TO_LINEAR[rgbaSrgb8[o]], g = SRGB8_TO_LINEAR[rgbaSrgb8[o + 1]], b = SRGB8_TO_LINEAR[rgbaSrgb8[o + 2]];
        s[k++] = clamp01(m[0] * r + m[3] * g + m[6] * b);
        s[k++] = clamp01(m[1] * r + m[4] * g + m[7] * b);
        s[k++] = clamp01(m[2] * r + m[5] * g + m[8] * b);
      }
    }
    out[label] = s;
  }
  return out;
}

/** The detail rectangles of an object.json's hyperspectral entries that name a region and an atlasRect. */
export function detailRectsOf(manifest: { regions?: readonly { id: string }[]; hyperspectral?: readonly { region?: string; atlasRect?: readonly [number, number, number, number] }[] }): DetailRect[] {
  const regions = manifest.regions ?? [];
  const rects: DetailRect[] = [];
  for (const h of manifest.hyperspectral ?? []) {
    const i = h.region ? regions.findIndex((r) => r.id === h.region) : -1;
    if (i >= 0 && h.atlasRect) rects.push({ label: i + 1, rect: h.atlasRect });
  }
  return rects;
}
