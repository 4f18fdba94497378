// Issue 13, items 7 and 8: the app's spectral model against a world with richer physics than it
// assumes (tools/demo/richWorld.ts: two-constant Kubelka-Munk per thread with a Saunderson surface
// whose constants are not the app's, warp and weft of different fibres, fold shading, per-pixel
// stretched-exponential fading, a coloured photoproduct, substrate yellowing, band-dependent
// noise). The object is written to a folder with its truth.json next to it and read back as the
// app reads it. Every tolerance says why; `it.fails` marks a check the app does not meet yet (the
// known gaps): it runs, and turns red the day the app meets it, so that the check can become a
// plain `it`. Since the timeline reads dyes as Kubelka-Munk concentrations (issue 13 (b)), the
// checks on the dyes, the dress's dose and made colour and the folds' 95th percentile on the dress
// are plain `it`s.
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { deltaE2000, spectrumToXyz, WHITE_D65_XYZ, xyzToLab } from '../../../src/colour';
import { ksFromReflectance } from '../../../src/spectral/kubelkaMunk/kubelkaMunk';
import { ksBandWeights, KsUnmixer, readEnvi, resampleSpectrum, SAUNDERSON_TEXTILE, unitKsFromMockups } from '../../../src/spectral';
import { buildSpectralModelFromObject, detailColourStats, type SpectralModel } from '../../../src/spectral/timeline';
import { percentile } from '../../../src/spectral/timeline/percentile';
import {
  buildRichObject,
  dressRichSpec,
  kimonoRichSpec,
  readRichObject,
  RichWorld,
  richTruth,
  writeRichObject,
  type RichObject,
  type RichTruth,
} from '../../../tools/demo/richWorld';

// 2.5 mm pixels (the test scale's): 52 x 68 pixels, so the truth's colours take seconds.
const PIXEL_MM = 2.5;
type Lab = [number, number, number];
const lab = (w: ArrayLike<number>, s: ArrayLike<number>): Lab => xyzToLab(spectrumToXyz(w, s), WHITE_D65_XYZ) as Lab;
const hue = (l: ArrayLike<number>): number => ((Math.atan2(l[2], l[1]) * 180) / Math.PI + 360) % 360;
const chroma = (l: ArrayLike<number>): number => Math.hypot(l[1], l[2]);
const fmt = (l: ArrayLike<number>): string => Array.from(l, (v) => v.toFixed(1)).join('/');

interface Loaded {
  obj: RichObject;
  truth: RichTruth;
  dir: string;
  /** The app's model built from the files as written (dye composition inferred, as for any object). */
  inferred: () => SpectralModel;
  /** The same with the dye composition given (object.json cannot state it): isolates the colour model. */
  given: () => SpectralModel;
  /** Dyes given, the app's own region (the pixels it judges pure enough to date the detail by). */
  ownRegion: () => SpectralModel;
  /** As given, but without object.json's substrate yellowing term. */
  givenWithoutYellowing: () => SpectralModel;
  /** Each pixel's true light exposure (truth/exposure.f32). */
  exposure: Float32Array;
}

function load(id: 'kimono' | 'dress'): Loaded {
  const world = new RichWorld(id === 'kimono' ? kimonoRichSpec() : dressRichSpec());
  const obj = buildRichObject(world, PIXEL_MM);
  const dir = join(mkdtempSync(join(tmpdir(), `fadeatlas-rich-${id}-`)), id);
  writeRichObject(obj, dir);
  const { truth, manifest, cube, texts } = readRichObject(dir);
  // Both sides over the same pixels: the truth's ground (not the app's own region inference).
  const regionMask = readFileSync(join(dir, 'truth/labels.u8')).map((v) => (v === 1 ? 1 : 0));
  const g = world.garment;
  const fugitive = g.dyes.filter((d) => d.kPerMlxh > 0).map((d) => d.id);
  const holds: Record<string, string[]> = {};
  for (const e of g.endmembers) holds[e.id] = e.dyes.filter((d) => fugitive.includes(d));
  let inferred: SpectralModel | null = null;
  let given: SpectralModel | null = null;
  let own: SpectralModel | null = null;
  let plain: SpectralModel | null = null;
  const raw = readFileSync(join(dir, 'truth/exposure.f32'));
  const exposure = new Float32Array(raw.buffer, raw.byteOffset, raw.byteLength / 4);
  return {
    exposure,
    ownRegion: () => (own ??= buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube }, { dyes: { dyeIds: fugitive, holds } })),
    obj,
    truth,
    dir,
    inferred: () => (inferred ??= buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube }, { regionMask })),
    given: () => (given ??= buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube }, { regionMask, dyes: { dyeIds: fugitive, holds } })),
    givenWithoutYellowing: () =>
      (plain ??= buildSpectralModelFromObject({ ...manifest, ageing: { ...manifest.ageing, substrateYellowing: undefined } }, { spectraCsvTexts: texts, cube }, { regionMask, dyes: { dyeIds: fugitive, holds } })),
  };
}

