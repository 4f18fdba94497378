import { describe, expect, it } from 'vitest';
import { labCompand, LAB_EPSILON, LAB_KAPPA } from '../../../src/colour';

// CIELAB's f(t) straight from its definition (CIE 15:2004), the reference for the table-driven one.
const f = (t: number): number => (t > LAB_EPSILON ? Math.cbrt(t) : (LAB_KAPPA * t + 16) / 116);

describe('labCompand', () => {
  it('equals the definition within 1e-12 over 0..1 (every table cell, its edges and between) and beyond 1', () => {
    let worst = 0;
    const n = 400_000;
    for (let i = 0; i <= n; i++) {
      const t = i / n;
      worst = Math.max(worst, Math.abs(labCompand(t) - f(t)));
    }
    for (const t of [LAB_EPSILON, LAB_EPSILON * (1 + 1e-9), 1 / 16384, 1 - 1e-12, 1, 1.0000001, 1.09, 4]) {
      worst = Math.max(worst, Math.abs(labCompand(t) - f(t)));
    }
    expect(worst).toBeLessThan(1e-12);
  });

  it('keeps the linear segment below ε and is continuous at ε', () => {
    expect(labCompand(0)).toBe(16 / 116);
    expect(labCompand(-0.01)).toBeCloseTo((LAB_KAPPA * -0.01 + 16) / 116, 15);
    expect(Math.abs(labCompand(LAB_EPSILON * (1 + 1e-12)) - labCompand(LAB_EPSILON))).toBeLessThan(1e-10);
  });
});
