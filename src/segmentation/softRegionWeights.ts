// Soft region edges for rendering: per texel, the share of each region in a (2r+1)^2 window, so a
// shader can blend region materials across a border instead of switching at one texel. (The
// renderer may instead sample label ids with nearest filtering and smooth the edge itself.)

/**
 * Interleaved weights, `regionCount` bytes per texel: `out[i * regionCount + (l - 1)]` =
 * round(255 * (texels of label l in the window) / (texels counted in the window)). The window is
 * the square |dx|, |dy| <= radiusPx clipped to the image; with `coverage` only covered texels count
 * (the gutter neither dilutes a chart's border nor receives weights). Box sums are separable
 * running sums, O(texels) per region whatever the radius.
 */
export function softRegionWeights(
  labels: Uint8Array, width: number, height: number, regionCount: number, radiusPx: number,
  coverage?: Uint8Array,
): Uint8Array {
  const n = width * height;
  if (labels.length < n) throw new RangeError(`labels hold ${labels.length} texels, ${width} x ${height} needs ${n}`);
  if (coverage && coverage.length < n) throw new RangeError(`coverage holds ${coverage.length} texels, needs ${n}`);
  if (!Number.isInteger(radiusPx) || radiusPx < 0) throw new RangeError(`radiusPx must be an integer >= 0, got ${radiusPx}`);
  const r = radiusPx;
  const out = new Uint8Array(n * regionCount);
  const rowSums = new Int32Array(n);
  const counted = new Int32Array(n);
  // Box sum of indicator(i) into dst: horizontal running sums, then vertical ones in place.
  const boxSum = (indicator: (i: number) => number, dst: Int32Array): void => {
    for (let y = 0; y < height; y++) {
      const row = y * width;
      let acc = 0;
      for (let x = 0; x < Math.min(r, width); x++) acc += indicator(row + x);
      for (let x = 0; x < width; x++) {
        if (x + r < width) acc += indicator(row + x + r);
        if (x - r - 1 >= 0) acc -= indicator(row + x - r - 1);
        rowSums[row + x] = acc;
      }
    }
    for (let x = 0; x < width; x++) {
      let acc = 0;
      for (let y = 0; y < Math.min(r, height); y++) acc += rowSums[y * width + x];
      for (let y = 0; y < height; y++) {
        if (y + r < height) acc += rowSums[(y + r) * width + x];
        if (y - r - 1 >= 0) acc -= rowSums[(y - r - 1) * width + x];
        dst[y * width + x] = acc;
      }
    }
  };
  boxSum(coverage ? (i) => (coverage[i] !== 0 ? 1 : 0) : () => 1, counted);
  const sums = new Int32Array(n);
  for (let l = 1; l <= regionCount; l++) {
    boxSum(coverage ? (i) => (labels[i] === l && coverage[i] !== 0 ? 1 : 0) : (i) => (labels[i] === l ? 1 : 0), sums);
    for (let i = 0; i < n; i++) {
      if (coverage && coverage[i] === 0) continue;
      const c = counted[i];
      if (c > 0 && sums[i] > 0) out[i * regionCount + l - 1] = Math.round((255 * sums[i]) / c);
    }
  }
  return out;
}
