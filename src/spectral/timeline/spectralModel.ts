// The spectral fading model of one object's HSI detail: endmembers on the cube's bands, today's
// per-pixel abundances (FCLS), each fugitive dye's fading curve from the mockup's ageing series,
// the unfaded dye amounts and the object's equivalent dose today. Everything the timeline needs per
// call is precomputed here, so moving in time or changing the light costs one pass over the pixels.
import { DEFAULT_DISPLAY, type DisplayConditions } from '../displayDose';
import type { HyperCube } from '../hyperCube';
import { resampleSpectrum } from '../resampleSpectrum';
import { unmix, type UnmixMethod } from '../unmix';
import { buildDyeFadingCurve, type DyeFadingCurve } from './dyeFadingCurve';
import { dyeAmounts } from './dyeAmounts';
import { findExtraEndmembers, prepareEndmembers, type Endmember } from './endmemberSet';
import { estimateTodayDose } from './estimateTodayDose';
import { computePixelDoses } from './pixelDoses';
import { buildStateTransitions } from './stateTransition';
import type { AgeingSpectrumStep, BuildSpectralModelInput, MadeFrom, SpectralModel, UnmixedAgeingStep } from './modelTypes';

export type { AgeingEvidence, AgeingSpectrumStep, BuildSpectralModelInput, DyeAmountSeries, MadeFrom, SpectralModel, UnmixedAgeingStep } from './modelTypes';
export { dyeAmounts } from './dyeAmounts';
export { DEFAULT_DISPLAY } from '../displayDose';








function unmixAgeingSpectra(cube: HyperCube, endmembers: readonly Endmember[], steps: readonly AgeingSpectrumStep[], method: UnmixMethod): UnmixedAgeingStep[] {
  if (steps.length < 2) throw new Error(`the ageing series needs at least two measured steps, got ${steps.length}`);
  const bands = cube.bands;
  const data = new Float32Array(steps.length * bands);
  steps.forEach((step, i) => {
    let resampled: Float64Array;
    try {
      resampled = resampleSpectrumOnto(step, cube.wavelengths);
    } catch (error) {
      const Kind = error instanceof RangeError ? RangeError : Error;
      throw new Kind(`ageing step at ${step.doseLuxHours} lx h: ${(error as Error).message}`, { cause: error });
    }
    data.set(resampled, i * bands);
  });
  const seriesCube: HyperCube = { width: steps.length, height: 1, bands, wavelengths: cube.wavelengths, data };
  const k = endmembers.length;
  const result = unmix(seriesCube, endmembers.map((e) => e.values), { method });
  return steps.map((step, i) => ({
    doseLuxHours: step.doseLuxHours,
    abundances: Float64Array.from(result.abundances.subarray(i * k, i * k + k)),
    rmse: result.rmse[i],
  }));
}

function resampleSpectrumOnto(step: AgeingSpectrumStep, wavelengths: Float64Array): Float64Array {
  return resampleSpectrum(step.wavelengthsNm, step.values, wavelengths);
}

