// `npm run bench -- peer`: fadeatlas against the viewer a museum would pick instead, Google's
// <model-viewer>, in the same headless Chromium: time to first frame and median frame time, as
// ratios. model-viewer (a devDependency, bench only) is served from our own origin beside the built
// app; it shows each demo object's mesh with the atlas as its glTF base colour (a GLB made here, in
// a temp folder), from the object's own camera, at the same canvas size, environment-image="neutral".
// fadeatlas uses the object's default lights. The two are alternated load by load.
import { mkdtempSync, readFileSync, readdirSync, rmSync, symlinkSync, writeFileSync, copyFileSync, mkdirSync } from 'node:fs';
import { tmpdir, loadavg } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import type { Browser, Page } from 'playwright-core';
import { startStaticServer } from '../tools/staticServer';
import { launchChromium } from '../tests/e2e/chromium';
import { buildApp } from './modes.bench';
import { type BenchRow, median } from './row';

const root = resolve(import.meta.dirname, '..');
const outDir = resolve(root, 'bench-results/dist-peer');
const OBJECTS = (process.env.FADEATLAS_BENCH_OBJECTS ?? 'kimono,dress').split(',');
const LOADS = Number(process.env.FADEATLAS_BENCH_LOADS ?? 3);
const FRAMES = 10;
/**
 * Both pages rest this long after loading before their frames are timed: the steady frame, not the
 * tail of a page open (fadeatlas uploads what its first frame did not sample once it is ready; frames
 * in that second took up to 1.3x the steady ones here).
 */
const SETTLE_MS = 2000;
const WIDTH = 1280;
const HEIGHT = 720;

interface Manifest {
  camera?: { position: [number, number, number]; target: [number, number, number]; fovDeg?: number };
  model: { gltf: string; metresPerUnit?: number; atlas: { path: string } };
}

/** The object's mesh with its atlas as base colour (no factor, not metallic), as one GLB. */
async function peerGlb(datasetDir: string, manifest: Manifest, out: string): Promise<void> {
  const io = new NodeIO().registerExtensions(ALL_EXTENSIONS);
  const doc = await io.read(join(datasetDir, manifest.model.gltf));
  const atlas = doc.createTexture('atlas').setImage(readFileSync(join(datasetDir, manifest.model.atlas.path))).setMimeType('image/png');
  const material = doc.createMaterial('atlas').setBaseColorTexture(atlas).setBaseColorFactor([1, 1, 1, 1])
    .setMetallicFactor(0).setRoughnessFactor(0.8).setDoubleSided(true);
  for (const mesh of doc.getRoot().listMeshes()) for (const prim of mesh.listPrimitives()) prim.setMaterial(material);
  for (const m of doc.getRoot().listMaterials()) if (m !== material) m.dispose();
  for (const t of doc.getRoot().listTextures()) if (t !== atlas) t.dispose();
  const s = manifest.model.metresPerUnit ?? 1;
  if (s !== 1) for (const scene of doc.getRoot().listScenes()) for (const n of scene.listChildren()) n.setScale(n.getScale().map((v) => v * s) as [number, number, number]);
  await io.write(out, doc);
}

/** model-viewer's camera attributes for our camera pose (spherical about the target; fov vertical). */
export function orbitOf(camera: NonNullable<Manifest['camera']>): { target: string; orbit: string; fov: string } {
  const [px, py, pz] = camera.position;
  const [tx, ty, tz] = camera.target;
  const d = [px - tx, py - ty, pz - tz];
  const r = Math.hypot(d[0], d[1], d[2]);
  const theta = (Math.atan2(d[0], d[2]) * 180) / Math.PI;
  const phi = (Math.acos(d[1] / r) * 180) / Math.PI;
  return { target: `${tx}m ${ty}m ${tz}m`, orbit: `${theta}deg ${phi}deg ${r}m`, fov: `${camera.fovDeg ?? 38}deg` };
}

