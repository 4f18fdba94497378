// The spectrum of a mockup at any light dose between its measured ageing steps, by linear
// interpolation; a dose equal to a step returns that step's measurement unchanged.
// Beyond the last step the kinetic model takes over (fitFirstOrderKinetics), so this refuses.

export interface DoseStep {
  doseLuxHours: number;
  values: Float64Array;
}

export function interpolateSpectraByDose(steps: readonly DoseStep[], doseLuxHours: number): Float64Array {
  if (steps.length === 0) throw new Error('no ageing steps to interpolate');
  const n = steps[0].values.length;
  for (let i = 0; i < steps.length; i++) {
    if (!Number.isFinite(steps[i].doseLuxHours)) throw new Error(`ageing step ${i} has a non-finite dose`);
    if (steps[i].values.length !== n) {
      throw new Error(`ageing step ${i} has ${steps[i].values.length} values, step 0 has ${n}`);
    }
    if (i > 0 && !(steps[i].doseLuxHours > steps[i - 1].doseLuxHours)) {
      throw new Error(
        `ageing steps must have increasing doses: step ${i} (${steps[i].doseLuxHours} lx h) follows ${steps[i - 1].doseLuxHours} lx h`,
      );
    }
  }
  const first = steps[0].doseLuxHours;
  const last = steps[steps.length - 1].doseLuxHours;
  if (!(doseLuxHours >= first && doseLuxHours <= last)) {
    throw new RangeError(`dose ${doseLuxHours} lx h lies outside the measured steps ${first}..${last} lx h`);
  }
  let upper = 0;
  while (steps[upper].doseLuxHours < doseLuxHours) upper++;
  if (steps[upper].doseLuxHours === doseLuxHours) return Float64Array.from(steps[upper].values);
  const lo = steps[upper - 1];
  const hi = steps[upper];
  const t = (doseLuxHours - lo.doseLuxHours) / (hi.doseLuxHours - lo.doseLuxHours);
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = lo.values[i] + t * (hi.values[i] - lo.values[i]);
  return out;
}
