// Issue 15's "done when": the Khronos GlamVelvetSofa (CC-BY 4.0) and SheenCloth (CC0), as exported
// (copies in tests/e2e/fixtures/khronos-*, each with its SOURCE.md), become objects with `init`,
// `validate` and `bake` alone and open in the app with their own colours (the SheenChair has its own
// file, ownMaterial.test.ts). Colours are read in the diffuse-only view (the base colour as the
// model's own material draws it, no light to model) and compared with values taken from the files
// themselves, not from the app: the sofa's material factors, the cloth's texture averaged in linear
// light (tiled 30 times, its texels average on screen).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdtempSync, readFileSync, rmSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { decode } from 'fast-png';
import { NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';
import type { Page } from 'playwright-core';
import { runInit, type InitOptions } from '../../tools/init';
import { main } from '../../tools/cli';
import { rgba8OfPng } from '../../tools/pngRgba';
import { deltaE2000, linearToSrgb, srgb8ToLab, srgbToLinear } from '../../src/colour';
import { useChromium, errorsOf } from './chromium';
import { canvasRgba, pngOf, type RgbaShot } from './pixels';

type Rgb = [number, number, number];
const fixtures = fileURLToPath(new URL('./fixtures/', import.meta.url));
const results = new URL('../../test-results/', import.meta.url);
const chromium = useChromium({ beforeAll, afterAll }, { viewport: { width: 480, height: 360 } });
const temp = mkdtempSync(join(tmpdir(), 'fadeatlas-khronos-e2e-'));
let page: Page;

beforeAll(async () => {
  mkdirSync(results, { recursive: true });
  page = await chromium.open('object=kimono');
});
afterAll(() => rmSync(temp, { recursive: true, force: true }));

const toSrgb8 = (lin: number[]): Rgb => lin.slice(0, 3).map((x) => Math.round(255 * linearToSrgb(Math.min(1, x)))) as Rgb;

/** Share of the canvas's pixels within `tolerance` CIEDE2000 of `colour`, and the nearest colour seen. */
function near(shot: RgbaShot, colour: Rgb, tolerance: number): { share: number; nearest: number } {
  const target = srgb8ToLab(colour);
  const memo = new Map<number, number>();
  let n = 0;
  let best = Infinity;
  const px = shot.width * shot.height;
  for (let i = 0; i < px; i++) {
    const k = i * 4;
    const key = (shot.data[k] << 16) | (shot.data[k + 1] << 8) | shot.data[k + 2];
    let d = memo.get(key);
    if (d === undefined) memo.set(key, (d = deltaE2000(srgb8ToLab([shot.data[k], shot.data[k + 1], shot.data[k + 2]]), target)));
    if (d < tolerance) n++;
    if (d < best) best = d;
  }
  return { share: n / px, nearest: best };
}

/** The object's pixels: those that change when the object is hidden (the plinth and room stay). */
async function objectMask(shot: RgbaShot): Promise<Uint8Array> {
  await page.evaluate(async () => {
    (window.fadeatlas.debug().objectRoot as { visible: boolean }).visible = false;
    await window.fadeatlas.frame();
  });
  const without = await canvasRgba(page);
  await page.evaluate(async () => {
    (window.fadeatlas.debug().objectRoot as { visible: boolean }).visible = true;
    await window.fadeatlas.frame();
  });
  const mask = new Uint8Array(shot.width * shot.height);
  for (let i = 0; i < mask.length; i++) {
    let d = 0;
    for (let c = 0; c < 3; c++) d += Math.abs(shot.data[i * 4 + c] - without.data[i * 4 + c]);
    mask[i] = d > 6 ? 1 : 0;
  }
  return mask;
}

/** Mean colour (averaged in linear light) of the pixels under `mask` (8-bit RGBA, one byte per pixel), and their number. */
function maskMean(data: ArrayLike<number>, mask: Uint8Array): { mean: Rgb; count: number } {
  const sum = [0, 0, 0];
  let count = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    count++;
    for (let c = 0; c < 3; c++) sum[c] += srgbToLinear(data[i * 4 + c] / 255);
  }
  return { mean: toSrgb8(sum.map((v) => v / count)), count };
}

