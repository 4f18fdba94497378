// Paper eq. 1 on an 8-bit sRGB atlas: a texel belongs to a region when its HSV lies inside one of
// the region's boxes (bounds inclusive, hue wrapping through 0/360 when hMin > hMax). The HSV values
// are exactly those of `rgbToHsv` from ../colour, so a curator's rule decides the same texels here,
// in a Worker and in the CLI.
import { rgbToHsvInto } from '../colour';
import { createBitMask } from './bitMask';
import type { BitMask } from './bitMask';
import { SegmentationAbortedError } from './types';
import type { AbortFlag, HsvBox, ProgressCallback, RegionRule, RgbaBytes } from './types';

/** Floats per flattened box: hMin, hMax, sMin, sMax, vMin, vMax. */
const BOX_STRIDE = 6;
/** Rows between abort checks / progress reports: cheap enough, yet responsive. */
const ROWS_PER_CHECK = 64;

/** R/255 for every byte, computed by the same division a caller would write (identical doubles). */
const UNIT_FROM_BYTE = (() => {
  const t = new Float64Array(256);
  for (let i = 0; i < 256; i++) t[i] = i / 255;
  return t;
})();

export interface SegmentRegionsOptions {
  signal?: AbortFlag;
  /** Reports the fraction of rows done (0..1) with stage `"hsv"`. */
  onProgress?: ProgressCallback;
  /** Reuse this buffer (width * height) for the result. */
  out?: Uint8Array;
}

function checkImage(rgba: RgbaBytes, width: number, height: number): void {
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 0 || height < 0) {
    throw new RangeError(`image size must be non-negative integers, got ${width} x ${height}`);
  }
  if (rgba.length < width * height * 4) {
    throw new RangeError(`rgba holds ${rgba.length} bytes, ${width} x ${height} RGBA needs ${width * height * 4}`);
  }
}

function flattenBoxes(boxes: readonly HsvBox[], into: Float64Array, at: number): void {
  for (let k = 0; k < boxes.length; k++) {
    const b = boxes[k];
    const vals = [b.h[0], b.h[1], b.s[0], b.s[1], b.v[0], b.v[1]];
    for (let c = 0; c < BOX_STRIDE; c++) {
      // A NaN bound would make every comparison false and so silently match everything below.
      if (!Number.isFinite(vals[c])) throw new RangeError(`box ${k} has a non-finite bound (${vals[c]})`);
      into[(at + k) * BOX_STRIDE + c] = vals[c];
    }
  }
}

/**
 * Index+1 of the first box (in the flattened order) containing (h, s, v), or 0.
 * Small enough for V8 to inline into the texel loops.
 */
function firstBoxHit(boxes: Float64Array, boxLabels: Uint8Array, count: number, h: number, s: number, v: number): number {
  for (let k = 0, o = 0; k < count; k++, o += BOX_STRIDE) {
    if (s < boxes[o + 2] || s > boxes[o + 3] || v < boxes[o + 4] || v > boxes[o + 5]) continue;
    const h0 = boxes[o];
    const h1 = boxes[o + 1];
    if (h0 <= h1 ? h >= h0 && h <= h1 : h >= h0 || h <= h1) return boxLabels[k];
  }
  return 0;
}

const LITTLE_ENDIAN = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

/**
 * One 32-bit word per texel whose low 24 bits are r | g << 8 | b << 16: a view of the RGBA bytes
 * on little-endian machines when aligned (one load per texel instead of three), else a copy.
 */
function texelWords(rgba: RgbaBytes, n: number): Uint32Array {
  if (LITTLE_ENDIAN && rgba.byteOffset % 4 === 0) return new Uint32Array(rgba.buffer, rgba.byteOffset, n);
  const words = new Uint32Array(n);
  for (let i = 0, p = 0; i < n; i++, p += 4) words[i] = rgba[p] | (rgba[p + 1] << 8) | (rgba[p + 2] << 16);
  return words;
}

/** Below this many texels a per-colour memo costs more (16 MiB to allocate) than it saves. */
const MEMO_MIN_TEXELS = 1 << 18;

/**
 * Core loop shared by `segmentHsv` and `segmentRegions`: writes `boxLabels[k]` of the first box
 * hit, else 0. The decision depends only on the texel's 24-bit RGB, so on large images it is
 * memoised per colour (a photographed atlas has far fewer distinct colours than texels and they
 * cluster, so the memo stays cache-friendly); every decision still comes from `rgbToHsvInto` and
 * the same comparisons, so memoised and direct results are identical.
 */
