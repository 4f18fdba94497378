// Issue 14, today's mode relit (RELIGHT_SCAN): a flat patch whose atlas holds the D65 colour of a demo
// dye's reflectance, its left half labelled as the dye's region and relit through a 3x3 fitted to the
// dye's ageing steps (relightMatrix, as the app fits it to the region's spectra), the right half not.
// Under 3000 K, 3500 K, 6600 K and the CIE LEDs B1 and B2, the relit half must show the exact spectral
// product of the reflectance under that light (through the CPU twin's shading, no renderer involved
// in the reference) within 1 CIEDE2000; the right half must be the per-channel product as before, the
// same bytes with and without RELIGHT_SCAN. One case's atlas was captured under the demo's 5000 K
// daylight, so the shader's white balance comes before the relighting.
import { afterAll, beforeAll, describe, expect, it, inject } from 'vitest';
import type { Page } from 'playwright-core';
import { deltaE2000, linearToSrgb, mat3Invert, relightMatrix, spectralAlbedoLinearSrgb, spectrumToXyz, srgb8ToLab, srgbToLinear, xyzToRenderRgb, type LightSource, type Mat3, type Vec3 } from '../../src/colour';
import { shadePixel } from '../../src/render/brdfReference';
import { captureWhiteXyz, whiteBalanceLinearSrgb } from '../../src/render/material/whiteBalance';
import { FADE_CURVE_SAMPLES } from '../../src/render/material/limits';
import { restoreTexel, type CurveRestore } from '../../src/render/fadeRestore';
import type { LightParams } from '../../src/render/material/lightParams';
import { cottonReflectance, dyedReflectance, FIBRE_WAVELENGTHS_NM as wl, silkReflectance, type AbsorberId } from '../../tools/demo/fibreSpectra';
import { openPage, useChromium, waitForReady } from './chromium';
import type { RelightCase, RelightResult } from './pages/relight';

const baseUrl = inject('baseUrl');
const chromium = useChromium({ beforeAll, afterAll });
let page: Page;

beforeAll(async () => {
  ({ page } = await openPage(chromium.browser, `${baseUrl}tests/e2e/pages/relight.html`, { width: 320, height: 120 }));
  await waitForReady(page, 120_000);
}, 150_000);

type Dyes = { id: AbsorberId; concentration: number }[];
// As tools/demo (and tests/unit/render/colourPipeline.test.ts): fading family f = 1 (made) .. 0.
// capture: the atlas captured under the demo's 5000 K daylight (its bytes W⁻¹ x the D65 colour, W the
// white balance the shader applies before the region's relighting).
const REGIONS: { name: string; substrate: Float64Array; dyes: (f: number) => Dyes; today: number[]; capture?: { kelvin: number; locus: 'daylight' } }[] = [
  // f = 0.3: the demo turquoise as saturated as an 8-bit sRGB atlas can hold it (f > 0.45 has red < 0).
  { name: 'dress turquoise', substrate: cottonReflectance, dyes: (f) => [{ id: 'turquoise', concentration: 5 * f }], today: [0.3] },
  { name: 'kimono green', substrate: silkReflectance, dyes: (f) => [{ id: 'yellow', concentration: 6 * Math.min(1, 0.5 + f) }, { id: 'indigo', concentration: 3 * f }], today: [1, 0.45] },
  { name: 'kimono green, atlas captured at 5000 K', substrate: silkReflectance, dyes: (f) => [{ id: 'yellow', concentration: 6 * Math.min(1, 0.5 + f) }, { id: 'indigo', concentration: 3 * f }], today: [0.45], capture: { kelvin: 5000, locus: 'daylight' } },
];
const TRAIN = [1, 0.6, 0.3, 0]; // the ageing steps the region's spectra hold
const LIGHTS: [string, LightSource][] = [
  ['3000 K', { kelvin: 3000 }],
  ['3500 K', { kelvin: 3500 }],
  ['6600 K', { kelvin: 6600 }],
  ['LED-B2', { spd: 'LED-B2' }],
  ['LED-B1', { spd: 'LED-B1' }],
];

const lightsFor = (source: LightSource): LightParams[] => [
  // Along the normal, irradiance 0.8 pi: radiance = 0.8 albedo x the light's RGB.
  { type: 'directional', kelvin: 'kelvin' in source ? source.kelvin : 3000, source, intensity: 0.8 * Math.PI, position: [0, 5, 0], target: [0, 0, 0] },
];

