// Issue 15 item 5: does a mesh's UV footprint touch a fugitive label? A mesh whose triangles cover
// no fugitive texel of the segmentation atlas keeps the model's own material; one that covers any
// keeps the atlas-driven FugitiveMaterial. The answer must never be "not fugitive" for a mesh that
// shows a fugitive texel, so the test is conservative:
// - the label atlas is reduced to coarse cells (`cell` x `cell` texels), a cell fugitive when any
//   texel in it or one texel around it is (the shader's 2x2 bilinear label weights reach one texel
//   beyond a region's edge);
// - a triangle covers a cell when they overlap at all (separating axes: the cell's two and the
//   triangle's three edge normals), not only at the cell's centre;
// - UVs outside 0..1 sample the atlas's edge (clamped, as the shader's label lookup is), so the edge
//   cells reach to infinity outwards.
// Pure: no DOM, no three.js.

export interface UvFootprintInput {
  /** u, v per vertex (the UV set the atlas uses), v up as glTF stores it (0 = the image's top row). */
  uvs: ArrayLike<number>;
  /** Triangle vertex indices; null: non-indexed (every 3 vertices a triangle). */
  indices: ArrayLike<number> | null;
}

/** A coarse "any fugitive texel here (or one texel around)" grid of the label atlas. */
export interface FugitiveGrid {
  cols: number;
  rows: number;
  /** Texels per cell along each axis. */
  cell: number;
  width: number;
  height: number;
  /** 1 where the cell holds a fugitive texel (after the one-texel reach). */
  cells: Uint8Array;
  /** Whether any cell is fugitive at all (an object with no fugitive texel: every mesh is its own). */
  any: boolean;
}

/**
 * The coarse grid of `labels` (width x height, row 0 = v 0) where `fugitive[label]` is true.
 * `fugitive` is indexed by label id (0 = outside every region, never fugitive).
 */
export function fugitiveGrid(labels: ArrayLike<number>, width: number, height: number, fugitive: ArrayLike<boolean>, cell = 4): FugitiveGrid {
  if (labels.length !== width * height) throw new RangeError(`fugitiveGrid: ${labels.length} labels for ${width} x ${height}`);
  if (!(cell >= 1 && Number.isInteger(cell))) throw new RangeError(`fugitiveGrid: cell ${cell} is not a positive integer`);
  const cols = Math.ceil(width / cell);
  const rows = Math.ceil(height / cell);
  const cells = new Uint8Array(cols * rows);
  let any = false;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const l = labels[y * width + x];
      if (l === 0 || !fugitive[l]) continue;
      any = true;
      // The texel and its 8 neighbours mark their cells.
      const c0 = Math.max(0, Math.floor((x - 1) / cell)), c1 = Math.min(cols - 1, Math.floor((x + 1) / cell));
      const r0 = Math.max(0, Math.floor((y - 1) / cell)), r1 = Math.min(rows - 1, Math.floor((y + 1) / cell));
      for (let r = r0; r <= r1; r++) for (let c = c0; c <= c1; c++) cells[r * cols + c] = 1;
    }
  }
  return { cols, rows, cell, width, height, cells, any };
}

const FAR = 1e30;

/** Whether the triangle (in texel units) overlaps the axis-aligned box [x0, x1] x [y0, y1] (closed). */
function triangleOverlapsBox(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, x0: number, y0: number, x1: number, y1: number): boolean {
  if (Math.max(ax, bx, cx) < x0 || Math.min(ax, bx, cx) > x1) return false;
  if (Math.max(ay, by, cy) < y0 || Math.min(ay, by, cy) > y1) return false;
  const edges = [ax, ay, bx, by, bx, by, cx, cy, cx, cy, ax, ay];
  for (let e = 0; e < 12; e += 4) {
    const px = edges[e], py = edges[e + 1];
    // The edge's normal; the triangle's third vertex is on one side, the box must not be wholly on the other.
    const nx = -(edges[e + 3] - py), ny = edges[e + 2] - px;
    if (nx === 0 && ny === 0) continue; // degenerate edge: the other axes decide
    const tri = [ax, bx, cx].map((vx, k) => nx * (vx - px) + ny * ([ay, by, cy][k] - py));
    const tMin = Math.min(...tri), tMax = Math.max(...tri);
    // The box's extreme projections: pick corners by the normal's signs (no 0 * infinity).
    const boxMin = (nx > 0 ? nx * (x0 - px) : nx < 0 ? nx * (x1 - px) : 0) + (ny > 0 ? ny * (y0 - py) : ny < 0 ? ny * (y1 - py) : 0);
    const boxMax = (nx > 0 ? nx * (x1 - px) : nx < 0 ? nx * (x0 - px) : 0) + (ny > 0 ? ny * (y1 - py) : ny < 0 ? ny * (y0 - py) : 0);
    if (boxMax < tMin || boxMin > tMax) return false;
  }
  return true;
}

/**
 * Whether any triangle of the mesh overlaps a fugitive cell of `grid`. The label atlas's row y holds
 * v in [y, y + 1) / height (the texture is uploaded without a flip, as glTF UVs expect).
 */
export function footprintTouchesFugitive(mesh: UvFootprintInput, grid: FugitiveGrid): boolean {
  if (!grid.any) return false;
  const { uvs, indices } = mesh;
  const count = indices ? indices.length : uvs.length / 2;
  const { cols, rows, cell, width, height, cells } = grid;
  for (let t = 0; t + 2 < count; t += 3) {
    const i0 = indices ? indices[t] : t, i1 = indices ? indices[t + 1] : t + 1, i2 = indices ? indices[t + 2] : t + 2;
    // In cell units.
    const ax = (uvs[2 * i0] * width) / cell, ay = (uvs[2 * i0 + 1] * height) / cell;
    const bx = (uvs[2 * i1] * width) / cell, by = (uvs[2 * i1 + 1] * height) / cell;
    const cx = (uvs[2 * i2] * width) / cell, cy = (uvs[2 * i2 + 1] * height) / cell;
    if (![ax, ay, bx, by, cx, cy].every(Number.isFinite)) return true; // unreadable UVs: assume the worst
    const c0 = Math.max(0, Math.min(cols - 1, Math.floor(Math.min(ax, bx, cx))));
    const c1 = Math.max(0, Math.min(cols - 1, Math.floor(Math.max(ax, bx, cx))));
    const r0 = Math.max(0, Math.min(rows - 1, Math.floor(Math.min(ay, by, cy))));
    const r1 = Math.max(0, Math.min(rows - 1, Math.floor(Math.max(ay, by, cy))));
    for (let r = r0; r <= r1; r++) {
      for (let c = c0; c <= c1; c++) {
        if (!cells[r * cols + c]) continue;
        // Edge cells reach outwards to infinity (clamped UVs land on the edge texels).
        const x0 = c === 0 ? -FAR : c, x1 = c === cols - 1 ? FAR : c + 1;
        const y0 = r === 0 ? -FAR : r, y1 = r === rows - 1 ? FAR : r + 1;
        if (triangleOverlapsBox(ax, ay, bx, by, cx, cy, x0, y0, x1, y1)) return true;
      }
    }
  }
  return false;
}

/** Label ids 0..255 -> fugitive: regions[i - 1].fugitive !== false (label 0 and unknown ids are not). */
export function fugitiveLabelsOf(regions: readonly { fugitive?: boolean }[]): boolean[] {
  const out = new Array<boolean>(256).fill(false);
  regions.forEach((r, i) => {
    if (i + 1 < 256) out[i + 1] = r.fugitive !== false;
  });
  return out;
}
