// Rasterisation of UV triangles into atlas texels: which texels a mesh samples (coverage, and
// from it the charts and the gutter) and which texels each triangle owns (for surface areas).
// UV convention (glTF): (0, 0) is the top-left corner of the image, u to the right, v down, so
// texel (x, y) spans [x, x+1] x [y, y+1] in pixel units and its centre is ((x+0.5)/W, (y+0.5)/H).
// UVs outside 0..1 are clipped to the image, not wrapped.

export type TriangleIndices = Uint32Array | Uint16Array | null;

/**
 * `centre`: texels whose centre lies inside the triangle (edges inclusive).
 * `conservative`: texels whose square [x, x+1] x [y, y+1] meets the closed triangle, so a triangle
 * sliver thinner than a texel still marks the texels a sampler can read.
 */
export type RasterMode = 'centre' | 'conservative';

/** Called once per covered row span, texels x0..x1 inclusive (already clipped to the image). */
export type SpanCallback = (y: number, x0: number, x1: number) => void;

export function triangleCount(uvs: Float32Array, indices: TriangleIndices): number {
  return indices ? Math.floor(indices.length / 3) : Math.floor(uvs.length / 6);
}

/** Extend [lo, hi] (kept in spanBounds) by the x of the edge a-b clipped to y in [ya, yb]. */
function clipEdgeToSlab(
  ax: number, ay: number, bx: number, by: number, ya: number, yb: number, bounds: Float64Array,
): void {
  let y0 = ay, y1 = by, x0 = ax, x1 = bx;
  if (y0 > y1) { y0 = by; y1 = ay; x0 = bx; x1 = ax; }
  if (y1 < ya || y0 > yb) return;
  if (y1 === y0) {
    bounds[0] = Math.min(bounds[0], x0, x1);
    bounds[1] = Math.max(bounds[1], x0, x1);
    return;
  }
  const slope = (x1 - x0) / (y1 - y0);
  const lo = Math.max(y0, ya);
  const hi = Math.min(y1, yb);
  const xl = x0 + (lo - y0) * slope;
  const xh = x0 + (hi - y0) * slope;
  bounds[0] = Math.min(bounds[0], xl, xh);
  bounds[1] = Math.max(bounds[1], xl, xh);
}

const bounds = new Float64Array(2);

/**
 * Visits the texel spans of one triangle given in pixel units (x = u W, y = v H).
 */
export function rasteriseTriangle(
  ax: number, ay: number, bx: number, by: number, cx: number, cy: number,
  width: number, height: number, mode: RasterMode, onSpan: SpanCallback,
): void {
  if (!(Number.isFinite(ax + ay + bx + by + cx + cy))) return;
  const minY = Math.min(ay, by, cy);
  const maxY = Math.max(ay, by, cy);
  let yStart: number;
  let yEnd: number;
  if (mode === 'conservative') {
    yStart = Math.max(0, Math.floor(minY));
    yEnd = Math.min(height - 1, Math.max(Math.ceil(maxY) - 1, Math.floor(minY)));
  } else {
    yStart = Math.max(0, Math.ceil(minY - 0.5));
    yEnd = Math.min(height - 1, Math.floor(maxY - 0.5));
  }
  for (let y = yStart; y <= yEnd; y++) {
    const ya = mode === 'conservative' ? y : y + 0.5;
    const yb = mode === 'conservative' ? y + 1 : y + 0.5;
    bounds[0] = Infinity;
    bounds[1] = -Infinity;
    clipEdgeToSlab(ax, ay, bx, by, ya, yb, bounds);
    clipEdgeToSlab(bx, by, cx, cy, ya, yb, bounds);
    clipEdgeToSlab(cx, cy, ax, ay, ya, yb, bounds);
    const lo = bounds[0];
    const hi = bounds[1];
    if (lo > hi) continue;
    let x0: number;
    let x1: number;
    if (mode === 'conservative') {
      x0 = Math.floor(lo);
      x1 = Math.max(Math.ceil(hi) - 1, x0);
    } else {
      x0 = Math.ceil(lo - 0.5);
      x1 = Math.floor(hi - 0.5);
    }
    if (x0 < 0) x0 = 0;
    if (x1 > width - 1) x1 = width - 1;
    if (x0 <= x1) onSpan(y, x0, x1);
  }
}

/** Pixel-unit corners of triangle t into `out` (6 numbers). */
export function trianglePixels(
  uvs: Float32Array, indices: TriangleIndices, t: number, width: number, height: number, out: Float64Array,
): void {
  for (let k = 0; k < 3; k++) {
    const v = indices ? indices[3 * t + k] : 3 * t + k;
    out[2 * k] = uvs[2 * v] * width;
    out[2 * k + 1] = uvs[2 * v + 1] * height;
  }
}

/**
 * Coverage mask of a UV layout: 1 where a texel is read when the mesh is textured, else 0 (the
 * gutter). Default `conservative` (texel centres inside a triangle plus every texel a triangle
 * edge passes through), so no chart-border texel that bilinear sampling reads is missed.
 */
export function rasteriseUvCoverage(
  uvs: Float32Array, indices: TriangleIndices, width: number, height: number,
  mode: RasterMode = 'conservative',
): Uint8Array {
  const coverage = new Uint8Array(width * height);
  const corners = new Float64Array(6);
  const n = triangleCount(uvs, indices);
  const fill: SpanCallback = (y, x0, x1) => coverage.fill(1, y * width + x0, y * width + x1 + 1);
  for (let t = 0; t < n; t++) {
    trianglePixels(uvs, indices, t, width, height, corners);
    rasteriseTriangle(corners[0], corners[1], corners[2], corners[3], corners[4], corners[5], width, height, mode, fill);
  }
  return coverage;
}
