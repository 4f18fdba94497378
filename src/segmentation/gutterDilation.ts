// Seam safety: a label atlas sampled with bilinear filtering and mipmaps reads texels of the
// gutter around each UV chart, so every chart's labels are pushed outward into the gutter. Each
// gutter texel takes the label of its nearest covered texel (Euclidean), so labels never leak
// from one chart into another and covered texels (including "not fugitive" 0) never change.
import { createBitMask } from './bitMask';
import type { BitMask } from './bitMask';
import { dilateBitMask } from './morphology';

/**
 * Gutter width (base-level texels) that keeps sampling at mip level `m` inside one chart's labels.
 * A level-m texel is a block of 2^m x 2^m base texels. Bilinear filtering at a point on a chart
 * border reads the level-m block holding the point and the neighbouring block whose centre is
 * nearer, whose far edge lies at most 1.5 blocks beyond the point: padding = ceil(1.5 * 2^m)
 * (1 block, 2^m, would do for nearest filtering). m = 0 gives 2; the usual "~2^m" with margin.
 */
export function gutterPaddingForMipLevel(m: number, filter: 'linear' | 'nearest' = 'linear'): number {
  if (!Number.isInteger(m) || m < 0) throw new RangeError(`mip level must be an integer >= 0, got ${m}`);
  const block = 2 ** m;
  return filter === 'nearest' ? block : Math.ceil(1.5 * block);
}

export type CoverageLike = Uint8Array | Uint16Array | Int32Array | Uint32Array;

/** Window offsets (dx, dy), |dx|, |dy| <= r, (0, 0) left out, nearest first: by dx^2 + dy^2, then dy, then dx. */
function offsetsByDistance(r: number): Int32Array {
  const list: [number, number][] = [];
  for (let dy = -r; dy <= r; dy++) for (let dx = -r; dx <= r; dx++) if (dx !== 0 || dy !== 0) list.push([dx, dy]);
  list.sort((a, b) => a[0] * a[0] + a[1] * a[1] - (b[0] * b[0] + b[1] * b[1]) || a[1] - b[1] || a[0] - b[0]);
  const out = new Int32Array(list.length * 2);
  list.forEach(([dx, dy], k) => { out[2 * k] = dx; out[2 * k + 1] = dy; });
  return out;
}

/**
 * Gives every gutter texel of the band around the coverage (square window of half-size r) the
 * label of its nearest covered texel, in place. `out` must already hold the covered labels and 0
 * in the gutter; `covBits` is the packed coverage. Work is proportional to the band, not the image.
 */
export function fillGutterInPlace(
  out: Uint8Array, coverage: CoverageLike, covBits: BitMask, width: number, height: number, r: number,
): void {
  if (r <= 0) return;
  const band = dilateBitMask(covBits, r, 'square');
  const bw = band.words;
  const cw = covBits.words;
  const wpr = band.wordsPerRow;
  const offs = offsetsByDistance(r);
  const nOffs = offs.length >> 1;
  const rel = new Int32Array(nOffs);
  for (let k = 0; k < nOffs; k++) rel[k] = offs[2 * k + 1] * width + offs[2 * k];
  for (let y = 0; y < height; y++) {
    const rowOff = y * width;
    const innerY = y >= r && y < height - r;
    for (let j = 0; j < wpr; j++) {
      let word = bw[y * wpr + j] & ~cw[y * wpr + j];
      while (word !== 0) {
        const low = word & -word;
        word ^= low;
        const x = (j << 5) + 31 - Math.clz32(low);
        const i = rowOff + x;
        if (innerY && x >= r && x < width - r) {
          for (let k = 0; k < nOffs; k++) {
            const src = i + rel[k];
            if (coverage[src] !== 0) { out[i] = out[src]; break; }
          }
        } else {
          for (let k = 0; k < nOffs; k++) {
            const sx = x + offs[2 * k];
            const sy = y + offs[2 * k + 1];
            if (sx < 0 || sy < 0 || sx >= width || sy >= height) continue;
            const src = sy * width + sx;
            if (coverage[src] !== 0) { out[i] = out[src]; break; }
          }
        }
      }
    }
  }
}

/**
 * Copy of `labels` where covered texels (coverage or chart id != 0) keep their label, gutter texels
 * whose square window |dx|, |dy| <= ceil(radiusPx) holds a covered texel take the label of the
 * nearest covered texel in that window (Euclidean; ties: the smaller dy, then the smaller dx), and
 * all other gutter texels are 0. Charts are not needed: nearest-covered assignment already splits
 * a shared gutter between the charts on either side, and never writes a covered texel.
 *
 * Cost: a pass to copy and pack the coverage, then work only in the band around the charts, each
 * band texel trying window offsets nearest first until one is covered.
 */
export function dilateIntoGutter(
  labels: Uint8Array, coverage: CoverageLike, width: number, height: number, radiusPx: number,
): Uint8Array {
  const n = width * height;
  if (labels.length < n || coverage.length < n) {
    throw new RangeError(`labels (${labels.length}) and coverage (${coverage.length}) need ${n} texels each`);
  }
  if (!(radiusPx >= 0)) throw new RangeError(`radiusPx must be >= 0, got ${radiusPx}`);
  const r = Math.min(Math.ceil(radiusPx), Math.max(width, height));
  const out = labels.slice(0, n);
  const covBits = createBitMask(width, height);
  const cw = covBits.words;
  const wpr = covBits.wordsPerRow;
  for (let y = 0; y < height; y++) {
    const rowOff = y * width;
    for (let j = 0; j < wpr; j++) {
      const x0 = j << 5;
      const x1 = Math.min(x0 + 32, width);
      let acc = 0;
      for (let x = x0, bit = 0; x < x1; x++, bit++) {
        if (coverage[rowOff + x] !== 0) acc |= 1 << bit;
        else out[rowOff + x] = 0;
      }
      cw[y * wpr + j] = acc;
    }
  }
  fillGutterInPlace(out, coverage, covBits, width, height, r);
  return out;
}
