// Per-texel restoration along the region's fading curve (issue 14): each scan texel's own share of
// the object's light dose is read off the curve by its chromaticity, and the texel moves by the
// change from its own share to that share at time t (its share times the object's dose ratio), as
// a per-channel ratio of the curve's colours. Chromaticity does not see shading (a texel in a fold
// has the colour of its neighbour in light, darker), so the weave and the folds keep their contrast;
// the ratio keeps them exactly. At t = today every texel is the scan itself.
// The CPU twin of shaders/colourTransfer.glsl's restoreAlongCurve; the renderer measures with it.
import type { LabStats } from './colourTransfer';
import { relitLabStats } from './regionSamples';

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
  const sum = scanMeanLinear[0] + scanMeanLinear[1] + scanMeanLinear[2];
  const share = sum > DARK_SUM ? projectedShare(curve, scanMeanLinear[0] / sum, scanMeanLinear[1] / sum) : 1;
  const c = curveAtShare(curve, share, [0, 0, 0]);
  return [0, 1, 2].map((i) => (scanMeanLinear[i] > MIN_CURVE && c[i] > MIN_CURVE ? c[i] / scanMeanLinear[i] : 1)) as [number, number, number];
}

/**
 * How far the scan may disagree with the model on how faded the region is on the whole: the scan's
 * mean read off the curve (its projected share) against the detail's mean share, as a factor.
 */
export const CURVE_AGREEMENT_FACTOR = 4;

/**
 * How far the scan's texels under the hyperspectral detail may read, on average, from the detail's
 * own mean share, as a factor: they are the same cloth, so a reading off by more says the curve's
 * path does not describe the scan's colours.
 */
export const DETAIL_AGREEMENT_FACTOR = 1.3;

/**
 * Whether the scan lies on the model's curve well enough to read each texel's dose off it: its mean,
 * projected onto the curve, within CURVE_AGREEMENT_FACTOR of the detail's mean share, and, where the
 * scan's texels under the detail are known (`detailScanMean`: their mean in the same space), their
 * mean read off the calibrated curve within DETAIL_AGREEMENT_FACTOR of the detail's mean share. The
 * second check sees what the first cannot: on the demo objects (a world richer than the app's model,
 * tools/demo/richWorld.ts) the scan's mean sits on the curve, but the texels under the detail read
 * 0.65 / 0.85 where the detail says 0.42 / 0.44, and restoring texel by texel was worse than the
 * mean change (kimono 4.40 against 1.81 CIEDE2000 as made; tests/unit/render/fadeRestore.test.ts). Where it is not
 * (the scan's mean beyond the curve's unfaded end while the model says the region has faded: the
 * model fades the colour along another path than the object did), the renderer moves the region by
 * the model's mean change instead. On the rich world's dress (tests/unit/render/fadeRestoreRich.test.ts)
 * reading texels off such a curve was worse than the mean change (3.42 against 2.80 CIEDE2000).
 */
export function scanAgreesWithCurve(
  curve: { shares: ArrayLike<number>; rgb: ArrayLike<number>; meanShare: number },
  scanMeanLinear: ArrayLike<number>,
  detailScanMean: ArrayLike<number> | null = null,
): boolean {
  const sum = scanMeanLinear[0] + scanMeanLinear[1] + scanMeanLinear[2];
  if (!(sum > DARK_SUM) || !(curve.meanShare > 0)) return false;
  const share = projectedShare(curve, scanMeanLinear[0] / sum, scanMeanLinear[1] / sum);
  // A texel moves by the per-channel ratio of two points of the curve, which means nothing where a
  // channel of the curve is at or below 0 (a colour outside the display's gamut: the rich world's
  // Kubelka-Munk turquoise, whose red the curve takes through 0 near the scan's share).
  const at = curveAtShare(curve, share, [0, 0, 0]);
  if (!(Math.min(at[0], at[1], at[2]) > MIN_CURVE)) return false;
  if (!(share >= curve.meanShare / CURVE_AGREEMENT_FACTOR && share <= curve.meanShare * CURVE_AGREEMENT_FACTOR)) return false;
  if (!detailScanMean) return true;
  const underDetail = detailShare(curve, scanMeanLinear, detailScanMean);
  return underDetail >= curve.meanShare / DETAIL_AGREEMENT_FACTOR && underDetail <= curve.meanShare * DETAIL_AGREEMENT_FACTOR;
}