export function buildSpectralModel(input: BuildSpectralModelInput): SpectralModel {
  const { cube, dyeIds, substrateId } = input;
  const method = input.unmixMethod ?? 'fcls';
  if (dyeIds.length === 0) throw new Error('the spectral model needs at least one fugitive dye');
  if (dyeIds.length > 8) throw new Error(`at most 8 fugitive dyes per region, got ${dyeIds.length}`);
  if (new Set(dyeIds).size !== dyeIds.length) throw new Error(`dye ids repeat: ${dyeIds.join(', ')}`);
  const pixels = cube.width * cube.height;
  if (cube.data.length !== pixels * cube.bands) {
    throw new Error(`cube data has ${cube.data.length} samples, expected ${cube.width} x ${cube.height} x ${cube.bands}`);
  }

  const given = prepareEndmembers(cube, input.endmembers, dyeIds, substrateId);
  const endmembers = [...given, ...findExtraEndmembers(cube, given, input.extraEndmembers ?? 0, input.vcaSeed)];
  const k = endmembers.length;
  const substrateIndex = endmembers.findIndex((e) => e.id === substrateId);
  const dyeCount = dyeIds.length;

  // Dye kinetics from the mockup's series.
  let ageingSteps: UnmixedAgeingStep[] = [];
  let dyes: DyeFadingCurve[];
  if ('spectra' in input.ageing) {
    ageingSteps = unmixAgeingSpectra(cube, endmembers, input.ageing.spectra, method);
    const amounts = ageingSteps.map((s) => dyeAmounts(endmembers, dyeCount, s.abundances, 0, new Float64Array(dyeCount)));
    dyes = dyeIds.map((id, d) => buildDyeFadingCurve(id, ageingSteps.map((s) => s.doseLuxHours), amounts.map((a) => a[d]), { kinetics: input.kinetics }));
  } else {
    const series = input.ageing.dyeAmounts;
    dyes = dyeIds.map((id) => {
      const s = series.find((x) => x.dyeId === id);
      if (!s) throw new Error(`no ageing series for the dye ${JSON.stringify(id)}`);
      return buildDyeFadingCurve(id, s.doseLuxHours, s.amounts, { kinetics: input.kinetics });
    });
  }

  const { abundances: abundancesToday, rmse: rmseToday } = unmix(cube, endmembers.map((e) => e.values), { method });

  // The fugitive region of the detail.
  const regionMask = new Uint8Array(pixels);
  if (input.regionMask) {
    if (input.regionMask.length !== pixels) throw new Error(`regionMask has ${input.regionMask.length} entries for ${pixels} pixels`);
    for (let p = 0; p < pixels; p++) regionMask[p] = input.regionMask[p] ? 1 : 0;
  } else {
    const minDye = input.minDyeShare ?? 0.25;
    const maxOther = input.maxOtherShare ?? 0.1;
    for (let p = 0; p < pixels; p++) {
      let dyed = 0;
      let other = 0;
      for (let j = 0; j < k; j++) {
        const v = abundancesToday[p * k + j];
        if (endmembers[j].dyeMask !== 0) dyed += v;
        else if (j !== substrateIndex) other += v;
      }
      regionMask[p] = dyed >= minDye && other <= maxOther ? 1 : 0;
    }
  }
  let regionCount = 0;
  for (let p = 0; p < pixels; p++) regionCount += regionMask[p];
  if (regionCount === 0) throw new Error('no pixel of the detail belongs to the fugitive region (no dyed pixels); check the endmembers or give a regionMask');
  const regionPixels = new Int32Array(regionCount);
  const regionAbundances = new Float32Array(regionCount * k);
  for (let p = 0, n = 0; p < pixels; p++) {
    if (!regionMask[p]) continue;
    regionPixels[n] = p;
    regionAbundances.set(abundancesToday.subarray(p * k, p * k + k), n * k);
    n++;
  }

  // The model without today's placement, which is estimated from it; then the whole model at once.
  const core = {
    width: cube.width,
    height: cube.height,
    bands: cube.bands,
    wavelengthsNm: Float64Array.from(cube.wavelengths),
    endmembers,
    k,
    substrateIndex,
    dyeIds: [...dyeIds],
    dyes,
    ageingSteps,
    abundancesToday,
    rmseToday,
    regionMask,
    regionPixels,
    regionAbundances,
    maxMeasuredDoseLuxHours: Math.min(...dyes.map((c) => c.maxMeasuredDoseLuxHours)),
    display: { ...(input.display ?? DEFAULT_DISPLAY) },
    transitions: buildStateTransitions(endmembers, dyeIds, substrateIndex),
    lightCache: new Map(),
    lightCacheBySpd: new WeakMap(),
  };
  const today = estimateTodayDose(core, input.today);
  const madeFrom: MadeFrom = today.unfaded === 'mockup'
    ? { kind: 'kinetics' }
    : input.protectedEvidence
      ? { kind: 'protected', evidence: input.protectedEvidence }
      : { kind: 'detail-percentile' };
  const placed = { ...core, today, madeFrom, todayDoseLuxHours: today.doseLuxHours, unfadedAmounts: Float64Array.from(today.perDye, (d) => d.unfadedAmount) };
  return { ...placed, pixelDoses: computePixelDoses(placed) };
}

/** The same model with today placed at another dose (e.g. a curator's own estimate); caches are fresh. */
export function withTodayDose(model: SpectralModel, doseLuxHours: number): SpectralModel {
  if (!(Number.isFinite(doseLuxHours) && doseLuxHours >= 0)) throw new RangeError(`today's dose must be finite and >= 0, got ${doseLuxHours}`);
  const moved = {
    ...model,
    today: { ...model.today, doseLuxHours, source: 'given' as const },
    todayDoseLuxHours: doseLuxHours,
    lightCache: new Map<string, unknown>(),
    lightCacheBySpd: new WeakMap<object, unknown>(),
  };
  return { ...moved, pixelDoses: computePixelDoses(moved) };
}
