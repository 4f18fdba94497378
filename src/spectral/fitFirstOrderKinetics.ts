// Fits first-order fading a(D) = a0 exp(-k D) of a dye abundance against light dose D (lx h),
// the model that extends a mockup's ageing curve past its last measured step. Least squares on
// a itself (not on log a, which overweights the faded, noisiest points): a weighted log-linear
// fit gives the start, Gauss-Newton with step halving refines it.

export interface FirstOrderFit {
  /** Rate constant per lux-hour. */
  k: number;
  /** Abundance at zero dose. */
  a0: number;
  /** sqrt(mean of squared residuals). */
  residualRms: number;
  /** abundances[i] - a0 exp(-k doses[i]). */
  residuals: Float64Array;
}

function sumSquares(doses: ArrayLike<number>, values: ArrayLike<number>, a0: number, rate: number): number {
  let s = 0;
  for (let i = 0; i < doses.length; i++) {
    const r = values[i] - a0 * Math.exp(-rate * doses[i]);
    s += r * r;
  }
  return s;
}

export function fitFirstOrderKinetics(doses: ArrayLike<number>, abundances: ArrayLike<number>): FirstOrderFit {
  const n = doses.length;
  if (abundances.length !== n) throw new Error(`${n} doses but ${abundances.length} abundances`);
  if (n < 2) throw new Error('a first-order fit needs at least two points');
  let maxDose = 0;
  for (let i = 0; i < n; i++) {
    if (!Number.isFinite(doses[i]) || doses[i] < 0) throw new Error(`dose ${i} (${doses[i]}) must be finite and >= 0`);
    if (!Number.isFinite(abundances[i])) throw new Error(`abundance ${i} is not finite`);
    maxDose = Math.max(maxDose, doses[i]);
  }
  if (!(maxDose > 0)) throw new Error('a first-order fit needs at least one dose above zero');

  // Work in D / maxDose so both parameters are of order one.
  const x = Float64Array.from(doses, (d) => d / maxDose);

  // Start: log a = log a0 - k x, weighted by a^2 (var(log a) ~ var(a) / a^2).
  let sw = 0;
  let swx = 0;
  let swy = 0;
  let swxx = 0;
  let swxy = 0;
  for (let i = 0; i < n; i++) {
    const a = abundances[i];
    if (!(a > 0)) continue;
    const w = a * a;
    const ly = Math.log(a);
    sw += w;
    swx += w * x[i];
    swy += w * ly;
    swxx += w * x[i] * x[i];
    swxy += w * x[i] * ly;
  }
  const det = sw * swxx - swx * swx;
  let rate = det > 0 ? -(sw * swxy - swx * swy) / det : 0;
  let a0 = det > 0 ? Math.exp((swy + rate * swx) / sw) : Math.max(...Array.from(abundances));
  if (!Number.isFinite(rate) || !Number.isFinite(a0)) {
    rate = 0;
    a0 = Array.from(abundances).reduce((s, v) => s + v, 0) / n;
  }

  let current = sumSquares(x, abundances, a0, rate);
  for (let iteration = 0; iteration < 100; iteration++) {
    // J columns: d model / d a0 = e, d model / d rate = -a0 x e.
    let jaa = 0;
    let jak = 0;
    let jkk = 0;
    let ga = 0;
    let gk = 0;
    for (let i = 0; i < n; i++) {
      const e = Math.exp(-rate * x[i]);
      const r = abundances[i] - a0 * e;
      const da = e;
      const dk = -a0 * x[i] * e;
      jaa += da * da;
      jak += da * dk;
      jkk += dk * dk;
      ga += da * r;
      gk += dk * r;
    }
    const d = jaa * jkk - jak * jak;
    if (!(d > 0)) break;
    const stepA = (jkk * ga - jak * gk) / d;
    const stepK = (jaa * gk - jak * ga) / d;
    let factor = 1;
    let improved = false;
    for (let halving = 0; halving < 30; halving++) {
      const trial = sumSquares(x, abundances, a0 + factor * stepA, rate + factor * stepK);
      if (trial <= current) {
        a0 += factor * stepA;
        rate += factor * stepK;
        improved = current - trial > 1e-15 * current;
        current = trial;
        break;
      }
      factor /= 2;
    }
    if (!improved || (Math.abs(stepA) <= 1e-14 * Math.abs(a0) && Math.abs(stepK) <= 1e-14 * (Math.abs(rate) + 1e-12))) break;
  }

  const k = rate / maxDose;
  const residuals = new Float64Array(n);
  let ss = 0;
  for (let i = 0; i < n; i++) {
    residuals[i] = abundances[i] - a0 * Math.exp(-k * doses[i]);
    ss += residuals[i] * residuals[i];
  }
  return { k, a0, residualRms: Math.sqrt(ss / n), residuals };
}

/** The fitted abundance at a dose, for extrapolating past the last measured step. */
export function firstOrderAbundance(fit: Pick<FirstOrderFit, 'k' | 'a0'>, doseLuxHours: number): number {
  return fit.a0 * Math.exp(-fit.k * doseLuxHours);
}
