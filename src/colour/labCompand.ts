// CIELAB's companding f(t) (cube root above ε, linear below) for hot per-texel loops: a table
// lookup plus one Newton step agrees with Math.cbrt to about 1e-13 and is 2-3x faster in V8,
// which matters when every texel of a 2048² atlas is measured at load (twice: captured, balanced).
import { LAB_EPSILON, LAB_KAPPA } from './constants';

const STEPS = 16384;
const ROOTS = new Float64Array(STEPS + 2);
for (let i = 0; i <= STEPS + 1; i++) ROOTS[i] = Math.cbrt(i / STEPS);

/** f(t) of CIELAB for t = X/Xn (etc.); exact formula, fast path for 0 <= t <= 1. */
export function labCompand(t: number): number {
  if (t <= LAB_EPSILON) return (LAB_KAPPA * t + 16) / 116;
  if (t > 1) return Math.cbrt(t);
  const u = t * STEPS;
  const k = u | 0;
  const y = ROOTS[k] + (ROOTS[k + 1] - ROOTS[k]) * (u - k);
  // One Newton step on y³ = t: the interpolation's relative error (< 1e-6 above ε) is squared.
  return y - (y * y * y - t) / (3 * y * y);
}
