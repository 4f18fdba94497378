// Triangulates every panel as a regular grid in (s, t), maps (s, t) linearly into its atlas chart,
// and derives per-vertex normals and tangents, giving the arrays the GLB writer stores.
import type { AtlasLayout } from './atlasLayout';
import type { Panel } from './garment';
import { computeTangents } from './tangents';

export interface MeshArrays {
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly tangents: Float32Array;
  readonly uvs: Float32Array;
  readonly indices: Uint32Array;
  /** Panel index of each triangle (for the photo renderer). */
  readonly trianglePanel: Uint16Array;
  /** Fabric (s, t) of each vertex. */
  readonly st: Float32Array;
}

/** Grid resolution per panel for roughly targetTriangles in all. */
export function panelGrid(panels: readonly Panel[], targetTriangles: number): Array<[number, number]> {
  const area = panels.reduce((a, p) => a + p.widthM * p.heightM, 0);
  const cellM = Math.sqrt((2 * area) / targetTriangles);
  return panels.map((p) => [Math.max(2, Math.round(p.widthM / cellM)), Math.max(2, Math.round(p.heightM / cellM))]);
}

export function buildGarmentMesh(panels: readonly Panel[], layout: AtlasLayout, targetTriangles: number): MeshArrays {
  const grids = panelGrid(panels, targetTriangles);
  let nVert = 0;
  let nTri = 0;
  for (const [nu, nv] of grids) {
    nVert += (nu + 1) * (nv + 1);
    nTri += 2 * nu * nv;
  }
  const positions = new Float32Array(nVert * 3);
  const uvs = new Float32Array(nVert * 2);
  const st = new Float32Array(nVert * 2);
  const indices = new Uint32Array(nTri * 3);
  const trianglePanel = new Uint16Array(nTri);
  const p = new Float64Array(3);
  let v = 0;
  let tri = 0;
  panels.forEach((panel, pi) => {
    const [nu, nv] = grids[pi];
    const chart = layout.charts[pi];
    const base = v;
    for (let j = 0; j <= nv; j++) {
      const t = j / nv;
      for (let i = 0; i <= nu; i++) {
        const s = i / nu;
        panel.position(s, t, p);
        positions[v * 3] = p[0];
        positions[v * 3 + 1] = p[1];
        positions[v * 3 + 2] = p[2];
        uvs[v * 2] = (chart.x0 + s * chart.w) / layout.sizePx;
        uvs[v * 2 + 1] = (chart.y0 + t * chart.h) / layout.sizePx;
        st[v * 2] = s;
        st[v * 2 + 1] = t;
        v++;
      }
    }
    for (let j = 0; j < nv; j++) {
      for (let i = 0; i < nu; i++) {
        const a = base + j * (nu + 1) + i;
        const b = a + 1;
        const c = a + (nu + 1);
        const d = c + 1;
        // (a, c, b): d/dt x d/ds points out of the garment for panels seen from outside.
        indices.set([a, c, b, b, c, d], tri * 3);
        trianglePanel[tri] = pi;
        trianglePanel[tri + 1] = pi;
        tri += 2;
      }
    }
  });
  const normals = computeNormals(positions, indices);
  const tangents = computeTangents(positions, normals, uvs, indices);
  return { positions, normals, tangents, uvs, indices, trianglePanel, st };
}

/** Area-weighted vertex normals. */
export function computeNormals(positions: Float32Array, indices: Uint32Array): Float32Array {
  const n = new Float64Array(positions.length);
  for (let k = 0; k < indices.length; k += 3) {
    const a = indices[k] * 3;
    const b = indices[k + 1] * 3;
    const c = indices[k + 2] * 3;
    const ux = positions[b] - positions[a];
    const uy = positions[b + 1] - positions[a + 1];
    const uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a];
    const vy = positions[c + 1] - positions[a + 1];
    const vz = positions[c + 2] - positions[a + 2];
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    for (const o of [a, b, c]) {
      n[o] += nx;
      n[o + 1] += ny;
      n[o + 2] += nz;
    }
  }
  const out = new Float32Array(positions.length);
  for (let i = 0; i < n.length; i += 3) {
    const l = Math.hypot(n[i], n[i + 1], n[i + 2]) || 1;
    out[i] = n[i] / l;
    out[i + 1] = n[i + 1] / l;
    out[i + 2] = n[i + 2] / l;
  }
  return out;
}
