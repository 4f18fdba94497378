// The timeline on the two generated demo objects, whose world is richer than the app's model
// (tools/demo/richWorld.ts): the mixing it chooses, its kinetics against the world's, today's dose
// against the generator's truth, the remix at today against the cube and the world's noise-free
// cloth, the made colour against the world's, and the dress's chroma over time.
import { describe, expect, it } from 'vitest';
import { colourfulness, deltaE2000, spectrumToXyz, WHITE_D65_XYZ, xyzToLab } from '../../../src/colour';
import {
  buildSpectralModelFromObject,
  buildTimeline,
  detailColourStats,
  detailImageSrgb,
  remixCube,
  survivalAt,
  type SpectralModel,
} from '../../../src/spectral/timeline';
import { percentile } from '../../../src/spectral/timeline/percentile';
import { cleanPixelSpectrum, detailExposure, loadDemoObject, type DemoId, type DemoObject } from './demoObjects';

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

  it('chooses Kubelka-Munk mixing: the demo world mixes dyes within threads, and K/S reproduces its series far better than areas', () => {
    // The demo world is two-constant Kubelka-Munk with a surface; the app's single-constant K/S is
    // an approximation of it, areas of fibre states a worse one.
    const { model } = demo(id);
    const c = model.mixingChoice;
    console.log(`[timeline] ${id}: mixing ${c.mixing}, series RMSE areal ${c.arealSeriesRmse?.toExponential(2)} vs K/S ${c.ksSeriesRmse?.toExponential(2)}`);
    expect(model.mixing).toBe('ks');
    expect(c.ksSeriesRmse!).toBeLessThan(0.25 * c.arealSeriesRmse!);
  });

  it('fits each dye’s kinetics from the mockup series: its survival over the series within 0.2 of the world’s (stretched, with a rate spread)', () => {
    const { obj, model } = demo(id);
    const spec = obj.world.spec;
    for (const curve of model.dyes) {
      const dye = spec.dyes.find((d) => d.id === curve.dyeId)!;
      const ageing = spec.garment.ageing;
      const rows = ageing.seriesHours.map((h) => {
        const dose = ageing.illuminanceLux * h;
        // The world's swatch: the mean over its rate spread of exp(-(m k D)^beta).
        const world = obj.world.meanDyeLeft(dye, dose);
        return { h, app: survivalAt(curve, dose), world };
      });
      console.log(`[timeline] ${id} ${curve.dyeId}: ${curve.kineticsName}; survival app / world ${rows.map((r) => `${r.h} h ${r.app.toFixed(3)}/${r.world.toFixed(3)}`).join(', ')}`);
      for (const r of rows) expect(Math.abs(r.app - r.world), `${curve.dyeId} at ${r.h} h`).toBeLessThan(0.2);
    }
  });

  // Measured: dress +13 %, kimono +6.6 % (its yellow, slowed by its brown product, reads 14.6 Mlx h
  // against the indigo's 3.45: the dyes disagree, and the indigo, whose curve pins the dose best,
  // places today alone; averaged they gave +51 %).
  const doseTolerance = 0.2;
  it(`places today on the curve within ${100 * doseTolerance} % of the true dose of the detail’s exposed part`, () => {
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
    expect(Math.abs(error)).toBeLessThan(doseTolerance);
    // The kimono's dyes disagree (yellow 14.6 against indigo 3.45 Mlx h): the indigo alone; the dress has one dye.
    expect(model.today.combination).toEqual(id === 'kimono' ? expect.objectContaining({ kind: 'most-pinned', dyeId: 'indigo' }) : { kind: 'weighted' });
    // The detail never sees the object's full exposure: the estimate cannot exceed what it shows by much.
    expect(estimate).toBeLessThan(obj.truth.doseTodayLuxHours * maxExposure * (1 + doseTolerance));
  });

  it('remixes today’s cube to the cube’s own colour but for its noise', () => {
    const { obj, model } = demo(id);
    const remixed = remixCube(model, 0);
    const { bands, wavelengths } = obj.cube;
    const n = obj.cube.width * obj.cube.height;
    const age = obj.truth.dates.today - obj.truth.dates.made;
    const lab = (s: ArrayLike<number>) => xyzToLab(spectrumToXyz(wavelengths, s), WHITE_D65_XYZ);
    const vsCube = new Float64Array(n);
    const vsClean = new Float64Array(n);
    const noise = new Float64Array(n);
    for (let p = 0; p < n; p++) {
      // The noise-free truth of each pixel: the world's cloth at its dose, rate and age, times its shade.
      const clean = cleanPixelSpectrum(obj, p, obj.truth.doseTodayLuxHours, age);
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
    expect(mean(vsClean)).toBeLessThanOrEqual(mean(noise) + 0.01);
    expect(max(vsClean)).toBeLessThanOrEqual(max(noise) + 0.05);
  });

  // The made colour against the world's (its ground in the detail, no light, today's age): the
  // app shows today's scan moved by the modelled change, so the truth's today plus that change.
  // The app does not model the substrate's yellowing (about 0.1-0.2 here), so it is allowed; the
  // kimono's error is a known gap (goal: within the yellowing + 1, an it.fails in richWorld.test.ts).
  const madeTolerance = id === 'dress' ? 1 : 1.45;
  it(`shows the made colour within the unmodelled yellowing + ${madeTolerance} CIEDE2000 of the world’s`, () => {
    const { obj, model } = demo(id);
    const t = buildTimeline(model);
    const s = detailColourStats(model, -t.pastYears);
    const region = obj.truth.rich.region;
    const app = region.todayLab.map((v, i) => v + s.meanLab[i] - s.todayMeanLab[i]) as [number, number, number];
    const error = deltaE2000(app, region.madeLab);
    const yellowing = deltaE2000(region.madeLab, region.madeWithTodaysYellowingLab);
    console.log(`[timeline] ${id}: made, ΔE00 ${error.toFixed(2)} from the world's (yellowing ${yellowing.toFixed(2)}, true change made to today ${deltaE2000(region.madeLab, region.todayLab).toFixed(2)})`);
    expect(error).toBeLessThan(yellowing + madeTolerance);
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
  it('loses chroma monotonically from made to the future, and colourfulness where light reaches it over the future', () => {
    const { model } = demo('dress');
    const t = buildTimeline(model);
    let previousChroma = Infinity;
    const figures: string[] = [];
    const image = new Uint8ClampedArray(model.width * model.height * 4);
    // Colourfulness over the exposed part of the region (its own dose today at least half the
    // object's): each pixel takes its share of the dose to come at its own rate, so the exposed
    // pixels drift apart while they pale, and the spread of colours (which colourfulness counts)
    // grows at first (measured 62.5 -> 63.2 from today to the next step) before the loss of
    // saturation wins (51.6 at the end of the future).
    const exposed = Uint8Array.from(model.regionMask, (m, p) => (m && model.pixelDoses.doseLuxHours[p] >= 0.5 * model.todayDoseLuxHours ? 1 : 0));
    const mToday = colourfulness(detailImageSrgb(model, 0, undefined, undefined, image), model.width, model.height, exposed);
    let mMax = 0;
    let mEnd = NaN;
    for (let i = 0; i <= 20; i++) {
      const years = -t.pastYears + ((t.pastYears + t.futureYears) * i) / 20;
      const chroma = detailColourStats(model, years).meanChroma;
      const m = colourfulness(detailImageSrgb(model, years, undefined, undefined, image), model.width, model.height, exposed);
      if (i % 5 === 0) figures.push(`${years.toFixed(1)} y: C* ${chroma.toFixed(2)}, M ${m.toFixed(2)}`);
      expect(chroma).toBeLessThan(previousChroma);
      previousChroma = chroma;
      // Colourfulness is measured on the clipped sRGB image, and the restored turquoise lies outside
      // the sRGB gamut, so it is only checked from today on.
      if (years >= 0) mMax = Math.max(mMax, m);
      mEnd = m;
    }
    expect(mMax).toBeLessThan(1.03 * mToday);
    expect(mEnd).toBeLessThan(0.9 * mToday);
    console.log(`[timeline] dress detail: ${figures.join('; ')}`);
  });
});
