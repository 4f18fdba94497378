// Issue 18: the sheen lobe in FugitiveMaterial (Chromium, SwiftShader) against its CPU twin at
// grazing views, pixel by pixel within 1/255, and the gallery environment: calibrated (a white
// diffuser under the room at intensity 1 reflects radiance 1), finite, and adding light.
import { mkdirSync, writeFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it, inject } from 'vitest';
import { encode } from 'fast-png';
import { srgbToLinear, type Vec3 } from '../../src/colour';
import { decodeRoughnessTexel, expectedSrgb8Image, type BrdfParams, type GeometryBuffers } from '../../src/render/brdfReference';
import { FIBRE_DEFAULTS } from '../../src/render/material/fugitiveUniforms';
import { ROOM_MEAN_RADIANCE } from '../../src/render/galleryEnvironment';
import { ROOM_RADIANCE_SH } from '../../src/render/roomSh';
import { openPage, waitForReady, useChromium } from './chromium';
import type { EnvironmentResult, SheenScene, SheenSceneResult } from './pages/sheen';

const baseUrl = inject('baseUrl');
const resultsDir = new URL('../../test-results/', import.meta.url);
const chromium = useChromium({ beforeAll, afterAll });
let scenes: SheenSceneResult[] = [];
let environment: EnvironmentResult;
let pageErrors: string[] = [];

const floatsOf = (b64: string): Float32Array => {
  const b = Buffer.from(b64, 'base64');
  return new Float32Array(b.buffer, b.byteOffset, b.byteLength / 4);
};

