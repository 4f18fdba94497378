// The timeline's fitted kinetics and their band: a stretched-exponential dye extrapolated past its
// last aged step by the fitted law (not first order), the band of a change from today widening
// with extrapolation and covering the truth, and the timeline's ΔE00 samples carrying it.
import { describe, expect, it } from 'vitest';
import { buildDyeFadingCurve, buildSpectralModel, buildTimeline, detailColourBand, ratioBandFactors, survivalAt } from '../../../src/spectral/timeline';
import { seededRandom } from '../../../src/spectral/seededRandom';
import { GRID_5NM, SINGLE_ENDMEMBERS, cubeFrom, mixSpectra, substrate, turquoise } from './syntheticWorld';

// A stretched-exponential dye (beta 0.6: a spread of rates), measured at 7 steps over 0-2 Mlx h.
const K = 1 / 1.5e6;
const BETA = 0.6;
const trueSurvival = (d: number): number => Math.exp(-Math.pow(K * d, BETA));
const DOSES = [0, 0.25e6, 0.5e6, 0.8e6, 1.2e6, 1.6e6, 2e6];
const display = { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 };

function noisyAmounts(sd: number, seed: number): number[] {
  const random = seededRandom(seed);
  const gauss = (): number => Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());
  return DOSES.map((d, i) => trueSurvival(d) + (i === 0 ? 0 : sd * gauss()));
}

describe('fitted kinetics in the dye curve', () => {
  it('extrapolates a stretched dye by the fitted law, far closer than first order', () => {
    const amounts = DOSES.map(trueSurvival);
    const fitted = buildDyeFadingCurve('s', DOSES, amounts);
    const firstOrder = buildDyeFadingCurve('s', DOSES, amounts, { kinetics: 'first-order' });
    expect(fitted.kineticsName).toBe('stretched');
    expect(fitted.kinetics?.parameters.beta).toBeCloseTo(BETA, 2);
    for (const d of [3e6, 6e6]) {
      const errFitted = Math.abs(survivalAt(fitted, d) - trueSurvival(d));
      const errFirst = Math.abs(survivalAt(firstOrder, d) - trueSurvival(d));
      console.log(`[band] survival at ${d / 1e6} Mlx h: truth ${trueSurvival(d).toFixed(4)}, fitted ${survivalAt(fitted, d).toFixed(4)}, first order ${survivalAt(firstOrder, d).toFixed(4)}`);
      expect(errFitted).toBeLessThan(0.002);
      expect(errFirst).toBeGreaterThan(10 * errFitted);
    }
    // Continuous at the last measured step.
    expect(survivalAt(fitted, 2e6 * (1 + 1e-9))).toBeCloseTo(amounts[6], 6);
  });

  it('gives a band for the change from today that widens with extrapolation and covers the truth', () => {
    const amounts = noisyAmounts(0.01, 7);
    const curve = buildDyeFadingCurve('s', DOSES, amounts);
    const today = 1e6;
    const widths = [1.5e6, 3e6, 6e6].map((d) => {
      const [lo, hi] = ratioBandFactors(curve, today, d, 0.95);
      expect(lo).toBeLessThanOrEqual(1);
      expect(hi).toBeGreaterThanOrEqual(1);
      return hi - lo;
    });
    console.log(`[band] 95 % ratio-band widths at 1.5, 3, 6 Mlx h from 1 Mlx h: ${widths.map((w) => w.toFixed(4)).join(', ')}`);
    expect(widths[1]).toBeGreaterThan(widths[0]);
    expect(widths[2]).toBeGreaterThan(widths[1]);
    // Over 20 noisy series, how often the true ratio at 3 Mlx h (1.5x the last step) lies in the
    // 95 % band. Measured 13 of 20: the residual bootstrap of 7 steps, the family held fixed, is
    // narrower than its nominal level (docs/science.md section 5); it must still cover it in at
    // least half, and a band of zero width (or the truth far off) would fail.
    let covered = 0;
    for (let seed = 1; seed <= 20; seed++) {
      const c = buildDyeFadingCurve('s', DOSES, noisyAmounts(0.01, 100 + seed), { bootstrapReplicates: 60 });
      const central = c.kinetics!.predict(3e6) / c.kinetics!.predict(today);
      const [lo, hi] = ratioBandFactors(c, today, 3e6, 0.95);
      const truth = trueSurvival(3e6) / trueSurvival(today);
      if (truth >= central * lo && truth <= central * hi) covered++;
    }
    console.log(`[band] true 3 Mlx h ratio inside the 95 % band in ${covered} of 20 noisy series`);
    expect(covered).toBeGreaterThanOrEqual(10);
  });

  it('is [1, 1] without fitted kinetics (fewer than four steps)', () => {
    const curve = buildDyeFadingCurve('s', [0, 1e6, 2e6], [1, 0.6, 0.4]);
    expect(curve.kinetics).toBeNull();
    expect(Array.from(ratioBandFactors(curve, 1e6, 4e6))).toEqual([1, 1]);
  });
});