const worlds = new Map<string, Loaded>();
const get = (id: 'kimono' | 'dress'): Loaded => {
  let w = worlds.get(id);
  if (!w) worlds.set(id, (w = load(id)));
  return w;
};

/**
 * The colour the app shows for the region at a time: its spectral modes move today's scan by the
 * model's change (detail at t minus detail today, in CIELAB), so the mean it shows is the truth's
 * mean today plus that change.
 */
function shown(model: SpectralModel, truth: RichTruth, years: number): Lab {
  const s = detailColourStats(model, years);
  return truth.region.todayLab.map((v, i) => v + s.meanLab[i] - s.todayMeanLab[i]) as Lab;
}

/**
 * The future colours the app shows against the truth's, at each of truth.json's times.
 * Tolerance: what a curator should read from the timeline is the direction and rough size of the
 * change (docs/science.md, section 6); within half the true change the size is right to a factor
 * of 2 either way, and the +1 covers the noise and the transfer of the change onto the scan.
 */
function futureRows(id: 'kimono' | 'dress'): { years: number; error: number; change: number }[] {
  const { truth, given } = get(id);
  const model = given();
  const rows = truth.region.future.map((f) => {
    const app = shown(model, truth, f.years);
    const modelled = detailColourStats(model, f.years).deltaE00VsToday;
    return { f, app, error: deltaE2000(app, f.lab), change: deltaE2000(truth.region.todayLab, f.lab), modelled };
  });
  for (const { f, app, error, change, modelled } of rows) {
    console.log(
      `[rich] ${id} +${f.years} y: shown ${fmt(app)}, truth ${fmt(f.lab)}: ΔE00 ${error.toFixed(2)} ` +
        `(true change ${change.toFixed(2)} = the error of "no change", modelled change ${modelled.toFixed(2)}, tolerance ${(0.5 * change + 1).toFixed(2)})`,
    );
  }
  return rows.map(({ f, error, change }) => ({ years: f.years, error, change }));
}

/** Today's dose over the app's own region against the truth's most exposed part of it (relative error). */
function todayDoseError(id: 'kimono' | 'dress'): number {
  const { truth, ownRegion, exposure } = get(id);
  const model = ownRegion();
  const trueDose = percentile(Float64Array.from(model.regionPixels, (p) => exposure[p] * truth.doseTodayLuxHours), 95);
  const error = model.todayDoseLuxHours / trueDose - 1;
  console.log(`[rich] ${id}: today ${(model.todayDoseLuxHours / 1e6).toFixed(3)} Mlx h over the app's ${model.regionPixels.length} region pixels, truth ${(trueDose / 1e6).toFixed(3)} (${(100 * error).toFixed(1)} %)`);
  return error;
}

