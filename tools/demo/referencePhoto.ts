// Dated reference photographs: orthographic renders of the garment's front or reverse, the cloth
// recomputed (rich world) at the dose and age of that year and seen through that day's light and camera white-balance
// error, with an 18 % grey card in a corner photographed under the same cast.
import { linearToSrgb8 } from './captureColour';
import type { FabricSample, Garment } from './garment';
import type { MeshArrays } from './garmentMesh';
import { Prng } from './prng';
import type { RichCapture } from './richCapture';
import type { RichWorld } from './richWorld';

export interface PhotoResult {
  width: number;
  height: number;
  rgb: Uint8Array;
  /** Polygon (photo pixels) of a patch of fugitive ground, and of the grey card. */
  region: Array<[number, number]>;
  greyPatch: Array<[number, number]>;
}

export interface PhotoOptions {
  side: 'front' | 'reverse';
  widthPx: number;
  /** Object dose at exposure 1 on that day, lx h. */
  doseLuxHours: number;
  /** Camera for the cloth (at that day's age of the cloth), plus the linear RGB of the backdrop and of the grey card under the same light. */
  camera: RichCapture;
  backdropLinear: readonly [number, number, number];
  greyLinear: readonly [number, number, number];
  /** Which panel, and the (s, t) rectangle of it, the region polygon outlines. */
  regionPanel: number;
  regionSt: [number, number, number, number];
  seed: number;
}

export function renderPhoto(garment: Garment, mesh: MeshArrays, world: RichWorld, o: PhotoOptions): PhotoResult {
  const flip = o.side === 'reverse' ? -1 : 1;
  // Image x follows world x seen from the front, -x seen from behind; image y down.
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  const P = mesh.positions;
  for (let i = 0; i < P.length; i += 3) {
    const x = flip * P[i];
    minX = Math.min(minX, x);
    maxX = Math.max(maxX, x);
    minY = Math.min(minY, P[i + 1]);
    maxY = Math.max(maxY, P[i + 1]);
  }
  const margin = 0.08 * (maxX - minX);
  const metresPerPx = (maxX - minX + 2 * margin) / o.widthPx;
  const width = o.widthPx;
  const height = Math.ceil((maxY - minY + 2 * margin) / metresPerPx);
  const toPx = (x: number, y: number): [number, number] => [(flip * x - minX + margin) / metresPerPx, (maxY + margin - y) / metresPerPx];
  const depth = new Float32Array(width * height).fill(-Infinity);
  const pixPanel = new Int16Array(width * height).fill(-1);
  const pixS = new Float32Array(width * height);
  const pixT = new Float32Array(width * height);
  const pixLight = new Float32Array(width * height);
  const I = mesh.indices;
  const sx = new Float64Array(3), sy = new Float64Array(3), sz = new Float64Array(3);
  for (let tri = 0; tri < I.length / 3; tri++) {
    const v = [I[tri * 3], I[tri * 3 + 1], I[tri * 3 + 2]];
    for (let k = 0; k < 3; k++) {
      const [px, py] = toPx(P[v[k] * 3], P[v[k] * 3 + 1]);
      sx[k] = px;
      sy[k] = py;
      sz[k] = flip * P[v[k] * 3 + 2];
    }
    const area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
    if (area === 0) continue;
    const x0 = Math.max(0, Math.floor(Math.min(sx[0], sx[1], sx[2])));
    const x1 = Math.min(width - 1, Math.ceil(Math.max(sx[0], sx[1], sx[2])));
    const y0 = Math.max(0, Math.floor(Math.min(sy[0], sy[1], sy[2])));
    const y1 = Math.min(height - 1, Math.ceil(Math.max(sy[0], sy[1], sy[2])));
    for (let y = y0; y <= y1; y++) {
      const cy = y + 0.5;
      for (let x = x0; x <= x1; x++) {
        const cx = x + 0.5;
        const w0 = ((sx[1] - cx) * (sy[2] - cy) - (sx[2] - cx) * (sy[1] - cy)) / area;
        const w1 = ((sx[2] - cx) * (sy[0] - cy) - (sx[0] - cx) * (sy[2] - cy)) / area;
        const w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const z = w0 * sz[0] + w1 * sz[1] + w2 * sz[2];
        const k = y * width + x;
        if (z <= depth[k]) continue;
        depth[k] = z;
        pixPanel[k] = mesh.trianglePanel[tri];
        pixS[k] = w0 * mesh.st[v[0] * 2] + w1 * mesh.st[v[1] * 2] + w2 * mesh.st[v[2] * 2];
        pixT[k] = w0 * mesh.st[v[0] * 2 + 1] + w1 * mesh.st[v[1] * 2 + 1] + w2 * mesh.st[v[2] * 2 + 1];
        const nz = flip * (w0 * mesh.normals[v[0] * 3 + 2] + w1 * mesh.normals[v[1] * 3 + 2] + w2 * mesh.normals[v[2] * 3 + 2]);
        // Soft frontal studio light: a gentle fall-off where the cloth turns away.
        pixLight[k] = 0.72 + 0.28 * Math.abs(nz);
      }
    }
  }
  const rgb = new Uint8Array(width * height * 3);
  const nE = garment.endmembers.length;
  const sample: FabricSample = { abundance0: new Float64Array(nE), exposure: 0, shading: 1, label: 0 };
  const lin = new Float64Array(3);
  const rng = new Prng(o.seed ^ 0x9047);
  const footprintMm = metresPerPx * 1000;
  const card = Math.round(0.07 * width);
  const cardX0 = Math.round(0.03 * width);
  const cardY0 = height - Math.round(0.03 * width) - card;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const k = y * width + x;
      const pi = pixPanel[k];
      if (x >= cardX0 && x < cardX0 + card && y >= cardY0 && y < cardY0 + card) {
        lin[0] = o.greyLinear[0];
        lin[1] = o.greyLinear[1];
        lin[2] = o.greyLinear[2];
      } else if (pi < 0) {
        lin[0] = o.backdropLinear[0];
        lin[1] = o.backdropLinear[1];
        lin[2] = o.backdropLinear[2];
      } else {
        garment.surface.sample(pi, pixS[k], pixT[k], footprintMm, sample);
        const panel = garment.panels[pi];
        const m = world.rateMultiplierAt(pi, pixS[k] * panel.widthM * 1000, pixT[k] * panel.heightM * 1000);
        o.camera.mixLinear(sample.abundance0, sample.exposure * o.doseLuxHours, m, sample.shading * pixLight[k], lin);
      }
      for (let c = 0; c < 3; c++) rgb[k * 3 + c] = linearToSrgb8(lin[c] * (1 + 0.01 * rng.gaussian()));
    }
  }
  const p = new Float64Array(3);
  const [s0, t0, s1, t1] = o.regionSt;
  const region: Array<[number, number]> = [[s0, t0], [s1, t0], [s1, t1], [s0, t1]].map(([s, t]) => {
    garment.panels[o.regionPanel].position(s, t, p);
    const [px, py] = toPx(p[0], p[1]);
    return [Math.round(px), Math.round(py)];
  });
  const greyPatch: Array<[number, number]> = [
    [cardX0, cardY0], [cardX0 + card, cardY0], [cardX0 + card, cardY0 + card], [cardX0, cardY0 + card],
  ];
  return { width, height, rgb, region, greyPatch };
}
