// Issue 14: per-texel restoration along the region's fading curve. Against the generator's truth,
// which knows every scan texel's light exposure and its dyes as made: the share each texel is read
// at follows its true exposure, and the restored texels are nearer the true "as made" colours than
// the region-mean statistics transfer the app used before (the kimono's faded front stayed light).
// Then the twin's own properties: today is the scan exactly, shading does not move a texel's share,
// a point of the curve is read back at its own share. Data: public/datasets (npm run demo) and
// generated/truth, else generated now.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { decode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import { deltaE2000, linearSrgbToXyz, relightMatrix, spectrumToXyz, srgbToLinear, xyzToLab, type Vec3Like } from '../../../src/colour';
import { buildSpectralModelFromObject, buildTimeline, detailColourStats, regionFadingCurve, type FadingCurve, type SpectralModel } from '../../../src/spectral/timeline';
import { regionSamples, relitLabStats } from '../../../src/render/regionSamples';
import { captureWhiteXyz, whiteBalanceLinearSrgb } from '../../../src/render/material/whiteBalance';
import { curveAtShare, curveCalibration, restoreTexel, scanAgreesWithCurve, shareOfTexel, type CurveRestore } from '../../../src/render/fadeRestore';
import { relativeTarget, transferLab } from '../../../src/render/colourTransfer';
import { MIN_SPREAD_KEPT } from '../../../src/render/appearance';
import { demoObjectDir, demoTruthDir, loadDemoObject, type DemoId } from '../spectral-timeline/demoObjects';
import { doseFromDisplay } from '../../../src/spectral';
import { doseAtYears } from '../../../src/spectral/timeline';
import { DyeFading } from '../../../tools/demo/dyeFading';
import { kimonoGarment } from '../../../tools/demo/kimonoGarment';
import { dressGarment } from '../../../tools/demo/dressGarment';

interface Probe { x: number; y: number; label: number; exposure: number; shading: number; abundance0: number[] }

const columnMajor = (m: readonly number[]): number[] => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
const mulRow = (m: ArrayLike<number>, v: ArrayLike<number>): [number, number, number] => [0, 1, 2].map((r) => m[r * 3] * v[0] + m[r * 3 + 1] * v[1] + m[r * 3 + 2] * v[2]) as [number, number, number];
const labOf = (linear: Vec3Like): [number, number, number] => xyzToLab(linearSrgbToXyz(linear)) as [number, number, number];

interface Setup {
  model: SpectralModel;
  curve: FadingCurve;
  restore: CurveRestore;
  /** The scan texel at (x, y): white-balanced from the atlas's capture light and relit through the region's spectra for D65, as the shader takes it. */
  texel(x: number, y: number): [number, number, number];
  regionLabel: number;
  labels: Uint8Array;
  width: number;
  relitSample: Float32Array;
  balancedSample: Float32Array;
  relight: ArrayLike<number>;
  probes: Probe[];
  exposure: Float32Array;
  /** The generator's dose today at exposure 1 over the model's estimate of the object's dose today. */
  doseScale: number;
  endmemberCsv: number[][][];
}