/** The made colour the app shows against the truth's, and the yellowing since (which the app cannot know). */
function madeError(id: 'kimono' | 'dress'): { error: number; yellowing: number } {
  const { truth, given } = get(id);
  const app = shown(given(), truth, -1e4);
  const error = deltaE2000(app, truth.region.madeLab);
  const yellowing = deltaE2000(truth.region.madeLab, truth.region.madeWithTodaysYellowingLab);
  console.log(`[rich] ${id} made: shown ${fmt(app)}, truth ${fmt(truth.region.madeLab)}: ΔE00 ${error.toFixed(2)} (yellowing ${yellowing.toFixed(2)}, true change made to today ${deltaE2000(truth.region.madeLab, truth.region.todayLab).toFixed(2)})`);
  return { error, yellowing };
}

function checkFuture(id: 'kimono' | 'dress'): void {
  for (const { error, change } of futureRows(id)) expect(error).toBeLessThan(0.5 * change + 1);
}

describe('the rich demo world (item 7)', () => {
  it('kimono: indigo over a yellow fades from green to an olive brown, then pales to a yellowish beige', () => {
    const world = new RichWorld(kimonoRichSpec());
    const swatch = world.garment.mockupAbundance;
    const at = (mlxh: number): Lab => lab(world.wavelengthsNm, world.swatchReflectance(swatch, mlxh * 1e6, 0));
    const path = [0, 4, 16, 64].map((d) => ({ d, l: at(d) }));
    console.log(`[rich] kimono swatch: ${path.map(({ d, l }) => `${d} Mlx h L* ${l[0].toFixed(1)} h ${hue(l).toFixed(0)} C* ${chroma(l).toFixed(1)}`).join('; ')}`);
    expect(hue(path[0].l)).toBeGreaterThan(125); // green
    expect(hue(path[2].l)).toBeGreaterThan(70); // brown: orange-yellow hue, dark
    expect(hue(path[2].l)).toBeLessThan(95);
    expect(path[2].l[0]).toBeLessThan(56);
    expect(path[3].l[0]).toBeGreaterThan(path[2].l[0] + 10); // then pale and yellowish
    expect(hue(path[3].l)).toBeGreaterThan(75);
    expect(hue(path[3].l)).toBeLessThan(100);
  });

  it('dress: its one dye fades without a hue shift', () => {
    const world = new RichWorld(dressRichSpec());
    const swatch = world.garment.mockupAbundance;
    // Over the doses its timeline spans (today about 5 Mlx h, 100 years more at 50 lx about 12 more).
    // Tolerance 4 degrees: the dye's products are colourless, so the hue moves only as the cream
    // substrate (hue about 90) shows through a thinner dye; by 64 Mlx h (C* 14) that is 4 degrees.
    const path = [0, 4, 10, 20].map((d) => lab(world.wavelengthsNm, world.swatchReflectance(swatch, d * 1e6, 0)));
    console.log(`[rich] dress swatch at 0, 4, 10, 20 Mlx h: ${path.map((l) => `h ${hue(l).toFixed(1)} C* ${chroma(l).toFixed(1)}`).join('; ')}`);
    for (const l of path) expect(Math.abs(hue(l) - hue(path[0]))).toBeLessThan(4);
    expect(chroma(path[3])).toBeLessThan(0.75 * chroma(path[0]));
  });

  it('is not the app’s model: single-constant K/S does not add up the unaged swatches', () => {
    // The kimono's green swatch holds the recipe of both single-dye swatches (amount 1 each). In the
    // app's single-constant model its concentrations would come out 1 and 1; two constants, the
    // thread mix and a surface the app's Saunderson constants do not describe put them elsewhere.
    const { obj } = get('kimono');
    const bands = obj.detail.cube.wavelengths;
    const onBands = (s: Float64Array): Float64Array => resampleSpectrum(obj.world.wavelengthsNm, s, bands);
    const substrate = onBands(obj.endmemberSpectra[0]);
    const unitKs = unitKsFromMockups({
      substrate,
      mockups: [1, 2].map((j, i) => ({ reflectance: onBands(obj.endmemberSpectra[j]), concentrations: [i === 0 ? 1 : 0, i === 1 ? 1 : 0] })),
      saunderson: SAUNDERSON_TEXTILE,
    });
    const c = new Float64Array(2);
    new KsUnmixer({ unitKs, substrate, saunderson: SAUNDERSON_TEXTILE }).solve(onBands(obj.endmemberSpectra[3]), 0, c);
    console.log(`[rich] kimono green swatch, single-constant K/S concentrations ${Array.from(c, (v) => v.toFixed(3))} (recipe 1, 1)`);
    expect(Math.max(Math.abs(c[0] - 1), Math.abs(c[1] - 1))).toBeGreaterThan(0.05);
  });

  it('writes its truth next to the object, and the app reads the object back from the files', () => {
    const { obj, truth, dir } = get('dress');
    const cube = readEnvi(readFileSync(join(dir, 'hsi/detail.hdr'), 'utf8'), readFileSync(join(dir, 'hsi/detail.raw')));
    expect(cube.width * cube.height * cube.bands).toBe(obj.detail.cube.data.length);
    expect(Array.from(cube.data.subarray(0, 256))).toEqual(Array.from(obj.detail.cube.data.subarray(0, 256)));
    expect(truth.region.pixels).toBeGreaterThan(1000);
    expect(truth.region.exposedDoseLuxHours).toBeGreaterThan(10 * truth.region.protectedDoseLuxHours);
    expect(truth.region.future.map((f) => f.years)).toEqual([10, 25, 50, 100]);
    // The fold shading is in the detail: the darkest 1 % of the pixels get under 85 % of the light.
    const raw = readFileSync(join(dir, 'truth/shade.f32'));
    const shade = new Float32Array(raw.buffer, raw.byteOffset, raw.byteLength / 4);
    expect(percentile(Float64Array.from(shade), 1)).toBeLessThan(0.85);
    // truth.json is the world's own computation, not the app's: the same as computing it again.
    expect(richTruth(obj).region.todayLab).toEqual(truth.region.todayLab);
  });
});

