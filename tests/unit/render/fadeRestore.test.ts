// Issue 14: per-texel restoration along the region's fading curve. Against the generator's truth
// (its rich world, tools/demo/richWorld.ts), which knows every scan texel's light exposure, its
// fading rate and its fibre states as made: on the kimono the share each texel is read at follows
// its true exposure x rate, but not at the right scale: the texels under the detail read far more
// faded than the detail itself says, the renderer sees that and refuses the curve (it moves the
// region by the mean change), and that refusal is right: restored texel by texel the probes would
// be far farther from the truth as made than the mean change puts them, and in the future about as
// far (the kimono's a little nearer, the dress's farther). (On the
// first-release demo world, linear and first order, the curve was right and beat the mean change.)
// Then the twin's own properties: today is the scan exactly, shading does not move a texel's share,
// a point of the curve is read back at its own share. Data: public/datasets (npm run demo) and
// generated/truth, else generated now.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { decode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import { deltaE2000, linearSrgbToXyz, relightMatrix, spectrumToXyz, srgbToLinear, xyzToLab, type Vec3Like } from '../../../src/colour';
import { buildSpectralModelFromObject, buildTimeline, detailColourStats, regionFadingCurve, type FadingCurve, type SpectralModel } from '../../../src/spectral/timeline';
import { detailRectsOf, detailSamples, regionSamples, relitLabStats } from '../../../src/render/regionSamples';
import { captureWhiteXyz, whiteBalanceLinearSrgb } from '../../../src/render/material/whiteBalance';
import { curveAtShare, curveCalibration, DETAIL_AGREEMENT_FACTOR, detailShare, restoreTexel, scanAgreesWithCurve, shareOfTexel, type CurveRestore } from '../../../src/render/fadeRestore';
import { relativeTarget, transferLab } from '../../../src/render/colourTransfer';
import { MIN_SPREAD_KEPT } from '../../../src/render/appearance';
import { demoObjectDir, demoTruthDir, loadDemoObject, type DemoId } from '../spectral-timeline/demoObjects';
import { doseFromDisplay } from '../../../src/spectral';
import { doseAtYears } from '../../../src/spectral/timeline';
import type { RichWorld } from '../../../tools/demo/richWorld';

interface Probe { x: number; y: number; label: number; exposure: number; shading: number; abundance0: number[]; rateMultiplier: number; doseLuxHours: number }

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
  /** The relit mean of the region's scan texels under the hyperspectral detail (the app's detailSamples). */
  detailMean: [number, number, number];
  balancedSample: Float32Array;
  relight: ArrayLike<number>;
  probes: Probe[];
  exposure: Float32Array;
  /** The cloth's fading-rate multiplier per atlas texel: a texel's effective exposure is exposure x rate. */
  rate: Float32Array;
  /** The generator's dose today at exposure 1 over the model's estimate of the object's dose today. */
  doseScale: number;
  /** The generator's world (its cloth at any dose, rate and age). */
  world: RichWorld;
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
  const under = detailSamples(rgba, labels, img.width, img.height, m.regions.length, detailRectsOf(obj.manifest as Parameters<typeof detailRectsOf>[0]), columnMajor(wb))[regionIndex + 1]!;
  const detailMean: [number, number, number] = [0, 0, 0];
  for (let i = 0; i < under.length / 3; i++) {
    const v = mulRow(relight, under.subarray(i * 3, i * 3 + 3));
    for (let c = 0; c < 3; c++) detailMean[c] += v[c] / (under.length / 3);
  }
  const texel = (x: number, y: number): [number, number, number] => {
    const k = (y * img.width + x) * 4;
    const lin = [0, 1, 2].map((c) => srgbToLinear(rgba[k + c] / 255));
    return mulRow(relight, mulRow(wb, lin).map((v) => Math.min(1, Math.max(0, v))));
  };
  const truth = demoTruthDir(id);
  const exposureBytes = readFileSync(join(truth, 'exposure.bin'));
  const rateBytes = readFileSync(join(truth, 'rate.bin'));
  const s: Setup = {
    model, curve, restore, texel, regionLabel: regionIndex + 1, labels, width: img.width, relitSample, detailMean, balancedSample, relight,
    probes: JSON.parse(readFileSync(join(truth, 'atlas-probes.json'), 'utf8')) as Probe[],
    doseScale: obj.truth.doseTodayLuxHours / model.todayDoseLuxHours,
    exposure: new Float32Array(exposureBytes.buffer.slice(exposureBytes.byteOffset, exposureBytes.byteOffset + exposureBytes.byteLength)),
    rate: new Float32Array(rateBytes.buffer.slice(rateBytes.byteOffset, rateBytes.byteOffset + rateBytes.byteLength)),
    world: obj.world,
  };
  setups.set(id, s);
  return s;
}

