// Public face of the FugitiveMaterial package: the material, its uniforms, lights, regions,
// mockup texture arrays, white balance and physical-size tiling.
export { FugitiveMaterial, DEFAULT_FEATURES, MODEL_PBR_BITS, type FugitiveFeatures, type FugitiveMode, type FugitiveToneMapping, type FugitiveDebugOutput } from './FugitiveMaterial';
export { createFugitiveUniforms, MODEL_MAP_NAMES, type ModelMapName, FIBRE_DEFAULTS, MAX_LIGHTS, MAX_REGIONS, FADE_CURVE_SAMPLES, type FugitiveUniforms } from './fugitiveUniforms';
export { setLights } from './lights';
export { spotPreset, LIGHT_MIN_KELVIN, LIGHT_MAX_KELVIN, type LightParams, type SpotLightParams, type DirectionalLightParams, type PointLightParams, type AmbientLightParams, type HemisphereLightParams } from './lightParams';
export { setRegion, clearRegion, clearRegions, setViewAdaptation, setFibreSheen, setFadeCurve, type RegionSlotParams, type RotationEncoding, type FadeCurveParams } from './regions';
export {
  packMockupTextures,
  packMockupRole,
  configureMockupArray,
  mockupRoleIsSrgb,
  bindMockupTextures,
  MOCKUP_ROLES,
  type MockupRole,
  type DecodedImage,
  type MockupMapImages,
  type MockupTextureArrays,
} from './mockupTextures';
export { whiteBalanceMatrix, whiteBalanceLinearSrgb, captureWhiteXyz, type CaptureIlluminant } from './whiteBalance';
export { uvRepeatForPhysicalSize } from './tiling';
export { resolveIncludes } from './includeResolver';