describe('the app against the rich world’s truth (item 8)', () => {
  beforeAll(() => {
    get('kimono');
    get('dress');
  });

  describe.each(['kimono', 'dress'] as const)('%s', (id) => {
    const shadeSpread = new Map<string, { withShade: { median: number; p95: number }; without: { median: number; p95: number } }>();
    const spreads = (): { withShade: { median: number; p95: number }; without: { median: number; p95: number } } => {
      const hit = shadeSpread.get(id);
      if (hit) return hit;
      const { obj } = get(id);
      const g = obj.world.garment;
      const bands = obj.detail.cube.wavelengths;
      const onBands = (s: Float64Array): Float64Array => resampleSpectrum(obj.world.wavelengthsNm, s, bands);
      const substrate = onBands(obj.endmemberSpectra[0]);
      const dyeIds = g.dyes.filter((d) => d.kPerMlxh > 0).map((d) => d.id);
      const single = dyeIds.map((d) => g.endmembers.findIndex((e) => e.dyes.length === 1 && e.dyes[0] === d));
      const unitKs = unitKsFromMockups({
        substrate,
        mockups: single.map((j, i) => ({ reflectance: onBands(obj.endmemberSpectra[j]), concentrations: dyeIds.map((_, q) => (q === i ? 1 : 0)) })),
        saunderson: SAUNDERSON_TEXTILE,
      });
      // Bands weighted as the app weighs them (K/S's noise gain at the detail's mean reflectance).
      const B = obj.detail.cube.bands;
      const meanR = new Float64Array(B);
      const n = obj.detail.cube.width * obj.detail.cube.height;
      for (let p = 0; p < n; p++) for (let b = 0; b < B; b++) meanR[b] += obj.detail.cube.data[p * B + b] / n;
      const bandWeights = ksBandWeights(meanR);
      const spread = (shadeTerm: boolean): { median: number; p95: number } => {
        const u = new KsUnmixer({ unitKs, substrate, saunderson: SAUNDERSON_TEXTILE, shade: shadeTerm, bandWeights });
        const a = new Float64Array(u.k);
        const b = new Float64Array(u.k);
        const errors: number[] = [];
        const { label, width, height } = obj.detail.truth;
        for (let p = 0; p < width * height; p++) {
          if (label[p] !== 1) continue;
          u.solve(obj.detail.cube.data, p * B, a);
          u.solve(obj.detail.unshadedCube.data, p * B, b);
          for (let i = 0; i < u.k; i++) if (b[i] > 0.02) errors.push(Math.abs(a[i] - b[i]) / b[i]);
        }
        const e = Float64Array.from(errors);
        return { median: percentile(e, 50), p95: percentile(e, 95) };
      };
      const result = { withShade: spread(true), without: spread(false) };
      console.log(
        `[rich] ${id}: K/S concentrations shaded vs unshaded (same noise), relative, over the ground: with the shade term median ${result.withShade.median.toFixed(4)} p95 ${result.withShade.p95.toFixed(3)}; ` +
          `without it median ${result.without.median.toFixed(3)} p95 ${result.without.p95.toFixed(3)}`,
      );
      shadeSpread.set(id, result);
      return result;
    };

    it('reads the folds\' shade near the truth only with the brightness bound (a dyed pixel reflects no more than the substrate)', () => {
      // Without the bound a dark pixel brightened until its bands clip at reflectance 1 reads as
      // undyed in a deep shadow: the 5th percentile of the solved shade fell to 0.12 on the kimono
      // (truth 0.68). Tolerance 0.1: the single-constant model reads the threads' mix a little darker.
      const { obj } = get(id);
      const g = obj.world.garment;
      const bands = obj.detail.cube.wavelengths;
      const onBands = (sp: Float64Array): Float64Array => resampleSpectrum(obj.world.wavelengthsNm, sp, bands);
      const substrate = onBands(obj.endmemberSpectra[0]);
      const dyeIds = g.dyes.filter((d) => d.kPerMlxh > 0).map((d) => d.id);
      const single = dyeIds.map((d) => g.endmembers.findIndex((e) => e.dyes.length === 1 && e.dyes[0] === d));
      const unitKs = single.map((j) => Float64Array.from(onBands(obj.endmemberSpectra[j]), (r, b) => ksFromReflectance(r) - ksFromReflectance(substrate[b])));
      const B = obj.detail.cube.bands;
      const { label } = obj.detail.truth;
      const p5 = (bound: number): number => {
        const u = new KsUnmixer({ unitKs, substrate, substrateBrightness: bound });
        const c = new Float64Array(u.k);
        const shades: number[] = [];
        for (let p = 0; p < label.length; p++) if (label[p] === 1) shades.push(u.solve(obj.detail.cube.data, p * B, c));
        return percentile(Float64Array.from(shades), 5);
      };
      const truth = percentile(Float64Array.from(obj.detail.truth.shade).filter((_, p) => label[p] === 1), 5);
      const bounded = p5(1.1);
      const unbounded = p5(Infinity);
      console.log(`[rich] ${id}: shade, 5th percentile over the ground: truth ${truth.toFixed(3)}, with the bound ${bounded.toFixed(3)}, without ${unbounded.toFixed(3)}`);
      expect(Math.abs(bounded - truth)).toBeLessThan(0.1);
      expect(unbounded).toBeLessThan(truth - 0.3);
    });

    it('gives the same Kubelka-Munk concentrations in a fold and out of it, at the median (shade term)', () => {
      // The same pixels with and without the folds' shading, the same noise draws. The shade term
      // makes the concentrations a function of the spectrum's shape, not its level: what remains at
      // the median is the noise, which a darker pixel carries relatively more of (3 %: the noise is
      // 0.6-2 % of reflectance on bands where the ground reflects 5-10 %). Without the shade term
      // the same pixels differ by at least 3 times as much, which shows the check can fail.
      const { withShade, without } = spreads();
      expect(withShade.median).toBeLessThan(0.03);
      expect(without.median).toBeGreaterThan(3 * withShade.median);
    });

    // Where undyed silk or cotton shows between the dyed threads (resist edges, uneven uptake: 1-10 %
    // of the area) reflectances mix by area, not in K/S. With every band weighted alike the dark bands,
    // where K/S magnifies that without bound, decided the shade (p95 0.602 kimono, 1.000 dress, as
    // first measured); weighted by K/S's noise gain (ksBandWeights) and with the brightness bound
    // (a dyed pixel reflects no more than the undyed substrate) the dress meets 5 %, the kimono not yet.
    (id === 'dress' ? it : it.fails)('gives the same Kubelka-Munk concentrations in a fold and out of it, at the 95th percentile, within 5 %', () => {
      expect(spreads().withShade.p95).toBeLessThan(0.05);
    });

    // The kimono's gap cannot grow unnoticed: its 95th percentile measured 0.083 (2026-12-25, rate field in panel mm, seed
    // 1887, band weights and brightness bound), bound 10 % above.
    if (id === 'kimono') it('the 95th percentile of the fold-to-flat spread stays within its measured size (0.083, bound 0.091)', () => {
      expect(spreads().withShade.p95).toBeLessThan(0.091);
    });
  });

  it('both objects choose Kubelka-Munk mixing: it reproduces the ageing series far better than areas of fibre states', () => {
    // The series' steps predicted from the unaged one by each model's change, reflectance RMSE. The
    // kimono's needs the change product learnt from the series (its yellow's brown photoproduct).
    for (const id of ['kimono', 'dress'] as const) {
      const { mixingChoice, ks } = get(id).inferred();
      console.log(`[rich] ${id}: mixing ${mixingChoice.mixing}, series RMSE K/S ${mixingChoice.ksSeriesRmse?.toFixed(4)} vs areal ${mixingChoice.arealSeriesRmse?.toFixed(4)}, change product ${ks?.composition.product ? 'learnt' : 'none'}`);
      expect(mixingChoice.mixing).toBe('ks');
      expect(mixingChoice.ksSeriesRmse!).toBeLessThan(0.25 * mixingChoice.arealSeriesRmse!);
    }
    expect(get('kimono').inferred().ks!.composition.product).toBeTruthy();
  });

  it('kimono: infers its two dyes from the ageing series (the green swatch is their recipe, not a dye)', () => {
    // With areas of fibre states it found the yellow alone, fitted it a rate of 0 and refused to
    // place today. In K/S the green swatch is the sum of the yellow and the indigo swatches.
    let model: SpectralModel;
    try {
      model = get('kimono').inferred();
    } catch (error) {
      console.log(`[rich] kimono, dye composition inferred: ${(error as Error).message}`);
      throw error;
    }
    console.log(`[rich] kimono: dyes inferred from the rich series: ${model.dyeIds.join(', ')}`);
    expect([...model.dyeIds].sort()).toEqual(['indigo', 'yellow']);
  });

  it.each(['dress', 'kimono'] as const)('%s: today’s dose within 40 % of the detail’s most exposed part', (id) => {
    // The kimono's yellow reads as fading slowly (its brown photoproduct absorbs where it does, and
    // one series cannot tell them apart), so its own dose is 13-15 Mlx h against the indigo's 3.5
    // (truth 3.24); averaged by the inverse of their variances they gave +58 %, so where the dyes
    // disagree by more than 2x the best-pinned one (the indigo) places today alone (+6.7 %).
    // Over the app's own region (the pixels it judges pure enough to date the detail by), against
    // the true dose of the most exposed part of the same pixels (the 95th percentile: the estimate
    // reads the most faded 5 %). Tolerance: those pixels also fade faster than the mean (rate spread
    // sigma 0.25 in log, about 0.19 over the pixels), so the dose that brings the mean-rate curve
    // there can be up to exp(1.645 x 0.19) = 1.36 times the true one.
    expect(Math.abs(todayDoseError(id))).toBeLessThan(0.4);
  });

  // Tolerance: "made" comes from the protected part of the detail (exposure a few per cent), which
  // has yellowed since; object.json states the world's yellowing and the app takes it off, but it
  // sees only part of it (the next test), so the yellowing's size + 1 for it and the noise.
  it.each(['dress'] as const)('%s: the made colour within the yellowing + 1 CIEDE2000', (id) => {
    const { error, yellowing } = madeError(id);
    expect(error).toBeLessThan(yellowing + 1);
  });

  it.fails.each(['kimono'] as const)('%s: the made colour within the yellowing + 1 CIEDE2000 (fails: 1.33 against 1.08)', (id) => {
    const { error, yellowing } = madeError(id);
    expect(error).toBeLessThan(yellowing + 1);
  });

  // Issue 13 item 5 against a richer world than the term assumes: the world adds its yellowing to
  // each thread's two-constant K (in units of its own S), most visibly in the bright weft; the app
  // adds the same K/S per year to a pixel's single-constant K/S. The term must move the made colour
  // the way the world's yellowing does (b*, towards blue, as the yellowing is taken off), and by no
  // more than the world's own yellowing (measured: dress 0.05 of the world's 0.23, kimono 0.01 of 0.11).
  it.each(['dress', 'kimono'] as const)('%s: the yellowing term moves the made colour as the world’s yellowing does, by no more', (id) => {
    const { truth, given, givenWithoutYellowing } = get(id);
    const withTerm = shown(given(), truth, -1e4);
    const without = shown(givenWithoutYellowing(), truth, -1e4);
    const app = withTerm[2] - without[2];
    const world = truth.region.madeLab[2] - truth.region.madeWithTodaysYellowingLab[2];
    console.log(`[rich] ${id}: yellowing term moves the made b* by ${app.toFixed(3)}; the world's yellowing since made ${(-world).toFixed(3)} (made b* ${truth.region.madeLab[2].toFixed(2)}, with today's yellowing ${truth.region.madeWithTodaysYellowingLab[2].toFixed(2)})`);
    expect(world).toBeLessThan(0);
    expect(app).toBeLessThan(0);
    expect(Math.abs(app)).toBeLessThanOrEqual(Math.abs(world));
  });

  it('dress: the future colours the app shows within half the true change + 1 CIEDE2000, to 100 years', () => {
    checkFuture('dress');
  });

  it.fails('kimono: the future colours the app shows within half the true change + 1 CIEDE2000, to 100 years', () => {
    // Fails from 10 years on (the dose there is 6 times the last aged mockup's): the yellow's curve,
    // read slow (see the dose check), extrapolated by its power law keeps too much yellow, and the
    // single-constant model lightens the cloth more than the world's finite layer over its backing
    // does as the dyes go (the shown colour is too light and too yellow).
    checkFuture('kimono');
  });
});

