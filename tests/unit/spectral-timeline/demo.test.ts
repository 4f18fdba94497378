// The timeline on the two generated demo objects: kinetics, today's dose against the generator's
// truth, the remix at today against the cube's own colour, and the dress's chroma over time.
import { describe, expect, it } from 'vitest';
import { colourfulness, deltaE2000, spectrumToXyz, WHITE_D65_XYZ, xyzToLab } from '../../../src/colour';
import {
  buildSpectralModelFromObject,
  buildTimeline,
  detailColourStats,
  detailImageSrgb,
  remixCube,
  type SpectralModel,
} from '../../../src/spectral/timeline';
import { percentile } from '../../../src/spectral/timeline/percentile';
import { detailExposure, loadDemoObject, type DemoId, type DemoObject } from './demoObjects';

const objects = new Map<DemoId, { obj: DemoObject; model: SpectralModel }>();
function demo(id: DemoId): { obj: DemoObject; model: SpectralModel } {
  let hit = objects.get(id);
  if (!hit) {
    const obj = loadDemoObject(id);
    hit = { obj, model: buildSpectralModelFromObject(obj.manifest, { spectraCsvTexts: obj.texts, cube: obj.cube }) };
    objects.set(id, hit);
  }
  return hit;
}

describe.each(['kimono', 'dress'] as const)('demo %s', (id) => {
  it('infers the substrate and the dyes each fibre state holds, as the generator made them', () => {
    const { obj, model } = demo(id);
    console.log(`[timeline] ${id}: data from ${obj.source}`);
    expect(model.endmembers[model.substrateIndex].id).toBe(obj.truth.endmembers.find((e) => e.dyes.length === 0)?.id);
    const fugitive = obj.truth.dyes.filter((d) => d.kPerLuxHour > 0).map((d) => d.id);
    expect([...model.dyeIds].sort()).toEqual(fugitive.sort());
    for (const e of model.endmembers) {
      const t = obj.truth.endmembers.find((x) => x.id === e.id);
      expect([...e.dyes].sort(), e.id).toEqual(t?.dyes.filter((d) => fugitive.includes(d)).sort());
    }
  });

  it('keeps areal mixing: the demo generator mixes fibre states by area, and areas reproduce its series better than K/S', () => {
    // The demo world is the app's first-release model (states side by side, first-order fading);
    // the choice of mixing must see that (the rich world of tests/unit/demo chooses K/S).
    const { model } = demo(id);
    const c = model.mixingChoice;
    console.log(`[timeline] ${id}: mixing ${c.mixing}, series RMSE areal ${c.arealSeriesRmse?.toExponential(2)} vs K/S ${c.ksSeriesRmse?.toExponential(2)}`);
    expect(model.mixing).toBe('areal');
    expect(c.arealSeriesRmse!).toBeLessThan(c.ksSeriesRmse!);
  });

  it('fits each dye’s first-order rate from the unmixed mockup series', () => {
    const { obj, model } = demo(id);
    for (const curve of model.dyes) {
      const k = obj.truth.dyes.find((d) => d.id === curve.dyeId)?.kPerLuxHour as number;
      console.log(`[timeline] ${id} ${curve.dyeId}: k ${(curve.fit.k * 1e6).toFixed(5)} /Mlx h (truth ${(k * 1e6).toFixed(5)}), fit residual rms ${curve.fit.residualRms.toExponential(2)}`);
      expect(Math.abs(curve.fit.k - k) / k).toBeLessThan(0.01);
      expect(curve.fit.residualRms).toBeLessThan(1e-3);
    }
  });

  it('places today on the curve within 10 % of the true dose of the detail’s exposed part', () => {
    const { obj, model } = demo(id);
    const exposure = detailExposure(obj);
    // The estimate reads the most faded 5 % of the region (its most exposed part), so compare with
    // the true dose there: the 95th percentile of exposure x doseToday over the same pixels.
    const trueDoses = Float64Array.from(model.regionPixels, (p) => exposure[p] * obj.truth.doseTodayLuxHours);
    const trueExposedDose = percentile(trueDoses, 95);
    const estimate = model.todayDoseLuxHours;
    const error = estimate / trueExposedDose - 1;
    const maxExposure = Math.max(...exposure);
    console.log(
      `[timeline] ${id}: today ${(estimate / 1e6).toFixed(3)} Mlx h; true dose of the detail's exposed part ${(trueExposedDose / 1e6).toFixed(3)} Mlx h (error ${(100 * error).toFixed(1)} %); ` +
        `truth.json doseToday ${(obj.truth.doseTodayLuxHours / 1e6).toFixed(3)} Mlx h at exposure 1 (estimate ${(100 * (estimate / obj.truth.doseTodayLuxHours - 1)).toFixed(1)} %), the detail's highest exposure is ${maxExposure.toFixed(3)}; ` +
        `per dye ${model.today.perDye.map((d) => `${d.dyeId} ${(d.doseLuxHours / 1e6).toFixed(3)}`).join(', ')}`,
    );
    expect(Math.abs(error)).toBeLessThan(0.1);
    // The detail never sees the object's full exposure: the estimate cannot exceed what it shows by much.
    expect(estimate).toBeLessThan(obj.truth.doseTodayLuxHours * maxExposure * 1.1);
  });

  it('remixes today’s cube to the cube’s own colour but for its noise', () => {
    const { obj, model } = demo(id);
    const remixed = remixCube(model, 0);
    const { bands, wavelengths } = obj.cube;
    const n = obj.cube.width * obj.cube.height;
    const k = model.k;
    // The noise-free truth of each pixel: the generator's abundances remixed with the same endmembers.
    const ends = model.endmembers.map((e) => e.values);
    const clean = new Float64Array(bands);
    const lab = (s: ArrayLike<number>) => xyzToLab(spectrumToXyz(wavelengths, s), WHITE_D65_XYZ);
    const vsCube = new Float64Array(n);
    const vsClean = new Float64Array(n);
    const noise = new Float64Array(n);
    for (let p = 0; p < n; p++) {
      for (let b = 0; b < bands; b++) {
        let v = 0;
        for (let j = 0; j < k; j++) v += obj.trueAbundances[p * k + j] * ends[j][b];
        clean[b] = v;
      }
      const own = lab(obj.cube.data.subarray(p * bands, (p + 1) * bands));
      const mine = lab(remixed.data.subarray(p * bands, (p + 1) * bands));
      const truth = lab(clean);
      vsCube[p] = deltaE2000(own, mine);
      vsClean[p] = deltaE2000(truth, mine);
      noise[p] = deltaE2000(truth, own);
    }
    const mean = (a: Float64Array) => a.reduce((s, v) => s + v, 0) / a.length;
    const max = (a: Float64Array) => a.reduce((m, v) => Math.max(m, v), 0);
    const within1 = vsCube.reduce((c, v) => c + (v <= 1 ? 1 : 0), 0) / n;
    console.log(
      `[timeline] ${id}: remix at today, ΔE00 (D65) over ${n} pixels: vs the cube max ${max(vsCube).toFixed(3)}, mean ${mean(vsCube).toFixed(3)}, ` +
        `p99 ${percentile(vsCube, 99).toFixed(3)}, ${(100 * within1).toFixed(2)} % within 1; vs the noise-free truth max ${max(vsClean).toFixed(3)}, mean ${mean(vsClean).toFixed(3)}; ` +
        `the cube's own noise vs the truth max ${max(noise).toFixed(3)}, mean ${mean(noise).toFixed(3)}`,
    );
    expect(percentile(vsCube, 99)).toBeLessThan(1);
    expect(mean(vsCube)).toBeLessThan(0.5);
    // What remains is noise: the remix is no farther from the truth than the measurement is.
    expect(mean(vsClean)).toBeLessThanOrEqual(mean(noise));
    expect(max(vsClean)).toBeLessThanOrEqual(max(noise));
  });

  it('describes the timeline at the object’s display conditions', () => {
    const { model } = demo(id);
    const t = buildTimeline(model);
    const made = detailColourStats(model, -t.pastYears);
    console.log(
      `[timeline] ${id}: past ${t.pastYears.toFixed(2)} y, measured to ${t.extrapolatedFromYears.toFixed(2)} y, noticeable (ΔE00 1.6) at ${t.noticeableAtYears?.toFixed(2)} y, ` +
        `ΔE00 made vs today ${made.deltaE00VsToday.toFixed(2)}, today Lab ${Array.from(made.todayMeanLab, (v) => v.toFixed(1)).join('/')}, made Lab ${Array.from(made.meanLab, (v) => v.toFixed(1)).join('/')}`,
    );
    expect(t.pastYears).toBeGreaterThan(0);
    expect(t.samples[0].doseLuxHours).toBeCloseTo(0, 0);
    expect(made.deltaE00VsToday).toBeGreaterThan(1.6);
    expect(t.noticeableAtYears).not.toBeNull();
  });
});