async function openMade(model: string, id: string, extra: Partial<InitOptions> = {}): Promise<RgbaShot> {
  const folder = join(mkdtempSync(join(temp, `${id}-`)), id);
  await runInit(model, { out: folder, id, atlasSize: 512, fugitive: [], gutterPx: 2, seed: 1, ...extra }, () => {});
  expect(await main(['validate', folder])).toBe(0);
  expect(await main(['bake', folder, '--no-ktx2'])).toBe(0);
  await page.setInputFiles('#open-files', folder);
  await page.waitForFunction((i) => window.fadeatlas.getState().objectId === i && window.fadeatlas.getState().state === 'ready', id, { timeout: 90_000 });
  // Nothing is marked fugitive: every part draws its own glTF material.
  const meshes = await page.evaluate(() => window.fadeatlas.debug.meshMaterials());
  expect(meshes.length).toBeGreaterThan(0);
  expect(meshes.filter((m) => m.own === null), 'parts on the atlas-driven material').toEqual([]);
  await page.evaluate(async () => {
    window.fadeatlas.setMode('original', { diffuseOnly: true });
    await window.fadeatlas.frame();
  });
  const shot = await canvasRgba(page);
  writeFileSync(new URL(`khronosSamples-${id}.png`, results), pngOf(shot));
  return shot;
}

describe('the Khronos samples as exported, through init -> validate -> bake, open with their own colours', () => {
  it('GlamVelvetSofa: the velvet\'s and legs\' base colours in their material factors, and lit, the navy of the velvet\'s sheen', async () => {
    const sofa = join(fixtures, 'khronos-glamvelvetsofa', 'GlamVelvetSofa.glb');
    const doc = await new NodeIO().registerExtensions(ALL_EXTENSIONS).read(sofa);
    const factorOf = (name: string): Rgb => toSrgb8(doc.getRoot().listMaterials().find((m) => m.getName() === name)!.getBaseColorFactor());
    const shot = await openMade(sofa, 'glamvelvetsofa');
    const rows: string[] = [];
    for (const [name, minShare] of [['GlamVelvetSofa_fabric_navy', 0.05], ['GlamVelvetSofa_legs', 0.001]] as const) {
      const want = factorOf(name);
      const got = near(shot, want, 2);
      rows.push(`${name} ${want}: ${(100 * got.share).toFixed(2)} % of the canvas within ΔE00 2 (nearest ${got.nearest.toFixed(2)})`);
      expect(got.share, rows.at(-1)).toBeGreaterThan(minShare);
    }
    // The navy is the velvet's sheen (KHR_materials_sheen colour 0.05, 0.17, 0.5 over a base of 0.01):
    // lit, the model's own material shows it. The sofa's pixels, lit by its default lights, are blue.
    await page.evaluate(async () => {
      window.fadeatlas.setMode('original', { diffuseOnly: false });
      await window.fadeatlas.frame();
    });
    const lit = await canvasRgba(page);
    writeFileSync(new URL('khronosSamples-glamvelvetsofa-lit.png', results), pngOf(lit));
    const litMean = maskMean(lit.data, await objectMask(lit)).mean;
    const lab = srgb8ToLab(litMean);
    rows.push(`lit, the sofa's pixels average ${litMean} (L*a*b* ${lab.map((v) => v.toFixed(1))})`);
    console.log(`GlamVelvetSofa: ${rows.join('; ')}`);
    expect(lab[2], 'b* of the lit sofa: the navy sheen').toBeLessThan(-3);
    expect(Math.abs(lab[2])).toBeGreaterThan(Math.abs(lab[1]));
    expect(errorsOf(page)).toEqual([]);
  }, 240_000);

  it('SheenCloth: its 30x tiled technical fabric, averaged on screen to the texture\'s own mean', async () => {
    const dir = join(fixtures, 'khronos-sheencloth');
    const png = decode(readFileSync(join(dir, 'technicalFabricSmall_basecolor_256.png')));
    const want = maskMean(rgba8OfPng(png)!, new Uint8Array(png.width * png.height).fill(1)).mean;
    // 7 cm across in file units: a garment's scale, so the camera frames it as one.
    const shot = await openMade(join(dir, 'SheenCloth.gltf'), 'sheencloth', { metresPerUnit: 10 });
    const mask = await objectMask(shot);
    const { mean: got, count: n } = maskMean(shot.data, mask);
    const d = deltaE2000(srgb8ToLab(got), srgb8ToLab(want));
    console.log(`SheenCloth: the cloth's pixels (${(100 * n / mask.length).toFixed(1)} % of the canvas) average ${got} against the texture's mean ${want}: ΔE00 ${d.toFixed(2)}`);
    expect(n / mask.length).toBeGreaterThan(0.02);
    expect(d).toBeLessThan(3);
    expect(errorsOf(page)).toEqual([]);
  }, 240_000);
});
