// The spectral timeline model's types, on their own so that the modules building the model
// (today's dose, per-pixel doses) and the model itself import them without importing each other.
import type { DisplayConditions } from '../displayDose';
import type { HyperCube } from '../hyperCube';
import type { SaundersonConstants } from '../kubelkaMunk/saunderson';
import type { UnmixMethod } from '../unmix';
import type { DyeFadingCurve } from './dyeFadingCurve';
import type { Endmember, EndmemberInput } from './endmemberSet';
import type { KsDetail, Mixing } from './ksDetail';
import type { StateTransitions } from './stateTransition';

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
  /** The light-protected evidence the unfaded amounts come from (named for the UI), if any. */
  protectedEvidence?: string;
  /** How each dye's curve extrapolates past the last step (default 'auto': fitted by AICc). */
  kinetics?: 'auto' | 'first-order' | 'stretched' | 'power';
  /**
   * How dyes mix (docs/science.md sections 1 and 5). 'ks': Kubelka-Munk concentrations inside the
   * fibre (each fugitive dye needs an endmember holding it alone: its unaged single-dye swatch);
   * 'areal': FCLS areas of fibre states. 'auto' (default): the one that reproduces the measured
   * ageing spectra better (reflectance RMSE over the series), areal when K/S cannot be set up or
   * the evidence is per-dye amounts.
   */
  mixing?: 'auto' | Mixing;
  /** Saunderson surface constants for the K/S path (default none: the measured reflectance is the body's). */
  saunderson?: SaundersonConstants;
  /**
   * Slow yellowing of the substrate itself with calendar time (issue 13 item 5), light-independent
   * and kept apart from the dyes' rates: a K/S spectrum added per year. Applied in Kubelka-Munk
   * mixing only (it is a K/S term); with areal mixing the model records it as not applied.
   */
  substrateYellowing?: SubstrateYellowingInput;
}

/** The substrate's yellowing: K/S added per calendar year on wavelengthsNm, and the object's age at the scan. */
export interface SubstrateYellowingInput {
  wavelengthsNm: ArrayLike<number>;
  ksPerYear: ArrayLike<number>;
  /** Years from "as made" to the scan (today); >= 0. */
  ageYears: number;
  /** Where the rate comes from (plain text, for "about the model"). */
  source?: string;
}

/** The yellowing term as the model holds it. */
export interface SubstrateYellowing {
  /** K/S per calendar year on the model's bands. */
  ksPerYear: Float64Array;
  ageYearsToday: number;
  /** False where the model's mixing is areal (the term is then left out, and said so). */
  applied: boolean;
  source?: string;
}

/** Which mixing the model uses and how well each reproduced the ageing series (reflectance RMSE, mean over the steps). */
export interface MixingChoice {
  mixing: Mixing;
  requested: 'auto' | Mixing;
  arealSeriesRmse: number | null;
  ksSeriesRmse: number | null;
  /** Why K/S could not be used, when it could not. */
  ksUnavailable?: string;
}

/**
 * Where "made" (dose 0 for every pixel) comes from: light-protected evidence named in object.json,
 * the best-kept part of a detail not marked protected, or the unaged mockup reached by running the
 * kinetics back from today.
 */
export type MadeFrom = { kind: 'protected'; evidence: string } | { kind: 'detail-percentile' } | { kind: 'kinetics' };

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
  /** How dyes mix in this model's colour at a time, and why. */
  mixing: Mixing;
  mixingChoice: MixingChoice;
  /** The Kubelka-Munk detail (concentrations, shade, gains) when mixing is 'ks', else null. */
  ks: KsDetail | null;
  /**
   * Each fugitive dye's amount in every pixel today, pixelDyeAmounts[p * dyes + d]: the FCLS
   * abundance of the states holding it (areal) or its K/S concentration (ks); regionDyeAmounts
   * the same for the region's pixels, compact.
   */
  pixelDyeAmounts: Float32Array;
  regionDyeAmounts: Float32Array;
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
  madeFrom: MadeFrom;
  /** Each pixel's own dose today (<= the object's) and its dose group. */
  pixelDoses: PixelDoses;
  /** The last dose the mockup series measured (the smallest over the dyes): beyond it, extrapolated. */
  maxMeasuredDoseLuxHours: number;
  display: DisplayConditions;
  transitions: StateTransitions;
  /** The substrate's yellowing with calendar time, when object.json gives it; null otherwise. */
  yellowing: SubstrateYellowing | null;
  /** Colour tables per light, filled on first use. */
  lightCache: Map<string, unknown>;
  lightCacheBySpd: WeakMap<object, unknown>;
}

