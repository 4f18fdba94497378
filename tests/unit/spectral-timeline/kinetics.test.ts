import { describe, expect, it } from 'vitest';
import {
  abundancesAt,
  buildDyeFadingCurve,
  buildSpectralModel,
  doseAtYears,
  doseForSurvival,
  survivalAt,
  yearsSinceMade,
} from '../../../src/spectral/timeline';
import {
  K_INDIGO,
  K_TURQUOISE,
  K_YELLOW,
  SINGLE_ENDMEMBERS,
  SINGLE_SERIES_DOSES,
  TWO_DYE_ENDMEMBERS,
  TWO_DYE_SPECTRA,
  cubeFrom,
  singleDyeCube,
  singleDyeSeries,
  twoDyeSeries,
  twoDyeState,
  GRID_5NM,
  substrate,
} from './syntheticWorld';

const display = { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 };
const PER_YEAR = 50 * 8 * 300;

function singleModel(doseLuxHours: number) {
  const { cube } = singleDyeCube(16, 12, doseLuxHours);
  return buildSpectralModel({ cube, endmembers: SINGLE_ENDMEMBERS, dyeIds: ['turquoise'], substrateId: 'cotton', ageing: { spectra: singleDyeSeries() }, display, today: { unfaded: 'mockup' } });
}

describe('dye fading curve', () => {
  const doses = [0, 1e6, 2e6, 5e6];
  const amounts = doses.map((d) => 0.9 * Math.exp(-2e-7 * d));
  const curve = buildDyeFadingCurve('x', doses, amounts);

  it('is exact at the measured steps and linear in dose between them', () => {
    doses.forEach((d, i) => expect(survivalAt(curve, d)).toBe(amounts[i] / 0.9));
    const mid = 0.5 * (amounts[1] + amounts[2]) / 0.9;
    expect(survivalAt(curve, 1.5e6)).toBeCloseTo(mid, 14);
    const quarter = (0.75 * amounts[2] + 0.25 * amounts[3]) / 0.9;
    expect(survivalAt(curve, 2.75e6)).toBeCloseTo(quarter, 14);
  });

  it('follows the fitted first-order model past the last step, continuous there', () => {
    expect(curve.fit.k).toBeCloseTo(2e-7, 12);
    expect(survivalAt(curve, 8e6)).toBeCloseTo(Math.exp(-2e-7 * 8e6), 10);
    expect(survivalAt(curve, 5e6 + 1e-3)).toBeCloseTo(amounts[3] / 0.9, 8);
  });

  it('inverts: doseForSurvival(survivalAt(D)) = D inside and beyond the measured range', () => {
    for (const d of [0.3e6, 1e6, 1.7e6, 4.2e6, 5e6, 7.5e6, 20e6]) {
      expect(doseForSurvival(curve, survivalAt(curve, d)) / d).toBeCloseTo(1, 9);
    }
    expect(doseForSurvival(curve, 1)).toBe(0);
    expect(doseForSurvival(curve, 1.2)).toBe(0);
  });

  it('starts from 1 at dose 0 when the first step is later (reference = fitted a0)', () => {
    const late = buildDyeFadingCurve('y', [1e6, 3e6], [Math.exp(-1e-7 * 1e6), Math.exp(-1e-7 * 3e6)]);
    expect(late.referenceAmount).toBeCloseTo(1, 10);
    expect(survivalAt(late, 0)).toBe(1);
    expect(survivalAt(late, 0.5e6)).toBeCloseTo(1 + 0.5 * (late.survival[0] - 1), 12);
  });

  it('refuses fewer than two steps and repeated doses', () => {
    expect(() => buildDyeFadingCurve('z', [0], [1])).toThrow(/at least two/);
    expect(() => buildDyeFadingCurve('z', [0, 0], [1, 1])).toThrow(/same dose/);
  });
});

