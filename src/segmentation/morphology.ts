// Binary morphology (erosion, dilation, opening, closing) on bit-packed masks, used to clean the
// speckle that HSV thresholding leaves. Radii up to 31 (square: 8) stream row by row: a word's
// horizontal erosions come from shifts of itself and its two neighbours, kept in a ring of 2r+1
// rows that the vertical AND reads. Larger radii build runs by doubling (AND with the mask
// shifted by 1, 2, 4, ... texels), O(log r) word passes per row.
//
// Structuring elements: `square` = (2r+1) x (2r+1); `disc` = texels with dx^2 + dy^2 <= r^2
// (r = 1 gives the 4-neighbour cross). Both are symmetric, so opening = dilate(erode(m)) and
// closing = erode(dilate(m)) with the same element. At the image border the element is clipped to
// the image (erosion treats outside as set, dilation as unset); that keeps erosion and dilation an
// adjunction on the image domain, so opening and closing are idempotent as in the textbook.
import { packLabels, packMask, paintLabel, setTailBits, tailBits, unpackMask } from './bitMask';
import type { BitMask } from './bitMask';

export type StructuringElement = 'disc' | 'square';

/** row[x] &= row[x + k] for x in the row, reading ones past the row's end (in place). */
function andShiftedFromRight(row: Int32Array, off: number, wpr: number, k: number): void {
  const q = k >>> 5;
  const s = k & 31;
  for (let j = 0; j < wpr; j++) {
    const a = j + q < wpr ? row[off + j + q] : -1;
    let v = a;
    if (s !== 0) {
      const b = j + q + 1 < wpr ? row[off + j + q + 1] : -1;
      v = (a >>> s) | (b << (32 - s));
    }
    row[off + j] &= v;
  }
}

/** row[x] &= row[x - k], reading ones before the row's start (in place, right to left). */
function andShiftedFromLeft(row: Int32Array, off: number, wpr: number, k: number): void {
  const q = k >>> 5;
  const s = k & 31;
  for (let j = wpr - 1; j >= 0; j--) {
    const a = j - q >= 0 ? row[off + j - q] : -1;
    let v = a;
    if (s !== 0) {
      const b = j - q - 1 >= 0 ? row[off + j - q - 1] : -1;
      v = (a << s) | (b >>> (32 - s));
    }
    row[off + j] &= v;
  }
}

/** After it, row[x] = AND of the input over [x, x + len - 1] (fromRight) or [x - len + 1, x]. */
function runAndInRow(row: Int32Array, off: number, wpr: number, len: number, fromRight: boolean): void {
  let c = 1;
  while (c * 2 <= len) {
    if (fromRight) andShiftedFromRight(row, off, wpr, c); else andShiftedFromLeft(row, off, wpr, c);
    c *= 2;
  }
  // Two runs of length c, offset by len - c <= c, cover exactly len texels.
  if (c < len) {
    if (fromRight) andShiftedFromRight(row, off, wpr, len - c); else andShiftedFromLeft(row, off, wpr, len - c);
  }
}

/** Largest half-width done word by word in registers; wider ones go through doubling. */
const DIRECT_MAX = 31;

/**
 * dst = horizontal erosion of src by half-width r (tail bits of src must be set). For r <= 31 each
 * output word needs only its two neighbours: AND of the word shifted by 1..r both ways.
 */