/** The CPU twin's 8-bit output of a flat patch of `albedo` under `lights`, seen from above (no specular). */
function cpuSrgb8(albedo: Vec3, lights: LightParams[]): [number, number, number] {
  const rad = shadePixel({
    positionWorld: [0, 0, 0], tangent: [1, 0, 0], bitangent: [0, 0, -1], normal: [0, 1, 0], cameraPositionWorld: [0, 5, 0],
    params: { diffuseLinear: albedo, specularLinear: [0, 0, 0], f0: 0, alphaX: 0.3, alphaY: 0.3 },
    normalTangent: [0, 0, 1], rotationRad: 0,
  }, lights);
  return rad.map((v) => Math.round(255 * linearToSrgb(Math.min(1, Math.max(0, v))))) as [number, number, number];
}

/** Mean 8-bit colour of screen columns x0..x1 (all rows), and the largest spread of any channel. */
function columns(r: RelightResult, x0: number, x1: number): { mean: [number, number, number]; spread: number } {
  const sum = [0, 0, 0], lo = [255, 255, 255], hi = [0, 0, 0];
  let n = 0;
  for (let y = 0; y < r.height; y++) {
    for (let x = x0; x <= x1; x++) {
      const o = (y * r.width + x) * 4;
      for (let c = 0; c < 3; c++) { sum[c] += r.srgb8[o + c]; lo[c] = Math.min(lo[c], r.srgb8[o + c]); hi[c] = Math.max(hi[c], r.srgb8[o + c]); }
      n++;
    }
  }
  return { mean: sum.map((v) => v / n) as [number, number, number], spread: Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) };
}

const render = (c: RelightCase): Promise<RelightResult> => page.evaluate((c) => window.relightTest!.render(c), c);

describe("today's mode relit through the region's spectra (SwiftShader)", () => {
  const rows: string[] = [];
  for (const region of REGIONS) {
    for (const f of region.today) {
      it(`${region.name} f=${f}: relit half within 1 CIEDE2000 of the exact spectral product under every light; the other half unchanged`, async () => {
        const reflectance = dyedReflectance(region.substrate, region.dyes(f));
        const d65 = Array.from(xyzToRenderRgb(spectrumToXyz(wl, reflectance, { illuminant: 'D65' })));
        const W = region.capture ? whiteBalanceLinearSrgb(captureWhiteXyz(region.capture)) : [1, 0, 0, 0, 1, 0, 0, 0, 1];
        const apply = (m: ArrayLike<number>, v: ArrayLike<number>): Vec3 => [0, 1, 2].map((k) => m[k * 3] * v[0] + m[k * 3 + 1] * v[1] + m[k * 3 + 2] * v[2]) as Vec3;
        const captured = apply(mat3Invert(W as unknown as Mat3), d65);
        expect(Math.min(...captured), 'the atlas colour must be inside sRGB').toBeGreaterThan(0);
        expect(Math.max(...captured), 'the atlas colour must be inside sRGB').toBeLessThan(1);
        const atlasSrgb8 = captured.map((v) => Math.round(255 * linearToSrgb(v))) as [number, number, number];
        // The balanced atlas texel, as the shader computes it (W x the 8-bit texel).
        const atlasLinear = apply(W, atlasSrgb8.map((v) => srgbToLinear(v / 255)));
        const spectra = TRAIN.map((t) => dyedReflectance(region.substrate, region.dyes(t)));
        for (const [label, source] of LIGHTS) {
          const lights = lightsFor(source);
          const albedoMatrix = Array.from(relightMatrix(wl, spectra, source));
          const capture = region.capture ? { captureIlluminant: region.capture } : {};
          const relit = await render({ atlasSrgb8, albedoMatrix, lights, relightScan: true, ...capture });
          const plain = await render({ atlasSrgb8, albedoMatrix, lights, relightScan: false, ...capture });
          const exact = cpuSrgb8(spectralAlbedoLinearSrgb(wl, reflectance, source) as Vec3, lights);
          const perChannel = cpuSrgb8(atlasLinear, lights);
          // Region: atlas texels 0-2 (20 px each), clear of the label edge's blend between texels 3 and 4.
          const inRegion = columns(relit, 4, 55);
          const beforeRegion = columns(plain, 4, 55);
          const outside = columns(relit, 104, 155);
          const outsidePlain = columns(plain, 104, 155);
          const de = deltaE2000(srgb8ToLab(inRegion.mean), srgb8ToLab(exact));
          const deBefore = deltaE2000(srgb8ToLab(beforeRegion.mean), srgb8ToLab(exact));
          rows.push(`${region.name} f=${f} ${label.padEnd(6)}: relit ${de.toFixed(2)} (before, per channel ${deBefore.toFixed(2)}) CIEDE2000 from the exact product; gpu ${inRegion.mean.map((v) => v.toFixed(1))} exact ${exact}`);
          expect(inRegion.spread, 'the region is flat').toBeLessThanOrEqual(1);
          expect(de, rows.at(-1)).toBeLessThan(1);
          // Before RELIGHT_SCAN today's mode was the per-channel product everywhere: the region shows it then.
          for (let c = 0; c < 3; c++) expect(Math.abs(beforeRegion.mean[c] - perChannel[c]), `${label} per channel`).toBeLessThanOrEqual(2);
          // Outside the region: the per-channel product, the same with and without the relighting.
          for (let c = 0; c < 3; c++) {
            expect(Math.abs(outside.mean[c] - outsidePlain.mean[c])).toBeLessThan(0.01);
            expect(Math.abs(outside.mean[c] - perChannel[c])).toBeLessThanOrEqual(2);
          }
          if (region.name === 'dress turquoise' && label === '3000 K') expect(deBefore, 'the per-channel product must be visibly off here, or this test shows nothing').toBeGreaterThan(3);
        }
      }, 240_000);
    }
  }
  it('prints the figures', () => {
    console.log(['today\'s mode, region mean against the exact spectral product (CIEDE2000):', ...rows].join('\n'));
    expect(rows.length).toBe(20);
  });
});