function classifyTexels(
  rgba: RgbaBytes, width: number, height: number,
  boxes: Float64Array, boxLabels: Uint8Array, boxCount: number,
  out: Uint8Array, options: SegmentRegionsOptions | undefined,
): void {
  const hsv = new Float64Array(3);
  const signal = options?.signal;
  const onProgress = options?.onProgress;
  // Memo entry: 0 = colour not seen yet, else label + 1 (label 255 needs the 16-bit table).
  let maxLabel = 0;
  for (let k = 0; k < boxCount; k++) if (boxLabels[k] > maxLabel) maxLabel = boxLabels[k];
  const memo = width * height < MEMO_MIN_TEXELS ? null : maxLabel < 255 ? new Uint8Array(1 << 24) : new Uint16Array(1 << 24);
  const texels = texelWords(rgba, width * height);
  let prevKey = -1;
  let prevLabel = 0;
  for (let y0 = 0; y0 < height; y0 += ROWS_PER_CHECK) {
    if (signal?.aborted) throw new SegmentationAbortedError('hsv');
    const y1 = Math.min(height, y0 + ROWS_PER_CHECK);
    const end = y1 * width;
    for (let i = y0 * width; i < end; i++) {
      const key = texels[i] & 0xffffff;
      if (key !== prevKey) {
        prevKey = key;
        const m = memo === null ? 0 : memo[key];
        if (m !== 0) {
          prevLabel = m - 1;
        } else {
          rgbToHsvInto(UNIT_FROM_BYTE[key & 255], UNIT_FROM_BYTE[(key >>> 8) & 255], UNIT_FROM_BYTE[key >>> 16], hsv, 0);
          prevLabel = firstBoxHit(boxes, boxLabels, boxCount, hsv[0], hsv[1], hsv[2]);
          if (memo !== null) memo[key] = prevLabel + 1;
        }
      }
      out[i] = prevLabel;
    }
    onProgress?.(y1 / height, 'hsv');
  }
}

/**
 * Paper eq. 1 for one region given as a union of boxes: 1 where the texel's HSV (from
 * `rgbToHsv([R/255, G/255, B/255])`) lies inside any box, bounds inclusive, else 0. Alpha is
 * ignored; no clean-up is applied.
 */
export function segmentHsv(rgba: RgbaBytes, width: number, height: number, boxes: readonly HsvBox[]): Uint8Array {
  checkImage(rgba, width, height);
  const flat = new Float64Array(boxes.length * BOX_STRIDE);
  flattenBoxes(boxes, flat, 0);
  const boxLabels = new Uint8Array(boxes.length).fill(1);
  const out = new Uint8Array(width * height);
  classifyTexels(rgba, width, height, flat, boxLabels, boxes.length, out, undefined);
  return out;
}

/**
 * Rule indices in the order overlaps are decided: higher priority first, ties by array order.
 * Exported because the clean-up composes cleaned masks in the same order.
 */
export function ruleOrder(priorities: readonly number[]): number[] {
  const order = priorities.map((_, i) => i);
  order.sort((a, b) => priorities[b] - priorities[a] || a - b);
  return order;
}

interface CompiledRules {
  boxes: Float64Array;
  boxLabels: Uint8Array;
  boxCount: number;
}

/** Boxes of all rules flattened in decision order (priority, then rule order), each with its label. */
function compileRules(rules: readonly RegionRule[]): CompiledRules {
  if (rules.length > 255) throw new RangeError(`at most 255 region rules fit 8-bit labels, got ${rules.length}`);
  const order = ruleOrder(rules.map((r) => r.priority));
  let boxCount = 0;
  for (const r of rules) boxCount += r.boxes.length;
  const boxes = new Float64Array(boxCount * BOX_STRIDE);
  const boxLabels = new Uint8Array(boxCount);
  let at = 0;
  for (const ri of order) {
    const rb = rules[ri].boxes;
    flattenBoxes(rb, boxes, at);
    boxLabels.fill(ri + 1, at, at + rb.length);
    at += rb.length;
  }
  return { boxes, boxLabels, boxCount };
}

/**
 * Label image for several regions: 0 = no rule, i = `rules[i-1]`. Where boxes of several rules
 * hold a texel, the rule with the higher `priority` wins, ties by order in `rules`.
 * At most 255 rules (labels are bytes, matching the 8-bit segmentation PNG).
 */
