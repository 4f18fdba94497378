// The segmentation overlay across a UV seam, in real Chromium: a purpose-built quad whose two halves
// are separate UV charts (the right one ringed by region-coloured gutter) is baked with the CLI and
// viewed across the seam from close up (texels magnified) to a few pixels (mip ~5) and at grazing
// angles; no tint may appear on the right side beyond a 1-pixel antialiasing band. A deliberately
// bad segmentation (the right chart's gutter labelled) must fail the same check, so the check works.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { canvasRgba, pngOf } from './pixels';
import type { Page } from 'playwright-core';
import { waitForReady, useChromium } from './chromium';
import { bake, DEFAULT_BAKE_OPTIONS } from '../../tools/cli';
import { decodeSegmentationPng, encodeSegmentationPng } from '../../src/segmentation';
import { LEFT_CHART, RIGHT_CHART, SEAM_ATLAS_PX, writeSeamObject } from './fixtures/seamObject';

const baseUrl = inject('baseUrl');
const VIEW = { width: 640, height: 480 };
const outDir = new URL('../../test-results/', import.meta.url);
/** Pixels whose centre lies this far right of the seam line may be mixed by antialiasing. */
const AA_BAND_PX = 1;
/** The region labels dilated by the bad segmentation into the right chart's gutter, in texels. */
const BAD_RING_PX = 8;

const chromium = useChromium({ beforeAll, afterAll });
let work: string;
let goodFolder: string;
let badFolder: string;

beforeAll(async () => {
  mkdirSync(outDir, { recursive: true });
  work = mkdtempSync(join(tmpdir(), 'fadeatlas-seam-'));
  goodFolder = join(work, 'seam-good');
  writeSeamObject(goodFolder, 'seam-good');
  await bake(join(goodFolder, 'object.json'), DEFAULT_BAKE_OPTIONS);
  // The bad twin: the baked labels, plus the region label over the right chart's gutter ring, as a
  // bake that classified gutter texels by their (region-coloured) atlas colour would leave it.
  badFolder = join(work, 'seam-bad');
  cpSync(goodFolder, badFolder, { recursive: true });
  const manifest = JSON.parse(readFileSync(join(badFolder, 'object.json'), 'utf8')) as { id: string; segmentation: { path: string } };
  manifest.id = 'seam-bad';
  writeFileSync(join(badFolder, 'object.json'), JSON.stringify(manifest, null, 2));
  const seg = decodeSegmentationPng(new Uint8Array(readFileSync(join(badFolder, manifest.segmentation.path))));
  const [x0, y0, x1, y1] = RIGHT_CHART;
  for (let y = y0 - BAD_RING_PX; y < y1 + BAD_RING_PX; y++) {
    for (let x = x0 - BAD_RING_PX; x < x1 + BAD_RING_PX; x++) {
      if (x >= x0 && x < x1 && y >= y0 && y < y1) continue;
      seg.labels[y * seg.width + x] = 1;
    }
  }
  writeFileSync(join(badFolder, manifest.segmentation.path), encodeSegmentationPng(seg.labels, seg.width, seg.height));
}, 120_000);

afterAll(async () => {
  if (work) rmSync(work, { recursive: true, force: true });
});

interface Rgb {
  data: Uint8Array;
  width: number;
  height: number;
}

async function shot(page: Page, name?: string): Promise<Rgb> {
  const img = await canvasRgba(page);
  if (name) writeFileSync(new URL(`${name}.png`, outDir), pngOf(img));
  const rgb = new Uint8Array(img.width * img.height * 3);
  for (let i = 0; i < img.width * img.height; i++) {
    for (let c = 0; c < 3; c++) rgb[i * 3 + c] = img.data[i * 4 + c];
  }
  return { data: rgb, width: img.width, height: img.height };
}

async function setSlot0Tint(page: Page, rgb: number[]): Promise<void> {
  await page.evaluate((c) => {
    const root = window.fadeatlas.debug().objectRoot as { traverse(fn: (o: unknown) => void): void };
    root.traverse((o) => {
      const u = (o as { material?: { uniforms?: Record<string, { value: Float32Array }> } }).material?.uniforms?.regionOverlayColour;
      if (u) u.value.set(c, 0);
    });
  }, rgb);
}

