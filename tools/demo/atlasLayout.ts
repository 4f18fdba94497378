// Packs one rectangular UV chart per panel into a square atlas with gutters, at one texel density
// for the whole garment (found by bisection), so a texel covers the same cloth everywhere.
import type { Panel } from './garment';

export interface ChartRect {
  /** Texel rectangle [x0, x0 + w) x [y0, y0 + h) in the atlas (y down, as glTF v). */
  readonly x0: number;
  readonly y0: number;
  readonly w: number;
  readonly h: number;
}

export interface AtlasLayout {
  readonly sizePx: number;
  readonly gutterPx: number;
  /** Cloth metres per texel. */
  readonly texelM: number;
  readonly charts: readonly ChartRect[];
}

function shelfPack(sizes: ReadonlyArray<[number, number]>, sizePx: number, gutterPx: number): ChartRect[] | null {
  const order = sizes.map((_, i) => i).sort((a, b) => sizes[b][1] - sizes[a][1] || sizes[b][0] - sizes[a][0] || a - b);
  const out: ChartRect[] = new Array(sizes.length);
  let x = gutterPx;
  let y = gutterPx;
  let shelfH = 0;
  for (const i of order) {
    const [w, h] = sizes[i];
    if (x + w + gutterPx > sizePx) {
      x = gutterPx;
      y += shelfH + gutterPx;
      shelfH = 0;
    }
    if (x + w + gutterPx > sizePx || y + h + gutterPx > sizePx) return null;
    out[i] = { x0: x, y0: y, w, h };
    x += w + gutterPx;
    shelfH = Math.max(shelfH, h);
  }
  return out;
}

export function layoutAtlas(panels: readonly Panel[], sizePx: number, gutterPx: number): AtlasLayout {
  const sizesAt = (texelM: number): Array<[number, number]> =>
    panels.map((p) => [Math.ceil(p.widthM / texelM), Math.ceil(p.heightM / texelM)]);
  let lo = 1e-5; // too fine: does not fit
  let hi = 1; // coarse: fits
  for (let i = 0; i < 60; i++) {
    const mid = Math.sqrt(lo * hi);
    if (shelfPack(sizesAt(mid), sizePx, gutterPx)) hi = mid;
    else lo = mid;
  }
  const charts = shelfPack(sizesAt(hi), sizePx, gutterPx);
  if (!charts) throw new Error('atlas layout failed');
  return { sizePx, gutterPx, texelM: hi, charts };
}
