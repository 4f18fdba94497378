// Issue 14, today's mode relit: the relit scan's statistics from a sample (regionSamples, relitLabStats) against every texel, and applyAppearance's
// wiring: today's mode relights the regions with spectra and only those; the spectral mode at
// "today" is the relit scan (its transfer's source and target equal), read through the same matrix.
import { describe, expect, it } from 'vitest';
import { srgb8ToLab, srgbToLinear, linearSrgbToXyz, xyzToLab, WHITE_D65_XYZ } from '../../../src/colour';
import { regionSamples, relitLabStats } from '../../../src/render/regionSamples';
import { applyAppearance, type TargetProvider } from '../../../src/render/appearance';
import { FugitiveMaterial } from '../../../src/render/material';
import { defaultAppearance } from '../../../src/render/modes';
import type { ObjectScene } from '../../../src/render/objectScene';
import { relativeTarget, regionLabStatsPair } from '../../../src/render/colourTransfer';

describe('relit statistics from a sample of the region', () => {
  // A 256 x 256 texture of a noisy teal in region 1 and grey elsewhere.
  const W = 256, H = 256;
  const rgba = new Uint8Array(W * H * 4);
  const labels = new Uint8Array(W * H);
  let seed = 7;
  const rand = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32);
  for (let i = 0; i < W * H; i++) {
    const inRegion = (i % W) < 160;
    labels[i] = inRegion ? 1 : 0;
    const base = inRegion ? [40, 140, 130] : [128, 128, 128];
    for (let c = 0; c < 3; c++) rgba[i * 4 + c] = Math.max(0, Math.min(255, Math.round(base[c] + 30 * (rand() - 0.5))));
    rgba[i * 4 + 3] = 255;
  }
  const M = [1.1, -0.05, -0.02, 0.03, 0.95, 0.01, -0.01, 0.02, 0.8]; // row-major

  it('with the identity: the same statistics as regionLabStatsPair over every texel, within 0.1', () => {
    const samples = regionSamples(rgba, labels, 1, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    expect(samples[0]).toBeNull();
    expect(samples[1]!.length / 3).toBeLessThanOrEqual(8192);
    expect(samples[1]!.length / 3).toBeGreaterThan(8000);
    const full = regionLabStatsPair(rgba, labels, 1).captured[1];
    const s = relitLabStats(samples[1]!, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    for (let c = 0; c < 3; c++) {
      expect(Math.abs(s.meanLab[c] - full.meanLab[c])).toBeLessThan(0.1);
      expect(Math.abs(s.sdLab[c] - full.sdLab[c])).toBeLessThan(0.1);
    }
  });
  it('through a matrix: the mean CIELAB of every texel through it, computed texel by texel with the colour module', () => {
    const samples = regionSamples(rgba, labels, 1, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const s = relitLabStats(samples[1]!, M);
    const sum = [0, 0, 0];
    let n = 0;
    for (let i = 0; i < W * H; i++) {
      if (labels[i] !== 1) continue;
      const lin = [0, 1, 2].map((c) => srgbToLinear(rgba[i * 4 + c] / 255));
      const relit = [0, 1, 2].map((r) => M[r * 3] * lin[0] + M[r * 3 + 1] * lin[1] + M[r * 3 + 2] * lin[2]);
      const lab = xyzToLab(linearSrgbToXyz(relit as [number, number, number]), WHITE_D65_XYZ);
      for (let c = 0; c < 3; c++) sum[c] += lab[c];
      n++;
    }
    for (let c = 0; c < 3; c++) expect(Math.abs(s.meanLab[c] - sum[c] / n)).toBeLessThan(0.1);
    // And the matrix moves it: not the unrelit mean.
    expect(Math.abs(s.meanLab[2] - srgb8ToLab([40, 140, 130])[2])).toBeGreaterThan(1);
  });
});

describe('applyAppearance: today relit, spectral at today equal to it', () => {
  const N = [1.2, -0.1, 0.0, 0.05, 0.9, 0.05, 0.0, -0.05, 0.7];
  const wbColumnMajor = [0.9, 0, 0, 0, 1, 0, 0, 0, 1.1]; // a diagonal white balance
  const sample = new Float32Array([0.1, 0.4, 0.35, 0.12, 0.38, 0.3, 0.08, 0.42, 0.4]);
  const stat = (L: number) => ({ count: 100, meanLab: [L, -20, -5] as [number, number, number], sdLab: [2, 3, 1] as [number, number, number] });
  const scene = {
    manifest: { id: 'x', title: 'x', model: {}, regions: [{ id: 'ground', fugitive: true }, { id: 'trim', fugitive: true }] },
    capturedStats: [stat(0), stat(50), stat(60)],
    balancedStats: [stat(0), stat(51), stat(61)],
    scanSamples: [null, sample, sample],
    whiteBalance: wbColumnMajor,
    mockups: [],
  } as unknown as ObjectScene;
  const modelToday = { meanLab: [40, -30, -8] as [number, number, number], sdLab: [1, 1, 1] as [number, number, number] };
  const targets: TargetProvider = {
    spectral: (ri, t, _light, scan) => (ri === 0 ? relativeTarget(scan ?? scene.balancedStats[1], modelToday, t === 0 ? modelToday : { meanLab: [45, -25, -6], sdLab: [1, 1, 1] }) : null),
    reference: () => null,
    mockupAt: () => null,
    relight: (ri) => (ri === 0 ? N : null),
  };
  const albedo = (m: FugitiveMaterial, slot: number) => Array.from(m.uniforms.regionAlbedoMatrix.value.subarray(slot * 9, slot * 9 + 9));
  const transfer = (m: FugitiveMaterial, slot: number) => Array.from(m.uniforms.regionTransferMatrix.value.subarray(slot * 9, slot * 9 + 9));
  const columnMajor = (rm: number[]) => [0, 1, 2].flatMap((c) => [rm[c], rm[3 + c], rm[6 + c]]);

  it("today's mode: RELIGHT_SCAN on, the spectral region's albedo matrix is its relighting, the other region's the identity", () => {
    const m = new FugitiveMaterial();
    applyAppearance(scene, [m], { ...defaultAppearance(), mode: 'original' }, targets);
    expect(m.defines.RELIGHT_SCAN).toBe('');
    albedo(m, 0).forEach((v, i) => expect(v).toBeCloseTo(columnMajor(N)[i], 6));
    expect(albedo(m, 1)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });
  it('without spectra anywhere: no RELIGHT_SCAN (the shader is the old one)', () => {
    const m = new FugitiveMaterial();
    applyAppearance(scene, [m], { ...defaultAppearance(), mode: 'original' }, { ...targets, relight: () => null });
    expect(m.defines.RELIGHT_SCAN).toBeUndefined();
  });
  it('spectral mode at today: the transfer reads the atlas through relighting x white balance, from the relit statistics to themselves', () => {
    const m = new FugitiveMaterial();
    applyAppearance(scene, [m], { ...defaultAppearance(), mode: 'spectral', timeYears: 0 }, targets);
    expect(m.defines.RELIGHT_SCAN).toBeUndefined();
    // N x WB (row-major WB = diag(0.9, 1, 1.1)), in GLSL's column-major order.
    const nwb = [0, 1, 2].flatMap((r) => [N[r * 3] * 0.9, N[r * 3 + 1] * 1, N[r * 3 + 2] * 1.1]);
    transfer(m, 0).forEach((v, i) => expect(v).toBeCloseTo(columnMajor(nwb)[i], 6));
    expect(albedo(m, 0)).toEqual([1, 0, 0, 0, 1, 0, 0, 0, 1]);
    const u = m.uniforms;
    const relit = relitLabStats(sample, N);
    for (let c = 0; c < 3; c++) {
      expect(u.regionSourceMeanLab.value[c]).toBeCloseTo(relit.meanLab[c], 4);
      expect(u.regionTargetMeanLab.value[c]).toBeCloseTo(relit.meanLab[c], 4);
      expect(u.regionTargetSdLab.value[c]).toBeCloseTo(u.regionSourceSdLab.value[c], 5);
    }
    // Later, the relit scan moved by the model's change (+5 L*, +5 a*, +2 b*).
    applyAppearance(scene, [m], { ...defaultAppearance(), mode: 'spectral', timeYears: 10 }, targets);
    expect(u.regionTargetMeanLab.value[0] - u.regionSourceMeanLab.value[0]).toBeCloseTo(5, 4);
    expect(u.regionTargetMeanLab.value[1] - u.regionSourceMeanLab.value[1]).toBeCloseTo(5, 4);
  });
});
