// Public face of the dataset module: the object.json / index.json types, validation with precise
// problems, JSON parsing with located syntax errors, safe asset paths, serialization and loading.

export type * from './types';
export { validateObject } from './validateObject';
export { validateIndex } from './validateIndex';
export { parseObjectJson, parseIndexJson, parseJsonText } from './parseObjectJson';
export { formatProblems, formatProblem } from './formatProblems';
export { ManifestError } from './manifestError';
export { resolveAssetPath, objectFolderOf } from './resolveAssetPath';
export {
  relativePathProblem, isSafeRelativePath, SAFE_RELATIVE_PATH_PATTERN, folderHref, isInsideFolder, resolveInsideFolder,
  isDataUri, gltfUriPath, gltfUriProblems,
} from './pathRule';
export { serializeObject, serializeIndex } from './serializeObject';
export { findJsonSyntaxError } from './jsonSyntax';
export type { JsonSyntaxError } from './jsonSyntax';
export {
  OBJECT_FORMAT, INDEX_FORMAT, SUPPORTED_OBJECT_FORMATS, SUPPORTED_INDEX_FORMATS, SHAPES, UNIONS, ENUM_FIELDS, LIMITS,
  MAP_CHANNELS, ROUGHNESS_DOUBLED_ANGLE_CHANNELS, LIGHT_TYPES, SIDES, COLOUR_SPACES,
} from './shapes';
export { roughnessRotationEncoding } from './roughnessRotationEncoding';
export type { ShapeDef } from './shapes';
export {
  loadObject, loadSpectraForObject, loadHyperspectral, OVER_BUDGET_HINT, missingSeriesColumns, pngSizePx, atlasSizeProblems,
} from './load';
export type { FetchBytes, LoadedObject, LoadedSpectra, LoadedSpectraSeries } from './load';
export { loadDetailCube, planDetailCube } from './loadDetailCube';
export type { CubeSample, DetailCube, DetailCubePlan } from './loadDetailCube';
export { assetPaths } from './assetPaths';
export { zipStore, crc32, type ZipEntry } from './zipStore';
export { unmixingFiles, tilePath } from './unmixingFiles';
export type { AssetReference } from './assetPaths';
export { displayOf, DEFAULT_DISPLAY } from './display';
export { regionRulesOf, RegionRulesError } from './regionRules';
export type { ResourceBudget } from './budget';
export { DEFAULT_BUDGET, BUDGET_KEYS, BudgetError, TexelLedger, checkBudget, checkImageSize, resolveBudget } from './budget';
export type { ImageFormat, ImageHeader, Ktx2Summary, GltfSummary } from './fileHeaders';
export {
  FileHeaderError, sniffImageFormat, imageHeader, exrHeader, pngDecodedBytes, checkImageFile, checkKtx2File, inspectGltf,
} from './fileHeaders';
export { GARMENT_MIN_M, GARMENT_MAX_M, UV_RANGE_EPSILON, DETAIL_COLOUR_MAX_DE00, GPU_COPY_MAX_MEAN_DE00, modelSizeWarning, uvsOutsideUnitSquare, uvRangeWarning, cubeMeanLab, detailColourWarning, gpuCopyWarning, plausibilityWarnings, type DetailColourInput } from './plausibility';
