// Issue 15 item 5: the model's own materials stay where nothing is fugitive. The Khronos SheenChair
// (CC-BY 4.0, tests/e2e/fixtures/khronos-sheenchair/SOURCE.md) through `fadeatlas init`, opened from
// its folder: with nothing fugitive every mesh draws its own glTF material; with the fabric's cluster
// marked fugitive the fabric keeps the atlas-driven FugitiveMaterial (pixel for pixel as before) and the
// wood, metal and label keep their own; a change of light moves both kinds of surface alike.
// The GPU-vs-CPU check of the metallic-roughness path on a flat-lit patch is in brdf.test.ts
// (scenes model-pbr-*), where the geometry of every pixel is known.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdtemp, readFile, writeFile, mkdir, cp } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { encode } from 'fast-png';
import type { Page } from 'playwright-core';
import { useChromium, errorsOf } from './chromium';
import { runInit } from '../../tools/init';
import { srgbToLinear } from '../../src/colour';
import type { ObjectManifest } from '../../src/dataset';

const fixture = fileURLToPath(new URL('./fixtures/khronos-sheenchair/SheenChair.gltf', import.meta.url));
const results = new URL('../../test-results/', import.meta.url);
const chromium = useChromium({ beforeAll, afterAll }, { viewport: { width: 960, height: 720 } });
let page: Page;
let plainDir = '';
let fugitiveDir = '';
let keyOnlyDir = '';
let fabricId = '';

interface Shot { width: number; height: number; data: Uint8Array }
interface MeshRow { mesh: string; own: string | null; modelPbr: number; drawn: string }

async function shot(p: Page): Promise<Shot> {
  const r = await p.evaluate(() => window.fadeatlas.debug.pixels());
  return { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.rgbaBase64, 'base64')) };
}
async function save(name: string, s: Shot): Promise<void> {
  await writeFile(new URL(`ownMaterial-${name}.png`, results), encode({ width: s.width, height: s.height, data: s.data, channels: 4, depth: 8 }));
}
const meshMaterials = (p: Page): Promise<MeshRow[]> => p.evaluate(() => window.fadeatlas.debug.meshMaterials());

/**
 * In the page: every mesh visible but `hidden`; `atlasOnly` switches every material's modelPbr off
 * (what main drew) or back. The plinth is hidden throughout: its contact shadow changes with every
 * mesh hidden, which would leak plinth pixels into the masks.
 */
async function setView(p: Page, view: { hidden?: string | null; only?: string | null; atlasOnly?: boolean }): Promise<void> {
  await p.evaluate(({ hidden, only, atlasOnly }) => {
    const plinth = (window.fadeatlas.debug().scene as { getObjectByName(n: string): { visible: boolean } | undefined }).getObjectByName('plinth');
    if (plinth) plinth.visible = false;
    const root = window.fadeatlas.debug().objectRoot as { traverse(f: (o: Record<string, any>) => void): void };
    root.traverse((o) => {
      if (!o.isMesh) return;
      o.visible = only ? o.name === only : o.name !== hidden;
      const m = o.material;
      if (m.isFugitiveMaterial) {
        m.userData.ownBits ??= m.features.modelPbr;
        m.setFeatures({ modelPbr: atlasOnly ? 0 : m.userData.ownBits });
      }
    });
  }, { hidden: view.hidden ?? null, only: view.only ?? null, atlasOnly: view.atlasOnly ?? false });
}

/**
 * Pixels that change when `mesh` is hidden and do not change when it is drawn alone: where it is
 * drawn, in front, and no other mesh touches the pixel (contact and depth-fighting seams are out).
 */
async function maskOf(p: Page, mesh: string): Promise<Uint8Array> {
  await setView(p, {});
  const all = await shot(p);
  await setView(p, { hidden: mesh });
  const without = await shot(p);
  await setView(p, { only: mesh });
  const alone = await shot(p);
  await setView(p, {});
  const w = all.width, h = all.height;
  const raw = new Uint8Array(w * h);
  for (let i = 0; i < raw.length; i++) {
    const o = i * 4;
    const d = (a: Shot, b: Shot) => Math.abs(a.data[o] - b.data[o]) + Math.abs(a.data[o + 1] - b.data[o + 1]) + Math.abs(a.data[o + 2] - b.data[o + 2]);
    if (d(all, without) > 3 && d(all, alone) === 0) raw[i] = 1;
  }
  // Eroded by one pixel: an edge pixel is a multisampled blend with its neighbour (another mesh).
  const mask = new Uint8Array(w * h);
  for (let y = 1; y < h - 1; y++) for (let x = 1; x < w - 1; x++) {
    let all9 = 1;
    for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) all9 &= raw[(y + dy) * w + x + dx];
    mask[y * w + x] = all9;
  }
  return mask;
}

