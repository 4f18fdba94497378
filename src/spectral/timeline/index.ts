// Public surface of the spectral timeline: the bridge from the HSI detail and the mockup's ageing
// series to what the renderer shows at a time t (abundances, colour statistics, images, cubes) and
// to the numbers the timeline UI is drawn from. Pure: runs in Node, a Worker and the browser.
export type { DyeFadingCurve } from './dyeFadingCurve';
export { buildDyeFadingCurve, survivalAt, doseForSurvival, ratioBandFactors } from './dyeFadingCurve';
export type { DyeCurveOptions } from './dyeFadingCurve';
export type { EndmemberInput, Endmember } from './endmemberSet';
export { spectralAngle } from './endmemberSet';
export type {
  AgeingEvidence,
  AgeingSpectrumStep,
  BuildSpectralModelInput,
  DyeAmountSeries,
  MadeFrom,
  SpectralModel,
  SubstrateYellowing,
  SubstrateYellowingInput,
  UnmixedAgeingStep,
} from './spectralModel';
export { buildSpectralModel, withTodayDose, dyeAmounts, DEFAULT_DISPLAY } from './spectralModel';
export type { TodayDoseOptions, TodayDoseEstimate, DyeTodayEstimate } from './estimateTodayDose';
export { DYE_DISAGREEMENT_FACTOR, estimateTodayDose } from './estimateTodayDose';
export { ageAtDose, ageAtYears, doseAtYears, yearsSinceMade, survivalRatios } from './timelineDose';
export { abundancesAt } from './abundancesAt';
export type { Adaptation, LightOptions, LightTristimulus } from './lightTristimulus';
export { lightTristimulus } from './lightTristimulus';
export type { DetailColourStats, DetailColourBand } from './detailColourStats';
export { detailColourStats, createDetailColourStats, detailColourBand } from './detailColourStats';
export { detailImageSrgb } from './detailImageSrgb';
export { remixCube } from './remixCube';
export type { Timeline, TimelineOptions, TimelineSample } from './buildTimeline';
export { buildTimeline, timelineSteps } from './buildTimeline';
export type {
  LoadedSpectralAssets,
  SpectralModelFromObjectOptions,
  ObjectManifest as SpectralObjectManifest,
} from './buildSpectralModelFromObject';
export { buildSpectralModelFromObject, ageingDoseLuxHours, doseLightSpd, substrateYellowingOf } from './buildSpectralModelFromObject';
export type { DoseLight } from './buildSpectralModelFromObject';
export type { FadingCurve } from './fadingCurve';
export { regionFadingCurve, FADING_CURVE_SAMPLES } from './fadingCurve';