describe('the timeline band', () => {
  // A single-dye detail at 1.2 Mlx h, its mockup series stretched and noisy.
  const random = seededRandom(3);
  const series = DOSES.map((d, i) => {
    const s = trueSurvival(d);
    const values = mixSpectra([substrate, turquoise], [1 - s, s]).map((v) => v + (i === 0 ? 0 : 0.004 * (random() - 0.5)));
    return { doseLuxHours: d, wavelengthsNm: GRID_5NM, values };
  });
  const W = 12;
  const H = 8;
  const a = new Float64Array(W * H * 2);
  for (let p = 0; p < W * H; p++) {
    const s = trueSurvival(1.2e6);
    a[p * 2] = 1 - s;
    a[p * 2 + 1] = s;
  }
  const model = buildSpectralModel({
    cube: cubeFrom([substrate, turquoise], a, W, H),
    endmembers: SINGLE_ENDMEMBERS,
    dyeIds: ['turquoise'],
    substrateId: 'cotton',
    ageing: { spectra: series },
    display,
    today: { unfaded: 'mockup' },
  });

  it('carries a ΔE00 band around every sample: zero today, widening into the future', () => {
    const tl = buildTimeline(model, display, { sampleCount: 41, futureYears: 60 });
    expect(tl.bandLevel).toBe(0.95);
    expect(tl.kinetics).toEqual([{ dyeId: 'turquoise', family: model.dyes[0].kineticsName }]);
    for (const s of tl.samples) {
      expect(s.deltaE00Lower).toBeLessThanOrEqual(s.deltaE00 + 1e-12);
      expect(s.deltaE00Upper).toBeGreaterThanOrEqual(s.deltaE00 - 1e-12);
    }
    const today = tl.samples.find((s) => s.years === 0)!;
    expect(today.deltaE00Upper - today.deltaE00Lower).toBeLessThan(1e-9);
    const future = tl.samples.filter((s) => s.years > 0);
    const near = future[1];
    const far = future[future.length - 1];
    console.log(`[band] ΔE00 at +${near.years.toFixed(1)} y ${near.deltaE00.toFixed(2)} (${near.deltaE00Lower.toFixed(2)}-${near.deltaE00Upper.toFixed(2)}), at +${far.years.toFixed(1)} y ${far.deltaE00.toFixed(2)} (${far.deltaE00Lower.toFixed(2)}-${far.deltaE00Upper.toFixed(2)})`);
    expect(far.deltaE00Upper - far.deltaE00Lower).toBeGreaterThan(near.deltaE00Upper - near.deltaE00Lower);
    expect(far.deltaE00Upper - far.deltaE00Lower).toBeGreaterThan(0.01);
    // detailColourBand agrees with the sample it was drawn from.
    const band = detailColourBand(model, far.years, display);
    expect(band.lower).toBeCloseTo(far.deltaE00Lower, 9);
    expect(band.upper).toBeCloseTo(far.deltaE00Upper, 9);
  });
});
