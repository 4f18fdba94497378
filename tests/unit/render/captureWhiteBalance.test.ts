// Issue 14, item 7: every capture white-balanced from its own light. On both demo objects the unaged
// mockup's diffuse map (captured under the generator's 5000 K daylight, its cast kept in the pixels),
// balanced as the app balances it (mockupWhiteBalance, applied to the 8-bit map as the shader's
// albedo matrix applies it), against (a) the D65 colour of the same swatch's measured spectrum, (b)
// the spectral model's made state of the region and (c) what the visitor's "Restored (spectral)"
// shows: the scan's region moved by the model (the spectral plug-in's relative target). Prints the
// before (read as D65) / after figures. Data: public/datasets (npm run demo), else generated now.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { decode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import { deltaE2000, lightLinearSrgb, relightMatrix, spectralProductLinearSrgb, xyzToRenderRgb, spectrumToXyz, xyzToLab, xyzToLinearSrgb, linearSrgbToXyz, WHITE_D65_XYZ, type LightSource, type Vec3Like } from '../../../src/colour';
import type { ObjectManifest } from '../../../src/dataset';
import { buildSpectralModelFromObject, buildTimeline, detailColourStats, lightTristimulus, regionFadingCurve, type SpectralModel } from '../../../src/spectral/timeline';
import { regionLabStats, relativeTarget, type RegionLabStats } from '../../../src/render/colourTransfer';
import { curveCalibration, restoredSampleStats } from '../../../src/render/fadeRestore';
import { regionSamples } from '../../../src/render/regionSamples';
import { mockupWhiteBalance } from '../../../src/render/objectMockups';
import { captureWhiteXyz, whiteBalanceLinearSrgb } from '../../../src/render/material/whiteBalance';
import { applyMatrix3ToRgba8 } from '../../../src/render/whiteBalancePixels';
import { demoObjectDir, loadDemoObject, type DemoId } from '../spectral-timeline/demoObjects';

function rgba8(path: string): { width: number; height: number; data: Uint8Array } {
  const img = decode(readFileSync(path));
  const n = img.width * img.height;
  const out = new Uint8Array(n * 4);
  const src = img.data as Uint8Array;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) out[i * 4 + c] = src[i * img.channels + c];
    out[i * 4 + 3] = img.channels === 4 ? src[i * 4 + 3] : 255;
  }
  return { width: img.width, height: img.height, data: out };
}

const columnMajor = (m: readonly number[]): number[] => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
const allOnes = (n: number): Uint8Array => new Uint8Array(n).fill(1);
const statsOf = (data: Uint8Array): RegionLabStats => regionLabStats(data, allOnes(data.length / 4), 1)[1];

const rows: string[] = [];
const models = new Map<DemoId, SpectralModel>();

