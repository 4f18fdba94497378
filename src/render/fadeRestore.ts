// Per-texel restoration along the region's fading curve (issue 14): each scan texel's own share of
// the object's light dose is read off the curve by its chromaticity, and the texel moves by the
// change from its own share to that share at time t (its share times the object's dose ratio), as
// a per-channel ratio of the curve's colours. Chromaticity does not see shading (a texel in a fold
// has the colour of its neighbour in light, darker), so the weave and the folds keep their contrast;
// the ratio keeps them exactly. At t = today every texel is the scan itself.
// The CPU twin of shaders/colourTransfer.glsl's restoreAlongCurve; the renderer measures with it.
import { labCompand, SRGB_TO_XYZ_MATRIX, WHITE_D65_XYZ } from '../colour';
import type { LabStats } from './colourTransfer';

export interface CurveRestore {
  /** Curve shares (dose over the object's dose today), increasing from 0. */
  shares: ArrayLike<number>;
  /** Linear albedo at each share, 3 per sample. */
  rgb: ArrayLike<number>;
  /** Per-channel factors taking a scan texel onto the curve's chromaticity (curveCalibration). */
  calibration: ArrayLike<number>;
  /** The object's dose at t over its dose today (0: as made, 1: today). */
  doseRatio: number;
}

/** Below this channel sum a texel is black: its chromaticity says nothing and it keeps the region's mean share. */
const DARK_SUM = 1e-4;
const MIN_CURVE = 1e-4;

/**
 * The calibration factors, per channel: the curve's nearest point to the scan region's mean colour
 * (by chromaticity) over that mean. They take out only what puts the scan's mean off the curve (what
 * the scan's capture and the HSI detail disagree on); where the mean sits along the curve, how faded
 * the scanned region is on the whole, stays the scan's own. (Pinning the mean to the HSI detail's own
 * mean share instead assumes the patch saw the light the whole garment saw; on the kimono it did not.)
 */
export function curveCalibration(curve: { shares: ArrayLike<number>; rgb: ArrayLike<number> }, scanMeanLinear: ArrayLike<number>): [number, number, number] {
  const share = shareOfTexel({ shares: curve.shares, rgb: curve.rgb, calibration: [1, 1, 1], doseRatio: 1 }, scanMeanLinear, 1);
  const c = curveAtShare(curve, share, [0, 0, 0]);
  return [0, 1, 2].map((i) => (scanMeanLinear[i] > MIN_CURVE && c[i] > MIN_CURVE ? c[i] / scanMeanLinear[i] : 1)) as [number, number, number];
}

/** Linear interpolation of the curve's colour at a share (clamped to its ends), written into out. */
export function curveAtShare(curve: { shares: ArrayLike<number>; rgb: ArrayLike<number> }, share: number, out: [number, number, number]): [number, number, number] {
  const { shares, rgb } = curve;
  const n = shares.length;
  let i = 0;
  while (i < n - 2 && share > shares[i + 1]) i++;
  const span = shares[i + 1] - shares[i];
  const f = Math.min(1, Math.max(0, span > 0 ? (share - shares[i]) / span : 0));
  for (let c = 0; c < 3; c++) out[c] = rgb[i * 3 + c] * (1 - f) + rgb[(i + 1) * 3 + c] * f;
  return out;
}

/**
 * The share of the object's dose the curve puts a texel at (linear colour in the scan's space):
 * the nearest point of the curve's chromaticity polyline to the calibrated texel's chromaticity.
 */
export function shareOfTexel(r: CurveRestore, x: ArrayLike<number>, fallbackShare: number): number {
  const w = r.calibration;
  const y0 = x[0] * w[0], y1 = x[1] * w[1], y2 = x[2] * w[2];
  const sum = y0 + y1 + y2;
  if (!(sum > DARK_SUM)) return fallbackShare;
  const p0 = y0 / sum, p1 = y1 / sum;
  const { shares, rgb } = r;
  const n = shares.length;
  let best = Infinity;
  let bestShare = fallbackShare;
  let a0 = 0, a1 = 0;
  for (let i = 0; i < n; i++) {
    const s = rgb[i * 3] + rgb[i * 3 + 1] + rgb[i * 3 + 2];
    const b0 = rgb[i * 3] / s, b1 = rgb[i * 3 + 1] / s;
    if (i > 0) {
      // The segment from the previous sample's chromaticity (a) to this one's (b), in (r, g): b = 1 - r - g adds nothing.
      const d0 = b0 - a0, d1 = b1 - a1;
      const len2 = d0 * d0 + d1 * d1;
      const f = len2 > 0 ? Math.min(1, Math.max(0, ((p0 - a0) * d0 + (p1 - a1) * d1) / len2)) : 0;
      const e0 = a0 + f * d0 - p0, e1 = a1 + f * d1 - p1;
      const dist = e0 * e0 + e1 * e1;
      if (dist < best) {
        best = dist;
        bestShare = shares[i - 1] + f * (shares[i] - shares[i - 1]);
      }
    }
    a0 = b0;
    a1 = b1;
  }
  return bestShare;
}

/** One texel (linear, in the scan's relit space) at the curve restore's time; out may alias x. */
export function restoreTexel(r: CurveRestore, x: ArrayLike<number>, fallbackShare: number, out: [number, number, number] = [0, 0, 0]): [number, number, number] {
  const share = shareOfTexel(r, x, fallbackShare);
  const from = curveAtShare(r, share, [0, 0, 0]);
  const to = curveAtShare(r, share * r.doseRatio, [0, 0, 0]);
  const x0 = x[0], x1 = x[1], x2 = x[2];
  out[0] = (x0 * to[0]) / Math.max(from[0], MIN_CURVE);
  out[1] = (x1 * to[1]) / Math.max(from[1], MIN_CURVE);
  out[2] = (x2 * to[2]) / Math.max(from[2], MIN_CURVE);
  return out;
}

const M = SRGB_TO_XYZ_MATRIX;
const WX = WHITE_D65_XYZ[0] / 100, WY = WHITE_D65_XYZ[1] / 100, WZ = WHITE_D65_XYZ[2] / 100;

/**
 * CIELAB statistics of a region sample (linear RGB, 3 floats a texel, already in the scan's relit
 * space) restored along the curve: what the shader shows of the region, before its gamut mapping.
 */
export function restoredSampleStats(r: CurveRestore, sample: ArrayLike<number>, fallbackShare: number): LabStats & { count: number } {
  const n = Math.floor(sample.length / 3);
  const s = new Float64Array(6);
  const x: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    x[0] = sample[i * 3]; x[1] = sample[i * 3 + 1]; x[2] = sample[i * 3 + 2];
    restoreTexel(r, x, fallbackShare, x);
    const fx = labCompand((M[0] * x[0] + M[1] * x[1] + M[2] * x[2]) / WX);
    const fy = labCompand((M[3] * x[0] + M[4] * x[1] + M[5] * x[2]) / WY);
    const fz = labCompand((M[6] * x[0] + M[7] * x[1] + M[8] * x[2]) / WZ);
    const L = 116 * fy - 16, A = 500 * (fx - fy), B = 200 * (fy - fz);
    s[0] += L; s[1] += A; s[2] += B; s[3] += L * L; s[4] += A * A; s[5] += B * B;
  }
  const meanLab: [number, number, number] = [0, 0, 0];
  const sdLab: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 3; c++) {
    meanLab[c] = n ? s[c] / n : 0;
    sdLab[c] = n ? Math.sqrt(Math.max(0, s[3 + c] / n - meanLab[c] * meanLab[c])) : 0;
  }
  return { count: n, meanLab, sdLab };
}
