// The spectral fading model of one object's HSI detail: endmembers on the cube's bands, today's
// per-pixel abundances (FCLS), each fugitive dye's fading curve from the mockup's ageing series,
// the unfaded dye amounts and the object's equivalent dose today. Everything the timeline needs per
// call is precomputed here, so moving in time or changing the light costs one pass over the pixels.
import type { DisplayConditions } from '../displayDose';
import type { HyperCube } from '../hyperCube';
import { resampleSpectrum } from '../resampleSpectrum';
import { unmix, type UnmixMethod } from '../unmix';
import { buildDyeFadingCurve, type DyeFadingCurve } from './dyeFadingCurve';
import { findExtraEndmembers, prepareEndmembers, type Endmember, type EndmemberInput } from './endmemberSet';
import { estimateTodayDose, type TodayDoseEstimate, type TodayDoseOptions } from './estimateTodayDose';
import { computePixelDoses, type PixelDoses } from './pixelDoses';
import { buildStateTransitions, type StateTransitions } from './stateTransition';

/** The curator's default display conditions when the object names none. */
export const DEFAULT_DISPLAY: Readonly<DisplayConditions> = Object.freeze({ illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 });

/** One measured step of the mockup's ageing series: its reflectance after doseLuxHours. */
export interface AgeingSpectrumStep {
  doseLuxHours: number;
  wavelengthsNm: ArrayLike<number>;
  values: ArrayLike<number>;
}

/** Per-dye amounts already measured against dose (instead of spectra to unmix). */
export interface DyeAmountSeries {
  dyeId: string;
  doseLuxHours: ArrayLike<number>;
  amounts: ArrayLike<number>;
}

export type AgeingEvidence = { spectra: readonly AgeingSpectrumStep[] } | { dyeAmounts: readonly DyeAmountSeries[] };

export interface BuildSpectralModelInput {
  cube: HyperCube;
  /** Substrate, dyed fibre states and other materials; resampled onto the cube's bands. */
  endmembers: readonly EndmemberInput[];
  /** The fugitive dyes, each with a fading curve from `ageing`. */
  dyeIds: readonly string[];
  substrateId: string;
  ageing: AgeingEvidence;
  /** Endmembers to find in the cube (VCA) for materials no mockup covers; default 0. */
  extraEndmembers?: number;
  vcaSeed?: number;
  /** Default 'fcls' (abundances >= 0 summing to 1, which the remixing relies on). */
  unmixMethod?: UnmixMethod;
  /**
   * Pixels (nonzero) that belong to the fugitive region, for the colour statistics and the dose
   * estimate. Default: pixels whose dyed fibre share is at least minDyeShare and whose other
   * (non-substrate, non-fugitive) share is at most maxOtherShare, i.e. no resist motif or emblem.
   */
  regionMask?: ArrayLike<number>;
  minDyeShare?: number;
  maxOtherShare?: number;
  today?: TodayDoseOptions;
  /** Display conditions the timeline uses when a call gives none. Default DEFAULT_DISPLAY. */
  display?: DisplayConditions;
}

/** One ageing step unmixed against the model's endmembers. */
export interface UnmixedAgeingStep {
  doseLuxHours: number;
  abundances: Float64Array;
  rmse: number;
}

export interface SpectralModel {
  width: number;
  height: number;
  bands: number;
  wavelengthsNm: Float64Array;
  endmembers: readonly Endmember[];
  k: number;
  substrateIndex: number;
  dyeIds: readonly string[];
  /** Aligned with dyeIds. */
  dyes: readonly DyeFadingCurve[];
  /** The mockup's steps as unmixed (empty when the evidence was per-dye amounts). */
  ageingSteps: readonly UnmixedAgeingStep[];
  /** abundancesToday[p * k + j]: FCLS abundances of every pixel, today. */
  abundancesToday: Float32Array;
  rmseToday: Float32Array;
  regionMask: Uint8Array;
  /** The region's pixels (y * width + x) and their abundances, compact, for the stats loop. */
  regionPixels: Int32Array;
  regionAbundances: Float32Array;
  /** Per dye: its amount in unfaded fibre, the ceiling restoration may not exceed. */
  unfadedAmounts: Float64Array;
  today: TodayDoseEstimate;
  todayDoseLuxHours: number;
  /** Each pixel's own dose today (<= the object's) and its dose group. */
  pixelDoses: PixelDoses;
  /** The last dose the mockup series measured (the smallest over the dyes): beyond it, extrapolated. */
  maxMeasuredDoseLuxHours: number;
  display: DisplayConditions;
  transitions: StateTransitions;
  /** Colour tables per light, filled on first use. */
  lightCache: Map<string, unknown>;
  lightCacheBySpd: WeakMap<object, unknown>;
}

/** Amount of each dye (sum over the states holding it) in one abundance vector. */
export function dyeAmounts(endmembers: readonly Endmember[], dyeCount: number, a: ArrayLike<number>, offset: number, out: Float64Array): Float64Array {
  out.fill(0, 0, dyeCount);
  for (let j = 0; j < endmembers.length; j++) {
    const m = endmembers[j].dyeMask;
    if (m === 0) continue;
    const v = a[offset + j];
    for (let d = 0; d < dyeCount; d++) if (m & (1 << d)) out[d] += v;
  }
  return out;
}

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
    dyes = dyeIds.map((id, d) => buildDyeFadingCurve(id, ageingSteps.map((s) => s.doseLuxHours), amounts.map((a) => a[d])));
  } else {
    const series = input.ageing.dyeAmounts;
    dyes = dyeIds.map((id) => {
      const s = series.find((x) => x.dyeId === id);
      if (!s) throw new Error(`no ageing series for the dye ${JSON.stringify(id)}`);
      return buildDyeFadingCurve(id, s.doseLuxHours, s.amounts);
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

  const model: SpectralModel = {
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
    unfadedAmounts: new Float64Array(dyeCount),
    today: undefined as unknown as TodayDoseEstimate,
    todayDoseLuxHours: 0,
    pixelDoses: undefined as unknown as PixelDoses,
    maxMeasuredDoseLuxHours: Math.min(...dyes.map((c) => c.maxMeasuredDoseLuxHours)),
    display: { ...(input.display ?? DEFAULT_DISPLAY) },
    transitions: buildStateTransitions(endmembers, dyeIds, substrateIndex),
    lightCache: new Map(),
    lightCacheBySpd: new WeakMap(),
  };
  const today = estimateTodayDose(model, input.today);
  model.today = today;
  model.todayDoseLuxHours = today.doseLuxHours;
  model.unfadedAmounts = Float64Array.from(today.perDye, (d) => d.unfadedAmount);
  model.pixelDoses = computePixelDoses(model);
  return model;
}

/** The same model with today placed at another dose (e.g. a curator's own estimate); caches are fresh. */
export function withTodayDose(model: SpectralModel, doseLuxHours: number): SpectralModel {
  if (!(Number.isFinite(doseLuxHours) && doseLuxHours >= 0)) throw new RangeError(`today's dose must be finite and >= 0, got ${doseLuxHours}`);
  const moved: SpectralModel = {
    ...model,
    today: { ...model.today, doseLuxHours, source: 'given' },
    todayDoseLuxHours: doseLuxHours,
    lightCache: new Map(),
    lightCacheBySpd: new WeakMap(),
  };
  moved.pixelDoses = computePixelDoses(moved);
  return moved;
}