function erodeRows(src: Int32Array, dst: Int32Array, wpr: number, height: number, r: number): void {
  if (r === 0) { dst.set(src); return; }
  if (r <= DIRECT_MAX) {
    for (let off = 0, end = wpr * height; off < end; off += wpr) {
      let prev = -1;
      let cur = src[off];
      for (let j = 0; j < wpr; j++) {
        const next = j + 1 < wpr ? src[off + j + 1] : -1;
        let e = cur;
        for (let k = 1; k <= r; k++) {
          e &= ((cur >>> k) | (next << (32 - k))) & ((cur << k) | (prev >>> (32 - k)));
        }
        dst[off + j] = e;
        prev = cur;
        cur = next;
      }
    }
    return;
  }
  const fwd = new Int32Array(wpr);
  const bwd = new Int32Array(wpr);
  for (let y = 0, off = 0; y < height; y++, off += wpr) {
    for (let j = 0; j < wpr; j++) { const v = src[off + j]; fwd[j] = v; bwd[j] = v; }
    runAndInRow(fwd, 0, wpr, r + 1, true);
    runAndInRow(bwd, 0, wpr, r + 1, false);
    for (let j = 0; j < wpr; j++) dst[off + j] = fwd[j] & bwd[j];
  }
}

/** buf[y] &= buf[y + k] (down) or buf[y - k] (up), rows past the image read as all ones. */
function andShiftedRows(buf: Int32Array, wpr: number, height: number, k: number, down: boolean): void {
  if (down) {
    const last = (height - k) * wpr; // rows y + k < height
    for (let i = 0; i < last; i++) buf[i] &= buf[i + k * wpr];
  } else {
    for (let i = buf.length - 1, first = k * wpr; i >= first; i--) buf[i] &= buf[i - k * wpr];
  }
}

function runAndRows(buf: Int32Array, wpr: number, height: number, len: number, down: boolean): void {
  let c = 1;
  while (c * 2 <= len) { if (c < height) andShiftedRows(buf, wpr, height, c, down); c *= 2; }
  if (c < len && len - c < height) andShiftedRows(buf, wpr, height, len - c, down);
}

/** Half-heights up to this are streamed (see erodeStreaming); taller ones use doubling. */
const DIRECT_ROWS_MAX = 8;

/** dst = vertical erosion of src by half-height r, by doubling runs of rows. */
function erodeColumns(src: Int32Array, dst: Int32Array, wpr: number, height: number, r: number): void {
  if (r === 0) { dst.set(src); return; }
  const up = src.slice();
  dst.set(src);
  runAndRows(dst, wpr, height, r + 1, true);
  runAndRows(up, wpr, height, r + 1, false);
  for (let i = 0; i < dst.length; i++) dst[i] &= up[i];
}

/** Half-width of the disc's row at vertical offset d. */
function discHalfWidth(r: number, d: number): number {
  return Math.floor(Math.sqrt(r * r - d * d) + 1e-9);
}

/** Erosion on raw words whose tail bits are set; result tail bits undefined. */
function erodeWords(src: Int32Array, width: number, height: number, r: number, element: StructuringElement): Int32Array {
  const wpr = (width + 31) >>> 5;
  const out = new Int32Array(src.length);
  if (element === 'square') {
    const tmp = new Int32Array(src.length);
    erodeRows(src, tmp, wpr, height, r);
    setTailBits(tmp, width, height, true);
    erodeColumns(tmp, out, wpr, height, r);
    return out;
  }
  // Disc: AND over the rows y + d of the horizontal erosion by the disc's half-width at |d|.
  const byHalfWidth = new Map<number, Int32Array>();
  byHalfWidth.set(0, src);
  for (let d = 0; d <= r; d++) {
    const hw = discHalfWidth(r, d);
    if (byHalfWidth.has(hw)) continue;
    const h = new Int32Array(src.length);
    erodeRows(src, h, wpr, height, hw);
    byHalfWidth.set(hw, h);
  }
  const rows: Int32Array[] = [];
  for (let d = 0; d <= r; d++) rows.push(byHalfWidth.get(discHalfWidth(r, d))!);
  for (let y = 0; y < height; y++) {
    const off = y * wpr;
    const centre = rows[0];
    for (let j = 0; j < wpr; j++) out[off + j] = centre[off + j];
    for (let d = 1; d <= r; d++) {
      const h = rows[d];
      if (y - d >= 0) { const o = off - d * wpr; for (let j = 0; j < wpr; j++) out[off + j] &= h[o + j]; }
      if (y + d < height) { const o = off + d * wpr; for (let j = 0; j < wpr; j++) out[off + j] &= h[o + j]; }
    }
  }
  return out;
}

