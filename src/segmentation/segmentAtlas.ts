// The whole atlas segmentation in one call, shared by the curator's Worker and the bake CLI:
// eq. 1 per region (covered texels only) -> opening + closing per label within the UV coverage ->
// drop small components -> fill small holes -> dilate every chart's labels into its gutter.
import { fillHoles, removeSmallComponents } from './components';
import type { Connectivity } from './components';
import { createBitMask } from './bitMask';
import type { BitMask } from './bitMask';
import { fillGutterInPlace } from './gutterDilation';
import { segmentRegionsToBitMasks } from './hsvRules';
import { openCloseBitMasks } from './morphology';
import type { StructuringElement } from './morphology';
import { SegmentationAbortedError } from './types';
import type { AbortFlag, ProgressCallback, RegionRule, RgbaBytes } from './types';
import { rasteriseUvCoverage } from './uvRaster';
import type { TriangleIndices } from './uvRaster';

export interface SegmentAtlasOptions {
  rules: readonly RegionRule[];
  /** Opening radius in texels (removes specks); default 1. */
  openRadius?: number;
  /** Closing radius in texels (closes gaps), after the opening; default 1. */
  closeRadius?: number;
  /** Default 'disc'. */
  element?: StructuringElement;
  /** Components of a region smaller than this become 0; default 0 (keep all). */
  minComponentTexels?: number;
  /** Enclosed 0 components up to this size take the surrounding label; default 0 (none). */
  maxHoleTexels?: number;
  /** Connectivity of region components (holes use the dual one); default 8. */
  connectivity?: Connectivity;
  /** Coverage mask (non-zero = sampled by the mesh). Without it and `uv`, the whole atlas counts as covered. */
  coverage?: Uint8Array;
  /** UV layout to rasterise the coverage from, when `coverage` is not given. */
  uv?: { uvs: Float32Array; indices: TriangleIndices };
  /** Gutter dilation radius in texels (see gutterPaddingForMipLevel); default 4, unused without coverage. */
  gutterPx?: number;
  onProgress?: ProgressCallback;
  signal?: AbortFlag;
}

export interface SegmentAtlasResult {
  /** label-ids: 0 = not fugitive, i = rules[i-1]. */
  labels: Uint8Array;
  width: number;
  height: number;
  coverage: Uint8Array | null;
  /** Wall time per stage, ms. */
  timingsMs: Record<string, number>;
}

interface Stage {
  name: string;
  /** Share of the whole run, for progress. */
  weight: number;
  run: () => void;
}

function planStages(rgba: RgbaBytes, width: number, height: number, o: SegmentAtlasOptions, result: SegmentAtlasResult): Stage[] {
  const openRadius = o.openRadius ?? 1;
  const closeRadius = o.closeRadius ?? 1;
  const priorities = o.rules.map((r) => r.priority);
  let coverage: Uint8Array | null = o.coverage ?? null;
  let covBits: BitMask | undefined;
  let masks: BitMask[] = [];
  const cleanOpts = () => ({ connectivity: o.connectivity ?? 8, coverage: coverage ?? undefined });
  let done = 0;
  let current = 0; // normalised weight of the running stage
  const report = (stage: string, within: number): void => {
    o.onProgress?.(Math.min(1, done + within * current), stage);
  };
  const stages: Stage[] = [];
  if (!coverage && o.uv) {
    stages.push({ name: 'coverage', weight: 0.05, run: () => {
      coverage = rasteriseUvCoverage(o.uv!.uvs, o.uv!.indices, width, height);
    } });
  }
  // Texels outside the coverage are never classified: gutter colours are arbitrary. The pass
  // also packs the coverage into bits for the morphology and the gutter.
  stages.push({ name: 'hsv', weight: 0.45, run: () => {
    if (coverage) covBits = createBitMask(width, height);
    masks = segmentRegionsToBitMasks(rgba, width, height, o.rules, {
      signal: o.signal,
      coverage: coverage ?? undefined,
      coverageBitsOut: covBits,
      onProgress: (f) => report('hsv', f),
    });
  } });
  // Per label, confined to the coverage (so it also restricts the labels to it), then composed by priority.
  stages.push({ name: 'morphology', weight: 0.2, run: () => {
    result.labels = openCloseBitMasks(masks, width, height, openRadius, closeRadius, o.element ?? 'disc', priorities, covBits);
    masks = [];
  } });
  if ((o.minComponentTexels ?? 0) > 1) {
    stages.push({ name: 'components', weight: 0.1, run: () => {
      result.labels = removeSmallComponents(result.labels, width, height, o.minComponentTexels!, cleanOpts());
    } });
  }
  if ((o.maxHoleTexels ?? 0) > 0) {
    stages.push({ name: 'holes', weight: 0.1, run: () => {
      result.labels = fillHoles(result.labels, width, height, o.maxHoleTexels!, cleanOpts());
    } });
  }
  stages.push({ name: 'gutter', weight: 0.1, run: () => {
    result.coverage = coverage;
    if (coverage && covBits) {
      const r = Math.min(Math.ceil(o.gutterPx ?? 4), Math.max(width, height));
      fillGutterInPlace(result.labels, coverage, covBits, width, height, r);
    }
  } });
  const total = stages.reduce((s, st) => s + st.weight, 0);
  return stages.map((st) => {
    const weight = st.weight / total;
    return { name: st.name, weight, run: () => {
      if (o.signal?.aborted) throw new SegmentationAbortedError(st.name);
      current = weight;
      const t0 = performance.now();
      st.run();
      result.timingsMs[st.name] = performance.now() - t0;
      done += weight;
      o.onProgress?.(Math.min(1, done), st.name);
    } };
  });
}

function checkInput(rgba: RgbaBytes, width: number, height: number, o: SegmentAtlasOptions): void {
  if (rgba.length < width * height * 4) throw new RangeError(`rgba holds ${rgba.length} bytes, ${width} x ${height} RGBA needs ${width * height * 4}`);
  if (o.coverage && o.coverage.length < width * height) throw new RangeError(`coverage holds ${o.coverage.length} texels, needs ${width * height}`);
}

/** Synchronous pipeline (CLI, tests). Throws SegmentationAbortedError when `signal.aborted` is seen. */
export function segmentAtlasSync(rgba: RgbaBytes, width: number, height: number, options: SegmentAtlasOptions): SegmentAtlasResult {
  checkInput(rgba, width, height, options);
  const result: SegmentAtlasResult = { labels: new Uint8Array(0), width, height, coverage: options.coverage ?? null, timingsMs: {} };
  for (const stage of planStages(rgba, width, height, options, result)) stage.run();
  return result;
}

/**
 * The same pipeline, yielding to the event loop between stages so a Worker can receive an abort
 * message (and set `signal.aborted`) while it runs.
 */
export async function segmentAtlas(rgba: RgbaBytes, width: number, height: number, options: SegmentAtlasOptions): Promise<SegmentAtlasResult> {
  checkInput(rgba, width, height, options);
  const result: SegmentAtlasResult = { labels: new Uint8Array(0), width, height, coverage: options.coverage ?? null, timingsMs: {} };
  for (const stage of planStages(rgba, width, height, options, result)) {
    await new Promise<void>((resolve) => setTimeout(resolve, 0));
    stage.run();
  }
  return result;
}