describe('demo dress (single dye)', () => {
  it('loses chroma monotonically from made to the future, and colourfulness where light reaches it from today on', () => {
    const { model } = demo('dress');
    const t = buildTimeline(model);
    let previousChroma = Infinity;
    let previousM = Infinity;
    const figures: string[] = [];
    const image = new Uint8ClampedArray(model.width * model.height * 4);
    // Colourfulness over the exposed part of the region (its own dose today at least half the
    // object's): each pixel takes its share of the dose to come, so the protected part keeps its
    // turquoise while the exposed part pales, and over the whole region the spread of colours (which
    // colourfulness counts) grows at first (measured 107.3 -> 108.4 from today to the next step).
    const exposed = Uint8Array.from(model.regionMask, (m, p) => (m && model.pixelDoses.doseLuxHours[p] >= 0.5 * model.todayDoseLuxHours ? 1 : 0));
    for (let i = 0; i <= 20; i++) {
      const years = -t.pastYears + ((t.pastYears + t.futureYears) * i) / 20;
      const chroma = detailColourStats(model, years).meanChroma;
      const m = colourfulness(detailImageSrgb(model, years, undefined, undefined, image), model.width, model.height, exposed);
      if (i % 5 === 0) figures.push(`${years.toFixed(1)} y: C* ${chroma.toFixed(2)}, M ${m.toFixed(2)}`);
      expect(chroma).toBeLessThan(previousChroma);
      // Colourfulness is measured on the clipped sRGB image, and the restored turquoise lies outside
      // the sRGB gamut, so it is only checked from today on.
      if (years >= 0) expect(m).toBeLessThanOrEqual(previousM + 0.05);
      previousChroma = chroma;
      previousM = years >= 0 ? m : Infinity;
    }
    console.log(`[timeline] dress detail: ${figures.join('; ')}`);
  });
});
