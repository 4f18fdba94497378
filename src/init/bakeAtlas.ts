// The software rasteriser of `fadeatlas init`: every triangle is drawn in the chosen UV set's atlas
// space, and each texel takes the material's base colour (factor x texture x COLOR_0) at the point
// of the surface it shows, with the texture's own UV set, transform, wrap modes and a trilinear
// level chosen from the triangle's texel footprint. Then a gutter is dilated around the charts.
import type { Primitive } from '@gltf-transform/core';
import { linearToSrgb } from '../colour';
import { rasteriseTriangle, type RasterMode } from '../segmentation/uvRaster';
import type { BaseColourSource } from './baseColourSource';
import { sampleTrilinear } from './textureSampler';
import { trianglesOf, uvArrayOf } from './uvSets';

export interface BakeInput {
  prim: Primitive;
  source: BaseColourSource;
}

export interface BakedAtlas {
  width: number;
  height: number;
  /** sRGB8 RGBA, alpha 255. */
  rgba: Uint8Array;
  /** 1 where a triangle covers the texel, else 0 (the gutter). */
  coverage: Uint8Array;
}

/** Per-draw state the span callback reads, so no closure is made per triangle. */
interface DrawState {
  lin: Float32Array;
  written: Uint8Array;
  width: number;
  height: number;
  // target triangle in pixels, and its barycentric denominator
  ax: number; ay: number; bx: number; by: number; cx: number; cy: number; inv: number;
  // source texture coordinates at the corners (after the transform)
  su0: number; sv0: number; su1: number; sv1: number; su2: number; sv2: number;
  // vertex colours at the corners (linear RGB)
  col: Float64Array;
  lod: number;
  source: BaseColourSource;
  clampBary: boolean;
  sample: Float64Array;
}

function shade(st: DrawState, y: number, x0: number, x1: number): void {
  const px = 0.5, py = y + 0.5;
  const { source, sample, lin, written, col } = st;
  const f = source.factor;
  for (let x = x0; x <= x1; x++) {
    const i = y * st.width + x;
    if (st.clampBary && written[i]) continue;
    const qx = x + px;
    let w1 = ((qx - st.ax) * (st.cy - st.ay) - (py - st.ay) * (st.cx - st.ax)) * st.inv;
    let w2 = ((st.bx - st.ax) * (py - st.ay) - (st.by - st.ay) * (qx - st.ax)) * st.inv;
    let w0 = 1 - w1 - w2;
    if (st.clampBary) {
      // edge texels whose centre lies just outside: take the nearest point's colour, not an extrapolation
      w0 = w0 < 0 ? 0 : w0; w1 = w1 < 0 ? 0 : w1; w2 = w2 < 0 ? 0 : w2;
      const s = w0 + w1 + w2 || 1;
      w0 /= s; w1 /= s; w2 /= s;
    }
    let r = f[0], g = f[1], b = f[2];
    if (source.chain) {
      const u = w0 * st.su0 + w1 * st.su1 + w2 * st.su2;
      const v = w0 * st.sv0 + w1 * st.sv1 + w2 * st.sv2;
      sampleTrilinear(source.chain, u, v, st.lod, source.wrapS, source.wrapT, sample);
      r *= sample[0]; g *= sample[1]; b *= sample[2];
    }
    r *= w0 * col[0] + w1 * col[3] + w2 * col[6];
    g *= w0 * col[1] + w1 * col[4] + w2 * col[7];
    b *= w0 * col[2] + w1 * col[5] + w2 * col[8];
    lin[3 * i] = r; lin[3 * i + 1] = g; lin[3 * i + 2] = b;
    written[i] = 1;
  }
}

function colourArrayOf(prim: Primitive): Float32Array | null {
  const acc = prim.getAttribute('COLOR_0');
  if (!acc) return null;
  const out = new Float32Array(acc.getCount() * 3);
  const el = [0, 0, 0, 0];
  for (let i = 0; i < acc.getCount(); i++) {
    acc.getElement(i, el);
    out[3 * i] = el[0]; out[3 * i + 1] = el[1]; out[3 * i + 2] = el[2];
  }
  return out;
}

/**
 * Bakes `inputs` into a width x height atlas laid out by UV set `targetSet`. Texel centres inside a
 * triangle first ('centre'), then the texels its edges touch that no centre pass wrote
 * ('conservative', barycentrics clamped), so bilinear sampling at chart borders reads the chart's colour.
 */