function savePng(name: string, rgba: Uint8Array, width: number, height: number): void {
  const flipped = new Uint8Array(rgba.length);
  for (let y = 0; y < height; y++) flipped.set(rgba.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  mkdirSync(resultsDir, { recursive: true });
  writeFileSync(new URL(`sheen-${name}.png`, resultsDir), encode({ width, height, data: flipped, channels: 4, depth: 8 }));
}

/** The scene's surface as the CPU reads the map bytes (today: the atlas with the fibre defaults). */
function cpuSurface(s: SheenScene): { params: BrdfParams; normalTangent: Vec3; rotationRad: number } {
  const lin = (v: number[]): Vec3 => [srgbToLinear(v[0] / 255), srgbToLinear(v[1] / 255), srgbToLinear(v[2] / 255)];
  const sheen = { colour: s.sheen.colour, roughness: s.sheen.roughness };
  if (s.mode === 'today') {
    return {
      params: { diffuseLinear: lin(s.diffuseSrgb8), specularLinear: [...FIBRE_DEFAULTS.specularLinear], f0: FIBRE_DEFAULTS.f0, alphaX: FIBRE_DEFAULTS.alphaX, alphaY: FIBRE_DEFAULTS.alphaY, sheen },
      normalTangent: [0, 0, 1],
      rotationRad: FIBRE_DEFAULTS.rotationRad,
    };
  }
  const normalTangent: Vec3 = [128 / 255 * 2 - 1, 128 / 255 * 2 - 1, 1];
  const rough = decodeRoughnessTexel(s.roughnessBytes.map((v) => v / 255) as Vec3, normalTangent, 'angle', [0, 180]);
  return {
    params: { diffuseLinear: lin(s.diffuseSrgb8), specularLinear: lin(s.specularSrgb8), f0: s.f0Byte / 255, alphaX: rough.alphaX, alphaY: rough.alphaY, sheen },
    normalTangent,
    rotationRad: rough.rotationRad,
  };
}

beforeAll(async () => {
  const { page, log } = await openPage(chromium.browser, `${baseUrl}tests/e2e/pages/sheen.html`, { width: 320, height: 240 });
  await waitForReady(page, 120_000);
  scenes = await page.evaluate(() => window.sheenTest!.scenes);
  environment = await page.evaluate(() => window.sheenTest!.environment);
  mkdirSync(resultsDir, { recursive: true });
  await page.locator('canvas').screenshot({ path: new URL('sheen-environment-canvas.png', resultsDir).pathname });
  pageErrors = log.errors;
}, 150_000);

describe('sheen lobe: FugitiveMaterial against the CPU twin (SwiftShader)', () => {
  it('renders without page or shader errors', () => {
    expect(pageErrors).toEqual([]);
    expect(scenes.length).toBe(3);
  });

  for (const name of ['velvet-backlit-grazing', 'silk-today-fibre-sheen', 'smooth-sheen-front-low']) {
    it(`${name}: max |gpu - cpu| <= 1/255 over the drawn pixels, and the sheen visibly changes the image`, () => {
      const r = scenes.find((s) => s.name === name)!;
      const s = r.scene;
      const gpu = new Uint8Array(Buffer.from(r.srgb8, 'base64'));
      const geometry: GeometryBuffers = {
        width: r.width, height: r.height,
        positionWorld: floatsOf(r.positionWorld), normal: floatsOf(r.normal), tangent: floatsOf(r.tangent), bitangent: floatsOf(r.bitangent),
      };
      const surface = cpuSurface(s);
      const cpu = expectedSrgb8Image(geometry, surface, s.lights, s.camera.position);
      // The same scene without its sheen, on the CPU: the lobe must matter where it is tested.
      const plain = expectedSrgb8Image(geometry, { ...surface, params: { ...surface.params, sheen: undefined } }, s.lights, s.camera.position);
      savePng(name, gpu, r.width, r.height);
      savePng(`${name}-cpu`, cpu, r.width, r.height);
      let drawn = 0, maxErr = 0, worst = -1, changed = 0, maxChange = 0;
      for (let i = 0; i < r.width * r.height; i++) {
        const o = i * 4;
        if (geometry.positionWorld[o + 3] < 0.5) continue;
        drawn++;
        let e = 0, d = 0;
        for (let c = 0; c < 3; c++) {
          e = Math.max(e, Math.abs(gpu[o + c] - cpu[o + c]));
          d = Math.max(d, Math.abs(cpu[o + c] - plain[o + c]));
        }
        if (e > maxErr) { maxErr = e; worst = i; }
        if (d >= 8) changed++;
        maxChange = Math.max(maxChange, d);
      }
      const where = worst >= 0 ? ` worst at ${worst % r.width},${Math.floor(worst / r.width)}: gpu ${Array.from(gpu.subarray(worst * 4, worst * 4 + 3))} cpu ${Array.from(cpu.subarray(worst * 4, worst * 4 + 3))}` : '';
      console.log(`${name}: ${drawn} drawn, max |gpu - cpu| ${maxErr}/255; sheen changes ${changed} pixels by >= 8/255 (at most ${maxChange})${where}`);
      expect(drawn).toBeGreaterThan(r.width * r.height * 0.1);
      expect(changed).toBeGreaterThan(drawn * 0.05);
      expect(maxErr, where).toBeLessThanOrEqual(1);
    });
  }
});

describe('gallery environment (RoomEnvironment through PMREM, in the page)', () => {
  it('is calibrated: a white diffuser under the room at intensity 1 reflects radiance 1 on average (within 15 %), ROOM_MEAN_RADIANCE divided out', () => {
    const m = environment.whiteDiffuserMean;
    const mean = (m[0] + m[1] + m[2]) / 3;
    console.log(`PMREM max LOD ${environment.maxLod}; white diffuser mean radiance ${m.map((v) => v.toFixed(4)).join(', ')} (ROOM_MEAN_RADIANCE ${ROOM_MEAN_RADIANCE})`);
    expect(environment.maxLod).toBeGreaterThanOrEqual(4);
    // The room is neutral: a white light gives a grey diffuser.
    expect(Math.max(...m) - Math.min(...m)).toBeLessThan(0.02 * mean);
    // setEnvironment divides by ROOM_MEAN_RADIANCE: 1 here means the constant is the room's measured mean.
    expect(Math.abs(mean - 1)).toBeLessThan(0.15);
  });

  it('its diffuse light is the room\'s: the shipped SH are three.js\'s projection of the room, and give the irradiance a direct sum over the cube\'s texels gives', () => {
    const projected = environment.roomSh;
    console.log(`room SH as projected in the page: ${JSON.stringify(projected.map((c) => c.map((v) => Number(v.toPrecision(6)))))}`);
    const scale = Math.max(...projected[0].map(Math.abs));
    let worstCoefficient = 0;
    for (let i = 0; i < 9; i++) for (let c = 0; c < 3; c++) worstCoefficient = Math.max(worstCoefficient, Math.abs(projected[i][c] - ROOM_RADIANCE_SH[i][c]));
    console.log(`shipped vs projected SH: max |difference| ${(worstCoefficient / scale * 100).toFixed(3)} % of L00`);
    expect(worstCoefficient).toBeLessThan(0.01 * scale);
    const grey = (v: number[]): number => (v[0] + v[1] + v[2]) / 3;
    const mean = environment.irradiance.reduce((a, r) => a + grey(r.direct), 0) / environment.irradiance.length;
    let worst = 0, squares = 0;
    for (const r of environment.irradiance) {
      const err = Math.max(...[0, 1, 2].map((c) => Math.abs(r.sh[c] - r.direct[c])));
      worst = Math.max(worst, err);
      squares += err * err;
      console.log(`n (${r.normal.map((v) => v.toFixed(2)).join(', ')}): E/pi direct ${grey(r.direct).toFixed(4)}, SH ${grey(r.sh).toFixed(4)}`);
    }
    const rms = Math.sqrt(squares / environment.irradiance.length);
    console.log(`SH irradiance vs direct sum over 26 normals: max |difference| ${(worst / mean * 100).toFixed(2)} %, RMS ${(rms / mean * 100).toFixed(2)} % of the mean ${mean.toFixed(4)}`);
    // Nine terms drop the bands from 3 up (Ramamoorthi and Hanrahan 2001: irradiance within a few per
    // cent on average). The room's bright overhead panel is sharper than most: up to 9 % of the mean
    // along the axes (the even bands 4, 6, ...), the odd band 1 exact.
    expect(worst).toBeLessThan(0.1 * mean);
    expect(rms).toBeLessThan(0.06 * mean);
    // Orientation: the room's light is overhead, so an upward normal receives more than a downward one.
    const up = environment.irradiance.find((r) => r.normal[1] > 0.99)!, down = environment.irradiance.find((r) => r.normal[1] < -0.99)!;
    expect(grey(up.direct)).toBeGreaterThan(1.5 * grey(down.direct));
  });

  it('adds light to the anisotropic, sheened velvet, and stays finite', () => {
    console.log(`velvet mean byte with the environment ${environment.withEnvironmentMean.toFixed(1)}, without ${environment.withoutEnvironmentMean.toFixed(1)}`);
    expect(environment.nonFinite).toBe(0);
    expect(environment.withEnvironmentMean).toBeGreaterThan(environment.withoutEnvironmentMean + 5);
  });
});