describe.each(['kimono', 'dress'] as const)('demo %s: each scan texel restored along the fading curve', (id: DemoId) => {
  it("reads each texel's share of the dose from its colour: on the kimono in the order of its true exposure x rate", () => {
    const s = setup(id);
    // Every region texel, in raster order, beside its true exposure (1 = the most exposed place).
    const est: number[] = [];
    const truth: number[] = [];
    for (let i = 0; i < s.labels.length; i += 7) {
      if (s.labels[i] !== s.regionLabel) continue;
      const x = i % s.width, y = Math.floor(i / s.width);
      est.push(shareOfTexel(s.restore, s.texel(x, y), s.curve.meanShare));
      truth.push(s.exposure[i] * s.rate[i]);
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
    console.log(`[fade restore] ${id}: ${n} texels, share read off the curve: mean ${me.toFixed(3)} (the HSI detail's ${s.curve.meanShare.toFixed(3)}), true share mean ${trueShare.toFixed(3)} (exposure x rate ${mt.toFixed(3)} x ${s.doseScale.toFixed(3)}), correlation ${corr.toFixed(3)}`);
    expect(n).toBeGreaterThan(1000);
    // The kimono's exposure varies a lot over the garment (front, sleeves, folds): its shares follow it in
    // order, but read about twice the true share (the next test). The dress's turquoise lies outside sRGB:
    // its least faded texels are clipped in the 8-bit scan, and their chromaticity says little about their
    // dose (measured correlation -0.19); only the kimono's is asserted.
    if (id === 'kimono') {
      expect(corr).toBeGreaterThan(0.9);
      expect(me).toBeGreaterThan(1.5 * trueShare);
    }
  });

  it('refuses the curve: the scan texels under the detail read another dose than the detail itself', () => {
    const s = setup(id);
    const scanMean = [0, 1, 2].map((c) => s.relitSample.reduce((acc, v, i) => (i % 3 === c ? acc + v : acc), 0) / (s.relitSample.length / 3));
    const under = detailShare(s.curve, scanMean, s.detailMean);
    console.log(`[fade restore] ${id}: the scan under the detail reads share ${under.toFixed(3)}, the detail's own mean share ${s.curve.meanShare.toFixed(3)} (agreement factor ${DETAIL_AGREEMENT_FACTOR}); the scan's mean alone agrees: ${scanAgreesWithCurve(s.curve, scanMean)}`);
    // The scan's mean alone sits on the curve (the check the renderer had), but the same cloth the detail measured reads far from it.
    expect(scanAgreesWithCurve(s.curve, scanMean)).toBe(true);
    expect(under).toBeGreaterThan(DETAIL_AGREEMENT_FACTOR * s.curve.meanShare);
    expect(scanAgreesWithCurve(s.curve, scanMean, s.detailMean)).toBe(false);
  });

  it("and rightly: restored texel by texel the probes would be farther from the world's 'as made' colours than the mean change puts them", () => {
    const s = setup(id);
    const timeline = buildTimeline(s.model);
    const made = detailColourStats(s.model, -timeline.pastYears, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const today = detailColourStats(s.model, 0, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const scanStats = relitLabStats(s.balancedSample, s.relight);
    const before = relativeTarget(scanStats, today, made);
    for (let c = 0; c < 3; c++) before.sdLab[c] = Math.max(before.sdLab[c], MIN_SPREAD_KEPT * scanStats.sdLab[c]);
    let perTexel = 0, regionMean = 0, count = 0;
    for (const p of s.probes) {
      if (p.label !== s.regionLabel) continue;
      // The truth: the world's cloth as made (no dose, no age), its spectrum under D65, shaded as the scan bakes it.
      const reflectance = s.world.clothReflectance(p.abundance0, 0, 1, 0);
      const truthLab = xyzToLab(spectrumToXyz(s.world.wavelengthsNm, reflectance, { illuminant: 'D65' }).map((v) => v * p.shading) as [number, number, number]);
      const x = s.texel(p.x, p.y);
      perTexel += deltaE2000(labOf(restoreTexel(s.restore, x, s.curve.meanShare)), truthLab);
      regionMean += deltaE2000(transferLab(labOf(x), scanStats, before), truthLab);
      count++;
    }
    perTexel /= count;
    regionMean /= count;
    console.log(`[fade restore] ${id}: ${count} probe texels as made, mean CIEDE2000 against the truth: per texel ${perTexel.toFixed(2)}, region-mean transfer ${regionMean.toFixed(2)}`);
    expect(count).toBeGreaterThan(50);
    // What the renderer shows (the mean change) is within 2.5 of the truth on average; the curve would not be nearer.
    expect(regionMean).toBeLessThan(2.5);
    expect(perTexel).toBeGreaterThan(regionMean);
  });
});

describe.each(['kimono', 'dress'] as const)('demo %s: into the future, each texel at its own rate', (id: DemoId) => {
  it("the mean change the renderer shows ages the probe texels nearer the world's truth than no change, and about as near as the refused curve", () => {
    const s = setup(id);
    const obj = loadDemoObject(id);
    const timeline = buildTimeline(s.model);
    const years = timeline.futureYears;
    // The same display light on both sides: the truth's most exposed place gets the display's dose over
    // its own dose today, every texel its exposure's share of it at its own rate, and the cloth ages.
    const added = doseFromDisplay(s.model.display, years);
    const truthDose = obj.truth.doseTodayLuxHours + added;
    const age = obj.truth.dates.today - obj.truth.dates.made + years;
    const doseRatio = doseAtYears(s.model, years) / s.model.todayDoseLuxHours;
    const r: CurveRestore = { ...s.restore, doseRatio };
    const at = detailColourStats(s.model, years, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const today = detailColourStats(s.model, 0, s.model.display, 'D65', undefined, { adaptation: 'albedo' });
    const scanStats = relitLabStats(s.balancedSample, s.relight);
    const before = relativeTarget(scanStats, today, at);
    for (let c = 0; c < 3; c++) before.sdLab[c] = Math.max(before.sdLab[c], MIN_SPREAD_KEPT * scanStats.sdLab[c]);
    let perTexel = 0, regionMean = 0, change = 0, count = 0;
    for (const p of s.probes) {
      if (p.label !== s.regionLabel) continue;
      const reflectance = s.world.clothReflectance(p.abundance0, p.exposure * truthDose, p.rateMultiplier, age);
      const truthLab = xyzToLab(spectrumToXyz(s.world.wavelengthsNm, reflectance, { illuminant: 'D65' }).map((v) => v * p.shading) as [number, number, number]);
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
    // Better than no change. Against the refused curve: nearer on the dress (1.64 against 1.94); on the
    // kimono the curve would be a little nearer 10 years on (3.87 against 4.26) but far off as made
    // (4.47 against 1.76), and the check decides for both directions at once.
    expect(regionMean).toBeLessThan(0.9 * change);
    expect(regionMean).toBeLessThan(perTexel + 0.5);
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

  it('accepts the curve where the texels under the detail read the detail’s own share, and only then', () => {
    const { curve } = s();
    const at = (share: number): [number, number, number] => curveAtShare(curve, share, [0, 0, 0]);
    const scanMean = at(curve.meanShare);
    for (const [factor, agrees] of [[1, true], [1.15, true], [0.85, true], [1.6, false], [0.5, false]] as const) {
      // A darker detail (a fold) of the same chromaticity reads the same share.
      const detail = at(curve.meanShare * factor).map((v) => 0.7 * v);
      expect(scanAgreesWithCurve(curve, scanMean, detail), `detail at ${factor} x the mean share`).toBe(agrees);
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
    expect(dToday).toBeGreaterThan(1.5);
    expect(() => regionFadingCurve(model, 'D65', 0.5)).toThrow(/maxShare/);
  });
});
