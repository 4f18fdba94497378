// Colour-statistics transfer (Reinhard et al. 2001, in CIELAB D65): per region, mean and standard
// deviation of the region in today's atlas (source) and of the target (mockup, remixed HSI or a
// reference photo's region); each texel moves as target_mean + (x - source_mean) * target_sd / source_sd.
// The shader does the per-texel move (shaders/colourTransfer.glsl); this file measures the statistics.
import { labCompand, SRGB_TO_XYZ_MATRIX, srgbToLinear, WHITE_D65_XYZ } from '../colour';

export interface LabStats {
  meanLab: readonly [number, number, number] | Float64Array;
  sdLab: readonly [number, number, number] | Float64Array;
}

/**
 * The scan's region moved by a modelled change: the mean by (at − today) and the spread by the
 * ratio at / today, per CIELAB channel. At t = today the target is the scan itself, so a model's
 * own error at today never shows; only its change does.
 */
export function relativeTarget(scan: LabStats, today: LabStats, at: LabStats): { meanLab: [number, number, number]; sdLab: [number, number, number] } {
  const meanLab: [number, number, number] = [0, 0, 0];
  const sdLab: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    meanLab[c] = scan.meanLab[c] + (at.meanLab[c] - today.meanLab[c]);
    sdLab[c] = today.sdLab[c] > 1e-6 ? scan.sdLab[c] * (at.sdLab[c] / today.sdLab[c]) : scan.sdLab[c];
  }
  return { meanLab, sdLab };
}

export interface RegionLabStats {
  count: number;
  meanLab: [number, number, number];
  sdLab: [number, number, number];
}

// 8-bit sRGB → linear, once: the per-texel loop then only multiplies and takes cube roots.
const SRGB8_TO_LINEAR = new Float64Array(256);
for (let i = 0; i < 256; i++) SRGB8_TO_LINEAR[i] = srgbToLinear(i / 255);

const M = SRGB_TO_XYZ_MATRIX;
// The matrix is on the Y = 1 scale and the white on Y = 100: divide the white by 100 once.
const WX = WHITE_D65_XYZ[0] / 100, WY = WHITE_D65_XYZ[1] / 100, WZ = WHITE_D65_XYZ[2] / 100;

/**
 * One pass over an RGBA sRGB 8-bit image and its label ids (one byte per texel, same layout): the
 * CIELAB mean and standard deviation (population) of every label 0..regionCount. Texels with
 * alpha 0 (outside the charts) and labels above regionCount are skipped. stats[label] answers.
 */
export function regionLabStats(
  rgbaSrgb8: Uint8Array | Uint8ClampedArray,
  labels: Uint8Array | Uint8ClampedArray,
  regionCount: number,
): RegionLabStats[] {
  return regionLabStatsPair(rgbaSrgb8, labels, regionCount).captured;
}

/**
 * The statistics of the image as captured and, in the same pass, after a linear-RGB 3x3 matrix
 * (column-major, as three.js's Matrix3.elements: a white balance), clamped to 0..1 as the balanced
 * texel is. Without a matrix, or with the identity, `balanced` is a copy of `captured`. One pass
 * decodes each texel once and never builds the balanced image: at load this measured 3.9 s of
 * a 9 s reload of a 2048² demo object in SwiftShader (two passes and an 8-bit re-encode).
 * Labels below `firstLabel` are not measured (count 0): the loader passes 1, since nothing reads
 * the statistics of label 0 (outside every region, 40 % of the demo atlases' texels).
 */
export function regionLabStatsPair(
  rgbaSrgb8: Uint8Array | Uint8ClampedArray,
  labels: Uint8Array | Uint8ClampedArray,
  regionCount: number,
  balance?: ArrayLike<number>,
  firstLabel = 0,
): { captured: RegionLabStats[]; balanced: RegionLabStats[] } {
  const texels = labels.length;
  if (rgbaSrgb8.length !== texels * 4) {
    throw new RangeError(`regionLabStats: ${rgbaSrgb8.length} RGBA bytes for ${texels} labels (need 4 per label)`);
  }
  const n = regionCount + 1;
  const identity = !balance || isIdentity(balance);
  const acc = new Float64Array(n * 7); // count, sum L a b, sum of squares L a b
  const accB = identity ? acc : new Float64Array(n * 7);
  const m = balance ?? IDENTITY;
  for (let i = 0; i < texels; i++) {
    const label = labels[i];
    const o = i * 4;
    if (label > regionCount || label < firstLabel || rgbaSrgb8[o + 3] === 0) continue;
    const r = SRGB8_TO_LINEAR[rgbaSrgb8[o]], g = SRGB8_TO_LINEAR[rgbaSrgb8[o + 1]], b = SRGB8_TO_LINEAR[rgbaSrgb8[o + 2]];
    accumulateLab(acc, label * 7, r, g, b);
    if (!identity) {
      const rb = clamp01(m[0] * r + m[3] * g + m[6] * b);
      const gb = clamp01(m[1] * r + m[4] * g + m[7] * b);
      const bb = clamp01(m[2] * r + m[5] * g + m[8] * b);
      accumulateLab(accB, label * 7, rb, gb, bb);
    }
  }
  const captured = finishStats(acc, n);
  return { captured, balanced: identity ? finishStats(acc, n) : finishStats(accB, n) };
}

const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

function isIdentity(m: ArrayLike<number>): boolean {
  for (let i = 0; i < 9; i++) if (m[i] !== IDENTITY[i]) return false;
  return true;
}

function clamp01(v: number): number {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

function accumulateLab(acc: Float64Array, s: number, r: number, g: number, b: number): void {
  const fx = labCompand((M[0] * r + M[1] * g + M[2] * b) / WX);
  const fy = labCompand((M[3] * r + M[4] * g + M[5] * b) / WY);
  const fz = labCompand((M[6] * r + M[7] * g + M[8] * b) / WZ);
  const L = 116 * fy - 16, A = 500 * (fx - fy), B = 200 * (fy - fz);
  acc[s]++;
  acc[s + 1] += L; acc[s + 2] += A; acc[s + 3] += B;
  acc[s + 4] += L * L; acc[s + 5] += A * A; acc[s + 6] += B * B;
}

function finishStats(acc: Float64Array, n: number): RegionLabStats[] {
  const out: RegionLabStats[] = [];
  for (let k = 0; k < n; k++) {
    const c = acc[k * 7];
    const mean: [number, number, number] = [0, 0, 0];
    const sd: [number, number, number] = [0, 0, 0];
    if (c > 0) {
      for (let ch = 0; ch < 3; ch++) {
        mean[ch] = acc[k * 7 + 1 + ch] / c;
        sd[ch] = Math.sqrt(Math.max(0, acc[k * 7 + 4 + ch] / c - mean[ch] * mean[ch]));
      }
    }
    out.push({ count: c, meanLab: mean, sdLab: sd });
  }
  return out;
}

/** Smallest source spread divided by: a flat source region moves by its mean only. Same as the shader. */
export const MIN_SOURCE_SD = 1e-3;

/** One CIELAB colour moved from the source statistics to the target's, written into out. */
export function transferLab(
  lab: ArrayLike<number>,
  src: LabStats,
  dst: LabStats,
  out: [number, number, number] = [0, 0, 0],
): [number, number, number] {
  for (let c = 0; c < 3; c++) {
    out[c] = dst.meanLab[c] + ((lab[c] - src.meanLab[c]) * dst.sdLab[c]) / Math.max(src.sdLab[c], MIN_SOURCE_SD);
  }
  return out;
}