interface ViewSpec {
  name: string;
  /** Camera distance from the seam's midpoint, in quad half-heights. */
  distance: number;
  /** Rotation of the viewing direction away from the quad's normal: about y (yaw), about x (pitch). */
  yawDeg: number;
  pitchDeg: number;
}

/** Screen positions (canvas pixels, y down) of model-space points after placing the camera. */
async function placeCamera(page: Page, view: ViewSpec, points: [number, number, number][]): Promise<[number, number][]> {
  return page.evaluate(({ view, points }) => {
    type V3 = { x: number; y: number; z: number; set(x: number, y: number, z: number): V3; clone(): V3; project(c: unknown): V3; distanceTo(v: V3): number };
    const dbg = window.fadeatlas.debug() as unknown as {
      camera: { position: V3; near: number; far: number; updateProjectionMatrix(): void; updateMatrixWorld(): void };
      controls: { target: V3; update(): void; minDistance: number; maxDistance: number; enableDamping: boolean };
      objectRoot: { traverse(fn: (o: unknown) => void): void };
    };
    let mesh: { isMesh?: boolean; updateWorldMatrix(p: boolean, c: boolean): void; localToWorld(v: V3): V3 } | undefined;
    dbg.objectRoot.traverse((o) => {
      if (!mesh && (o as { isMesh?: boolean }).isMesh) mesh = o as typeof mesh;
    });
    if (!mesh) throw new Error('no mesh under objectRoot');
    mesh.updateWorldMatrix(true, false);
    const world = (p: number[]): V3 => mesh!.localToWorld(dbg.camera.position.clone().set(p[0], p[1], p[2]));
    const centre = world([0, 0, 0]);
    const halfHeight = world([0, 1, 0]).distanceTo(world([0, -1, 0])) / 2;
    // The model's own axes in world space, so the views hold however the app places the object.
    const axis = (p: number[]): number[] => {
      const v = world(p);
      const l = v.distanceTo(centre);
      return [(v.x - centre.x) / l, (v.y - centre.y) / l, (v.z - centre.z) / l];
    };
    const [X, Y, Z] = [axis([1, 0, 0]), axis([0, 1, 0]), axis([0, 0, 1])];
    const yaw = (view.yawDeg * Math.PI) / 180;
    const pitch = (view.pitchDeg * Math.PI) / 180;
    const d = view.distance * halfHeight;
    const dir = [0, 1, 2].map((k) => Math.sin(yaw) * Math.cos(pitch) * X[k] + Math.sin(pitch) * Y[k] + Math.cos(yaw) * Math.cos(pitch) * Z[k]);
    const { camera, controls } = dbg;
    camera.near = d * 1e-3;
    camera.far = d * 10;
    camera.updateProjectionMatrix();
    controls.minDistance = 0;
    controls.maxDistance = Infinity;
    controls.enableDamping = false;
    camera.position.set(centre.x + d * dir[0], centre.y + d * dir[1], centre.z + d * dir[2]);
    controls.target.set(centre.x, centre.y, centre.z);
    controls.update();
    camera.updateMatrixWorld();
    const canvas = document.getElementById('canvas') as HTMLCanvasElement;
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    return points.map((p) => {
      const v = world(p).project(camera);
      return [((v.x + 1) / 2) * w, ((1 - v.y) / 2) * h] as [number, number];
    });
  }, { view, points });
}

interface ViewResult {
  name: string;
  quadHeightPx: number;
  halfWidthPx: number;
  texelsPerPx: number;
  mipLevel: number;
  tinted: number;
  leftInside: number;
  leftTinted: number;
  wrongSide: number;
  maxWrongDistancePx: number;
}

const len = (a: [number, number], b: [number, number]): number => Math.hypot(a[0] - b[0], a[1] - b[1]);