/**
 * Per channel, the ratio of the summed linear values of shot a to shot b over the mask's pixels where
 * that channel is neither dark nor clipped in either (each channel its own pixels: a dark wood's
 * blue is too dark to read where its red is fine; for one light the ratio is the same on any subset).
 */
function channelRatios(mask: Uint8Array, a: Shot, b: Shot): { r: [number, number, number]; n: [number, number, number] } {
  const sa = [0, 0, 0], sb = [0, 0, 0], n: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    for (let c = 0; c < 3; c++) {
      const va = a.data[i * 4 + c], vb = b.data[i * 4 + c];
      if (va <= 8 || vb <= 8 || va >= 250 || vb >= 250) continue;
      n[c]++;
      sa[c] += srgbToLinear(va / 255);
      sb[c] += srgbToLinear(vb / 255);
    }
  }
  return { r: sa.map((v, c) => v / sb[c]) as [number, number, number], n };
}

/** Moves the camera to `distance` m from the vertex of `mesh` nearest to it, looking at that vertex along the current view direction. */
async function zoomTo(p: Page, mesh: string, distance: number): Promise<void> {
  await p.evaluate(({ mesh, distance }) => {
    const d = window.fadeatlas.debug() as unknown as { camera: any; controls: any; objectRoot: any };
    const m = d.objectRoot.getObjectByName(mesh);
    m.updateWorldMatrix(true, false);
    const pos = m.geometry.getAttribute('position');
    const v = d.camera.position.clone();
    let best = v.clone(), bestD = Infinity;
    for (let i = 0; i < pos.count; i++) {
      v.fromBufferAttribute(pos, i).applyMatrix4(m.matrixWorld);
      const dd = v.distanceTo(d.camera.position);
      if (dd < bestD) { bestD = dd; best = v.clone(); }
    }
    const dir = d.camera.position.clone().sub(d.controls.target).normalize();
    d.controls.target.copy(best);
    d.camera.position.copy(best).addScaledVector(dir, distance);
    d.controls.update();
  }, { mesh, distance });
}

async function openFolder(p: Page, dir: string, id: string): Promise<void> {
  await p.setInputFiles('#open-files', dir);
  await p.waitForFunction((i) => window.fadeatlas.getState().objectId === i && window.fadeatlas.getState().state === 'ready', id, { timeout: 120_000 });
  await p.evaluate(() => window.fadeatlas.frame());
}

async function variant(from: string, id: string, edit: (m: ObjectManifest) => void): Promise<string> {
  const dir = join(await mkdtemp(join(tmpdir(), 'fadeatlas-ownmat-')), id);
  await cp(from, dir, { recursive: true });
  const m = JSON.parse(await readFile(join(dir, 'object.json'), 'utf8')) as ObjectManifest;
  m.id = id;
  edit(m);
  await writeFile(join(dir, 'object.json'), JSON.stringify(m, null, 2));
  return dir;
}

