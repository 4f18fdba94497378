// How much of the object each region covers: texel counts in the atlas, and, given the mesh,
// surface area in model units^2. Atlas texels are not equal-area on the surface (charts are
// scaled unevenly), so each triangle's 3D area is shared over the texels it owns.
import { rasteriseTriangle, triangleCount, trianglePixels } from './uvRaster';
import type { SpanCallback, TriangleIndices } from './uvRaster';

export interface RegionArea {
  texels: number;
  /** texels / (width * height). */
  texelFraction: number;
  /** Model units^2; NaN when no mesh was given. */
  surfaceArea: number;
  /** surfaceArea / total triangle area of the mesh; NaN when no mesh was given. */
  surfaceFraction: number;
}

export interface AreaMesh {
  /** xyz per vertex. */
  positions: Float32Array;
  /** uv per vertex, glTF convention (v down, see uvRaster). */
  uvs: Float32Array;
  indices: TriangleIndices;
}

/**
 * Per region (result[i - 1] for label i, i = 1..regionCount): texel count and fraction and, with a
 * mesh, the surface area: each triangle's area is split equally over the texels whose centres it
 * holds (a triangle holding no centre gives its area to the texels it touches), then summed by label.
 * Area falling on texels of label 0 or above regionCount counts in the total only.
 */
export function regionAreaStats(
  labels: Uint8Array, width: number, height: number, regionCount: number, mesh?: AreaMesh,
): RegionArea[] {
  const n = width * height;
  if (labels.length < n) throw new RangeError(`labels hold ${labels.length} texels, ${width} x ${height} needs ${n}`);
  const texels = new Float64Array(256);
  for (let i = 0; i < n; i++) texels[labels[i]]++;
  const area = new Float64Array(256);
  let totalArea = 0;
  if (mesh) {
    const { positions, uvs, indices } = mesh;
    const tri = triangleCount(uvs, indices);
    const corners = new Float64Array(6);
    // Texels per label within the current triangle; only the labels it touched are reset.
    const hist = new Float64Array(256);
    const touched = new Uint8Array(256);
    let nTouched = 0;
    let owned = 0;
    const count: SpanCallback = (y, x0, x1) => {
      owned += x1 - x0 + 1;
      const row = y * width;
      for (let x = x0; x <= x1; x++) {
        const l = labels[row + x];
        if (hist[l] === 0) touched[nTouched++] = l;
        hist[l]++;
      }
    };
    for (let t = 0; t < tri; t++) {
      const ia = indices ? indices[3 * t] : 3 * t;
      const ib = indices ? indices[3 * t + 1] : 3 * t + 1;
      const ic = indices ? indices[3 * t + 2] : 3 * t + 2;
      const ux = positions[3 * ib] - positions[3 * ia];
      const uy = positions[3 * ib + 1] - positions[3 * ia + 1];
      const uz = positions[3 * ib + 2] - positions[3 * ia + 2];
      const vx = positions[3 * ic] - positions[3 * ia];
      const vy = positions[3 * ic + 1] - positions[3 * ia + 1];
      const vz = positions[3 * ic + 2] - positions[3 * ia + 2];
      const cx = uy * vz - uz * vy;
      const cy = uz * vx - ux * vz;
      const cz = ux * vy - uy * vx;
      const a = 0.5 * Math.sqrt(cx * cx + cy * cy + cz * cz);
      totalArea += a;
      if (a === 0) continue;
      trianglePixels(uvs, indices, t, width, height, corners);
      owned = 0;
      rasteriseTriangle(corners[0], corners[1], corners[2], corners[3], corners[4], corners[5], width, height, 'centre', count);
      if (owned === 0) {
        rasteriseTriangle(corners[0], corners[1], corners[2], corners[3], corners[4], corners[5], width, height, 'conservative', count);
      }
      if (owned === 0) continue; // entirely outside the image
      const perTexel = a / owned;
      for (let k = 0; k < nTouched; k++) {
        const l = touched[k];
        area[l] += hist[l] * perTexel;
        hist[l] = 0;
      }
      nTouched = 0;
    }
  }
  const out: RegionArea[] = [];
  for (let l = 1; l <= regionCount; l++) {
    out.push({
      texels: texels[l],
      texelFraction: n > 0 ? texels[l] / n : 0,
      surfaceArea: mesh ? area[l] : NaN,
      surfaceFraction: mesh ? (totalArea > 0 ? area[l] / totalArea : 0) : NaN,
    });
  }
  return out;
}
