// Today's dose from several dyes (estimateTodayDose): each dye's amount today is read on its own
// curve; with inverse-variance weighting the doses combine by the inverse of their variances, and
// where they disagree by more than DYE_DISAGREEMENT_FACTOR (one curve does not describe the object)
// the dye that pins the dose best is used alone. Curves here are exact first-order ones written in
// the test, so every expected dose is computed independently of the estimator.
import { describe, expect, it } from 'vitest';
import { buildDyeFadingCurve, DYE_DISAGREEMENT_FACTOR, estimateTodayDose } from '../../../src/spectral/timeline';

const DOSES = [0, 0.5e6, 1e6, 1.5e6, 2e6];
const curveOf = (id: string, k: number) => buildDyeFadingCurve(id, DOSES, DOSES.map((d) => Math.exp(-k * d)), { kinetics: 'first-order' });

/** A region of `n` pixels: the first 10 % at the given survivals (so the 5th percentile), the rest unfaded (so the 99th is 1). */
function region(survivals: number[], n = 200) {
  const amounts = new Float32Array(n * survivals.length);
  for (let p = 0; p < n; p++) survivals.forEach((s, d) => (amounts[p * survivals.length + d] = p < 0.1 * n ? s : 1));
  return { regionDyeAmounts: amounts, regionPixels: Int32Array.from({ length: n }, (_, p) => p) };
}

describe('today\'s dose from several dyes', () => {
  const fast = curveOf('fast', 1e-6);
  const slow = curveOf('slow', 2e-7);

  it('combines agreeing dyes by the inverse of their variances (the weighted mean)', () => {
    const dose = 1.5e6; // a measured step: between steps the curve interpolates the measured survivals
    const model = { dyeIds: ['fast', 'slow'], dyes: [fast, slow], ...region([Math.exp(-1e-6 * dose), Math.exp(-2e-7 * dose)]) };
    const r = estimateTodayDose(model, { weighting: 'inverse-variance' });
    expect(r.combination).toEqual({ kind: 'weighted' });
    for (const d of r.perDye) expect(d.doseLuxHours / dose).toBeCloseTo(1, 2);
    expect(r.doseLuxHours / dose).toBeCloseTo(1, 2);
  });

  it('uses the best-pinned dye alone where the dyes disagree by more than the factor, and says so', () => {
    // The slow dye reads four times the fast one's dose (as the rich kimono's yellow, slowed by its product, does).
    const model = { dyeIds: ['fast', 'slow'], dyes: [fast, slow], ...region([Math.exp(-1e-6 * 1e6), Math.exp(-2e-7 * 4e6)]) };
    const r = estimateTodayDose(model, { weighting: 'inverse-variance' });
    const [f, s] = r.perDye;
    expect(f.doseLuxHours / 1e6).toBeCloseTo(1, 2);
    expect(s.doseLuxHours / 4e6).toBeCloseTo(1, 2);
    expect(s.doseLuxHours).toBeGreaterThan(DYE_DISAGREEMENT_FACTOR * f.doseLuxHours);
    // The fast dye's curve is the steeper where it sits: it pins the dose.
    expect(f.weight).toBeGreaterThan(s.weight);
    expect(r.combination?.kind).toBe('most-pinned');
    expect(r.doseLuxHours).toBe(f.doseLuxHours);
    const weighted = (f.weight * f.doseLuxHours + s.weight * s.doseLuxHours) / (f.weight + s.weight);
    expect(r.combination).toEqual({ kind: 'most-pinned', dyeId: 'fast', weightedLuxHours: weighted });
    expect(weighted).toBeGreaterThan(1.05 * f.doseLuxHours);
  });

  it('keeps the weighted mean with the other weightings, disagreement or not', () => {
    const model = { dyeIds: ['fast', 'slow'], dyes: [fast, slow], ...region([Math.exp(-1e-6 * 1e6), Math.exp(-2e-7 * 4e6)]) };
    for (const weighting of ['amount-rate', 'amount'] as const) {
      const r = estimateTodayDose(model, { weighting });
      expect(r.combination).toEqual({ kind: 'weighted' });
      expect(r.doseLuxHours).toBeGreaterThan(1.05e6);
    }
  });
});