beforeAll(async () => {
  await mkdir(results, { recursive: true });
  plainDir = join(await mkdtemp(join(tmpdir(), 'fadeatlas-ownmat-')), 'chair-own');
  await runInit(fixture, { out: plainDir, id: 'chair-own', fugitive: [], atlasSize: 1024, gutterPx: 4, seed: 1 });
  const m = JSON.parse(await readFile(join(plainDir, 'object.json'), 'utf8')) as ObjectManifest;
  // The mango velvet's cluster: the reddest mean (its label names the cluster's mean sRGB).
  const reddest = m.regions!.map((r) => ({ id: r.id, rgb: /#([0-9a-f]{6})/.exec(r.label ?? '')![1] }))
    .map((r) => ({ id: r.id, d: parseInt(r.rgb.slice(0, 2), 16) - parseInt(r.rgb.slice(4, 6), 16) }))
    .sort((a, b) => b.d - a.d)[0];
  fabricId = reddest.id;
  fugitiveDir = await variant(plainDir, 'chair-fugitive', (j) => {
    for (const r of j.regions!) r.fugitive = r.id === fabricId;
  });
  // One light (the key spot), no ambient and no gallery room: every pixel's radiance is linear in that light's colour.
  keyOnlyDir = await variant(fugitiveDir, 'chair-key-only', (j) => {
    j.lights = j.lights!.filter((l) => l.type === 'spot').map((l) => ({ ...l, intensity: (l as { intensity: number }).intensity * 3, angleDeg: 50 }));
    j.camera = { ...j.camera!, position: j.camera!.position.map((v, k) => j.camera!.target[k] + 0.55 * (v - j.camera!.target[k])) as [number, number, number] };
  });
  page = await chromium.open('object=kimono');
}, 300_000);

describe("the model's own materials where nothing is fugitive (SheenChair)", () => {
  it('with no fugitive region every mesh draws its own glTF material', async () => {
    await openFolder(page, plainDir, 'chair-own');
    const rows = await meshMaterials(page);
    console.log('nothing fugitive:', JSON.stringify(rows));
    expect(rows.length).toBe(4);
    for (const r of rows) {
      expect(r.own, r.mesh).not.toBeNull();
      expect(r.modelPbr & 1, r.mesh).toBe(1);
      expect(r.drawn).toBe('FugitiveMaterial');
    }
    expect(rows.map((r) => r.own).sort()).toEqual(['fabric Mystere Mango Velvet', 'label', 'metal', 'wood Brown']);
    // The glTF's own textures are bound (so counted by the GPU memory figures) while a mesh draws with them.
    const gpu = async () => page.evaluate(() => ({ total: window.fadeatlas.stats().gpuBytesEstimate, rows: window.fadeatlas.memory().filter((r) => r.kind === 'texture') }));
    const withOwn = await gpu();
    console.log(`GPU estimate, every mesh its own material: ${withOwn.total} bytes; textures: ${withOwn.rows.map((r) => `${r.name} ${r.bytes}`).join('; ')}`);
    expect(withOwn.rows.some((r) => /^model fabric Mystere Mango Velvet NormalMap/.test(r.name))).toBe(true);
    // The metal's own material (metallic 1, roughness 0.3) against the atlas with fibre defaults (what
    // main drew): a metal has no diffuse, so under the spot and the ambient most of its pixels darken,
    // and its colour comes only from the specular lobe.
    // Frame time, own materials against the atlas alone (SwiftShader, beside other work: a figure to
    // read, not to assert): the median of 7 still frames each, interleaved.
    const frameMs = async () => page.evaluate(async () => {
      const t0 = performance.now();
      await window.fadeatlas.frame();
      return performance.now() - t0;
    });
    const times: { own: number[]; atlas: number[] } = { own: [], atlas: [] };
    for (let k = 0; k < 7; k++) {
      for (const kind of ['own', 'atlas'] as const) {
        await setView(page, { atlasOnly: kind === 'atlas' });
        await frameMs(); // the first after a switch may compile
        times[kind].push(await frameMs());
      }
    }
    await setView(page, {});
    const median = (v: number[]) => [...v].sort((a, b) => a - b)[v.length >> 1];
    console.log(`frame (still, full view): own materials ${median(times.own).toFixed(1)} ms, atlas only ${median(times.atlas).toFixed(1)} ms (median of 7)`);
    const metal = rows.find((r) => r.own === 'metal')!.mesh;
    await zoomTo(page, metal, 0.12);
    const mask = await maskOf(page, metal);
    const own = await shot(page);
    await setView(page, { atlasOnly: true });
    const atlas = await shot(page);
    await setView(page, {});
    await save('own', own);
    await save('atlas-only', atlas);
    let n = 0, darker = 0, changed = 0;
    for (let i = 0; i < mask.length; i++) {
      if (!mask[i]) continue;
      n++;
      const lo = own.data[i * 4] + own.data[i * 4 + 1] + own.data[i * 4 + 2];
      const la = atlas.data[i * 4] + atlas.data[i * 4 + 1] + atlas.data[i * 4 + 2];
      if (lo !== la) changed++;
      if (lo < la) darker++;
    }
    console.log(`metal: ${n} pixels; ${changed} changed from the atlas-only render, ${darker} darker (no diffuse on a metal)`);
    expect(n).toBeGreaterThan(200);
    expect(changed / n).toBeGreaterThan(0.9);
    expect(darker / n).toBeGreaterThan(0.6);
    expect(errorsOf(page)).toEqual([]);
  });

  it('a fugitive region keeps the atlas path: its mesh is drawn exactly as before, the others by their own', async () => {
    await openFolder(page, fugitiveDir, 'chair-fugitive');
    const rows = await meshMaterials(page);
    console.log(`fabric cluster ${fabricId} fugitive:`, JSON.stringify(rows));
    const mem = await page.evaluate(() => ({ total: window.fadeatlas.stats().gpuBytesEstimate, rows: window.fadeatlas.memory().filter((r) => r.kind === 'texture') }));
    console.log(`GPU estimate, fabric fugitive: ${mem.total} bytes; textures: ${mem.rows.map((r) => `${r.name} ${r.bytes}`).join('; ')}`);
    // the fabric's own maps (its normal map) are not kept for a mesh that keeps the atlas path
    expect(mem.rows.some((r) => /^model fabric Mystere Mango Velvet NormalMap/.test(r.name))).toBe(false);
    const fabric = rows.find((r) => /fabric/.test(r.mesh))!;
    expect(fabric.own).toBeNull();
    expect(fabric.modelPbr).toBe(0);
    const others = rows.filter((r) => r !== fabric);
    const ownNames = others.filter((r) => r.own !== null).map((r) => r.own);
    console.log(`non-fugitive meshes drawing their own material: ${ownNames.join(', ')}`);
    expect(ownNames).toContain('metal');
    const mask = await maskOf(page, fabric.mesh);
    const now = await shot(page);
    await setView(page, { atlasOnly: true });
    const before = await shot(page);
    await setView(page, {});
    await save('fabric-fugitive', now);
    let n = 0, maxDiff = 0;
    for (let i = 0; i < mask.length; i++) {
      if (!mask[i]) continue;
      n++;
      for (let c = 0; c < 3; c++) maxDiff = Math.max(maxDiff, Math.abs(now.data[i * 4 + c] - before.data[i * 4 + c]));
    }
    console.log(`fabric: ${n} pixels, max |now - atlas-only| = ${maxDiff}/255`);
    expect(n).toBeGreaterThan(1000);
    expect(maxDiff).toBe(0);
    // Every mode draws a non-fugitive mesh alike (the chair has no ageing evidence, so the modes are
    // switched on the materials themselves): the metal's pixels stay, bit for bit.
    const metal = others.find((r) => r.own === 'metal')!.mesh;
    const metalMask = await maskOf(page, metal);
    const today = await shot(page);
    for (const mode of ['mockup', 'transfer'] as const) {
      await page.evaluate((md) => {
        (window.fadeatlas.debug().objectRoot as { traverse(f: (o: Record<string, any>) => void): void }).traverse((o) => {
          if (o.isMesh && o.material.isFugitiveMaterial) o.material.setFeatures({ mode: md });
        });
      }, mode);
      const other = await shot(page);
      let diff = 0;
      for (let i = 0; i < metalMask.length; i++) if (metalMask[i]) for (let c = 0; c < 3; c++) diff = Math.max(diff, Math.abs(other.data[i * 4 + c] - today.data[i * 4 + c]));
      console.log(`metal in ${mode} mode: max |difference| to today's = ${diff}/255`);
      expect(diff).toBe(0);
    }
    expect(errorsOf(page)).toEqual([]);
  });

  it('a change of light moves both kinds of surface alike (one white point)', async () => {
    await openFolder(page, keyOnlyDir, 'chair-key-only');
    const rows = await meshMaterials(page);
    const fabric = rows.find((r) => r.own === null)!;
    const own = rows.filter((r) => r.own !== null).map((r) => r.mesh);
    const fabricMask = await maskOf(page, fabric.mesh);
    const ownMask = new Uint8Array(fabricMask.length);
    for (const m of own) (await maskOf(page, m)).forEach((v, i) => (ownMask[i] |= v));
    await page.evaluate(() => window.fadeatlas.setAdaptation({ mode: 'camera' }));
    const at = async (kelvin: number) => {
      await page.evaluate((k) => window.fadeatlas.setLight({ kelvin: k, environment: 0 }), kelvin);
      await page.evaluate(() => window.fadeatlas.frame());
      return shot(page);
    };
    const warm = await at(2700);
    const cool = await at(6500);
    await save('key-2700K-camera', warm);
    await save('key-6500K-camera', cool);
    const ratio = (mask: Uint8Array) => channelRatios(mask, warm, cool);
    const f = ratio(fabricMask), o = ratio(ownMask);
    for (const m of own) {
      const q = ratio(await maskOf(page, m));
      console.log(`  ${m}: ${q.n.join('/')} px (R/G/B), 2700 K / 6500 K ${q.r.map((v) => v.toFixed(3)).join(' ')}`);
    }
    console.log(`2700 K / 6500 K, mean linear RGB per channel: fabric (atlas path, ${f.n.join('/')} px) ${f.r.map((v) => v.toFixed(3)).join(' ')}; own materials (${o.n.join('/')} px) ${o.r.map((v) => v.toFixed(3)).join(' ')}`);
    for (let c = 0; c < 3; c++) {
      expect(f.n[c]).toBeGreaterThan(300);
      // the own-material meshes' blue is read on the metal's bolts alone (the wood's is below 9/255)
      expect(o.n[c]).toBeGreaterThan(c === 2 ? 5 : 100);
    }
    // The light's colour shows (red up, blue down against green) ...
    for (const q of [f.r, o.r]) {
      expect(q[0] / q[1]).toBeGreaterThan(1.15);
      expect(q[2] / q[1]).toBeLessThan(0.8);
    }
    // ... and by the same factors on both kinds: radiance is linear in the light's colour for any BRDF.
    for (let c = 0; c < 3; c++) expect(Math.abs(f.r[c] / f.r[1] - o.r[c] / o.r[1])).toBeLessThan(0.05);
    expect(errorsOf(page)).toEqual([]);
  });
});
