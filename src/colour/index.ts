// Public face of the pure colour-science module: CIE data tables, spectra to XYZ, illuminants and
// colour temperature, CIELAB, CIEDE2000, sRGB, HSV and colourfulness. No DOM, no three.js.
export type { Vec2, Vec3, Vec3Like, Mat3 } from './vec3';

export { CMF_1931_2 } from './data/cmf1931';
export { CMF_1964_10 } from './data/cmf1964';
export { ILLUMINANT_D65 } from './data/illuminantD65';
export { ILLUMINANT_A } from './data/illuminantA';
export { ILLUMINANTS_D, type DSeriesName } from './data/illuminantsD';
export { DAYLIGHT_BASIS } from './data/daylightBasis';
export { ILLUMINANTS_LED, type LedIlluminantName } from './data/illuminantsLed';
export { ILLUMINANTS_FL, type FlIlluminantName } from './data/illuminantsFl';
export type { SampledSpd, CmfTable, DaylightBasisTable, SpdSet } from './data/spectralTables';
export {
  ILLUMINANT_E,
  ILLUMINANT_NAMES,
  namedIlluminantSpd,
  isIlluminantName,
  canonicalIlluminantName,
  type IlluminantName,
} from './namedIlluminantSpd';

export {
  PLANCK_C2_M_K,
  LAB_EPSILON,
  LAB_KAPPA,
  WHITE_D65_XY,
  WHITE_D50_XY,
  WHITE_A_XY,
  WHITE_E_XY,
  WHITE_D65_XYZ,
  WHITE_D50_XYZ,
  WHITE_A_XYZ,
  WHITE_E_XYZ,
  SRGB_TO_XYZ_MATRIX,
  BRADFORD_MATRIX,
} from './constants';

export {
  SPECTRAL_GRID_NM,
  SPECTRAL_GRID_START_NM,
  SPECTRAL_GRID_END_NM,
  SPECTRAL_GRID_STEP_NM,
  SPECTRAL_GRID_LENGTH,
  resampleLinearHeld,
} from './spectralGrid';
export { spectrumToXyz } from './spectrumToXyz';
export {
  spectralWeights,
  illuminantWhiteXyz,
  type Observer,
  type IlluminantOption,
  type ColorimetryOptions,
  type SampledSpdLike,
  type SpectralWeights,
} from './spectralWeights';
export { planckSpd } from './planckSpd';
export { daylightSpd, daylightLocusXy, daylightCoefficients, DAYLIGHT_MIN_KELVIN, DAYLIGHT_MAX_KELVIN } from './daylightSpd';
export { cctToXy, type CctLocus } from './cctToXy';
export { lightColourLinearSrgb, LIGHT_COLOUR_MIN_KELVIN, LIGHT_COLOUR_MAX_KELVIN } from './lightColourLinearSrgb';

export { xyToXyz, xyzToXy } from './xyChromaticity';
export { labCompand } from './labCompand';
export { xyzToLab } from './xyzToLab';
export { labToXyz } from './labToXyz';
export { xyzToLinearSrgb, linearSrgbToXyz, XYZ_TO_SRGB_MATRIX } from './srgbMatrix';
export { linearToSrgb, srgbToLinear } from './srgbTransfer';
export { srgb8ToLab, labToSrgb8 } from './srgb8Lab';
export { adaptBradford, bradfordMatrix } from './adaptBradford';
export { mat3Invert, mat3Mul, mat3MulVec3 } from './mat3';
export { deltaE2000 } from './deltaE2000';
export { rgbToHsv, rgbToHsvInto } from './rgbToHsv';
export { hsvToRgb, hsvToRgbInto } from './hsvToRgb';
export { colourfulness } from './colourfulness';
export {
  lightSourceIlluminant,
  lightWhiteXyz,
  lightLinearSrgb,
  spectralProductXyz,
  spectralProductLinearSrgb,
  spectralAlbedoLinearSrgb,
  albedoFromProductXyz,
  xyzToRenderRgb,
  renderRgbToXyz,
  defaultLocusForKelvin,
  DAYLIGHT_LOCUS_FROM_KELVIN,
  LIGHT_SOURCE_MIN_KELVIN,
  LIGHT_SOURCE_MAX_KELVIN,
  type LightSource,
} from './lightSource';
export { parseSpdCsv, type SpdCsvOptions } from './parseSpdCsv';
export {
  CAT16_MATRIX,
  CAT02_MATRIX,
  chromaticAdaptationMatrix,
  adaptXyz,
  viewAdaptationMatrixRgb,
  applyViewAdaptation,
  type ChromaticAdaptationTransform,
  type ViewAdaptation,
} from './chromaticAdaptation';
export { linearColourToSrgbInPlace } from './linearColourToSrgb';
export { relightMatrix, type RelightMatrixOptions } from './relightMatrix';
export { cctFromXyMcCamy } from './cctFromXy';