export function bakeAtlas(inputs: BakeInput[], targetSet: number, width: number, height: number, gutterPx: number): BakedAtlas {
  const lin = new Float32Array(width * height * 3);
  const written = new Uint8Array(width * height);
  const st: DrawState = {
    lin, written, width, height, ax: 0, ay: 0, bx: 0, by: 0, cx: 0, cy: 0, inv: 0,
    su0: 0, sv0: 0, su1: 0, sv1: 0, su2: 0, sv2: 0, col: new Float64Array(9), lod: 0,
    source: inputs[0]?.source, clampBary: false, sample: new Float64Array(4),
  };
  const onSpan = (y: number, x0: number, x1: number): void => shade(st, y, x0, x1);
  for (const mode of ['centre', 'conservative'] as RasterMode[]) {
    st.clampBary = mode === 'conservative';
    for (const { prim, source } of inputs) {
      const tgt = uvArrayOf(prim, targetSet);
      const src = uvArrayOf(prim, source.texCoord) ?? tgt;
      if (!tgt || !src) continue;
      const colours = colourArrayOf(prim);
      const idx = trianglesOf(prim);
      const m = source.transform;
      const tw = source.chain ? source.chain.levels[0].width : 1;
      const th = source.chain ? source.chain.levels[0].height : 1;
      st.source = source;
      for (let t = 0; t + 2 < idx.length; t += 3) {
        const a = idx[t], b = idx[t + 1], c = idx[t + 2];
        st.ax = tgt[2 * a] * width; st.ay = tgt[2 * a + 1] * height;
        st.bx = tgt[2 * b] * width; st.by = tgt[2 * b + 1] * height;
        st.cx = tgt[2 * c] * width; st.cy = tgt[2 * c + 1] * height;
        const det = (st.bx - st.ax) * (st.cy - st.ay) - (st.by - st.ay) * (st.cx - st.ax);
        if (!(Math.abs(det) > 1e-12)) continue; // degenerate in the atlas: it shows no texel
        st.inv = 1 / det;
        const corner = (k: number): [number, number] => {
          const u = src[2 * k], v = src[2 * k + 1];
          return [m[0] * u + m[1] * v + m[2], m[3] * u + m[4] * v + m[5]];
        };
        [st.su0, st.sv0] = corner(a); [st.su1, st.sv1] = corner(b); [st.su2, st.sv2] = corner(c);
        // Texture texels per atlas texel: the affine map's Jacobian, from two edges (area ratio's square root).
        const srcArea = Math.abs((st.su1 - st.su0) * tw * (st.sv2 - st.sv0) * th - (st.sv1 - st.sv0) * th * (st.su2 - st.su0) * tw);
        const e1 = Math.hypot((st.su1 - st.su0) * tw, (st.sv1 - st.sv0) * th) / Math.max(1e-12, Math.hypot(st.bx - st.ax, st.by - st.ay));
        const e2 = Math.hypot((st.su2 - st.su0) * tw, (st.sv2 - st.sv0) * th) / Math.max(1e-12, Math.hypot(st.cx - st.ax, st.cy - st.ay));
        const areaScale = Math.sqrt(srcArea / Math.abs(det));
        st.lod = Math.log2(Math.max(1e-12, Math.max(areaScale, Math.min(e1, e2))));
        for (let k = 0; k < 3; k++) {
          const v = k === 0 ? a : k === 1 ? b : c;
          st.col[3 * k] = colours ? colours[3 * v] : 1;
          st.col[3 * k + 1] = colours ? colours[3 * v + 1] : 1;
          st.col[3 * k + 2] = colours ? colours[3 * v + 2] : 1;
        }
        rasteriseTriangle(st.ax, st.ay, st.bx, st.by, st.cx, st.cy, width, height, mode, onSpan);
      }
    }
  }
  const coverage = written.slice();
  dilateLinearRgb(lin, written, width, height, gutterPx);
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    for (let c = 0; c < 3; c++) {
      const v = linearToSrgb(Math.min(1, Math.max(0, lin[3 * i + c])));
      rgba[4 * i + c] = Math.round(v * 255);
    }
    rgba[4 * i + 3] = 255;
  }
  return { width, height, rgba, coverage };
}

/**
 * Gutter: `rings` passes, each giving every unwritten texel next to a written one (8-neighbourhood)
 * the mean of those neighbours, so mipmaps and bilinear taps at chart borders read the chart's colour,
 * not black. Texels further out take the mean colour of the charts.
 */
export function dilateLinearRgb(lin: Float32Array, written: Uint8Array, width: number, height: number, rings: number): void {
  const next = new Uint8Array(written.length);
  for (let r = 0; r < rings; r++) {
    next.set(written);
    let changed = false;
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const i = y * width + x;
        if (written[i]) continue;
        let n = 0, sr = 0, sg = 0, sb = 0;
        for (let dy = -1; dy <= 1; dy++) {
          const yy = y + dy;
          if (yy < 0 || yy >= height) continue;
          for (let dx = -1; dx <= 1; dx++) {
            const xx = x + dx;
            if (xx < 0 || xx >= width || (dx === 0 && dy === 0)) continue;
            const j = yy * width + xx;
            if (!written[j]) continue;
            n++; sr += lin[3 * j]; sg += lin[3 * j + 1]; sb += lin[3 * j + 2];
          }
        }
        if (n) { lin[3 * i] = sr / n; lin[3 * i + 1] = sg / n; lin[3 * i + 2] = sb / n; next[i] = 1; changed = true; }
      }
    }
    written.set(next);
    if (!changed) break;
  }
  let n = 0, sr = 0, sg = 0, sb = 0;
  for (let i = 0; i < written.length; i++) if (written[i]) { n++; sr += lin[3 * i]; sg += lin[3 * i + 1]; sb += lin[3 * i + 2]; }
  if (!n) return;
  for (let i = 0; i < written.length; i++) if (!written[i]) { lin[3 * i] = sr / n; lin[3 * i + 1] = sg / n; lin[3 * i + 2] = sb / n; }
}