/** The share the calibrated curve reads for the scan's texels under the detail (their mean colour). */
export function detailShare(curve: { shares: ArrayLike<number>; rgb: ArrayLike<number> }, scanMeanLinear: ArrayLike<number>, detailScanMean: ArrayLike<number>): number {
  const w = curveCalibration(curve, scanMeanLinear);
  const y0 = detailScanMean[0] * w[0], y1 = detailScanMean[1] * w[1], y2 = detailScanMean[2] * w[2];
  const sum = y0 + y1 + y2;
  return sum > DARK_SUM ? projectedShare(curve, y0 / sum, y1 / sum) : NaN;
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
 * The share at chromaticity (p0, p1): the nearest point of the curve's chromaticity polyline, its
 * share interpolated along the segment it falls on. The share table is made of these.
 */
export function projectedShare(curve: { shares: ArrayLike<number>; rgb: ArrayLike<number> }, p0: number, p1: number): number {
  const { shares, rgb } = curve;
  const n = shares.length;
  let best = Infinity;
  let bestShare = shares[0];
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

/** Cells a side of the share table: the texel's chromaticity -> its share, read bilinearly. */
export const SHARE_TABLE_SIZE = 64;

/**
 * The curve's projection tabulated over a square of chromaticity around it (the curve's extent and
 * as much again on every side): the shader reads a texel's share with four texel fetches instead of
 * projecting onto 15 segments (SwiftShader: the projection cost more than the rest of the fragment).
 * Cell (i, j) holds the share at chromaticity origin + ((i, j) + 0.5) extent / size; a chromaticity
 * outside the square reads its border.
 */
export interface ShareTable {
  size: number;
  /** Chromaticity (r, g) of the square's corner, and its side. */
  origin: [number, number];
  extent: number;
  /** shares[j * size + i]: i along r, j along g. */
  shares: Float32Array;
}

const tables = new WeakMap<object, ShareTable>();

/** The share table of a curve (made once per colour array). */
export function shareTableOf(curve: { shares: ArrayLike<number>; rgb: ArrayLike<number> }, size = SHARE_TABLE_SIZE): ShareTable {
  const key = curve.rgb as unknown as object;
  const hit = tables.get(key);
  if (hit && hit.size === size) return hit;
  const n = curve.shares.length;
  let r0 = Infinity, r1 = -Infinity, g0 = Infinity, g1 = -Infinity;
  for (let i = 0; i < n; i++) {
    const s = curve.rgb[i * 3] + curve.rgb[i * 3 + 1] + curve.rgb[i * 3 + 2];
    const r = curve.rgb[i * 3] / s, g = curve.rgb[i * 3 + 1] / s;
    r0 = Math.min(r0, r); r1 = Math.max(r1, r);
    g0 = Math.min(g0, g); g1 = Math.max(g1, g);
  }
  const extent = 3 * Math.max(r1 - r0, g1 - g0, 0.02);
  const origin: [number, number] = [(r0 + r1) / 2 - extent / 2, (g0 + g1) / 2 - extent / 2];
  const shares = new Float32Array(size * size);
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) shares[j * size + i] = projectedShare(curve, origin[0] + ((i + 0.5) * extent) / size, origin[1] + ((j + 0.5) * extent) / size);
  }
  const table = { size, origin, extent, shares };
  tables.set(key, table);
  return table;
}

/** Bilinear read of the table at chromaticity (p0, p1), clamped to its border cells (as the shader reads it). */
export function sampleShareTable(t: ShareTable, p0: number, p1: number): number {
  const { size, shares } = t;
  const x = Math.min(size - 1, Math.max(0, ((p0 - t.origin[0]) / t.extent) * size - 0.5));
  const y = Math.min(size - 1, Math.max(0, ((p1 - t.origin[1]) / t.extent) * size - 0.5));
  const i = Math.min(size - 2, Math.floor(x)), j = Math.min(size - 2, Math.floor(y));
  const fx = x - i, fy = y - j;
  const a = shares[j * size + i], b = shares[j * size + i + 1], c = shares[(j + 1) * size + i], d = shares[(j + 1) * size + i + 1];
  return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
}

/**
 * The share of the object's dose the curve puts a texel at (linear colour in the scan's space):
 * the calibrated texel's chromaticity read off the curve's share table (its nearest point on the
 * curve's chromaticity polyline, tabulated).
 */
export function shareOfTexel(r: CurveRestore, x: ArrayLike<number>, fallbackShare: number): number {
  const w = r.calibration;
  const y0 = x[0] * w[0], y1 = x[1] * w[1], y2 = x[2] * w[2];
  const sum = y0 + y1 + y2;
  if (!(sum > DARK_SUM)) return fallbackShare;
  return sampleShareTable(shareTableOf(r), y0 / sum, y1 / sum);
}

// The curve's colours at a texel's two shares (restoreTexel runs once per texel of a sample).
const FROM: [number, number, number] = [0, 0, 0];
const TO: [number, number, number] = [0, 0, 0];

/** One texel (linear, in the scan's relit space) at the curve restore's time; out may alias x. */
export function restoreTexel(r: CurveRestore, x: ArrayLike<number>, fallbackShare: number, out: [number, number, number] = [0, 0, 0]): [number, number, number] {
  const share = shareOfTexel(r, x, fallbackShare);
  const from = curveAtShare(r, share, FROM);
  const to = curveAtShare(r, share * r.doseRatio, TO);
  const x0 = x[0], x1 = x[1], x2 = x[2];
  out[0] = (x0 * to[0]) / Math.max(from[0], MIN_CURVE);
  out[1] = (x1 * to[1]) / Math.max(from[1], MIN_CURVE);
  out[2] = (x2 * to[2]) / Math.max(from[2], MIN_CURVE);
  return out;
}

/**
 * CIELAB statistics of a region sample (linear RGB, 3 floats a texel, already in the scan's relit
 * space) restored along the curve: what the shader shows of the region, before its gamut mapping.
 */
export function restoredSampleStats(r: CurveRestore, sample: ArrayLike<number>, fallbackShare: number): LabStats & { count: number } {
  const n = Math.floor(sample.length / 3);
  const restored = new Float32Array(n * 3);
  const x: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    x[0] = sample[i * 3]; x[1] = sample[i * 3 + 1]; x[2] = sample[i * 3 + 2];
    restored.set(restoreTexel(r, x, fallbackShare, x), i * 3);
  }
  return { count: n, ...relitLabStats(restored, IDENTITY3) };
}

const IDENTITY3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