/** Largest radius the streaming erosion handles (direct shifts within a word; 2r+1 ring rows). */
const STREAM_MAX = 31;

/**
 * Erosion streamed row by row through ring buffers of the horizontal erosions (they stay in L1/L2
 * instead of full-image temporaries). The input row is prepared on the fly: `dilate` takes the
 * complement (dilation = complement of the erosion of the complement), `domain` counts texels
 * outside it as set, the bits past the width count as set; the output row gets the inverse.
 */
function erodeStreaming(
  src: Int32Array, width: number, height: number, r: number, element: StructuringElement,
  domain: Int32Array | undefined, dilate: boolean,
): Int32Array {
  const wpr = (width + 31) >>> 5;
  const tail = tailBits(width);
  const out = new Int32Array(wpr * height);
  const ringRows = 2 * r + 1;
  const halfWidth = new Int32Array(r + 1);
  let maxW = 0;
  for (let d = 0; d <= r; d++) {
    halfWidth[d] = element === 'square' ? r : discHalfWidth(r, d);
    if (halfWidth[d] > maxW) maxW = halfWidth[d];
  }
  // One flat ring: the erosion by half-width k of ring row t starts at (k * ringRows + t) * wpr.
  const plane = ringRows * wpr;
  const ring = new Int32Array((maxW + 1) * plane);
  const row = new Int32Array(wpr);
  const rowOffsets = new Int32Array(ringRows); // per output row: where each of its 2r+1 source rows lives
  let loaded = 0; // rows [0, loaded) are in the ring
  for (let y = 0; y < height; y++) {
    const lastNeeded = Math.min(height - 1, y + r);
    while (loaded <= lastNeeded) {
      const yy = loaded++;
      const off = yy * wpr;
      // Loop-invariant cases split so each loop stays branch-free.
      if (dilate && domain) for (let j = 0; j < wpr; j++) row[j] = ~(src[off + j] & domain[off + j]);
      else if (dilate) for (let j = 0; j < wpr; j++) row[j] = ~src[off + j];
      else if (domain) for (let j = 0; j < wpr; j++) row[j] = src[off + j] | ~domain[off + j];
      else for (let j = 0; j < wpr; j++) row[j] = src[off + j];
      row[wpr - 1] |= tail;
      const slot = (yy % ringRows) * wpr;
      let prev = -1;
      let cur = row[0];
      for (let j = 0; j < wpr; j++) {
        const next = j + 1 < wpr ? row[j + 1] : -1;
        let e = cur;
        let at = slot + j;
        ring[at] = e;
        for (let k = 1; k <= maxW; k++) {
          e &= ((cur >>> k) | (next << (32 - k))) & ((cur << k) | (prev >>> (32 - k)));
          at += plane;
          ring[at] = e;
        }
        prev = cur;
        cur = next;
      }
    }
    let terms = 0;
    for (let d = -r; d <= r; d++) {
      const yy = y + d;
      if (yy < 0 || yy >= height) continue;
      rowOffsets[terms++] = halfWidth[d < 0 ? -d : d] * plane + (yy % ringRows) * wpr;
    }
    const off = y * wpr;
    // Row-wise AND of the 2r+1 source rows (sequential runs, cheaper than gathering per word).
    const first = rowOffsets[0];
    for (let j = 0; j < wpr; j++) out[off + j] = ring[first + j];
    for (let t = 1; t < terms; t++) {
      const base = rowOffsets[t];
      for (let j = 0; j < wpr; j++) out[off + j] &= ring[base + j];
    }
    if (dilate && domain) for (let j = 0; j < wpr; j++) out[off + j] = ~out[off + j] & domain[off + j];
    else if (dilate) for (let j = 0; j < wpr; j++) out[off + j] = ~out[off + j];
    else if (domain) for (let j = 0; j < wpr; j++) out[off + j] &= domain[off + j];
    out[off + wpr - 1] &= ~tail;
  }
  return out;
}

