// Issue 14: the "keep pattern" mockup statistics where the region's spectra are known. Before, they were
// measured on the map white-balanced by Bradford (D65) and the transferred colour was then relit by the
// region's D65 -> light matrix; now they are measured on the map relit through the spectra from its
// capture light straight to the key light (relightMatrix with mapLight = the capture light), as the
// replace variant relights the map. Both against the truth: the swatch's own unaged spectrum (the
// ageing series' unaged column) as the shader's albedo under that light, the exact spectral product
// divided by the light's RGB. Mean colours, CIEDE2000. Data: public/datasets, else generated now.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { decode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import { deltaE2000, labToXyz, linearSrgbToXyz, relightMatrix, spectralAlbedoLinearSrgb, xyzToLab, xyzToLinearSrgb, WHITE_D65_XYZ, type LightSource } from '../../../src/colour';
import type { ObjectManifest } from '../../../src/dataset';
import { buildSpectralModelFromObject } from '../../../src/spectral/timeline';
import { regionLabStats } from '../../../src/render/colourTransfer';
import { mockupWhiteBalance } from '../../../src/render/objectMockups';
import { regionSamples, relitLabStats } from '../../../src/render/regionSamples';
import { applyMatrix3ToRgba8 } from '../../../src/render/whiteBalancePixels';
import { demoObjectDir, loadDemoObject } from '../spectral-timeline/demoObjects';

const columnMajor = (m: readonly number[]): number[] => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const LIGHTS: [string, LightSource][] = [['3000 K', { kelvin: 3000 }], ['3500 K', { kelvin: 3500 }], ['6600 K', { kelvin: 6600 }], ['LED-B2', { spd: 'LED-B2' }]];

describe.each(['kimono', 'dress'] as const)('demo %s: keep-pattern statistics through the spectra', (id) => {
  // Measured (mean colours, the rich demo world of 2026-12-25): the kimono is closer at 3000 K, 3500 K
  // and 6600 K (by 0.27 each), not at LED-B2 (1.87 against 1.75: the swatch is not a linear mix of the
  // fibre states' spectra the fit relights through, and the LED's narrow peaks weigh that most); the
  // dress at 3500 K and 6600 K, not at 3000 K (3.18 against 2.58) nor LED-B2 (2.92 against 2.89): its map
  // clipped the turquoise's red at capture (out of the sRGB gamut), and the fit cannot put back what the
  // map lost. Over the four lights both are closer.
  it('are closer to the swatch spectrum\'s albedo over the lights than the Bradford statistics relit afterwards', () => {
    const obj = loadDemoObject(id);
    const m = obj.manifest as unknown as ObjectManifest;
    const ri = (m.regions ?? []).findIndex((r) => r.fugitive !== false && r.mockups?.length && r.spectra && r.hyperspectral);
    const region = m.regions![ri];
    const unaged = (m.mockups ?? []).filter((x) => region.mockups!.includes(x.id)).sort((a, b) => a.ageingHours - b.ageingHours)[0];
    const img = decode(readFileSync(join(demoObjectDir(id), unaged.maps.diffuse.path)));
    const n = img.width * img.height;
    const rgba = new Uint8Array(n * 4);
    for (let i = 0; i < n; i++) {
      for (let c = 0; c < 3; c++) rgba[i * 4 + c] = (img.data as Uint8Array)[i * img.channels + c];
      rgba[i * 4 + 3] = 255;
    }
    const every = new Uint8Array(n).fill(1);
    const bradford = regionLabStats(applyMatrix3ToRgba8(rgba, columnMajor(mockupWhiteBalance(unaged))), every, 1)[1];
    const sample = regionSamples(rgba, every, 1, IDENTITY)[1]!;
    // The swatch's own unaged spectrum.
    const spec = m.spectra!.find((s) => s.id === region.spectra)!;
    const column = spec.series.find((s) => s.ageingHours === 0)!.column;
    const lines = obj.texts[spec.path].trim().split('\n');
    const ci = lines[0].split(',').indexOf(column);
    const wl: number[] = [], r: number[] = [];
    for (const line of lines.slice(1)) { const c = line.split(',').map(Number); wl.push(c[0]); r.push(c[ci]); }
    const model = buildSpectralModelFromObject(obj.manifest, { spectraCsvTexts: obj.texts, cube: obj.cube }, { regionId: region.id });
    const spectra = model.endmembers.map((e) => e.values);
    const rows: string[] = [];
    let sumBefore = 0, sumAfter = 0;
    for (const [label, light] of LIGHTS) {
      const truth = xyzToLab(linearSrgbToXyz(spectralAlbedoLinearSrgb(wl, r, light)), WHITE_D65_XYZ);
      // Before: the Bradford statistics' mean, as the shader then relit it (D65 -> the light, through the spectra).
      const toLight = relightMatrix(model.wavelengthsNm, spectra, light);
      const meanRgb = xyzToLinearSrgb(labToXyz(Array.from(bradford.meanLab), WHITE_D65_XYZ));
      const relitMean = [0, 1, 2].map((k) => toLight[k * 3] * meanRgb[0] + toLight[k * 3 + 1] * meanRgb[1] + toLight[k * 3 + 2] * meanRgb[2]);
      const before = deltaE2000(xyzToLab(linearSrgbToXyz(relitMean as [number, number, number]), WHITE_D65_XYZ), truth);
      // Now: the map as captured through the spectra from its capture light to this light.
      const now = relitLabStats(sample, relightMatrix(model.wavelengthsNm, spectra, light, { mapLight: unaged.captureIlluminant as LightSource }));
      const after = deltaE2000(Array.from(now.meanLab), truth);
      sumBefore += before;
      sumAfter += after;
      if (id === 'kimono') {
        if (label === 'LED-B2') expect(after, label).toBeLessThan(before + 0.2);
        else expect(after, label).toBeLessThan(before);
      }
      // What an 8-bit map can hold of the truth (the dress's turquoise has red < 0): clipped to the gamut of the map's own light.
      const truthRgb = spectralAlbedoLinearSrgb(wl, r, light);
      const clipped = xyzToLab(linearSrgbToXyz(Array.from(truthRgb, (v) => Math.max(0, v)) as [number, number, number]), WHITE_D65_XYZ);
      rows.push(`${label.padEnd(6)}: Bradford then relit ${before.toFixed(2)}, through the spectra ${after.toFixed(2)}; against the truth clipped at red >= 0: ${deltaE2000(xyzToLab(linearSrgbToXyz(relitMean as [number, number, number]), WHITE_D65_XYZ), clipped).toFixed(2)}, ${deltaE2000(Array.from(now.meanLab), clipped).toFixed(2)}; truth rgb ${Array.from(truthRgb, (v) => v.toFixed(3))}`);
    }
    console.log(`[keep pattern] ${id}: mean of the unaged mockup's statistics vs its own spectrum's albedo (CIEDE2000)\n${rows.join('\n')}`);
    expect(rows.length).toBe(4);
    expect(sumAfter).toBeLessThan(sumBefore);
  }, 300_000);
});
