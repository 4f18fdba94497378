// Kinetics of one dye's amount (a concentration from K/S unmixing of aged mockups, relative or
// absolute) against dose: fitFadingSeries on a one-value series in the 'linear' space, anchored at
// zero so first-order and stretched fits fade to no dye. The scalar face the timeline needs in place
// of fitFirstOrderKinetics.
import { fitFadingSeries, type FadingCandidate } from './fitFadingSeries';
import type { KineticsName } from './kineticFamilies';

export interface DyeAmountFit {
  model: { kinetics: KineticsName };
  parameters: Record<string, number>;
  residualRms: number;
  candidates: FadingCandidate[];
  maxFittedDose: number;
  /** Fitted amount at a dose. */
  predict(dose: number): number;
  /** Percentile band of the amount at a dose (seeded residual bootstrap). */
  band(dose: number, level?: number): { lower: number; upper: number };
  /** The bootstrap replicates' amounts at a dose (the same replicates at every dose, in one order). */
  samples(dose: number): Float64Array;
  /** The dose at which the fitted amount falls to a given fraction of its value at dose 0. */
  doseAtFraction(fraction: number): number;
}

export function fitDyeAmounts(
  doses: ArrayLike<number>,
  amounts: ArrayLike<number>,
  options: { kinetics?: 'auto' | KineticsName; bootstrapReplicates?: number; seed?: number } = {},
): DyeAmountFit {
  if (doses.length !== amounts.length) throw new RangeError(`${doses.length} doses but ${amounts.length} amounts`);
  const fit = fitFadingSeries(
    { wavelengthsNm: [0], doses, spectra: Array.from(amounts, (a) => [a]) },
    { space: 'linear', substrate: [0], kinetics: options.kinetics, bootstrapReplicates: options.bootstrapReplicates, seed: options.seed },
  );
  const start = fit.predict(0)[0];
  return {
    model: { kinetics: fit.model.kinetics },
    parameters: fit.parameters,
    residualRms: fit.residualRms,
    candidates: fit.candidates,
    maxFittedDose: fit.maxFittedDose,
    predict: (dose) => fit.predict(dose)[0],
    band: (dose, level) => {
      const { lower, upper } = fit.band(dose, level);
      return { lower: lower[0], upper: upper[0] };
    },
    samples: (dose) => Float64Array.from(fit.samples(dose), (s) => s[0]),
    doseAtFraction: (fraction) => {
      if (!(fraction > 0 && fraction <= 1)) throw new RangeError(`doseAtFraction: fraction (${fraction}) must be within (0, 1]`);
      if (fit.model.kinetics === 'power') {
        // Not anchored: the amount is u + v phi; solve u + v phi = fraction u for phi.
        const v = fit.predict(fit.maxFittedDose)[0] - start;
        const phiAtMax = fit.changeFraction(fit.maxFittedDose);
        const slope = v / phiAtMax;
        return slope < 0 ? fit.doseAtChange(((fraction - 1) * start) / slope) : Infinity;
      }
      return fit.doseAtChange(1 - fraction);
    },
  };
}