// Issue 14: the spectral modes' per-texel restoration, the shader (restoreAlongCurve) against its CPU
// twin (fadeRestore.ts). The curve is the kimono green's fading family under D65 (f = 1 as made, the
// indigo going first), shares 0..3 as the model samples them; texels on the curve at several shares
// and shadings, and one off it, restored to "as made" and aged on to 1.6 times today's dose.
describe('per-texel restoration along a fading curve (SwiftShader against the CPU twin)', () => {
  const kimono = REGIONS[1];
  const samples = FADE_CURVE_SAMPLES;
  const shares = Array.from({ length: samples }, (_, i) => 3 * (i / (samples - 1)) ** 2);
  // f falls with the dose share as first order would: the curve is a real dye mix's path, not a straight line.
  const colourAt = (share: number): Vec3 => Array.from(xyzToRenderRgb(spectrumToXyz(wl, dyedReflectance(kimono.substrate, kimono.dyes(Math.exp(-0.9 * share))), { illuminant: 'D65' }))) as Vec3;
  const rgb = shares.flatMap((s) => colourAt(s));
  const identity = [1, 0, 0, 0, 1, 0, 0, 0, 1];
  const lights = lightsFor({ spd: 'D65' });
  // moves: whether the texel changes away from today (a bluer texel than the curve's unfaded end reads as unfaded: it stays).
  const cases: { name: string; atlas: Vec3; moves: boolean }[] = [
    { name: 'on the curve at share 0.5', atlas: colourAt(0.5), moves: true },
    { name: 'on the curve at share 1.2, in a fold (x 0.55)', atlas: colourAt(1.2).map((v) => 0.55 * v) as Vec3, moves: true },
    { name: 'on the curve at share 2.2', atlas: colourAt(2.2), moves: true },
    { name: 'off the curve (bluer than as made)', atlas: [0.12, 0.2, 0.2], moves: false },
  ];
  for (const doseRatio of [0, 1, 1.6]) {
    it(`dose ratio ${doseRatio}: every texel within 1/255 per channel of the twin`, async () => {
      const fade = { shares, rgb, calibration: [1.02, 0.99, 1], doseRatio, meanShare: 0.6 };
      for (const c of cases) {
        const atlasSrgb8 = c.atlas.map((v) => Math.round(255 * linearToSrgb(v))) as [number, number, number];
        const gpu = columns(await render({ atlasSrgb8, albedoMatrix: identity, lights, relightScan: false, fade }), 4, 55);
        const atlasLinear = atlasSrgb8.map((v) => srgbToLinear(v / 255)) as Vec3;
        const restore: CurveRestore = { shares, rgb, calibration: fade.calibration, doseRatio };
        const restored = restoreTexel(restore, atlasLinear, fade.meanShare);
        expect(Math.max(...restored), `${c.name}: the case stays inside the gamut (no gamut mapping)`).toBeLessThan(1);
        const cpu = cpuSrgb8(restored, lights);
        const moved = Math.max(...[0, 1, 2].map((k) => Math.abs(cpuSrgb8(atlasLinear, lights)[k] - cpu[k])));
        expect(gpu.spread, 'the region is flat').toBeLessThanOrEqual(1);
        for (let k = 0; k < 3; k++) expect(Math.abs(gpu.mean[k] - cpu[k]), `${c.name} channel ${k}: gpu ${gpu.mean.map((v) => v.toFixed(1))} cpu ${cpu}`).toBeLessThanOrEqual(1);
        // Today gives the texel back; as made and beyond it moves (or this compares nothing).
        if (doseRatio === 1 || !c.moves) expect(moved, c.name).toBeLessThanOrEqual(0);
        else expect(moved, c.name).toBeGreaterThan(3);
      }
    }, 120_000);
  }
});
