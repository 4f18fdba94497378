// `fadeatlas init`'s core, browser-safe: no node:, no sharp, no DOM. The CLI (tools/init) and the
// browser's init worker (src/workers/init.worker.ts) both run it.
export { initCore, modelStem, DEFAULT_ATLAS_SIZE, type InitCoreOptions, type InitRerunOptions, type InitDeps, type InitResult, type InitProgress } from './initCore';
export { readModelFiles, modelKindOf, MODEL_EXTENSIONS, type ReadFile, type ModelKind } from './modelFiles';
export { InitError } from './initError';
export { imageSignature, decodePngRgba8, rgba8OfPng, unknownImageMessage, type DecodeImage, type Rgba8Image, type ImageSignature } from './image';
export { baseColourSource, materialFor, variantNames, textureTransformMatrix, type BaseColourSource } from './baseColourSource';
export { modelSheen, type ModelSheen } from './modelSheen';
export { proposeRegions, type Proposal, type Cluster } from './proposeRegions';
export { uvSetStats, chooseUvSet, fits, type UvSetStats } from './uvSets';
