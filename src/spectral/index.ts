// Public surface of the spectral module: cube and spectra readers, unmixing, endmembers,
// remixing, the light-dose ageing model, Kubelka-Munk dye concentrations and fading kinetics
// fitted to measured series. Pure: runs in Node, a Worker and the browser.
export type { HyperCube } from './hyperCube';
export { pixelCount, pixelSpectrum } from './hyperCube';
export { CubeFormatError } from './cubeFormatError';
export type { EnviDataType } from './enviDataType';
export { ENVI_DATA_TYPES, ENVI_DATA_TYPE_NAMES, enviBytesPerSample } from './enviDataType';
export type { EnviHeader, EnviInterleave } from './enviHeader';
export { parseEnviHeader } from './enviHeader';
export type { ReadEnviOptions } from './readEnvi';
export { readEnvi, assertCubeWithinLimit, DEFAULT_MAX_CUBE_BYTES } from './readEnvi';
export type { WriteEnviOptions, EnviFiles } from './writeEnvi';
export { writeEnvi } from './writeEnvi';
export { findEnviDataFile, enviDataFileCandidates } from './findEnviDataFile';
export type { ByteSource } from './stream/byteSource';
export { blobSource, bytesSource } from './stream/byteSource';
export type { CubeTile, CubeWindow, EnviBlock, EnviStream, StreamOptions } from './stream/streamEnvi';
export { openEnvi, decodeEnviBlock, checkEnviDataSize, collectTiles, DEFAULT_BLOCK_BYTES } from './stream/streamEnvi';
export type { StreamTiffOptions, TiffStream } from './stream/streamTiff';
export { openTiff } from './stream/streamTiff';
export type { ReadTiffCubeOptions } from './readTiffCube';
export { readTiffCube } from './readTiffCube';
export type { SpectraTable, SpectraSeries } from './readSpectraCsv';
export type { ReadSpectraCsvOptions } from './readSpectraCsv';
export { readSpectraCsv, DEFAULT_MAX_CSV_CELLS } from './readSpectraCsv';
export { excerpt } from './excerpt';
export { assertWavelengthsIncreasing } from './wavelengthChecks';
export type { UnmixMethod, UnmixOptions, UnmixOutput, UnmixResult } from './unmix';
export { unmix, unmixInto } from './unmix';
export { remix } from './remix';
export { resampleSpectrum } from './resampleSpectrum';
export { meanSpectrum } from './meanSpectrum';
export { polygonPixels } from './polygonPixels';
export type { EndmemberExtraction } from './endmemberExtraction';
export type { VcaOptions } from './vca';
export type { NfindrOptions } from './nfindr';
export { nfindr } from './nfindr';
export { vca } from './vca';
export { seededRandom } from './seededRandom';
export type { DoseStep } from './interpolateSpectraByDose';
export { interpolateSpectraByDose } from './interpolateSpectraByDose';
export type { FirstOrderFit } from './fitFirstOrderKinetics';
export { fitFirstOrderKinetics, firstOrderAbundance } from './fitFirstOrderKinetics';
export type { DisplayConditions } from './displayDose';
export { doseFromDisplay, yearsFromDose, doseLuxHoursPerYear, DEFAULT_DISPLAY } from './displayDose';
export type { AgeingDoseBasis } from './equivalentDose';
export { equivalentDose } from './equivalentDose';
export type { KineticsName, KineticFamily } from './kinetics/kineticFamilies';
export { KINETICS_NAMES, KINETIC_FAMILIES } from './kinetics/kineticFamilies';
export type { FadingSeriesInput, FitFadingOptions, FadingFit, FadingCandidate, FadingSpace } from './kinetics/fitFadingSeries';
export { fitFadingSeries } from './kinetics/fitFadingSeries';
export { levenbergMarquardt } from './kinetics/levenbergMarquardt';
export { aicc } from './kinetics/aicc';
export {
  ksFromReflectance,
  reflectanceFromKs,
  ksSlope,
  ksSpectrum,
  reflectanceSpectrumFromKs,
  MIN_REFLECTANCE,
} from './kubelkaMunk/kubelkaMunk';
export type { SaundersonConstants } from './kubelkaMunk/saunderson';
export { SAUNDERSON_TEXTILE, internalReflectance, measuredReflectance } from './kubelkaMunk/saunderson';
export type { DyedMockup, UnitKsInput } from './kubelkaMunk/unitKsSpectra';
export { unitKsFromMockups } from './kubelkaMunk/unitKsSpectra';
export { fibreReflectance } from './kubelkaMunk/fibreReflectance';
export type { KsUnmixerOptions, KsUnmixResult } from './kubelkaMunk/ksUnmixer';
export { KsUnmixer, unmixKs, ksBandWeights } from './kubelkaMunk/ksUnmixer';
export type { SpdSamples } from './effectiveDose';
export { effectiveDose, damagePerLuxHour, relativeDamageResponsivity } from './effectiveDose';
export type { PredictedColourDifference } from './kinetics/predictedColourDifference';
export { predictedColourDifference } from './kinetics/predictedColourDifference';
export type { DyeAmountFit } from './kinetics/fitDyeAmounts';
export { fitDyeAmounts } from './kinetics/fitDyeAmounts';