const setups = new Map<DemoId, Setup>();
function setup(id: DemoId): Setup {
  const hit = setups.get(id);
  if (hit) return hit;
  const obj = loadDemoObject(id);
  const dir = demoObjectDir(id);
  const m = obj.manifest as unknown as { model: { atlas: { path: string }; captureIlluminant: Parameters<typeof captureWhiteXyz>[0] }; segmentation: { path: string }; regions: { id: string; fugitive?: boolean; spectra?: string; hyperspectral?: string }[]; spectra: { id: string; dyes: { path: string }[] }[] };
  const regionIndex = m.regions.findIndex((r) => r.fugitive !== false && r.spectra && r.hyperspectral);
  const region = m.regions[regionIndex];
  const model = buildSpectralModelFromObject(obj.manifest, { spectraCsvTexts: obj.texts, cube: obj.cube }, { regionId: region.id });
  const curve = regionFadingCurve(model, 'D65', 3)!;
  const img = decode(readFileSync(join(dir, m.model.atlas.path)));
  const n = img.width * img.height;
  const rgba = new Uint8Array(n * 4);
  const src = img.data as Uint8Array;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) rgba[i * 4 + c] = src[i * img.channels + c];
    rgba[i * 4 + 3] = 255;
  }
  const seg = decode(readFileSync(join(dir, m.segmentation.path)));
  const labels = new Uint8Array(n);
  for (let i = 0; i < n; i++) labels[i] = (seg.data as Uint8Array)[i * seg.channels];
  const wb = whiteBalanceLinearSrgb(captureWhiteXyz(m.model.captureIlluminant));
  const balancedSample = regionSamples(rgba, labels, m.regions.length, columnMajor(wb))[regionIndex + 1]!;
  const relight = relightMatrix(model.wavelengthsNm, model.endmembers.map((e) => e.values), { spd: 'D65' });
  const relitSample = new Float32Array(balancedSample.length);
  const mean = [0, 0, 0];
  for (let i = 0; i < balancedSample.length / 3; i++) {
    const v = mulRow(relight, balancedSample.subarray(i * 3, i * 3 + 3));
    relitSample.set(v, i * 3);
    for (let c = 0; c < 3; c++) mean[c] += v[c] / (balancedSample.length / 3);
  }
  const restore: CurveRestore = { shares: curve.shares, rgb: curve.rgb, calibration: curveCalibration(curve, mean), doseRatio: 0 };
  const texel = (x: number, y: number): [number, number, number] => {
    const k = (y * img.width + x) * 4;
    const lin = [0, 1, 2].map((c) => srgbToLinear(rgba[k + c] / 255));
    return mulRow(relight, mulRow(wb, lin).map((v) => Math.min(1, Math.max(0, v))));
  };
  const truth = demoTruthDir(id);
  const exposureBytes = readFileSync(join(truth, 'exposure.bin'));
  const s: Setup = {
    model, curve, restore, texel, regionLabel: regionIndex + 1, labels, width: img.width, relitSample, balancedSample, relight,
    probes: JSON.parse(readFileSync(join(truth, 'atlas-probes.json'), 'utf8')) as Probe[],
    doseScale: obj.truth.doseTodayLuxHours / model.todayDoseLuxHours,
    exposure: new Float32Array(exposureBytes.buffer.slice(exposureBytes.byteOffset, exposureBytes.byteOffset + exposureBytes.byteLength)),
    endmemberCsv: m.spectra.find((x) => x.id === region.spectra)!.dyes.map((d) => obj.texts[d.path].trim().split('\n').slice(1).map((l) => l.split(',').map(Number))),
  };
  setups.set(id, s);
  return s;
}

