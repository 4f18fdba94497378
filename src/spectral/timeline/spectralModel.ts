// The spectral fading model of one object's HSI detail: endmembers on the cube's bands, today's
// per-pixel abundances (FCLS) and, where dyes mix inside the fibre (Kubelka-Munk, chosen by which
// reproduces the ageing series better: ksDetail.ts), every pixel's dye concentrations and shade;
// each fugitive dye's fading curve from the mockup's ageing series, the unfaded dye amounts and the
// object's equivalent dose today. Everything the timeline needs per call is precomputed here, so
// moving in time or changing the light costs one pass over the pixels.
import { DEFAULT_DISPLAY, type DisplayConditions } from '../displayDose';
import type { HyperCube } from '../hyperCube';
import { resampleSpectrum } from '../resampleSpectrum';
import { unmix, type UnmixMethod } from '../unmix';
import { buildDyeFadingCurve, type DyeFadingCurve } from './dyeFadingCurve';
import { dyeAmounts } from './dyeAmounts';
import { findExtraEndmembers, prepareEndmembers, type Endmember } from './endmemberSet';
import { arealSeriesChangeRmse, buildKsDetail, givenKsComposition, withSeriesProduct, type Mixing } from './ksDetail';
import { estimateTodayDose } from './estimateTodayDose';
import { computePixelDoses } from './pixelDoses';
import { buildStateTransitions } from './stateTransition';
import type { AgeingSpectrumStep, BuildSpectralModelInput, MadeFrom, MixingChoice, SpectralModel, SubstrateYellowing, UnmixedAgeingStep } from './modelTypes';

export type { AgeingEvidence, AgeingSpectrumStep, BuildSpectralModelInput, DyeAmountSeries, MadeFrom, MixingChoice, SpectralModel, SubstrateYellowing, SubstrateYellowingInput, UnmixedAgeingStep } from './modelTypes';
export { dyeAmounts } from './dyeAmounts';
export { DEFAULT_DISPLAY } from '../displayDose';

/** In K/S a region pixel holds at least this share of the region's median fugitive dye. */
const MIN_DYE_OF_MEDIAN = 0.25;

function dyeSum(amounts: Float32Array, p: number, dyeCount: number): number {
  let s = 0;
  for (let d = 0; d < dyeCount; d++) s += amounts[p * dyeCount + d];
  return s;
}

/** The ageing steps' spectra on the cube's bands. */
function seriesOnBands(cube: HyperCube, steps: readonly AgeingSpectrumStep[]): Float64Array[] {
  if (steps.length < 2) throw new Error(`the ageing series needs at least two measured steps, got ${steps.length}`);
  return steps.map((step) => {
    try {
      return resampleSpectrumOnto(step, cube.wavelengths);
    } catch (error) {
      const Kind = error instanceof RangeError ? RangeError : Error;
      throw new Kind(`ageing step at ${step.doseLuxHours} lx h: ${(error as Error).message}`, { cause: error });
    }
  });
}

function unmixAgeingSpectra(cube: HyperCube, endmembers: readonly Endmember[], steps: readonly AgeingSpectrumStep[], spectra: readonly Float64Array[], method: UnmixMethod): UnmixedAgeingStep[] {
  const bands = cube.bands;
  const data = new Float32Array(steps.length * bands);
  spectra.forEach((v, i) => data.set(v, i * bands));
  const seriesCube: HyperCube = { width: steps.length, height: 1, bands, wavelengths: cube.wavelengths, data };
  const k = endmembers.length;
  const result = unmix(seriesCube, endmembers.map((e) => e.values), { method });
  return steps.map((step, i) => ({
    doseLuxHours: step.doseLuxHours,
    abundances: Float64Array.from(result.abundances.subarray(i * k, i * k + k)),
    rmse: result.rmse[i],
  }));
}