export function segmentRegions(
  rgba: RgbaBytes, width: number, height: number,
  rules: readonly RegionRule[], options?: SegmentRegionsOptions,
): Uint8Array {
  checkImage(rgba, width, height);
  const { boxes, boxLabels, boxCount } = compileRules(rules);
  const out = options?.out ?? new Uint8Array(width * height);
  if (out.length < width * height) throw new RangeError(`out holds ${out.length} labels, needs ${width * height}`);
  classifyTexels(rgba, width, height, boxes, boxLabels, boxCount, out, options);
  return out;
}

export interface SegmentRegionsBitsOptions {
  signal?: AbortFlag;
  onProgress?: ProgressCallback;
  /** Non-zero = covered; texels outside get no label and their colour is not even converted. */
  coverage?: Uint8Array;
  /** With `coverage`: receives the coverage packed into bits (saves the morphology a pass). */
  coverageBitsOut?: BitMask;
}

/**
 * `segmentRegions` straight into one bit mask per rule (`result[i]` = texels labelled i + 1),
 * the form the morphology works on; saves writing and re-reading a byte per texel.
 */
export function segmentRegionsToBitMasks(
  rgba: RgbaBytes, width: number, height: number,
  rules: readonly RegionRule[], options?: SegmentRegionsBitsOptions,
): BitMask[] {
  checkImage(rgba, width, height);
  const { boxes, boxLabels, boxCount } = compileRules(rules);
  const coverage = options?.coverage;
  if (coverage && coverage.length < width * height) throw new RangeError(`coverage holds ${coverage.length} texels, needs ${width * height}`);
  const labelCount = rules.length;
  const masks: BitMask[] = [];
  const maskWords: Int32Array[] = [];
  for (let l = 0; l < labelCount; l++) {
    const m = createBitMask(width, height);
    masks.push(m);
    maskWords.push(m.words);
  }
  const wpr = (width + 31) >>> 5;
  const acc = new Int32Array(labelCount + 1);
  const hsv = new Float64Array(3);
  const memo = width * height < MEMO_MIN_TEXELS ? null : labelCount < 255 ? new Uint8Array(1 << 24) : new Uint16Array(1 << 24);
  const signal = options?.signal;
  const onProgress = options?.onProgress;
  let prevKey = -1;
  let prevLabel = 0;
  const covWords = options?.coverageBitsOut?.words;
  const texels = texelWords(rgba, width * height);
  for (let y = 0; y < height; y++) {
    if ((y & (ROWS_PER_CHECK - 1)) === 0) {
      if (signal?.aborted) throw new SegmentationAbortedError('hsv');
      onProgress?.(y / height, 'hsv');
    }
    const rowOff = y * width;
    for (let j = 0; j < wpr; j++) {
      const x0 = j << 5;
      const x1 = Math.min(width, x0 + 32);
      // Labels come in runs: collect the current run's bits in a register, spill on change.
      let runLabel = 0;
      let runBits = 0;
      let covBits = 0;
      for (let x = x0, bit = 0; x < x1; x++, bit++) {
        const i = rowOff + x;
        if (coverage !== undefined) {
          if (coverage[i] === 0) continue;
          covBits |= 1 << bit;
        }
        const key = texels[i] & 0xffffff;
        if (key !== prevKey) {
          prevKey = key;
          const m = memo === null ? 0 : memo[key];
          if (m !== 0) {
            prevLabel = m - 1;
          } else {
            rgbToHsvInto(UNIT_FROM_BYTE[key & 255], UNIT_FROM_BYTE[(key >>> 8) & 255], UNIT_FROM_BYTE[key >>> 16], hsv, 0);
            prevLabel = firstBoxHit(boxes, boxLabels, boxCount, hsv[0], hsv[1], hsv[2]);
            if (memo !== null) memo[key] = prevLabel + 1;
          }
        }
        if (prevLabel !== runLabel) {
          acc[runLabel] |= runBits;
          runLabel = prevLabel;
          runBits = 0;
        }
        runBits |= 1 << bit;
      }
      acc[runLabel] |= runBits; // acc[0] collects unlabelled texels and is ignored
      const w = y * wpr + j;
      if (covWords !== undefined) covWords[w] = covBits;
      for (let l = 1; l <= labelCount; l++) {
        maskWords[l - 1][w] = acc[l];
        acc[l] = 0;
      }
    }
  }
  onProgress?.(1, 'hsv');
  return masks;
}