function checkRadius(r: number): void {
  if (!Number.isInteger(r) || r < 0) throw new RangeError(`structuring element radius must be an integer >= 0, got ${r}`);
}

function checkDomain(bm: BitMask, domain: BitMask | undefined): void {
  if (domain && (domain.width !== bm.width || domain.height !== bm.height)) {
    throw new RangeError(`domain is ${domain.width} x ${domain.height}, mask is ${bm.width} x ${bm.height}`);
  }
}

/**
 * Erosion. With a `domain` (e.g. the UV coverage) the element is clipped to the domain as it is to
 * the image: texels outside count as set, and the result is restricted to the domain.
 */
export function erodeBitMask(bm: BitMask, radius: number, element: StructuringElement = 'disc', domain?: BitMask): BitMask {
  checkRadius(radius);
  checkDomain(bm, domain);
  const { width, height } = bm;
  if (radius > 0 && radius <= STREAM_MAX && (element === 'disc' || radius <= DIRECT_ROWS_MAX)) {
    return { width, height, wordsPerRow: bm.wordsPerRow, words: erodeStreaming(bm.words, width, height, radius, element, domain?.words, false) };
  }
  const src = bm.words.slice();
  if (domain) { const d = domain.words; for (let i = 0; i < src.length; i++) src[i] |= ~d[i]; }
  setTailBits(src, width, height, true);
  const words = radius === 0 ? src : erodeWords(src, width, height, radius, element);
  if (domain) { const d = domain.words; for (let i = 0; i < words.length; i++) words[i] &= d[i]; }
  setTailBits(words, width, height, false);
  return { width, height, wordsPerRow: bm.wordsPerRow, words };
}

/**
 * Dilation as the complement of the erosion of the complement (outside the image, or the
 * `domain`, counts as unset; the result is restricted to the domain).
 */
export function dilateBitMask(bm: BitMask, radius: number, element: StructuringElement = 'disc', domain?: BitMask): BitMask {
  checkRadius(radius);
  checkDomain(bm, domain);
  const { width, height } = bm;
  if (radius > 0 && radius <= STREAM_MAX && (element === 'disc' || radius <= DIRECT_ROWS_MAX)) {
    return { width, height, wordsPerRow: bm.wordsPerRow, words: erodeStreaming(bm.words, width, height, radius, element, domain?.words, true) };
  }
  const src = bm.words.slice();
  if (domain) { const d = domain.words; for (let i = 0; i < src.length; i++) src[i] = ~(src[i] & d[i]); }
  else for (let i = 0; i < src.length; i++) src[i] = ~src[i];
  setTailBits(src, width, height, true);
  const words = radius === 0 ? src : erodeWords(src, width, height, radius, element);
  if (domain) { const d = domain.words; for (let i = 0; i < words.length; i++) words[i] = ~words[i] & d[i]; }
  else for (let i = 0; i < words.length; i++) words[i] = ~words[i];
  setTailBits(words, width, height, false);
  return { width, height, wordsPerRow: bm.wordsPerRow, words };
}

export function openBitMask(bm: BitMask, radius: number, element: StructuringElement = 'disc', domain?: BitMask): BitMask {
  return radius === 0 ? bm : dilateBitMask(erodeBitMask(bm, radius, element, domain), radius, element, domain);
}

export function closeBitMask(bm: BitMask, radius: number, element: StructuringElement = 'disc', domain?: BitMask): BitMask {
  return radius === 0 ? bm : erodeBitMask(dilateBitMask(bm, radius, element, domain), radius, element, domain);
}

type BitOp = (bm: BitMask, radius: number, element?: StructuringElement, domain?: BitMask) => BitMask;