function peerHtml(id: string, manifest: Manifest, width: number, height: number): string {
  const cam = orbitOf(manifest.camera ?? { position: [0, 1, 3.4], target: [0, 1, 0], fovDeg: 38 });
  // Every WebGL 2 context the page makes is recorded, so the bench can wait for model-viewer's GPU
  // work (readPixels) as it does for fadeatlas's. minimumRenderScale = 1: model-viewer must not
  // lower its resolution on slow (SwiftShader) frames, as fadeatlas runs at ?quality=full.
  return `<!doctype html><html><head><meta charset="utf-8"><title>peer ${id}</title>
<style>html,body{margin:0;background:#fff}model-viewer{display:block;width:${width}px;height:${height}px}</style>
<script>
window.__gl = [];
const get = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (type, opts) {
  const c = get.call(this, type, opts);
  if (c && (type === 'webgl2' || type === 'webgl') && !window.__gl.includes(c)) window.__gl.push(c);
  return c;
};
</script>
<script type="module">
import './model-viewer.min.js';
customElements.get('model-viewer').minimumRenderScale = 1;
</script></head><body>
<model-viewer id="mv" src="./${id}.glb" environment-image="neutral" shadow-intensity="0" interaction-prompt="none"
  camera-target="${cam.target}" camera-orbit="${cam.orbit}" field-of-view="${cam.fov}"
  min-camera-orbit="auto auto 0m" max-camera-orbit="auto auto 1000m" min-field-of-view="1deg" max-field-of-view="120deg"></model-viewer>
<script>
const mv = document.getElementById('mv');
window.__loaded = new Promise((ok, fail) => { mv.addEventListener('load', () => ok(performance.now())); mv.addEventListener('error', (e) => fail(new Error('model-viewer: ' + JSON.stringify(e.detail)))); });
</script></body></html>`;
}

/** A temp folder that serves the built app (links) and the peer page, its GLBs and model-viewer. */
async function site(): Promise<{ dir: string }> {
  const dir = mkdtempSync(join(tmpdir(), 'fadeatlas-peer-'));
  for (const entry of readdirSync(outDir)) symlinkSync(join(outDir, entry), join(dir, entry));
  const peer = join(dir, 'peer');
  mkdirSync(peer);
  copyFileSync(join(root, 'node_modules/@google/model-viewer/dist/model-viewer.min.js'), join(peer, 'model-viewer.min.js'));
  for (const id of OBJECTS) {
    const datasetDir = join(root, 'public/datasets', id);
    const manifest = JSON.parse(readFileSync(join(datasetDir, 'object.json'), 'utf8')) as Manifest;
    await peerGlb(datasetDir, manifest, join(peer, `${id}.glb`));
    writeFileSync(join(peer, `${id}.html`), peerHtml(id, manifest, WIDTH, HEIGHT));
  }
  return { dir };
}

