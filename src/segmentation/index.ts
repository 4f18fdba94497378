// Public surface of the segmentation module (pure: no DOM, no three.js): HSV rules (paper eq. 1),
// morphology and component clean-up, UV coverage and gutter dilation, the label-id PNG, area stats.
export type { AbortFlag, HsvBox, ProgressCallback, RegionRule, RgbaBytes } from './types';
export { SegmentationAbortedError } from './types';
export { ruleOrder, segmentHsv, segmentRegions, segmentRegionsToBitMasks } from './hsvRules';
export type { SegmentRegionsBitsOptions, SegmentRegionsOptions } from './hsvRules';
export type { BitMask } from './bitMask';
export { countBits, createBitMask, packLabels, packMask, paintLabel, unpackMask } from './bitMask';
export {
  closeBitMask, closeMask, dilateBitMask, dilateMask, erodeBitMask, erodeMask, openBitMask, openCloseBitMasks, openCloseLabels, openMask,
} from './morphology';
export type { LabelMorphologyOptions, StructuringElement } from './morphology';
export { connectedComponents, fillHoles, labelCharts, removeSmallComponents } from './components';
export type { ComponentCleanOptions, ComponentLabels, Connectivity } from './components';
export { rasteriseTriangle, rasteriseUvCoverage, triangleCount, trianglePixels } from './uvRaster';
export type { RasterMode, SpanCallback, TriangleIndices } from './uvRaster';
export { dilateIntoGutter, fillGutterInPlace, gutterPaddingForMipLevel } from './gutterDilation';
export type { CoverageLike } from './gutterDilation';
export { decodeSegmentationPng, encodeSegmentationPng, readSegmentationPng, SegmentationPngError } from './segmentationPng';
export { readPng, inflateBounded, type PngImage } from './pngRead';
export type { SegmentationPngProblem } from './segmentationPng';
export { regionAreaStats } from './regionAreaStats';
export type { AreaMesh, RegionArea } from './regionAreaStats';
export { segmentAtlas, segmentAtlasSync } from './segmentAtlas';
export type { SegmentAtlasOptions, SegmentAtlasResult } from './segmentAtlas';
export { softRegionWeights } from './softRegionWeights';
export { SEGMENTATION_DEFAULTS } from './defaults';
export type { SegmentationDefaults } from './defaults';
export { fugitiveGrid, footprintTouchesFugitive, fugitiveLabelsOf, type FugitiveGrid, type UvFootprintInput } from './uvFootprint';