/** The yellowing input on the cube's bands, checked. */
function yellowingOnBands(cube: HyperCube, input: NonNullable<BuildSpectralModelInput['substrateYellowing']>, applied: boolean): SubstrateYellowing {
  if (!(Number.isFinite(input.ageYears) && input.ageYears >= 0)) throw new RangeError(`substrateYellowing.ageYears must be a finite number >= 0, got ${input.ageYears}`);
  let ksPerYear: Float64Array;
  try {
    ksPerYear = resampleSpectrum(input.wavelengthsNm, input.ksPerYear, cube.wavelengths);
  } catch (error) {
    throw new RangeError(`substrateYellowing.ksPerYear: ${(error as Error).message}`, { cause: error });
  }
  ksPerYear.forEach((v, b) => {
    if (!(Number.isFinite(v) && v >= 0)) throw new RangeError(`substrateYellowing.ksPerYear at ${cube.wavelengths[b]} nm is ${v}: K/S added per year must be finite and >= 0`);
  });
  return { ksPerYear, ageYearsToday: input.ageYears, applied, source: input.source };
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

  // Dye kinetics from the mockup's series, in the mixing that reproduces it better.
  const requested = input.mixing ?? 'auto';
  if (requested !== 'auto' && requested !== 'areal' && requested !== 'ks') throw new Error(`mixing must be 'auto', 'areal' or 'ks', got ${JSON.stringify(requested)}`);
  const saunderson = input.saunderson;
  const givenKs = requested === 'areal' ? null : givenKsComposition(endmembers, substrateIndex, dyeIds, saunderson);
  let composition = givenKs && !('reason' in givenKs) ? givenKs : null;
  const ksUnavailable = givenKs && 'reason' in givenKs ? givenKs.reason : undefined;
  if (requested === 'ks' && !composition) throw new Error(`mixing 'ks': ${ksUnavailable}`);
  let ageingSteps: UnmixedAgeingStep[] = [];
  let dyes: DyeFadingCurve[];
  let mixingChoice: MixingChoice;
  const mean = (v: readonly number[]): number => v.reduce((a, b) => a + b, 0) / v.length;
  if ('spectra' in input.ageing) {
    const spectra = seriesOnBands(cube, input.ageing.spectra);
    const doses = input.ageing.spectra.map((s) => s.doseLuxHours);
    ageingSteps = unmixAgeingSpectra(cube, endmembers, input.ageing.spectra, spectra, method);
    const first = doses.reduce((best, d, i) => (d < doses[best] ? i : best), 0);
    const stepAbundances = new Float64Array(ageingSteps.length * k);
    ageingSteps.forEach((st, i) => stepAbundances.set(st.abundances, i * k));
    const arealSeriesRmse = mean(arealSeriesChangeRmse(spectra, stepAbundances, endmembers.map((e) => e.values), first));
    const ksSeries = composition ? withSeriesProduct(composition, spectra, first, endmembers[substrateIndex].values, saunderson) : null;
    if (ksSeries) composition = ksSeries.composition;
    const ksSeriesRmse = ksSeries ? mean(ksSeries.rmse) : null;
    const mixing: Mixing = requested !== 'auto' ? requested : ksSeriesRmse !== null && ksSeriesRmse < arealSeriesRmse ? 'ks' : 'areal';
    mixingChoice = { mixing, requested, arealSeriesRmse, ksSeriesRmse, ksUnavailable };
    if (mixing === 'ks') {
      dyes = dyeIds.map((id, d) => buildDyeFadingCurve(id, doses, ksSeries!.amounts.map((a) => a[composition!.fugitiveBasis[d]]), { kinetics: input.kinetics }));
    } else {
      const amounts = ageingSteps.map((s) => dyeAmounts(endmembers, dyeCount, s.abundances, 0, new Float64Array(dyeCount)));
      dyes = dyeIds.map((id, d) => buildDyeFadingCurve(id, doses, amounts.map((a) => a[d]), { kinetics: input.kinetics }));
    }
  } else {
    const series = input.ageing.dyeAmounts;
    // Amounts measured elsewhere carry no spectra to judge the mixing by: areal unless asked.
    mixingChoice = { mixing: requested === 'ks' ? 'ks' : 'areal', requested, arealSeriesRmse: null, ksSeriesRmse: null, ksUnavailable };
    dyes = dyeIds.map((id) => {
      const s = series.find((x) => x.dyeId === id);
      if (!s) throw new Error(`no ageing series for the dye ${JSON.stringify(id)}`);
      return buildDyeFadingCurve(id, s.doseLuxHours, s.amounts, { kinetics: input.kinetics });
    });
  }
  const mixing = mixingChoice.mixing;

  const { abundances: abundancesToday, rmse: rmseToday } = unmix(cube, endmembers.map((e) => e.values), { method });
  const yellowing = input.substrateYellowing ? yellowingOnBands(cube, input.substrateYellowing, mixing === 'ks') : null;
  const ks = mixing === 'ks'
    ? buildKsDetail(cube, composition!, endmembers[substrateIndex].values, saunderson, yellowing ? { ksPerYear: yellowing.ksPerYear, ageYears: yellowing.ageYearsToday } : undefined)
    : null;
  const pixelDyeAmounts = new Float32Array(pixels * dyeCount);
  if (ks) {
    const basis = ks.composition.unitKs.length;
    for (let p = 0; p < pixels; p++) for (let d = 0; d < dyeCount; d++) pixelDyeAmounts[p * dyeCount + d] = ks.concentrations[p * basis + composition!.fugitiveBasis[d]];
  } else {
    const scratch = new Float64Array(dyeCount);
    for (let p = 0; p < pixels; p++) pixelDyeAmounts.set(dyeAmounts(endmembers, dyeCount, abundancesToday, p * k, scratch), p * dyeCount);
  }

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
  if (ks && !input.regionMask) {
    // In K/S the region comes from the concentrations, not from areas of fibre states: the pixels
    // holding at least a quarter of the median fugitive dye (not undyed fibre at a resist edge) and
    // less of the dyes that do not fade than a quarter of that (not a print or an emblem).
    const basis = ks.composition.unitKs.length;
    const fugitive = new Set(ks.composition.fugitiveBasis);
    const other = (p: number): number => {
      let o = 0;
      for (let i = 0; i < basis; i++) if (!fugitive.has(i) && i !== ks.composition.product?.basisIndex && i !== ks.composition.yellowing?.basisIndex) o += ks.concentrations[p * basis + i];
      return o;
    };
    const sums: number[] = [];
    for (let p = 0; p < pixels; p++) {
      const v = dyeSum(pixelDyeAmounts, p, dyeCount);
      if (v > 0) sums.push(v);
    }
    sums.sort((a, b) => a - b);
    const median = sums.length ? sums[sums.length >> 1] : 0;
    for (let p = 0; p < pixels; p++) {
      const v = dyeSum(pixelDyeAmounts, p, dyeCount);
      regionMask[p] = v > 0 && v >= MIN_DYE_OF_MEDIAN * median && other(p) <= MIN_DYE_OF_MEDIAN * v ? 1 : 0;
    }
  }
  let regionCount = 0;
  for (let p = 0; p < pixels; p++) regionCount += regionMask[p];
  if (regionCount === 0) throw new Error('no pixel of the detail belongs to the fugitive region (no dyed pixels); check the endmembers or give a regionMask');
  const regionPixels = new Int32Array(regionCount);
  const regionAbundances = new Float32Array(regionCount * k);
  const regionDyeAmounts = new Float32Array(regionCount * dyeCount);
  for (let p = 0, n = 0; p < pixels; p++) {
    if (!regionMask[p]) continue;
    regionPixels[n] = p;
    regionAbundances.set(abundancesToday.subarray(p * k, p * k + k), n * k);
    regionDyeAmounts.set(pixelDyeAmounts.subarray(p * dyeCount, (p + 1) * dyeCount), n * dyeCount);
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
    mixing,
    mixingChoice,
    ks,
    pixelDyeAmounts,
    regionDyeAmounts,
    abundancesToday,
    rmseToday,
    regionMask,
    regionPixels,
    regionAbundances,
    maxMeasuredDoseLuxHours: Math.min(...dyes.map((c) => c.maxMeasuredDoseLuxHours)),
    display: { ...(input.display ?? DEFAULT_DISPLAY) },
    transitions: buildStateTransitions(endmembers, dyeIds, substrateIndex),
    yellowing,
    lightCache: new Map(),
    lightCacheBySpd: new WeakMap(),
  };
  const today = estimateTodayDose(core, mixing === 'ks' ? { weighting: 'inverse-variance', ...input.today } : input.today);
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
