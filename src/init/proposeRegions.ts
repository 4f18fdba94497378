// Region proposals for a fresh object: the atlas's covered texels clustered in CIELAB by seeded
// k-means (k-means++ start), each cluster turned into one HSV box (the format's rule, paper eq. 1)
// from its texels' 2nd..98th percentiles. None is fugitive until a curator says so.
import { srgb8ToLab, rgbToHsvInto } from '../colour';
import { seededRandom } from '../spectral';
import type { RegionSpec } from '../dataset';

export const MAX_SAMPLES = 20000;
export const MAX_K = 8;
/** A cluster this tight (mean CIELAB distance to its centre, ΔE*ab) reads as one colour. */
export const TIGHT_DELTA_E = 5;
/** Stop adding clusters when one more lowers the mean distance by less than this share. */
export const MIN_GAIN = 0.15;
/** Clusters holding less of the atlas than this are not proposed (noise, seams). */
export const MIN_SHARE = 0.005;

export interface Cluster {
  id: string;
  share: number;
  meanSrgb8: [number, number, number];
  lab: [number, number, number];
  meanDeltaE: number;
  rule: { h: [number, number]; s: [number, number]; v: [number, number] };
}

export interface Proposal {
  k: number;
  /** Mean distance to the centre for k = 1..tried. */
  meanDeltaEByK: number[];
  clusters: Cluster[];
  regions: RegionSpec[];
}

function kmeans(lab: Float64Array, n: number, k: number, seed: number): { centres: Float64Array; assign: Uint8Array; meanDist: number } {
  const rand = seededRandom(seed);
  const centres = new Float64Array(3 * k);
  const d2 = new Float64Array(n).fill(Infinity);
  let first = Math.floor(rand() * n);
  for (let c = 0; c < k; c++) {
    centres.set(lab.subarray(3 * first, 3 * first + 3), 3 * c);
    let total = 0;
    for (let i = 0; i < n; i++) {
      const dx = lab[3 * i] - centres[3 * c], dy = lab[3 * i + 1] - centres[3 * c + 1], dz = lab[3 * i + 2] - centres[3 * c + 2];
      const d = dx * dx + dy * dy + dz * dz;
      if (d < d2[i]) d2[i] = d;
      total += d2[i];
    }
    // k-means++: the next centre drawn with probability proportional to the squared distance
    let r = rand() * total;
    first = n - 1;
    for (let i = 0; i < n; i++) { r -= d2[i]; if (r <= 0) { first = i; break; } }
  }
  const assign = new Uint8Array(n);
  const sums = new Float64Array(4 * k);
  let meanDist = 0;
  for (let iter = 0; iter < 50; iter++) {
    let moved = 0;
    meanDist = 0;
    for (let i = 0; i < n; i++) {
      let best = 0, bestD = Infinity;
      for (let c = 0; c < k; c++) {
        const dx = lab[3 * i] - centres[3 * c], dy = lab[3 * i + 1] - centres[3 * c + 1], dz = lab[3 * i + 2] - centres[3 * c + 2];
        const d = dx * dx + dy * dy + dz * dz;
        if (d < bestD) { bestD = d; best = c; }
      }
      if (assign[i] !== best) moved++;
      assign[i] = best;
      meanDist += Math.sqrt(bestD);
    }
    meanDist /= n;
    sums.fill(0);
    for (let i = 0; i < n; i++) {
      const c = assign[i];
      sums[4 * c] += lab[3 * i]; sums[4 * c + 1] += lab[3 * i + 1]; sums[4 * c + 2] += lab[3 * i + 2]; sums[4 * c + 3]++;
    }
    for (let c = 0; c < k; c++) if (sums[4 * c + 3]) for (let j = 0; j < 3; j++) centres[3 * c + j] = sums[4 * c + j] / sums[4 * c + 3];
    if (iter > 0 && moved === 0) break;
  }
  return { centres, assign, meanDist };
}

function percentile(sorted: Float64Array, p: number): number {
  if (sorted.length === 0) return 0;
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.round(p * (sorted.length - 1))))];
}

// Bounds are rounded outward to 3 decimals, so the texels a box was measured on stay inside it.
const down3 = (x: number): number => Math.max(0, Math.floor(x * 1000 - 1e-9) / 1000);
const up3 = (x: number, max = 1): number => Math.min(max, Math.ceil(x * 1000 + 1e-9) / 1000);

/**
 * Clusters the covered texels of `rgba`. k is the smallest of 1..8 whose clusters are tight (mean
 * ΔE*ab to the centre <= 5) or after which one more cluster gains less than 15 % (the elbow).
 */