describe.each(['kimono', 'dress'] as const)('demo %s: the unaged mockup white-balanced from its capture light', (id: DemoId) => {
  it('agrees with its own spectrum under D65 and with the spectral made state of its region within 6 CIEDE2000', () => {
    const obj = loadDemoObject(id);
    const dir = demoObjectDir(id);
    const m = obj.manifest as unknown as ObjectManifest;
    const regionIndex = (m.regions ?? []).findIndex((r) => r.fugitive !== false && r.mockups?.length && r.spectra && r.hyperspectral);
    expect(regionIndex).toBeGreaterThanOrEqual(0);
    const region = m.regions![regionIndex];
    const unaged = (m.mockups ?? []).filter((x) => region.mockups!.includes(x.id)).sort((a, b) => a.ageingHours - b.ageingHours)[0];
    expect(unaged.ageingHours).toBe(0);
    // The generator records the light it captured the swatches under (issue 14, item 5).
    expect(unaged.captureIlluminant, `${id}: mockups[].captureIlluminant`).toBeDefined();

    const map = rgba8(join(dir, unaged.maps.diffuse.path));
    const before = statsOf(map.data);
    const after = statsOf(applyMatrix3ToRgba8(map.data, columnMajor(mockupWhiteBalance(unaged))));

    // (a) The swatch's measured spectrum (the ageing series' unaged column) under D65.
    const spec = m.spectra!.find((s) => s.id === region.spectra)!;
    const column = spec.series.find((s) => s.ageingHours === 0)!.column;
    const lines = obj.texts[spec.path].trim().split('\n');
    const head = lines[0].split(',');
    const ci = head.indexOf(column);
    const wl: number[] = [], r: number[] = [];
    for (const line of lines.slice(1)) {
      const c = line.split(',').map(Number);
      wl.push(c[0]);
      r.push(c[ci]);
    }
    const ownXyz = spectrumToXyz(wl, r, { illuminant: 'D65' });
    const ownD65 = xyzToLab(ownXyz);
    // What an sRGB map can hold of it at all: the dress's turquoise lies outside the gamut (red < 0).
    const ownClipped = xyzToLab(linearSrgbToXyz(xyzToLinearSrgb(ownXyz).map((v) => Math.min(1, Math.max(0, v)))));
    // A perfect white captured as the swatches were (the 5000 K light's white in linear sRGB, read as D65).
    const capture = captureWhiteXyz(unaged.captureIlluminant!);
    const whiteBefore = xyzToLab(capture as Vec3Like, WHITE_D65_XYZ);
    const wb = whiteBalanceLinearSrgb(capture);
    // Balanced: the matrix maps the capture white onto D65's (checked through the sRGB primaries).
    const cw = xyzToLinearSrgb(capture), dw = xyzToLinearSrgb(WHITE_D65_XYZ);
    const whiteAfterRgb = [0, 1, 2].map((k) => (wb[k * 3] * cw[0] + wb[k * 3 + 1] * cw[1] + wb[k * 3 + 2] * cw[2]) / dw[k]);

    // (b) The spectral model's made state of the same region, D65 (the albedo under D65 is the D65 colour).
    const model = buildSpectralModelFromObject(obj.manifest, { spectraCsvTexts: obj.texts, cube: obj.cube }, { regionId: region.id });
    models.set(id, model);
    const timeline = buildTimeline(model);
    // Through the region's spectra instead (what the app does where the spectral evidence knows them):
    // relightMatrix from the capture light to D65, exact for any mix of the endmembers.
    const viaSpectra = relightMatrix(model.wavelengthsNm, model.endmembers.map((e) => e.values), { spd: 'D65' }, { mapLight: unaged.captureIlluminant as LightSource });
    const relit = statsOf(applyMatrix3ToRgba8(map.data, columnMajor(viaSpectra)));
    const made = detailColourStats(model, -timeline.pastYears, model.display, 'D65', undefined, { adaptation: 'albedo' });
    const today = detailColourStats(model, 0, model.display, 'D65', undefined, { adaptation: 'albedo' });

    // (c) What "Restored (spectral)" shows: the scan's region (balanced from the atlas's capture light and
    // relit through the region's spectra, as the shader takes it) restored texel by texel along the model's
    // fading curve; and, for the record, the region moved by the model's mean change (before issue 14's fix).
    const atlas = rgba8(join(dir, m.model.atlas.path));
    const labels = decode(readFileSync(join(dir, m.segmentation!.path)));
    const labelBytes = new Uint8Array(atlas.width * atlas.height);
    for (let i = 0; i < labelBytes.length; i++) labelBytes[i] = (labels.data as Uint8Array)[i * labels.channels];
    const atlasWb = m.model.captureIlluminant ? whiteBalanceLinearSrgb(captureWhiteXyz(m.model.captureIlluminant)) : [1, 0, 0, 0, 1, 0, 0, 0, 1];
    const scan = regionLabStats(applyMatrix3ToRgba8(atlas.data, columnMajor(atlasWb)), labelBytes, regionIndex + 1)[regionIndex + 1];
    const byMean = relativeTarget(scan, today, made);
    const curve = regionFadingCurve(model, 'D65', 3)!;
    const toAlbedo = relightMatrix(model.wavelengthsNm, model.endmembers.map((e) => e.values), { spd: 'D65' });
    const sample = regionSamples(atlas.data, labelBytes, regionIndex + 1, columnMajor(atlasWb))[regionIndex + 1]!;
    const relitSample = new Float32Array(sample.length);
    const mean = [0, 0, 0];
    for (let i = 0; i < sample.length; i += 3) {
      for (let r = 0; r < 3; r++) {
        relitSample[i + r] = toAlbedo[r * 3] * sample[i] + toAlbedo[r * 3 + 1] * sample[i + 1] + toAlbedo[r * 3 + 2] * sample[i + 2];
        mean[r] += (3 * relitSample[i + r]) / sample.length;
      }
    }
    const shown = restoredSampleStats({ shares: curve.shares, rgb: curve.rgb, calibration: curveCalibration(curve, mean), doseRatio: 0 }, relitSample, curve.meanShare);

    const d = (a: ArrayLike<number>, b: ArrayLike<number>) => deltaE2000(Array.from(a), Array.from(b));
    const fig = {
      ownBefore: d(before.meanLab, ownD65), ownAfter: d(after.meanLab, ownD65),
      white: d(whiteBefore, [100, 0, 0]),
      madeBefore: d(before.meanLab, made.meanLab), madeAfter: d(after.meanLab, made.meanLab),
      byMeanAfter: d(after.meanLab, byMean.meanLab), byMeanRelit: d(relit.meanLab, byMean.meanLab),
      shownBefore: d(before.meanLab, shown.meanLab), shownAfter: d(after.meanLab, shown.meanLab),
      ownRelit: d(relit.meanLab, ownD65), madeRelit: d(relit.meanLab, made.meanLab), shownRelit: d(relit.meanLab, shown.meanLab),
      floor: d(ownD65, made.meanLab), ownClippedRelit: d(relit.meanLab, ownClipped), ownClippedAfter: d(after.meanLab, ownClipped),
    };
    rows.push(`${id.padEnd(6)} unaged mockup read as D65 -> Bradford-balanced -> relit through the region's spectra (CIEDE2000 of mean colours):\n`
      + `  vs its own spectrum under D65 ${fig.ownBefore.toFixed(1)} -> ${fig.ownAfter.toFixed(2)} -> ${fig.ownRelit.toFixed(2)}; a white captured so ${fig.white.toFixed(1)} -> 0\n`
      + `  vs its own spectrum clipped to the sRGB gamut: Bradford ${fig.ownClippedAfter.toFixed(2)}, relit ${fig.ownClippedRelit.toFixed(2)}\n`
      + `  vs the spectral made state ${fig.madeBefore.toFixed(1)} -> ${fig.madeAfter.toFixed(1)} -> ${fig.madeRelit.toFixed(1)} (the swatch's own spectrum vs the made state: ${fig.floor.toFixed(1)})\n`
      + `  vs "Restored (spectral)" as shown (each texel along the fading curve) ${fig.shownBefore.toFixed(1)} -> ${fig.shownAfter.toFixed(1)} -> ${fig.shownRelit.toFixed(1)}`
      + ` (by the region's mean change: ${fig.byMeanAfter.toFixed(1)} -> ${fig.byMeanRelit.toFixed(1)})`);
    console.log(`[capture light] ${id}: data from ${obj.source}\n${rows[rows.length - 1]}`);

    for (let c = 0; c < 3; c++) expect(whiteAfterRgb[c], 'the capture white balances to D65').toBeCloseTo(1, 3);
    // Read as D65 the map is clearly off; balancing helps, and relighting through the spectra more. What
    // stays is the map's own make-up: its weave shading (cavities, thread variation darken the mean) and,
    // for the dress's turquoise, the sRGB gamut an 8-bit map cannot leave.
    expect(fig.ownBefore).toBeGreaterThan(5);
    expect(fig.ownAfter).toBeLessThan(fig.ownBefore - 1.5);
    expect(fig.ownRelit).toBeLessThan(fig.ownAfter);
    expect(fig.ownClippedRelit).toBeLessThan(3);
    // Item 7: what the visitor sees as made by the mockup and by spectral unmixing (the scan moved by
    // the model), after white balance, within 6 CIEDE2000 (before: 6.5 and 6.7).
    expect(fig.shownAfter).toBeLessThan(6);
    expect(fig.shownRelit).toBeLessThan(6);
    // The model's absolute made state (the HSI detail itself, not the scan) moves towards the mockup too.
    expect(fig.madeAfter).toBeLessThan(fig.madeBefore);
    expect(fig.madeRelit).toBeLessThan(fig.madeBefore);
  }, 300_000);

  // Item 1: the spectral target is handed to the shader as albedo = unadapted product / light RGB, so
  // albedo x the light's colour (what the shader multiplies) is the exact spectral product.
  it.each([['3000 K', { kelvin: 3000 }], ['3500 K', { kelvin: 3500 }], ['6600 K', { kelvin: 6600 }], ['LED-B2', { spd: 'LED-B2' }]] as [string, LightSource][])(
    'under %s the albedo table times the light colour is the spectral product of every endmember', (_label, light) => {
      const model = models.get(id);
      expect(model, 'the test above built the model').toBeDefined();
      const illuminant = 'kelvin' in light ? { kelvin: light.kelvin, locus: light.kelvin < 4000 ? 'planckian' as const : 'daylight' as const } : 'LED-B2';
      const table = lightTristimulus(model!, illuminant, { adaptation: 'albedo' });
      const lightRgb = lightLinearSrgb(light);
      let worst = 0;
      model!.endmembers.forEach((e, j) => {
        const albedo = xyzToRenderRgb([table.xyz[j * 3], table.xyz[j * 3 + 1], table.xyz[j * 3 + 2]]);
        const product = spectralProductLinearSrgb(model!.wavelengthsNm, e.values, light);
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(albedo[c] * lightRgb[c] - product[c]));
      });
      expect(worst).toBeLessThan(1e-9);
      // Not the old adapted table: that one differs wherever the light is not D65.
      const adapted = lightTristimulus(model!, illuminant, { adaptation: 'bradford' });
      let moved = 0;
      for (let i = 0; i < table.xyz.length; i++) moved = Math.max(moved, Math.abs(adapted.xyz[i] - table.xyz[i]));
      expect(moved).toBeGreaterThan(0.01);
    });

  // The soak's random lights go down to 1500 K, where blue leaves the sRGB gamut (negative): the
  // table must still be finite (it threw before), exact on the channels the light has, 0 on the other.
  it('under 1500 K (blue outside the sRGB gamut) the albedo table is finite and exact where the light has a channel', () => {
    const model = models.get(id);
    expect(model, 'the test above built the model').toBeDefined();
    const light: LightSource = { kelvin: 1500 };
    const lightRgb = lightLinearSrgb(light);
    expect(lightRgb[2]).toBeLessThan(1e-3 * Math.max(...lightRgb));
    const table = lightTristimulus(model!, { kelvin: 1500, locus: 'planckian' }, { adaptation: 'albedo' });
    expect(Array.from(table.xyz).every(Number.isFinite)).toBe(true);
    model!.endmembers.forEach((e, j) => {
      const albedo = xyzToRenderRgb([table.xyz[j * 3], table.xyz[j * 3 + 1], table.xyz[j * 3 + 2]]);
      const product = spectralProductLinearSrgb(model!.wavelengthsNm, e.values, light);
      for (const c of [0, 1]) expect(Math.abs(albedo[c] * lightRgb[c] - product[c])).toBeLessThan(1e-9);
      expect(Math.abs(albedo[2])).toBeLessThan(1e-12);
    });
  });
});