// The known gaps above cannot get worse unnoticed: an `it.fails` passes whatever the error. These
// bounds are the errors measured with the Kubelka-Munk timeline (2026-12-25, seed 1887, rate field in
// the cloth's own millimetres: the world is deterministic) plus a margin of about 10 %; they are not goals. Tighten them as the gaps close.
// (With areas of fibre states, 2026-12-20: today's dose +372 % / -42 %, made 2.54 / 2.16, the
// kimono's future 1.60 / 4.26 / 5.98 / 6.77 with a dose 4.7 times too high, which held it back.)
describe('the known gaps do not grow (errors measured 2026-12-25, plus a margin)', () => {
  it('kimono: the made colour’s error stays within its measured size (1.33, bound 1.45 CIEDE2000)', () => {
    expect(madeError('kimono').error).toBeLessThan(1.45);
  });

  // With today's dose right (+6.7 %) the kimono's future is farther off than with the dose 1.58x too
  // high (2.32 / 5.84 / 9.72 / 18.05), which slowed the extrapolated future per year and hid part of
  // the kinetics' error; and the app gives the detail's most exposed part the whole display dose,
  // where the world's has 0.86 of the object's most exposed place.
  it('kimono: the future colours’ errors stay within their measured sizes (3.69 / 7.91 / 12.72 / 20.62 at 10 / 25 / 50 / 100 y)', () => {
    const measured = new Map([[10, 3.69], [25, 7.91], [50, 12.72], [100, 20.62]]);
    const rows = futureRows('kimono');
    expect(rows.map((r) => r.years)).toEqual([...measured.keys()]);
    for (const r of rows) expect(r.error, `+${r.years} y`).toBeLessThan(1.1 * measured.get(r.years)! + 0.1);
  });
});