function onByteMask(op: BitOp, mask: Uint8Array, width: number, height: number, radius: number, element: StructuringElement): Uint8Array {
  if (mask.length < width * height) throw new RangeError(`mask holds ${mask.length} texels, needs ${width * height}`);
  return unpackMask(op(packMask(mask, width, height), radius, element));
}

/** Byte-mask (0 / non-zero) wrappers; results are 0/1. */
export function erodeMask(mask: Uint8Array, width: number, height: number, radius: number, element: StructuringElement = 'disc'): Uint8Array {
  return onByteMask(erodeBitMask, mask, width, height, radius, element);
}
export function dilateMask(mask: Uint8Array, width: number, height: number, radius: number, element: StructuringElement = 'disc'): Uint8Array {
  return onByteMask(dilateBitMask, mask, width, height, radius, element);
}
export function openMask(mask: Uint8Array, width: number, height: number, radius: number, element: StructuringElement = 'disc'): Uint8Array {
  return onByteMask(openBitMask, mask, width, height, radius, element);
}
export function closeMask(mask: Uint8Array, width: number, height: number, radius: number, element: StructuringElement = 'disc'): Uint8Array {
  return onByteMask(closeBitMask, mask, width, height, radius, element);
}

export interface LabelMorphologyOptions {
  /** Opening radius (removes specks and spurs thinner than the element); 0 = none. */
  openRadius: number;
  /** Closing radius (fills gaps and notches smaller than the element), applied after opening; 0 = none. */
  closeRadius: number;
  element?: StructuringElement;
  /** Number of labels (1..labelCount); labels above it are dropped. Default: the largest label present. */
  labelCount?: number;
  /**
   * Priority per label (index l - 1). A closing can grow a region over its neighbour; where cleaned
   * masks overlap, the higher priority wins (ties: the lower label). Default: lower label wins.
   */
  priorities?: readonly number[];
  /**
   * Non-zero = covered (UV coverage). The morphology is then confined to the covered texels: the
   * element is clipped at chart borders as at the image border, and nothing grows into the gutter.
   */
  coverage?: Uint8Array;
}

/**
 * Opening then closing of each label's mask (optionally within a domain), composed into one label
 * image: overlaps decided by priority, texels no cleaned mask holds become 0.
 */
export function openCloseBitMasks(
  masks: readonly BitMask[], width: number, height: number, openRadius: number, closeRadius: number,
  element: StructuringElement, priorities: readonly number[], domain?: BitMask,
): Uint8Array {
  checkRadius(openRadius);
  checkRadius(closeRadius);
  // Paint lowest priority first so the winner is painted last (ties: higher label first).
  const paintOrder = masks.map((_, i) => i).sort((a, b) => (priorities[a] ?? 0) - (priorities[b] ?? 0) || b - a);
  const out = new Uint8Array(width * height);
  for (const i of paintOrder) {
    let m = masks[i];
    if (domain && openRadius === 0) {
      m = { ...m, words: m.words.slice() };
      for (let k = 0; k < m.words.length; k++) m.words[k] &= domain.words[k];
    }
    m = openBitMask(m, openRadius, element, domain);
    m = closeBitMask(m, closeRadius, element, domain);
    paintLabel(m, out, i + 1);
  }
  return out;
}

/** `openCloseBitMasks` on a label image. */
export function openCloseLabels(labels: Uint8Array, width: number, height: number, options: LabelMorphologyOptions): Uint8Array {
  if (labels.length < width * height) throw new RangeError(`labels hold ${labels.length} texels, needs ${width * height}`);
  let labelCount = options.labelCount ?? 0;
  if (options.labelCount === undefined) for (let i = 0; i < width * height; i++) if (labels[i] > labelCount) labelCount = labels[i];
  const masks = packLabels(labels, width, height, labelCount);
  const domain = options.coverage ? packMask(options.coverage, width, height) : undefined;
  return openCloseBitMasks(
    masks, width, height, options.openRadius, options.closeRadius, options.element ?? 'disc',
    options.priorities ?? masks.map(() => 0), domain,
  );
}