describe('kinetics from the mockup series (unmixed spectra)', () => {
  it('recovers the rate constant of a first-order single-dye series', () => {
    const model = singleModel(2e6);
    const fit = model.dyes[0].fit;
    expect(fit.k / K_TURQUOISE).toBeCloseTo(1, 5);
    expect(fit.residualRms).toBeLessThan(1e-6);
    model.ageingSteps.forEach((s, i) => {
      expect(s.doseLuxHours).toBe(SINGLE_SERIES_DOSES[i]);
      expect(s.abundances[1]).toBeCloseTo(Math.exp(-K_TURQUOISE * s.doseLuxHours), 5);
    });
  });

  it('recovers both rates of an over-dyed two-dye series (fibre states)', () => {
    const doses = [0, 0.5e6, 1e6, 1.5e6];
    const cube = cubeFrom(TWO_DYE_SPECTRA, Float64Array.from([...twoDyeState(1, 3e6), ...twoDyeState(0.9, 3e6)]), 2, 1);
    const model = buildSpectralModel({ cube, endmembers: TWO_DYE_ENDMEMBERS, dyeIds: ['yellow', 'indigo'], substrateId: 'silk', ageing: { spectra: twoDyeSeries(doses) }, regionMask: [1, 1] });
    expect(model.dyes[0].fit.k / K_YELLOW).toBeCloseTo(1, 4);
    expect(model.dyes[1].fit.k / K_INDIGO).toBeCloseTo(1, 4);
  });

  it('passes on the resampler refusing an endmember that does not cover the cube', () => {
    const { cube } = singleDyeCube(4, 4, 1e6);
    const short = [{ id: 'cotton', wavelengthsNm: GRID_5NM.subarray(10), values: substrate.subarray(10) }, SINGLE_ENDMEMBERS[1]];
    expect(() => buildSpectralModel({ cube, endmembers: short, dyeIds: ['turquoise'], substrateId: 'cotton', ageing: { spectra: singleDyeSeries() } })).toThrow(
      /endmember "cotton": endmember spans 450-1000 nm but the cube needs 400-1000 nm/,
    );
  });
});

describe('today on the curve', () => {
  it('recovers a dose at a measured step, between steps and beyond the last (noise-free)', () => {
    // At a step and beyond the last one the curve is exactly the first-order truth.
    for (const d of [2e6, 6e6, 9e6]) {
      const model = singleModel(d);
      expect(Math.abs(model.todayDoseLuxHours - d) / d).toBeLessThan(1e-6);
      expect(model.today.perDye[0].extrapolated).toBe(d > 4e6);
    }
    // Between steps the curve is the straight line between the steps: invert that line here.
    const d = 1.5e6;
    const model = singleModel(d);
    const s = Math.exp(-K_TURQUOISE * d);
    const s1 = Math.exp(-K_TURQUOISE * 1e6);
    const s2 = Math.exp(-K_TURQUOISE * 2e6);
    const expected = 1e6 + ((s1 - s) / (s1 - s2)) * 1e6;
    expect(Math.abs(model.todayDoseLuxHours - expected) / expected).toBeLessThan(1e-6);
  });

  it('recovers the dose from two dyes faded together, both dyes agreeing', () => {
    const d = 2.5e6;
    const n = 20;
    const a = new Float64Array(n * 4);
    for (let p = 0; p < n; p++) a.set(twoDyeState(1, d), p * 4);
    const cube = cubeFrom(TWO_DYE_SPECTRA, a, n, 1);
    const model = buildSpectralModel({ cube, endmembers: TWO_DYE_ENDMEMBERS, dyeIds: ['yellow', 'indigo'], substrateId: 'silk', ageing: { spectra: twoDyeSeries([0, 0.5e6, 1e6, 2e6]) }, today: { unfaded: 'mockup' } });
    for (const dye of model.today.perDye) expect(Math.abs(dye.doseLuxHours - d) / d).toBeLessThan(1e-5);
    expect(Math.abs(model.todayDoseLuxHours - d) / d).toBeLessThan(1e-5);
    // amount x rate weighting: indigo (4x the rate) weighs 4x.
    expect(model.today.perDye[1].weight / model.today.perDye[0].weight).toBeCloseTo(4, 3);
  });

  it('takes the well-kept part of the detail as unfaded when asked (percentile reference)', () => {
    // Half the detail kept in the dark (dose 0), half at 4 Mlx h (the last step); dyed share 0.9.
    const d = 4e6;
    const { cube } = singleDyeCube(10, 10, d, { dyed0: () => 0.9, dose: (p) => (p % 10 < 5 ? 0 : d) });
    const base = { cube, endmembers: SINGLE_ENDMEMBERS, dyeIds: ['turquoise'], substrateId: 'cotton', ageing: { spectra: singleDyeSeries() } } as const;
    const model = buildSpectralModel({ ...base, today: { unfaded: 'percentile', unfadedPercentile: 99, todayAmount: { percentile: 10 } } });
    expect(model.today.perDye[0].unfadedAmount).toBeCloseTo(0.9, 5);
    expect(Math.abs(model.todayDoseLuxHours - d) / d).toBeLessThan(1e-5);
    // Against the mockup (amount 1) the same detail reads older, by -ln(0.9)/k.
    const mockup = buildSpectralModel({ ...base, today: { unfaded: 'mockup', todayAmount: { percentile: 10 } } });
    expect(mockup.todayDoseLuxHours - d).toBeCloseTo(-Math.log(0.9) / K_TURQUOISE, -1);
  });
});