/** Renders one view with the two-tint trick and measures tint either side of the seam. */
async function measure(page: Page, view: ViewSpec, prefix: string): Promise<ViewResult> {
  const [top, bottom, mid, right, rightEdge, l0, l1, l2, l3] = await placeCamera(page, view, [
    [0, 1, 0], [0, -1, 0], [0, 0, 0], [0.5, 0, 0], [1, 0, 0],
    [-1, -1, 0], [0, -1, 0], [0, 1, 0], [-1, 1, 0],
  ]);
  await setSlot0Tint(page, [1, 0, 0]);
  const red = await shot(page, `${prefix}-${view.name}`);
  await setSlot0Tint(page, [0, 0, 1]);
  const blue = await shot(page);
  const { width, height } = red;
  // Signed distance from the seam line, positive on the right half's side.
  const ex = bottom[0] - top[0];
  const ey = bottom[1] - top[1];
  const el = Math.hypot(ex, ey);
  let nx = -ey / el;
  let ny = ex / el;
  if ((right[0] - top[0]) * nx + (right[1] - top[1]) * ny < 0) {
    nx = -nx;
    ny = -ny;
  }
  // Inward edge normals of the left half's screen quad, for "well inside the left half".
  const poly = [l0, l1, l2, l3];
  let area = 0;
  for (let k = 0; k < 4; k++) area += poly[k][0] * poly[(k + 1) % 4][1] - poly[(k + 1) % 4][0] * poly[k][1];
  const insideBy = (x: number, y: number): number => {
    let m = Infinity;
    for (let k = 0; k < 4; k++) {
      const a = poly[k];
      const b = poly[(k + 1) % 4];
      const l = len(a, b);
      const s = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / l;
      m = Math.min(m, area > 0 ? s : -s);
    }
    return m;
  };
  let tinted = 0;
  let wrongSide = 0;
  let maxWrong = 0;
  let leftInside = 0;
  let leftTinted = 0;
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * 3;
      const diff = Math.abs(red.data[i] - blue.data[i]) + Math.abs(red.data[i + 1] - blue.data[i + 1]) + Math.abs(red.data[i + 2] - blue.data[i + 2]);
      const isTinted = diff > 30;
      const px = x + 0.5;
      const py = y + 0.5;
      const d = (px - top[0]) * nx + (py - top[1]) * ny;
      if (isTinted) {
        tinted++;
        if (d > AA_BAND_PX) {
          wrongSide++;
          maxWrong = Math.max(maxWrong, d);
        }
      }
      if (insideBy(px, py) >= 1.5) {
        leftInside++;
        if (isTinted) leftTinted++;
      }
    }
  }
  const halfWidthPx = len(mid, rightEdge);
  const quadHeightPx = len(top, bottom);
  const texelsPerPx = Math.max((RIGHT_CHART[2] - RIGHT_CHART[0]) / halfWidthPx, (RIGHT_CHART[3] - RIGHT_CHART[1]) / quadHeightPx);
  return {
    name: view.name, quadHeightPx, halfWidthPx, texelsPerPx, mipLevel: Math.max(0, Math.log2(texelsPerPx)),
    tinted, leftInside, leftTinted, wrongSide, maxWrongDistancePx: maxWrong,
  };
}

const VIEWS: ViewSpec[] = [
  ...[1, 3, 10, 20, 40, 80, 160, 320, 640].map((distance) => ({ name: `d${distance}`, distance, yawDeg: 0, pitchDeg: 0 })),
  { name: 'graze-yaw80-d4', distance: 4, yawDeg: 80, pitchDeg: 0 },
  { name: 'graze-yaw-80-d4', distance: 4, yawDeg: -80, pitchDeg: 0 },
  { name: 'graze-yaw75-d60', distance: 60, yawDeg: 75, pitchDeg: 0 },
  { name: 'graze-pitch75-d20', distance: 20, yawDeg: 0, pitchDeg: 75 },
];

async function openFolder(page: Page, folder: string, id: string): Promise<void> {
  await page.setInputFiles('#open-files', folder);
  await page.waitForFunction((i) => window.fadeatlas.getState().objectId === i && window.fadeatlas.getState().state === 'ready', id, { timeout: 60_000 });
  await page.evaluate(() => {
    window.fadeatlas.setMode('original', { overlay: true, diffuseOnly: true });
    // The stage's plinth would hide part of the quad at close range: only the object is drawn.
    type Node = { isMesh?: boolean; visible: boolean; traverse(fn: (o: Node) => void): void };
    const { scene, objectRoot } = window.fadeatlas.debug() as unknown as { scene: Node; objectRoot: Node };
    const own = new Set<Node>();
    objectRoot.traverse((o) => own.add(o));
    scene.traverse((o) => {
      if (o.isMesh && !own.has(o)) o.visible = false;
    });
  });
}

