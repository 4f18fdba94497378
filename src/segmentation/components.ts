// Connected components of a label image by run-length union-find (one pass over the texels, then
// work per run), for the clean-up after thresholding: dropping specks smaller than N texels and
// filling small holes. Texels connect when they hold the same value; a non-zero label connects
// through 8 neighbours by default and background (0) through 4, the dual pair, so an 8-connected
// ring of a region really encloses its hole. Texels outside `coverage` belong to no component.

export type Connectivity = 4 | 8;

/** Horizontal runs of equal value, joined into components. */
interface Runs {
  count: number;
  start: Int32Array;
  end: Int32Array; // exclusive
  row: Int32Array;
  value: Uint8Array;
  /** Component root per run after `resolve`; union-find parent before. */
  parent: Int32Array;
}

function grow<T extends Int32Array | Uint8Array>(a: T, size: number): T {
  const b = new (a.constructor as { new (n: number): T })(size);
  b.set(a);
  return b;
}

function findRoot(parent: Int32Array, i: number): number {
  while (parent[i] !== i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

function union(parent: Int32Array, a: number, b: number): void {
  let ra = findRoot(parent, a);
  let rb = findRoot(parent, b);
  if (ra === rb) return;
  if (ra > rb) { const t = ra; ra = rb; rb = t; }
  parent[rb] = ra;
}

function checkSizes(n: number, width: number, height: number, what: string): void {
  if (n < width * height) throw new RangeError(`${what} holds ${n} texels, ${width} x ${height} needs ${width * height}`);
}

function buildRuns(
  values: Uint8Array, width: number, height: number,
  coverage: ArrayLike<number> | undefined, fgConnectivity: Connectivity,
): Runs {
  let cap = Math.max(1024, height * 4);
  const runs: Runs = {
    count: 0,
    start: new Int32Array(cap), end: new Int32Array(cap), row: new Int32Array(cap),
    value: new Uint8Array(cap), parent: new Int32Array(cap),
  };
  const fgDiag = fgConnectivity === 8 ? 1 : 0;
  const bgDiag = 1 - fgDiag;
  let prevFirst = 0;
  let prevEnd = 0;
  for (let y = 0; y < height; y++) {
    const rowOff = y * width;
    const first = runs.count;
    let x = 0;
    while (x < width) {
      if (coverage !== undefined && coverage[rowOff + x] === 0) { x++; continue; }
      const v = values[rowOff + x];
      let e = x + 1;
      while (e < width && values[rowOff + e] === v && (coverage === undefined || coverage[rowOff + e] !== 0)) e++;
      if (runs.count === cap) {
        cap *= 2;
        runs.start = grow(runs.start, cap); runs.end = grow(runs.end, cap); runs.row = grow(runs.row, cap);
        runs.value = grow(runs.value, cap); runs.parent = grow(runs.parent, cap);
      }
      const id = runs.count++;
      runs.start[id] = x; runs.end[id] = e; runs.row[id] = y; runs.value[id] = v; runs.parent[id] = id;
      x = e;
    }
    // Join with the previous row's runs; both lists are sorted by start.
    let p = prevFirst;
    for (let c = first; c < runs.count; c++) {
      const s = runs.start[c];
      const e = runs.end[c];
      const v = runs.value[c];
      const diag = v === 0 ? bgDiag : fgDiag;
      while (p < prevEnd && runs.end[p] < s) p++;
      for (let q = p; q < prevEnd && runs.start[q] <= e; q++) {
        if (runs.value[q] !== v) continue;
        if (runs.start[q] < e + diag && runs.end[q] + diag > s) union(runs.parent, c, q);
      }
    }
    prevFirst = first;
    prevEnd = runs.count;
  }
  for (let i = 0; i < runs.count; i++) runs.parent[i] = findRoot(runs.parent, i);
  return runs;
}

export interface ComponentLabels {
  /** Component id per texel, 1..count; 0 where `values` is 0 or the texel is outside coverage. */
  ids: Int32Array;
  count: number;
  /** Texels per component, index = id (index 0 unused). */
  sizes: Int32Array;
}

/**
 * Components of the non-zero texels of `values` (texels connect when they hold the same value).
 * Ids are numbered in raster order of each component's first texel.
 */
export function connectedComponents(
  values: Uint8Array, width: number, height: number,
  connectivity: Connectivity = 8, coverage?: ArrayLike<number>,
): ComponentLabels {
  checkSizes(values.length, width, height, 'values');
  const runs = buildRuns(values, width, height, coverage, connectivity);
  const idOfRoot = new Int32Array(runs.count);
  let count = 0;
  for (let i = 0; i < runs.count; i++) {
    if (runs.value[i] !== 0 && runs.parent[i] === i) idOfRoot[i] = ++count;
  }
  const ids = new Int32Array(width * height);
  const sizes = new Int32Array(count + 1);
  for (let i = 0; i < runs.count; i++) {
    if (runs.value[i] === 0) continue;
    const id = idOfRoot[runs.parent[i]];
    const off = runs.row[i] * width;
    ids.fill(id, off + runs.start[i], off + runs.end[i]);
    sizes[id] += runs.end[i] - runs.start[i];
  }
  return { ids, count, sizes };
}

/**
 * UV charts: 8-connected components of the coverage mask (non-zero = covered), numbered 1..count
 * in raster order; 0 = gutter.
 */
export function labelCharts(coverage: Uint8Array, width: number, height: number): { charts: Int32Array; count: number } {
  checkSizes(coverage.length, width, height, 'coverage');
  const bin = new Uint8Array(width * height);
  for (let i = 0; i < bin.length; i++) bin[i] = coverage[i] !== 0 ? 1 : 0;
  const { ids, count } = connectedComponents(bin, width, height, 8);
  return { charts: ids, count };
}

export interface ComponentCleanOptions {
  /** Connectivity of non-zero labels (background uses the other one). Default 8. */
  connectivity?: Connectivity;
  /** Non-zero = covered. Uncovered texels join no component and count as outside (for holes). */
  coverage?: ArrayLike<number>;
}

/** Copy of `labels` with every connected component of a non-zero label smaller than `minTexels` set to 0. */
export function removeSmallComponents(
  labels: Uint8Array, width: number, height: number, minTexels: number, options?: ComponentCleanOptions,
): Uint8Array {
  checkSizes(labels.length, width, height, 'labels');
  const out = labels.slice(0, width * height);
  if (minTexels <= 1) return out;
  const runs = buildRuns(labels, width, height, options?.coverage, options?.connectivity ?? 8);
  const size = new Int32Array(runs.count);
  for (let i = 0; i < runs.count; i++) size[runs.parent[i]] += runs.end[i] - runs.start[i];
  for (let i = 0; i < runs.count; i++) {
    if (runs.value[i] === 0 || size[runs.parent[i]] >= minTexels) continue;
    const off = runs.row[i] * width;
    out.fill(0, off + runs.start[i], off + runs.end[i]);
  }
  return out;
}

/**
 * Copy of `labels` with holes of at most `maxHoleTexels` filled. A hole is a component of 0 (4-connected
 * when labels are 8-connected) that touches neither the image border nor an uncovered texel (the
 * gutter). It takes the label most of its neighbouring texels hold.
 */
export function fillHoles(
  labels: Uint8Array, width: number, height: number, maxHoleTexels: number, options?: ComponentCleanOptions,
): Uint8Array {
  checkSizes(labels.length, width, height, 'labels');
  const out = labels.slice(0, width * height);
  if (maxHoleTexels < 1) return out;
  const coverage = options?.coverage;
  const connectivity = options?.connectivity ?? 8;
  const bgDiag = connectivity === 8 ? 0 : 1;
  const runs = buildRuns(labels, width, height, coverage, connectivity);
  const n = runs.count;
  const size = new Int32Array(n);
  const open = new Uint8Array(n);
  const covered = (i: number): boolean => coverage === undefined || coverage[i] !== 0;
  for (let i = 0; i < n; i++) {
    if (runs.value[i] !== 0) continue;
    const root = runs.parent[i];
    const s = runs.start[i];
    const e = runs.end[i];
    const y = runs.row[i];
    size[root] += e - s;
    if (open[root]) continue;
    let isOpen = y === 0 || y === height - 1 || s === 0 || e === width;
    if (!isOpen && coverage !== undefined) {
      // Maximal runs end at a different value or at an uncovered texel: check both sides and the
      // rows above and below (diagonals too when the background is 8-connected).
      isOpen = !covered(y * width + s - 1) || !covered(y * width + e);
      const x0 = Math.max(0, s - bgDiag);
      const x1 = Math.min(width, e + bgDiag);
      for (let x = x0; x < x1 && !isOpen; x++) {
        if (!covered((y - 1) * width + x) || !covered((y + 1) * width + x)) isOpen = true;
      }
    }
    if (isOpen) open[root] = 1;
  }
  // Votes of the neighbouring labels, per hole: the first label seen, and a tally only if it is mixed.
  const firstLabel = new Int32Array(n).fill(-1);
  const firstCount = new Int32Array(n);
  const tallies = new Map<number, Map<number, number>>();
  const vote = (root: number, texel: number): void => {
    if (!covered(texel)) return;
    const l = labels[texel];
    if (l === 0) return;
    if (firstLabel[root] === -1) { firstLabel[root] = l; firstCount[root] = 1; return; }
    let t = tallies.get(root);
    if (t === undefined) {
      if (l === firstLabel[root]) { firstCount[root]++; return; }
      t = new Map([[firstLabel[root], firstCount[root]]]);
      tallies.set(root, t);
    }
    t.set(l, (t.get(l) ?? 0) + 1);
  };
  const isHole = (i: number): boolean => runs.value[i] === 0 && !open[runs.parent[i]] && size[runs.parent[i]] <= maxHoleTexels;
  for (let i = 0; i < n; i++) {
    if (!isHole(i)) continue;
    const root = runs.parent[i];
    const y = runs.row[i];
    const s = runs.start[i];
    const e = runs.end[i];
    vote(root, y * width + s - 1);
    vote(root, y * width + e);
    for (let x = s; x < e; x++) {
      vote(root, (y - 1) * width + x);
      vote(root, (y + 1) * width + x);
    }
  }
  const fillOf = new Int32Array(n);
  for (let i = 0; i < n; i++) {
    if (!isHole(i) || runs.parent[i] !== i) continue;
    let best = firstLabel[i];
    const t = tallies.get(i);
    if (t !== undefined) {
      let bestCount = -1;
      for (const [l, c] of t) if (c > bestCount || (c === bestCount && l < best)) { best = l; bestCount = c; }
    }
    fillOf[i] = best;
  }
  for (let i = 0; i < n; i++) {
    if (!isHole(i)) continue;
    const l = fillOf[runs.parent[i]];
    if (l <= 0) continue;
    const off = runs.row[i] * width;
    out.fill(l, off + runs.start[i], off + runs.end[i]);
  }
  return out;
}