describe('time and dose', () => {
  const model = singleModel(6e6);

  it('converts years to dose at the display conditions and back', () => {
    expect(doseAtYears(model, 0, display)).toBe(model.todayDoseLuxHours);
    expect(doseAtYears(model, 10, display)).toBeCloseTo(model.todayDoseLuxHours + 10 * PER_YEAR, 6);
    expect(doseAtYears(model, -3, display)).toBeCloseTo(model.todayDoseLuxHours - 3 * PER_YEAR, 6);
    expect(yearsSinceMade(model, display)).toBeCloseTo(model.todayDoseLuxHours / PER_YEAR, 9);
    expect(doseAtYears(model, -yearsSinceMade(model, display), display)).toBeCloseTo(0, 3);
    // Before "made" the dose stays at 0.
    expect(doseAtYears(model, -1000, display)).toBe(0);
    const brighter = { ...display, illuminanceLux: 200 };
    expect(yearsSinceMade(model, brighter)).toBeCloseTo(yearsSinceMade(model, display) / 4, 9);
  });

  it('moves a single dye by exp(-k dD) into the future, the substrate taking the rest', () => {
    const years = 25;
    const a = abundancesAt(model, years, display);
    const factor = Math.exp(-K_TURQUOISE * years * PER_YEAR);
    for (let p = 0; p < 16 * 12; p++) {
      const today = model.abundancesToday[p * 2 + 1];
      expect(a[p * 2 + 1]).toBeCloseTo(today * factor, 5);
      expect(a[p * 2] + a[p * 2 + 1]).toBeCloseTo(1, 6);
    }
  });

  it('restores into the past, capped at the unfaded amount', () => {
    const past = abundancesAt(model, -yearsSinceMade(model, display), display);
    // Fully restored: the pixels were dyed share 1 at making (the cap), faded by 6 Mlx h.
    for (let p = 0; p < 16 * 12; p++) expect(past[p * 2 + 1]).toBeCloseTo(1, 4);
    const halfway = abundancesAt(model, -0.5 * yearsSinceMade(model, display), display);
    // Halfway back (3 Mlx h) lies between the steps at 2 and 4 Mlx h: the straight line between them.
    expect(halfway[1]).toBeCloseTo(0.5 * (Math.exp(-K_TURQUOISE * 2e6) + Math.exp(-K_TURQUOISE * 4e6)), 4);
  });

  it('undoes two-dye fading exactly (the transition inverse), and redoes it going forward', () => {
    const d = 2.5e6;
    const green0 = [0.95, 0.9, 0.6];
    const a = new Float64Array(green0.length * 4);
    green0.forEach((g, p) => a.set(twoDyeState(g, d), p * 4));
    const cube = cubeFrom(TWO_DYE_SPECTRA, a, green0.length, 1);
    const model2 = buildSpectralModel({
      cube, endmembers: TWO_DYE_ENDMEMBERS, dyeIds: ['yellow', 'indigo'], substrateId: 'silk',
      ageing: { spectra: twoDyeSeries([0, 1e6, 2e6]) }, today: { doseLuxHours: d, unfaded: 'mockup' }, regionMask: [1, 1, 1], display,
    });
    const made = abundancesAt(model2, -d / PER_YEAR, display);
    green0.forEach((g, p) => {
      expect(made[p * 4 + 3]).toBeCloseTo(g, 4);
      expect(made[p * 4 + 1]).toBeCloseTo(0, 4);
      expect(made[p * 4 + 2]).toBeCloseTo(0, 4);
    });
    // 0.5 Mlx h later, every state follows the independent-survival formula.
    const later = abundancesAt(model2, 0.5e6 / PER_YEAR, display);
    green0.forEach((g, p) => {
      const expected = twoDyeState(g, 3e6);
      for (let j = 0; j < 4; j++) expect(later[p * 4 + j]).toBeCloseTo(expected[j], 4);
    });
  });
});
