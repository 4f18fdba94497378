// FugitiveMaterial in real Chromium (WebGL2, SwiftShader) against the CPU reference of the same
// equations: for each scene the page reports the 8-bit sRGB output and the geometry every pixel
// was shaded with; the reference shades those pixels and the two must agree within 2/255.
import { mkdirSync, writeFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import { encode } from 'fast-png';
import { deltaE2000, labToXyz, linearToSrgb, srgb8ToLab, srgbToLinear, WHITE_D65_XYZ, xyzToLinearSrgb, adaptBradford, linearSrgbToXyz, WHITE_A_XYZ, type Vec3 } from '../../src/colour';
import { decodeRoughnessTexel, expectedSrgb8Image, type BrdfParams, type GeometryBuffers } from '../../src/render/brdfReference';
import { modelPbrParams } from '../../src/render/modelPbrReference';
import { FIBRE_DEFAULTS } from '../../src/render/material/fugitiveUniforms';
import { openPage, waitForReady, useChromium } from './chromium';
import type { BrdfScene, BrdfSceneResult, RegionsResult } from './pages/brdf';

const baseUrl = inject('baseUrl');
const resultsDir = new URL('../../test-results/', import.meta.url);
const chromium = useChromium({ beforeAll, afterAll });
let scenes: BrdfSceneResult[] = [];
let regions: RegionsResult;
let pageErrors: string[] = [];

const linearToSrgbClamped = (v: number): number => linearToSrgb(Math.min(1, Math.max(0, v)));
const bytesOf = (b64: string): Uint8Array => new Uint8Array(Buffer.from(b64, 'base64'));
const floatsOf = (b64: string): Float32Array => {
  const b = bytesOf(b64);
  return new Float32Array(b.buffer, b.byteOffset, b.byteLength / 4);
};

/** Flips the bottom-up readPixels rows for a PNG. */
function savePng(name: string, rgba: Uint8Array, width: number, height: number): void {
  const flipped = new Uint8Array(rgba.length);
  for (let y = 0; y < height; y++) flipped.set(rgba.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  mkdirSync(resultsDir, { recursive: true });
  writeFileSync(new URL(`brdf-${name}.png`, resultsDir), encode({ width, height, data: flipped, channels: 4, depth: 8 }));
}

/** The scene's uniform surface as the CPU reads it from the map bytes (object-format packing). */
function cpuSurface(s: BrdfScene): { params: BrdfParams; normalTangent: Vec3; rotationRad: number; occlusion?: number } {
  const sf = s.surface;
  const lin = (v: [number, number, number]): Vec3 => [srgbToLinear(v[0] / 255), srgbToLinear(v[1] / 255), srgbToLinear(v[2] / 255)];
  const atlasLinear = lin(s.atlasSrgb8);
  const mp = s.modelPbr;
  if (mp) {
    // Issue 15 item 5: glTF metallic-roughness (brdfReference.modelPbrParams); base from the map, else
    // the atlas (D65 capture: no white balance), times the factor; occlusion = 1 + strength (ao - 1).
    const b = mp.baseMapSrgb8 ? lin(mp.baseMapSrgb8) : atlasLinear;
    return {
      params: modelPbrParams({ baseLinear: [b[0] * mp.baseColorFactor[0], b[1] * mp.baseColorFactor[1], b[2] * mp.baseColorFactor[2]], metallic: mp.metallic, roughness: mp.roughness }),
      normalTangent: [0, 0, 1],
      rotationRad: 0,
      occlusion: mp.occlusion ? 1 + mp.occlusion.strength * (mp.occlusion.byte / 255 - 1) : 1,
    };
  }
  if (s.mode === 'today') {
    // Bradford from the capture white to D65, applied to the linear atlas colour.
    const from = s.captureIlluminant && 'name' in s.captureIlluminant && s.captureIlluminant.name === 'A' ? WHITE_A_XYZ : WHITE_D65_XYZ;
    const diffuse = xyzToLinearSrgb(adaptBradford(linearSrgbToXyz(atlasLinear), from, WHITE_D65_XYZ));
    return {
      params: { diffuseLinear: diffuse, specularLinear: [...FIBRE_DEFAULTS.specularLinear], f0: FIBRE_DEFAULTS.f0, alphaX: FIBRE_DEFAULTS.alphaX, alphaY: FIBRE_DEFAULTS.alphaY },
      normalTangent: [0, 0, 1],
      rotationRad: FIBRE_DEFAULTS.rotationRad,
    };
  }
  // A diffuse map declared linear holds linear reflectance (issue 14: it was decoded as sRGB).
  let diffuse: Vec3 = sf.diffuseColourSpace === 'linear' ? [sf.diffuseSrgb8[0] / 255, sf.diffuseSrgb8[1] / 255, sf.diffuseSrgb8[2] / 255] : lin(sf.diffuseSrgb8);
  if (s.mode === 'transfer' && s.transfer) {
    const atlasLab = srgb8ToLab(s.atlasSrgb8);
    const t = s.transfer;
    // Written out rather than through transferLab, so the test does not trust the module it checks against.
    const moved = [0, 1, 2].map((c) => t.targetMeanLab[c] + ((atlasLab[c] - t.sourceMeanLab[c]) * t.targetSdLab[c]) / t.sourceSdLab[c]);
    diffuse = xyzToLinearSrgb(labToXyz(moved, WHITE_D65_XYZ)).map((v) => Math.min(1, Math.max(0, v))) as Vec3;
  }
  if (s.albedoMatrix) {
    // The region's albedo matrix (row-major), written out here rather than through a helper.
    const m = s.albedoMatrix, d = diffuse;
    diffuse = [m[0] * d[0] + m[1] * d[1] + m[2] * d[2], m[3] * d[0] + m[4] * d[1] + m[5] * d[2], m[6] * d[0] + m[7] * d[1] + m[8] * d[2]];
  }
  // The texel the shader filters: a 1 x 1 map as is, a 2 x 2 one minified to its 1 x 1 mip (the mean).
  const mean = (bytes: number[], channels: number): number[] =>
    Array.from({ length: channels }, (_, c) => (bytes[c] + bytes[channels + c] + bytes[2 * channels + c] + bytes[3 * channels + c]) / 4);
  const roughness = sf.roughness2x2 ? mean(sf.roughness2x2, 4) : [...sf.roughnessBytes, sf.rotationAlphaByte ?? 128];
  const normalBytes = sf.normal2x2 ? mean(sf.normal2x2, 3) : sf.normalBytes;
  const normalTangent: Vec3 = [normalBytes[0] / 255 * 2 - 1, normalBytes[1] / 255 * 2 - 1, normalBytes[2] / 255 * 2 - 1];
  // Doubled-angle axis (or the angle onto rotationRange), then Toksvig from the filtered normal's length.
  const rough = decodeRoughnessTexel(roughness.map((v) => v / 255) as [number, number, number, number], normalTangent, sf.rotationEncoding ?? 'angle', sf.rotationRangeDeg);
  return {
    params: {
      diffuseLinear: diffuse,
      specularLinear: lin(sf.specularSrgb8),
      f0: sf.f0Byte / 255,
      alphaX: rough.alphaX,
      alphaY: rough.alphaY,
    },
    normalTangent,
    rotationRad: rough.rotationRad,
  };
}

beforeAll(async () => {
  const { page, log } = await openPage(chromium.browser, `${baseUrl}tests/e2e/pages/brdf.html`, { width: 320, height: 240 });
  await waitForReady(page, 170_000);
  scenes = await page.evaluate(() => window.brdfTest!.scenes);
  regions = await page.evaluate(() => window.brdfTest!.regions);
  mkdirSync(resultsDir, { recursive: true });
  await page.locator('canvas').screenshot({ path: new URL('brdf-canvas-last.png', resultsDir).pathname });
  pageErrors = log.errors;
  if (pageErrors.length) console.log('requests:', log.requests.join('\n'));
}, 200_000);


describe('FugitiveMaterial against the CPU reference (SwiftShader)', () => {
  it('renders every scene without page or shader errors', () => {
    expect(pageErrors).toEqual([]);
    expect(scenes.length).toBe(16);
  });

  const ISSUE_14_SCENES = new Set(['back-face-mesh-tangents', 'back-face-derivative-frame', 'doubled-angle-30deg', 'mip-filtered-weave', 'linear-diffuse', 'spectral-lights-eye-cat16']);
  const names = ['iso-f0-0.02', 'aniso-f0-0.9', 'aniso-derivative-frame', 'grazing-f0-0.02', 'grazing-f0-0.9', 'pbr-neutral-exposure-2', 'today-white-balance-A', 'transfer-lab',
    'back-face-mesh-tangents', 'back-face-derivative-frame', 'doubled-angle-30deg', 'mip-filtered-weave', 'linear-diffuse', 'spectral-lights-eye-cat16',
    'model-pbr-metal', 'model-pbr-dielectric-ao'];
  for (const name of names) {
    it(`${name}: max error <= 2/255 over the drawn pixels, none NaN or black`, () => {
      const r = scenes.find((s) => s.name === name);
      expect(r, name).toBeDefined();
      const s = r!.scene;
      const gpu = bytesOf(r!.srgb8);
      const geometry: GeometryBuffers = {
        width: r!.width, height: r!.height,
        positionWorld: floatsOf(r!.positionWorld), normal: floatsOf(r!.normal),
        tangent: floatsOf(r!.tangent), bitangent: floatsOf(r!.bitangent),
      };
      const radiance = floatsOf(r!.radianceLinear);
      const cpu = expectedSrgb8Image(geometry, cpuSurface(s), s.lights, s.camera.position, s.exposure, s.toneMapping, s.viewAdaptation);
      savePng(name, gpu, r!.width, r!.height);
      savePng(`${name}-cpu`, cpu, r!.width, r!.height);

      let drawn = 0, maxErr = 0, worst = -1, nan = 0, black = 0, bright = 0;
      const diff = new Uint8Array(gpu.length);
      for (let i = 0; i < r!.width * r!.height; i++) {
        const o = i * 4;
        if (geometry.positionWorld[o + 3] < 0.5) continue;
        drawn++;
        for (let c = 0; c < 3; c++) if (!Number.isFinite(radiance[o + c])) nan++;
        if (gpu[o] + gpu[o + 1] + gpu[o + 2] === 0) black++;
        if (Math.max(cpu[o], cpu[o + 1], cpu[o + 2]) > 200) bright++;
        let e = 0;
        for (let c = 0; c < 3; c++) e = Math.max(e, Math.abs(gpu[o + c] - cpu[o + c]));
        if (e > maxErr) { maxErr = e; worst = i; }
        diff[o] = diff[o + 1] = diff[o + 2] = Math.min(255, e * 60);
        diff[o + 3] = 255;
      }
      savePng(`${name}-diff`, diff, r!.width, r!.height);
      const where = worst >= 0 ? ` worst at pixel ${worst % r!.width},${Math.floor(worst / r!.width)}: gpu ${Array.from(gpu.subarray(worst * 4, worst * 4 + 3))} cpu ${Array.from(cpu.subarray(worst * 4, worst * 4 + 3))}` : '';
      console.log(`${name}: ${drawn} drawn pixels, max |gpu - cpu| = ${maxErr}/255, ${bright} bright (> 200/255) pixels${where}`);
      // Both the patch and the sphere are on screen (the grazing views see the patch edge-on).
      expect(drawn).toBeGreaterThan(r!.width * r!.height * 0.1);
      expect(nan).toBe(0);
      expect(black).toBe(0);
      // Issue 14 scenes: within 1/255 (the older ones keep their 2/255).
      expect(maxErr, where).toBeLessThanOrEqual(ISSUE_14_SCENES.has(name) ? 1 : 2);
      if (name.startsWith('model-pbr')) {
        // Issue 15 item 5: the model's own material against its CPU twin, in CIEDE2000 as well.
        let sum = 0, max = 0, k = 0;
        for (let i = 0; i < r!.width * r!.height; i++) {
          const o = i * 4;
          if (geometry.positionWorld[o + 3] < 0.5) continue;
          const e = deltaE2000(srgb8ToLab([gpu[o], gpu[o + 1], gpu[o + 2]]), srgb8ToLab([cpu[o], cpu[o + 1], cpu[o + 2]]));
          sum += e; max = Math.max(max, e); k++;
        }
        console.log(`${name}: CIEDE2000 GPU vs CPU reference over ${k} pixels: mean ${(sum / k).toFixed(3)}, max ${max.toFixed(3)}`);
        expect(max).toBeLessThan(1);
      }
    });
  }

  it('the scenes exercise highlights: specular peaks reach bright pixels somewhere', () => {
    // Guards against a test that passes because everything is dim: the aniso F0 0.9 and the grazing
    // scenes must contain near-saturated highlights.
    for (const name of ['aniso-f0-0.9', 'grazing-f0-0.9']) {
      const r = scenes.find((s) => s.name === name)!;
      const gpu = bytesOf(r.srgb8);
      let max = 0;
      for (let i = 0; i < gpu.length; i += 4) max = Math.max(max, gpu[i], gpu[i + 1], gpu[i + 2]);
      expect(max, name).toBeGreaterThan(200);
    }
  });

  it('the geometry pass is the real geometry: sphere normals point away from its centre', () => {
    const r = scenes.find((s) => s.name === 'iso-f0-0.02')!;
    const p = floatsOf(r.positionWorld), n = floatsOf(r.normal);
    let checked = 0;
    for (let i = 0; i < r.width * r.height; i++) {
      const o = i * 4;
      if (p[o + 3] < 0.5 || p[o + 1] < 0.02) continue; // the plane is y = 0
      const v = [p[o] - 0.55, p[o + 1] - 0.35, p[o + 2] - 0.1];
      const l = Math.hypot(v[0], v[1], v[2]);
      expect(Math.abs(l - 0.35)).toBeLessThan(0.002);
      const cos = (v[0] * n[o] + v[1] * n[o + 1] + v[2] * n[o + 2]) / l;
      expect(cos).toBeGreaterThan(0.999);
      checked++;
    }
    expect(checked).toBeGreaterThan(500);
  });

  it('the UV frame on the patch follows its UVs (u along +x, v along -z), from mesh tangents and from derivatives', () => {
    for (const name of ['aniso-f0-0.9', 'aniso-derivative-frame']) {
      const r = scenes.find((s) => s.name === name)!;
      expect(r.scene.useTangent).toBe(name === 'aniso-f0-0.9');
      const p = floatsOf(r.positionWorld), t = floatsOf(r.tangent), b = floatsOf(r.bitangent);
      let checked = 0;
      for (let i = 0; i < r.width * r.height; i++) {
        const o = i * 4;
        if (p[o + 3] < 0.5 || Math.abs(p[o + 1]) > 1e-4) continue;
        const tl = Math.hypot(t[o], t[o + 1], t[o + 2]), bl = Math.hypot(b[o], b[o + 1], b[o + 2]);
        expect(t[o] / tl, name).toBeGreaterThan(0.999);
        expect(-b[o + 2] / bl, name).toBeGreaterThan(0.999);
        checked++;
      }
      expect(checked).toBeGreaterThan(1000);
    }
  });

  it('back faces: one frame convention with and without mesh tangents, (T, B, N) of the front turned over whole', () => {
    // The patch's front frame is u along +x, v along -z, N = +y; seen from below every pixel must
    // have T along -x, B along +z and N = -y, whichever way the frame was built.
    for (const name of ['back-face-mesh-tangents', 'back-face-derivative-frame']) {
      const r = scenes.find((s) => s.name === name)!;
      const p = floatsOf(r.positionWorld), t = floatsOf(r.tangent), b = floatsOf(r.bitangent), n = floatsOf(r.normal);
      let checked = 0;
      for (let i = 0; i < r.width * r.height; i++) {
        const o = i * 4;
        if (p[o + 3] < 0.5 || Math.abs(p[o + 1]) > 1e-4) continue;
        const tl = Math.hypot(t[o], t[o + 1], t[o + 2]), bl = Math.hypot(b[o], b[o + 1], b[o + 2]);
        expect(-t[o] / tl, `${name} T`).toBeGreaterThan(0.999);
        expect(b[o + 2] / bl, `${name} B`).toBeGreaterThan(0.999);
        expect(-n[o + 1], `${name} N`).toBeGreaterThan(0.999);
        checked++;
      }
      expect(checked, name).toBeGreaterThan(1000);
    }
  });

  it('mip-filtered weave: warp and weft axes cancel to an isotropic lobe widened by Toksvig, where the angle layout filtered to a 45 deg axis', () => {
    // The CPU twin of the filtered texel, and what the old angle encoding would have made of it.
    const r = scenes.find((s) => s.name === 'mip-filtered-weave')!;
    const surface = cpuSurface(r.scene);
    expect(Math.abs(surface.params.alphaX - surface.params.alphaY)).toBeLessThan(0.01);
    expect(surface.params.alphaX).toBeGreaterThan(0.45); // Toksvig-widened from the mean alpha 0.3
    // The angle layout of the same two thread directions (bytes 0 and 128 of 0..180) filters to 45 deg, anisotropic.
    const old = decodeRoughnessTexel([26 / 255, 128 / 255, 64 / 255], [0, 0, 1], 'angle', [0, 180]);
    expect(Math.abs(old.alphaX - old.alphaY)).toBeGreaterThan(0.3);
    expect(old.rotationRad * 180 / Math.PI).toBeCloseTo(45.2, 1);
  });

  it('regions: bilinear soft edges between label texels, each region its own mockup layer, others the atlas', () => {
    const r = regions;
    const gpu = bytesOf(r.srgb8);
    savePng('regions', gpu, r.width, r.height);
    const lin = (v: ArrayLike<number>): Vec3 => [srgbToLinear(v[0] / 255), srgbToLinear(v[1] / 255), srgbToLinear(v[2] / 255)];
    const colourOfLabel = (label: number): Vec3 => {
      const slot = r.slots.find((s) => s.label === label);
      return slot && slot.mockupLayer >= 0 ? lin(r.layerDiffuseSrgb8[slot.mockupLayer]) : lin(r.atlasSrgb8);
    };
    let maxErr = 0, mixed = 0;
    for (let y = 0; y < r.height; y++) {
      for (let x = 0; x < r.width; x++) {
        const u = (x + 0.5) / r.width;
        // Independent bilinear blend of the two nearest texels' colours (clamped at the edges).
        const p = u * r.labels.length - 0.5;
        const i0 = Math.floor(p), f = p - i0;
        const c0 = colourOfLabel(r.labels[Math.max(0, i0)]);
        const c1 = colourOfLabel(r.labels[Math.min(r.labels.length - 1, i0 + 1)]);
        const o = (y * r.width + x) * 4;
        let e = 0;
        for (let c = 0; c < 3; c++) {
          const expected = Math.round(linearToSrgbClamped(c0[c] * (1 - f) + c1[c] * f) * 255);
          e = Math.max(e, Math.abs(gpu[o + c] - expected));
        }
        maxErr = Math.max(maxErr, e);
        if (y === 0 && f > 0.3 && f < 0.7 && i0 >= 0 && i0 < 3) mixed++;
      }
    }
    console.log(`regions: max |gpu - cpu| = ${maxErr}/255 over ${r.width * r.height} pixels`);
    expect(maxErr).toBeLessThanOrEqual(2);
    expect(mixed).toBeGreaterThan(20);
    // Left of the first texel centre and right of the last one the clamped lookup is pure: label 1
    // shows its red mockup, label 3 (a slot without a mockup) keeps the atlas colour.
    const at = (u: number) => Array.from(gpu.subarray(Math.floor(u * r.width) * 4, Math.floor(u * r.width) * 4 + 3));
    const near = (a: number[], b: number[]) => a.every((v, i) => Math.abs(v - b[i]) <= 1);
    expect(near(at(0.05), [220, 40, 40]), String(at(0.05))).toBe(true);
    expect(near(at(0.95), [100, 100, 200]), String(at(0.95))).toBe(true);
  });
});