async function newPage(browser: Browser): Promise<Page> {
  const context = await browser.newContext({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
  return context.newPage();
}

/**
 * fadeatlas: navigation -> the first object's first frame (its mesh and atlas, before its evidence:
 * window.fadeatlas.firstFrame) finished on the GPU; navigation -> ready (every evidence loaded) -> one
 * frame finished; then median frame time; canvas size.
 */
async function fadeatlasRun(browser: Browser, url: string): Promise<{ firstMs: number; readyMs: number; frameMs: number; size: [number, number] }> {
  const page = await newPage(browser);
  try {
    await page.goto(`${url}&quality=full`);
    const { firstMs, readyMs } = await page.evaluate(async () => {
      const gl = (document.getElementById('canvas') as HTMLCanvasElement).getContext('webgl2')!;
      await window.fadeatlas.firstFrame;
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      const firstMs = performance.now();
      await window.fadeatlas.ready;
      await window.fadeatlas.frame();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      return { firstMs, readyMs: performance.now() };
    });
    await page.waitForTimeout(SETTLE_MS);
    const { times, size } = await page.evaluate(async (frames) => {
      const canvas = document.getElementById('canvas') as HTMLCanvasElement;
      const gl = canvas.getContext('webgl2')!;
      const px = new Uint8Array(4);
      const times: number[] = [];
      for (let i = 0; i < frames + 2; i++) {
        const t0 = performance.now();
        await window.fadeatlas.frame();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        if (i >= 2) times.push(performance.now() - t0);
      }
      return { times, size: [canvas.width, canvas.height] as [number, number] };
    }, FRAMES);
    return { firstMs, readyMs, frameMs: median(times), size };
  } finally {
    await page.context().close();
  }
}

/**
 * model-viewer: navigation -> its `load` event -> one frame drawn and finished. Frames: each nudges
 * the camera (model-viewer draws only when something changed), waits for its animation frame and
 * the next, then reads a pixel of its context.
 */
async function peerRun(browser: Browser, url: string, size: [number, number]): Promise<{ firstMs: number; frameMs: number; scale: string }> {
  const page = await newPage(browser);
  try {
    await page.goto(url);
    const firstMs = await page.evaluate(async ([w, h]) => {
      const mv = document.getElementById('mv') as HTMLElement;
      mv.style.width = `${w}px`;
      mv.style.height = `${h}px`;
      await (window as unknown as { __loaded: Promise<number> }).__loaded;
      await new Promise((ok) => requestAnimationFrame(ok));
      await new Promise((ok) => requestAnimationFrame(ok));
      const gl = (window as unknown as { __gl: WebGL2RenderingContext[] }).__gl[0];
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      return performance.now();
    }, size);
    await page.waitForTimeout(SETTLE_MS);
    const { times, scale } = await page.evaluate(async (frames) => {
      const mv = document.getElementById('mv') as HTMLElement & { cameraOrbit: string; getCameraOrbit(): { theta: number; phi: number; radius: number }; jumpCameraToGoal(): void };
      const gl = (window as unknown as { __gl: WebGL2RenderingContext[] }).__gl[0];
      const px = new Uint8Array(4);
      const o = mv.getCameraOrbit();
      const times: number[] = [];
      for (let i = 0; i < frames + 2; i++) {
        const t0 = performance.now();
        mv.cameraOrbit = `${o.theta + (i % 2 ? 1e-3 : -1e-3)}rad ${o.phi}rad ${o.radius}m`;
        mv.jumpCameraToGoal();
        await new Promise((ok) => requestAnimationFrame(ok));
        await new Promise((ok) => requestAnimationFrame(ok));
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
        if (i >= 2) times.push(performance.now() - t0);
      }
      const c = gl.canvas as HTMLCanvasElement;
      return { times, scale: `${c.width}x${c.height}` };
    }, FRAMES);
    return { firstMs, frameMs: median(times), scale };
  } finally {
    await page.context().close();
  }
}

export async function runPeerBench(): Promise<BenchRow[]> {
  await buildApp(outDir);
  const { dir } = await site();
  const server = await startStaticServer(dir);
  const browser = await launchChromium();
  const rows: BenchRow[] = [];
  const before = loadavg()[0];
  try {
    for (const id of OBJECTS) {
      const ours: { firstMs: number; readyMs: number; frameMs: number }[] = [];
      const theirs: { firstMs: number; frameMs: number }[] = [];
      let size: [number, number] = [WIDTH, HEIGHT];
      let scale = '';
      for (let i = 0; i < LOADS; i++) {
        const a = await fadeatlasRun(browser, `${server.url}?object=${id}`);
        size = a.size;
        ours.push(a);
        const b = await peerRun(browser, `${server.url}peer/${id}.html`, size);
        scale = b.scale;
        theirs.push(b);
      }
      const first = ours.map((o, i) => o.firstMs / theirs[i].firstMs);
      const frame = ours.map((o, i) => o.frameMs / theirs[i].frameMs);
      const ready = ours.map((o, i) => o.readyMs / theirs[i].firstMs);
      rows.push({ name: `peer ${id}: first frame, fadeatlas / model-viewer`, median: median(first), unit: 'ratio', runs: LOADS, note: `goal <= 0.5; the mesh and atlas before the evidence; fadeatlas ${ours.map((o) => o.firstMs.toFixed(0)).join(', ')} ms, model-viewer ${theirs.map((o) => o.firstMs.toFixed(0)).join(', ')} ms` });
      rows.push({ name: `peer ${id}: ready with evidence + a frame, fadeatlas / model-viewer's first`, median: median(ready), unit: 'ratio', runs: LOADS, note: `fadeatlas ${ours.map((o) => o.readyMs.toFixed(0)).join(', ')} ms` });
      rows.push({ name: `peer ${id}: median frame, fadeatlas / model-viewer`, median: median(frame), unit: 'ratio', runs: LOADS, note: `fadeatlas ${ours.map((o) => o.frameMs.toFixed(0)).join(', ')} ms, model-viewer ${theirs.map((o) => o.frameMs.toFixed(0)).join(', ')} ms; canvas ${size.join('x')} / ${scale}` });
    }
    rows.push({ name: 'peer bench machine load (1-min load average, after)', median: loadavg()[0], unit: 'load', runs: 1, note: `${before.toFixed(2)} before` });
  } finally {
    await browser.close();
    await server.close();
    rmSync(dir, { recursive: true, force: true });
  }
  return rows;
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  for (const r of await runPeerBench()) console.log(`${r.name.padEnd(56)} ${Number.isFinite(r.median) ? r.median.toFixed(2) : 'n/a'} ${r.unit} (${r.runs}) ${r.note ?? ''}`);
}
