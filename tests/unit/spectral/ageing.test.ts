import { describe, expect, it } from 'vitest';
import {
  doseFromDisplay,
  equivalentDose,
  fitFirstOrderKinetics,
  interpolateSpectraByDose,
  seededRandom,
  yearsFromDose,
} from '../../../src/spectral';

describe('interpolateSpectraByDose', () => {
  const steps = [
    { doseLuxHours: 0, values: Float64Array.of(0.1, 0.7, 0.3) },
    { doseLuxHours: 1.3e6, values: Float64Array.of(0.15, 0.6, 0.31) },
    { doseLuxHours: 1.295e7, values: Float64Array.of(0.3, 0.45, 0.33) },
  ];

  it('is exact at every measured step', () => {
    for (const step of steps) expect(interpolateSpectraByDose(steps, step.doseLuxHours)).toEqual(step.values);
  });

  it('is linear between steps', () => {
    const mid = (1.3e6 + 1.295e7) / 2;
    const out = interpolateSpectraByDose(steps, mid);
    expect(out[0]).toBeCloseTo(0.225, 12);
    expect(out[1]).toBeCloseTo(0.525, 12);
    const quarter = interpolateSpectraByDose(steps, 1.3e6 / 4);
    expect(quarter[1]).toBeCloseTo(0.7 - 0.1 / 4, 12);
  });

  it('refuses doses outside the measured range and unordered steps', () => {
    expect(() => interpolateSpectraByDose(steps, 2e7)).toThrow(/outside the measured steps/);
    expect(() => interpolateSpectraByDose(steps, -1)).toThrow(/outside/);
    expect(() => interpolateSpectraByDose([steps[1], steps[0]], 1)).toThrow(/increasing doses/);
    expect(() => interpolateSpectraByDose([steps[0], { doseLuxHours: 5, values: Float64Array.of(1) }], 1)).toThrow(/1 values/);
  });
});

describe('fitFirstOrderKinetics', () => {
  it('recovers known rate constants from exact series', () => {
    for (const [k, a0] of [[5e-8, 0.8], [2.3e-6, 0.35], [1e-9, 1]]) {
      const doses = [0, 1e5, 3e5, 1e6, 2e6, 5e6];
      const abundances = doses.map((d) => a0 * Math.exp(-k * d));
      const fit = fitFirstOrderKinetics(doses, abundances);
      expect(fit.k / k).toBeCloseTo(1, 8);
      expect(fit.a0).toBeCloseTo(a0, 9);
      expect(fit.residualRms).toBeLessThan(1e-10);
    }
  });

  it('is the least-squares fit on noisy data: no nearby (a0, k) does better', () => {
    const random = seededRandom(12);
    const k = 4e-7;
    const doses = Array.from({ length: 15 }, (_, i) => i * 4e5);
    const abundances = doses.map((d) => 0.6 * Math.exp(-k * d) + 0.01 * (random() - 0.5));
    const fit = fitFirstOrderKinetics(doses, abundances);
    expect(fit.k / k).toBeCloseTo(1, 1);
    const ss = (a0: number, rate: number) => doses.reduce((s, d, i) => s + (abundances[i] - a0 * Math.exp(-rate * d)) ** 2, 0);
    const best = ss(fit.a0, fit.k);
    for (const da of [-1e-4, 0, 1e-4]) {
      for (const dk of [-1e-3, 0, 1e-3]) {
        if (da === 0 && dk === 0) continue;
        expect(ss(fit.a0 + da, fit.k * (1 + dk))).toBeGreaterThan(best);
      }
    }
    expect(fit.residuals.length).toBe(15);
    expect(fit.residualRms).toBeCloseTo(Math.sqrt(best / 15), 12);
    fit.residuals.forEach((r, i) => expect(r).toBeCloseTo(abundances[i] - fit.a0 * Math.exp(-fit.k * doses[i]), 14));
  });

  it('refuses too few points and bad doses', () => {
    expect(() => fitFirstOrderKinetics([0], [1])).toThrow(/at least two/);
    expect(() => fitFirstOrderKinetics([0, 0], [1, 1])).toThrow(/above zero/);
    expect(() => fitFirstOrderKinetics([0, -1], [1, 1])).toThrow(/>= 0/);
    expect(() => fitFirstOrderKinetics([0, 1], [1])).toThrow(/2 doses but 1 abundances/);
  });
});

describe('light dose on display', () => {
  const display = { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 };

  it('computes dose by reciprocity and inverts it', () => {
    expect(doseFromDisplay(display, 1)).toBe(120000);
    expect(doseFromDisplay(display, 2.5)).toBe(300000);
    for (const years of [0, 0.25, 1, 7.3, 150]) expect(yearsFromDose(display, doseFromDisplay(display, years))).toBeCloseTo(years, 12);
    expect(() => yearsFromDose({ ...display, illuminanceLux: 0 }, 1)).toThrow(/no light dose/);
    expect(() => doseFromDisplay({ ...display, hoursPerDay: 25 }, 1)).toThrow(/exceeds 24/);
  });

  it('gives the dose of an accelerated-ageing step from illuminance or a stated equivalence', () => {
    expect(equivalentDose({ illuminanceLux: 50000, hours: 259 })).toBe(12950000);
    expect(equivalentDose({ illuminanceLux: 50000 }, 100)).toBe(5000000);
    // "259 h = 2.5 years" at 50 lx, 8 h/day, 300 days/year = 300,000 lx h; half the hours, half the dose
    expect(equivalentDose({ hours: 259, displayYears: 2.5, display })).toBeCloseTo(300000, 6);
    expect(equivalentDose({ hours: 259, displayYears: 2.5, display }, 129.5)).toBeCloseTo(150000, 6);
    expect(equivalentDose({ hours: 259, displayYears: 2.5 }, display)).toBeCloseTo(300000, 6);
    expect(equivalentDose({ hours: 259, displayYears: 2.5 }, 518, display)).toBeCloseTo(600000, 6);
    expect(() => equivalentDose({ illuminanceLux: 50000 })).toThrow(/ageing hours/);
    expect(() => equivalentDose({ hours: 259, displayYears: 2.5 })).toThrow(/display conditions/);
  });
});