/** One page for both views of the seam (each opens its folder in it): a page open is most of a test's set-up. */
let opened: Promise<{ page: Page; errors: string[] }> | undefined;
function seamPage(): Promise<{ page: Page; errors: string[] }> {
  opened ??= (async () => {
    const context = await chromium.browser.newContext({ viewport: VIEW, deviceScaleFactor: 1 });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(`${baseUrl}?object=dress`);
    await waitForReady(page);
    return { page, errors };
  })();
  return opened;
}
afterAll(async () => {
  if (opened) await (await opened).page.context().close();
});

function table(rows: ViewResult[]): string {
  return rows
    .map((r) => `${r.name.padEnd(18)} quad ${r.quadHeightPx.toFixed(1).padStart(7)} px tall, ${r.texelsPerPx.toFixed(2).padStart(6)} texel/px (mip ${r.mipLevel.toFixed(1)}), tinted ${r.tinted}, left ${r.leftTinted}/${r.leftInside}, wrong side ${r.wrongSide} (max ${r.maxWrongDistancePx.toFixed(1)} px)`)
    .join('\n');
}

describe('segmentation overlay across a UV seam', () => {
  it('the bake labels the left chart and its gutter, and neither the right chart nor its region-coloured gutter', () => {
    const seg = decodeSegmentationPng(new Uint8Array(readFileSync(join(goodFolder, 'segmentation.png'))));
    expect([seg.width, seg.height]).toEqual([SEAM_ATLAS_PX, SEAM_ATLAS_PX]);
    const at = (x: number, y: number): number => seg.labels[y * seg.width + x];
    const midY = (LEFT_CHART[1] + LEFT_CHART[3]) >> 1;
    for (let x = LEFT_CHART[0]; x < LEFT_CHART[2] + 2; x++) expect(at(x, midY), `left chart / its gutter, texel ${x}`).toBe(1);
    for (let x = RIGHT_CHART[0] - 8; x < RIGHT_CHART[2] + 8; x++) expect(at(x, midY), `right chart / its gutter, texel ${x}`).toBe(0);
    for (let y = RIGHT_CHART[1] - 8; y < RIGHT_CHART[3] + 8; y++) expect(at(RIGHT_CHART[0] - 1, y), `right chart's left gutter column, row ${y}`).toBe(0);
  });

  it('no tint on the wrong side of the seam at any distance or angle; the left half is tinted', async () => {
    const { page, errors } = await seamPage();
    await openFolder(page, goodFolder, 'seam-good');
    const rows: ViewResult[] = [];
    for (const v of VIEWS) rows.push(await measure(page, v, 'seam'));
    console.log('seam, baked segmentation:\n' + table(rows));
    for (const r of rows) {
      expect(r.wrongSide, `${r.name}: tinted pixels more than ${AA_BAND_PX} px right of the seam`).toBe(0);
      if (r.leftInside > 0) expect(r.leftTinted / r.leftInside, `${r.name}: share of the left half tinted`).toBeGreaterThan(0.95);
    }
    expect(rows[0].leftInside, 'the closest view shows the left half over many pixels').toBeGreaterThan(10_000);
    expect(Math.max(...rows.map((r) => r.mipLevel)), 'the far views reach mip level 5').toBeGreaterThanOrEqual(5);
    expect(errors).toEqual([]);
  });

  it('the same check catches a segmentation whose right-chart gutter carries the label', async () => {
    const { page } = await seamPage();
    await openFolder(page, badFolder, 'seam-bad');
    const rows: ViewResult[] = [];
    for (const v of VIEWS) rows.push(await measure(page, v, 'seam-bad'));
    console.log('seam, bad segmentation (right gutter labelled):\n' + table(rows));
    // Close up a texel spans ~19 px, so the gutter's label blends into the right chart's outer
    // half-texel: a band several pixels wide down the whole seam.
    expect(rows[0].wrongSide, 'closest view: tint on the wrong side').toBeGreaterThan(200);
    for (const r of rows.filter((row) => row.name.startsWith('d') && row.mipLevel < 2.5)) {
      expect(r.wrongSide, `${r.name} (mip ${r.mipLevel.toFixed(1)}): tint on the wrong side`).toBeGreaterThan(0);
    }
    expect(rows[0].maxWrongDistancePx, 'closest view: how far right the tint reaches').toBeGreaterThan(3);
  });
});