describe.each(['kimono', 'dress'] as const)('demo %s: each scan texel restored along the fading curve', (id: DemoId) => {
  it("reads each texel's share of the dose from its colour: it follows the generator's true exposure", () => {
    const s = setup(id);
    // Every region texel, in raster order, beside its true exposure (1 = the most exposed place).
    const est: number[] = [];
    const truth: number[] = [];
    for (let i = 0; i < s.labels.length; i += 7) {
      if (s.labels[i] !== s.regionLabel) continue;
      const x = i % s.width, y = Math.floor(i / s.width);
      est.push(shareOfTexel(s.restore, s.texel(x, y), s.curve.meanShare));
      truth.push(s.exposure[i]);
    }
    const n = est.length;
    const mean = (v: number[]) => v.reduce((a, b) => a + b, 0) / v.length;
    const me = mean(est), mt = mean(truth);
    let sxy = 0, sxx = 0, syy = 0;
    for (let i = 0; i < n; i++) {
      sxy += (est[i] - me) * (truth[i] - mt);
      sxx += (est[i] - me) ** 2;
      syy += (truth[i] - mt) ** 2;
    }
    const corr = sxy / Math.sqrt(sxx * syy);
    // A share is of the model's dose today; the truth's exposure is of the generator's: scale it over.
    const trueShare = mt * s.doseScale;
    console.log(`[fade restore] ${id}: ${n} texels, share read off the curve: mean ${me.toFixed(3)} (the HSI detail's ${s.curve.meanShare.toFixed(3)}), true share mean ${trueShare.toFixed(3)} (exposure ${mt.toFixed(3)} x ${s.doseScale.toFixed(3)}), correlation ${corr.toFixed(3)}`);
    expect(n).toBeGreaterThan(1000);
    // The renderer restores texel by texel only where the scan lies on the model's curve: the demo's does.
    const scanMean = [0, 1, 2].map((c) => s.relitSample.reduce((acc, v, i) => (i % 3 === c ? acc + v : acc), 0) / (s.relitSample.length / 3));
    expect(scanAgreesWithCurve(s.curve, scanMean)).toBe(true);
    // The kimono's exposure varies a lot over the garment (front, sleeves, folds): its shares must follow it.
    // The dress's turquoise lies outside sRGB: its least faded texels are clipped in the 8-bit scan, and
    // their chromaticity says less about their dose.
    expect(corr).toBeGreaterThan(id === 'kimono' ? 0.7 : 0.25);
    if (id === 'kimono') expect(Math.abs(me - trueShare)).toBeLessThan(0.1);
  });

  it("restores the probe texels nearer the generator's true 'as made' colours than the region-mean transfer", () => {
    const s = setup(id);
    const timeline = buildTimeline(s.model);
    const made = detailColourStats(s.model, -timeline.pastYears, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const today = detailColourStats(s.model, 0, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const scanStats = relitLabStats(s.balancedSample, s.relight);
    const before = relativeTarget(scanStats, today, made);
    for (let c = 0; c < 3; c++) before.sdLab[c] = Math.max(before.sdLab[c], MIN_SPREAD_KEPT * scanStats.sdLab[c]);
    const wl = s.endmemberCsv[0].map((row) => row[0]);
    let perTexel = 0, regionMean = 0, count = 0;
    for (const p of s.probes) {
      if (p.label !== s.regionLabel) continue;
      // The truth: the texel's mix as made, its spectrum under D65, shaded as the scan bakes it.
      const reflectance = wl.map((_, i) => s.endmemberCsv.reduce((acc, e, j) => acc + p.abundance0[j] * e[i][1], 0));
      const truthLab = xyzToLab(spectrumToXyz(wl, reflectance, { illuminant: 'D65' }).map((v) => v * p.shading) as [number, number, number]);
      const x = s.texel(p.x, p.y);
      perTexel += deltaE2000(labOf(restoreTexel(s.restore, x, s.curve.meanShare)), truthLab);
      regionMean += deltaE2000(transferLab(labOf(x), scanStats, before), truthLab);
      count++;
    }
    perTexel /= count;
    regionMean /= count;
    console.log(`[fade restore] ${id}: ${count} probe texels as made, mean CIEDE2000 against the truth: per texel ${perTexel.toFixed(2)}, region-mean transfer ${regionMean.toFixed(2)}`);
    expect(count).toBeGreaterThan(50);
    expect(perTexel).toBeLessThan(2.5);
    expect(perTexel).toBeLessThan(0.6 * regionMean);
  });
});

describe.each(['kimono', 'dress'] as const)('demo %s: into the future, each texel at its own rate', (id: DemoId) => {
  it("ages the probe texels nearer the generator's truth than the region-mean transfer", () => {
    const s = setup(id);
    const obj = loadDemoObject(id);
    const garment = id === 'kimono' ? kimonoGarment(obj.truth.seed) : dressGarment(obj.truth.seed + 1);
    const fading = new DyeFading(garment.endmembers, garment.dyes);
    const timeline = buildTimeline(s.model);
    const years = timeline.futureYears;
    // The same display light on both sides: the truth's most exposed place gets the display's dose over
    // its own dose today, every texel its exposure's share of it (the generator's physics, first order).
    const added = doseFromDisplay(s.model.display, years);
    const truthDoseMlxh = (obj.truth.doseTodayLuxHours + added) / 1e6;
    const doseRatio = doseAtYears(s.model, years) / s.model.todayDoseLuxHours;
    const r: CurveRestore = { ...s.restore, doseRatio };
    const at = detailColourStats(s.model, years, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const today = detailColourStats(s.model, 0, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const scanStats = relitLabStats(s.balancedSample, s.relight);
    const before = relativeTarget(scanStats, today, at);
    for (let c = 0; c < 3; c++) before.sdLab[c] = Math.max(before.sdLab[c], MIN_SPREAD_KEPT * scanStats.sdLab[c]);
    const wl = s.endmemberCsv[0].map((row) => row[0]);
    const aged = new Float64Array(garment.endmembers.length);
    let perTexel = 0, regionMean = 0, change = 0, count = 0;
    for (const p of s.probes) {
      if (p.label !== s.regionLabel) continue;
      fading.apply(Float64Array.from(p.abundance0), p.exposure * truthDoseMlxh, aged);
      const reflectance = wl.map((_, i) => s.endmemberCsv.reduce((acc, e, j) => acc + aged[j] * e[i][1], 0));
      const truthLab = xyzToLab(spectrumToXyz(wl, reflectance, { illuminant: 'D65' }).map((v) => v * p.shading) as [number, number, number]);
      const x = s.texel(p.x, p.y);
      perTexel += deltaE2000(labOf(restoreTexel(r, x, s.curve.meanShare)), truthLab);
      regionMean += deltaE2000(transferLab(labOf(x), scanStats, before), truthLab);
      change += deltaE2000(labOf(x), truthLab);
      count++;
    }
    perTexel /= count;
    regionMean /= count;
    change /= count;
    console.log(`[fade restore] ${id}: ${count} probe texels ${years.toFixed(0)} years on, mean CIEDE2000 against the truth: per texel ${perTexel.toFixed(2)}, region-mean transfer ${regionMean.toFixed(2)} (the truth's change from today ${change.toFixed(2)})`);
    expect(change, 'the future is a visible change').toBeGreaterThan(1);
    expect(perTexel).toBeLessThan(regionMean);
  });
});

describe('the restoration twin', () => {
  const s = () => setup('kimono');

  it('at today (dose ratio 1) gives every texel back exactly', () => {
    const r = { ...s().restore, doseRatio: 1 };
    const sample = s().relitSample;
    for (let i = 0; i < sample.length; i += 3 * 97) {
      const x: [number, number, number] = [sample[i], sample[i + 1], sample[i + 2]];
      const out = restoreTexel(r, x, s().curve.meanShare);
      for (let c = 0; c < 3; c++) expect(out[c]).toBeCloseTo(x[c], 12);
    }
  });

  it('reads a point of the curve back at its own share, whatever its shading, and keeps the shading', () => {
    const { curve } = s();
    const r: CurveRestore = { shares: curve.shares, rgb: curve.rgb, calibration: [1, 1, 1], doseRatio: 0 };
    for (const share of [0.05, 0.4, 1, 1.7]) {
      const c = curveAtShare(curve, share, [0, 0, 0]);
      for (const shade of [1, 0.6, 0.25]) {
        const x = c.map((v) => v * shade) as [number, number, number];
        // The curve's chromaticity path is nearly straight between samples: its share within a few per cent.
        expect(Math.abs(shareOfTexel(r, x, 1) - share)).toBeLessThan(0.03 * Math.max(1, share));
        const made = restoreTexel(r, x, 1);
        const c0 = curveAtShare(curve, 0, [0, 0, 0]);
        for (let k = 0; k < 3; k++) expect(made[k] / (c0[k] * shade)).toBeCloseTo(1, 1);
      }
    }
  });

  it("the curve as made is the detail's made state; the region's mean is not the curve at the mean share", () => {
    const { model, curve } = s();
    const timeline = buildTimeline(model);
    const made = detailColourStats(model, -timeline.pastYears, model.display, 'D65', undefined, { adaptation: 'albedo' });
    const today = detailColourStats(model, 0, model.display, 'D65', undefined, { adaptation: 'albedo' });
    for (let i = 1; i < curve.shares.length; i++) expect(curve.shares[i]).toBeGreaterThan(curve.shares[i - 1]);
    expect(curve.shares[0]).toBe(0);
    // Lab of the mean reflectance against the mean of the pixels' Lab: close, not equal (the detail's spread).
    const dMade = deltaE2000(labOf(curveAtShare(curve, 0, [0, 0, 0])), Array.from(made.meanLab));
    // Protected and exposed pixels average to another colour than the curve at their mean share
    // (colour is not linear in dose): the calibration must not pin the scan's mean there.
    const dToday = deltaE2000(labOf(curveAtShare(curve, curve.meanShare, [0, 0, 0])), Array.from(today.meanLab));
    console.log(`[fade restore] kimono curve vs the detail: as made ${dMade.toFixed(2)}; at the mean share against today's mean ${dToday.toFixed(2)} CIEDE2000`);
    expect(dMade).toBeLessThan(0.5);
    expect(dToday).toBeGreaterThan(2);
    expect(() => regionFadingCurve(model, 'D65', 0.5)).toThrow(/maxShare/);
  });
});