export function proposeRegions(rgba: Uint8Array, coverage: Uint8Array, seed = 1, fugitive: ReadonlySet<string> = new Set()): Proposal {
  let covered = 0;
  for (let i = 0; i < coverage.length; i++) if (coverage[i]) covered++;
  const stride = Math.max(1, Math.ceil(covered / MAX_SAMPLES));
  const n = Math.ceil(covered / stride);
  const lab = new Float64Array(3 * n);
  const hsv = new Float64Array(3 * n);
  const rgb8 = new Float64Array(3 * n);
  const rgb = [0, 0, 0];
  let s = 0, seen = 0;
  for (let i = 0; i < coverage.length && s < n; i++) {
    if (!coverage[i]) continue;
    if (seen++ % stride !== 0) continue;
    rgb[0] = rgba[4 * i]; rgb[1] = rgba[4 * i + 1]; rgb[2] = rgba[4 * i + 2];
    const L = srgb8ToLab(rgb as [number, number, number]);
    lab[3 * s] = L[0]; lab[3 * s + 1] = L[1]; lab[3 * s + 2] = L[2];
    rgb8.set(rgb, 3 * s);
    rgbToHsvInto(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, hsv, 3 * s);
    s++;
  }
  const used = s;
  const meanDeltaEByK: number[] = [];
  let chosen = kmeans(lab, used, 1, seed);
  meanDeltaEByK.push(chosen.meanDist);
  let k = 1;
  while (k < MAX_K && chosen.meanDist > TIGHT_DELTA_E && used > k + 1) {
    const next = kmeans(lab, used, k + 1, seed);
    meanDeltaEByK.push(next.meanDist);
    if (next.meanDist > chosen.meanDist * (1 - MIN_GAIN)) break;
    chosen = next;
    k++;
  }
  const clusters: Cluster[] = [];
  for (let c = 0; c < k; c++) {
    const members: number[] = [];
    for (let i = 0; i < used; i++) if (chosen.assign[i] === c) members.push(i);
    const share = members.length / Math.max(1, used);
    if (share < MIN_SHARE) continue;
    const m = members.length;
    const S = new Float64Array(m), V = new Float64Array(m);
    let sx = 0, sy = 0, dist = 0;
    const mean = [0, 0, 0];
    for (let j = 0; j < m; j++) {
      const i = members[j];
      S[j] = hsv[3 * i + 1]; V[j] = hsv[3 * i + 2];
      const hr = (hsv[3 * i] * Math.PI) / 180;
      // hue weighted by saturation: greys carry no hue
      sx += S[j] * Math.cos(hr); sy += S[j] * Math.sin(hr);
      for (let q = 0; q < 3; q++) mean[q] += rgb8[3 * i + q] / m;
      dist += Math.hypot(lab[3 * i] - chosen.centres[3 * c], lab[3 * i + 1] - chosen.centres[3 * c + 1], lab[3 * i + 2] - chosen.centres[3 * c + 2]) / m;
    }
    S.sort(); V.sort();
    const meanHue = ((Math.atan2(sy, sx) * 180) / Math.PI + 360) % 360;
    const offsets = new Float64Array(m);
    for (let j = 0; j < m; j++) {
      let d = hsv[3 * members[j]] - meanHue;
      d = ((d + 540) % 360) - 180;
      offsets[j] = d;
    }
    offsets.sort();
    const sLo = percentile(S, 0.02), sHi = percentile(S, 0.98);
    let h: [number, number];
    const lo = percentile(offsets, 0.02), hi = percentile(offsets, 0.98);
    if (percentile(S, 0.5) < 0.1 || hi - lo >= 350) h = [0, 360];
    else h = [down3((meanHue + lo + 360) % 360), up3((meanHue + hi + 360) % 360, 360)];
    const id = `c${clusters.length + 1}`;
    clusters.push({
      id, share,
      meanSrgb8: [Math.round(mean[0]), Math.round(mean[1]), Math.round(mean[2])],
      lab: [chosen.centres[3 * c], chosen.centres[3 * c + 1], chosen.centres[3 * c + 2]],
      meanDeltaE: dist,
      rule: { h, s: [down3(sLo), up3(sHi)], v: [down3(percentile(V, 0.02)), up3(percentile(V, 0.98))] },
    });
  }
  // Smaller clusters win overlaps: a small distinct colour (an emblem) inside a large one stays itself.
  const bySize = [...clusters].sort((a, b) => b.share - a.share);
  const regions: RegionSpec[] = clusters.map((c) => {
    const hex = c.meanSrgb8.map((x) => x.toString(16).padStart(2, '0')).join('');
    return {
      id: c.id,
      label: `Cluster ${c.id.slice(1)}: #${hex}, ${(100 * c.share).toFixed(1)} % of the atlas`,
      fugitive: fugitive.has(c.id),
      priority: bySize.indexOf(c),
      rule: { boxes: [c.rule] },
    };
  });
  return { k, meanDeltaEByK, clusters, regions };
}