export interface TodayDoseOptions {
  /**
   * What "unfaded" means. 'percentile' (default): the well-kept part of the detail itself, the
   * unfadedPercentile of each dye's amount over the region's pixels (the paper restores "to a
   * good-state green from the inner folds"). 'mockup': the unaged mockup's amount of each dye
   * (only when the series was unmixed from spectra; reads older where the object was dyed paler).
   */
  unfaded?: 'mockup' | 'percentile';
  /** Default 99. */
  unfadedPercentile?: number;
  /**
   * How the region's amount today is summarised: a percentile of the per-pixel amount, default
   * { percentile: 5 }, the most faded (most exposed) part of the detail: "made" is then when that
   * part was as the well-kept part is, so restoring it by the dose brings it back; 'mean' gives
   * the detail's average dose instead (too little to restore the exposed part).
   */
  todayAmount?: 'mean' | { percentile: number };
  /**
   * How the dyes' doses combine. 'amount-rate' (default): weights unfaded amount x rate constant,
   * i.e. how fast each dye's amount moves with dose, so a slow dye (whose dose is poorly
   * determined, and most biased by uneven dyeing) counts less. 'amount': unfaded amount only.
   * 'inverse-variance' (the default with Kubelka-Munk mixing): (unfaded amount x the curve's slope
   * at the dye's own dose)^2, each dye's dose weighted by the inverse of its variance for the same
   * error in the amount, so a dye whose curve has flattened where it sits (the kimono's yellow
   * past the series) barely counts; where the dyes' doses differ by more than
   * DYE_DISAGREEMENT_FACTOR, the best-pinned dye alone (TodayDoseEstimate.combination).
   */
  weighting?: 'amount-rate' | 'amount' | 'inverse-variance';
  /** Skip the estimate and take this dose (lx h). */
  doseLuxHours?: number;
}

export interface DyeTodayEstimate {
  dyeId: string;
  todayAmount: number;
  unfadedAmount: number;
  /** todayAmount / unfadedAmount, clamped to (0, 1]. */
  survival: number;
  /** Dose at which the curve falls to that survival; Infinity when it never does. */
  doseLuxHours: number;
  weight: number;
  /** True when the dose lies beyond the dye's last measured ageing step (fitted model). */
  extrapolated: boolean;
}

export interface TodayDoseEstimate {
  doseLuxHours: number;
  source: 'estimated' | 'given';
  unfaded: 'mockup' | 'percentile';
  perDye: DyeTodayEstimate[];
  /**
   * How the dyes' doses were combined (estimated only): weighted, or, where the dyes disagree by
   * more than DYE_DISAGREEMENT_FACTOR (inverse-variance weighting), the one that pins the dose best
   * alone, with what the weighted mean would have been.
   */
  combination?: { kind: 'weighted' } | { kind: 'most-pinned'; dyeId: string; weightedLuxHours: number };
}

export interface PixelDoses {
  /** Per pixel, lx h, 0..todayDoseLuxHours. */
  doseLuxHours: Float32Array;
  /** Per pixel, its dose group; and per region pixel (compact order). */
  group: Uint16Array;
  regionGroup: Uint16Array;
  /** The dose of each group, lx h. */
  groupDoseLuxHours: Float64Array;
}
