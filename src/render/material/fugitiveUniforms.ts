// Every uniform FugitiveMaterial's shaders read, built in one factory as three.js `{ value }`
// entries. Arrays are typed arrays written in place by setLights / setRegion, so updating them
// allocates nothing; three.js uploads them as they are.
import { Matrix3, Vector3, Vector4, type DataTexture, type Texture } from 'three';

import { FADE_CURVE_SAMPLES, MAX_LIGHTS, MAX_REGIONS } from './limits';
import { SHEEN_ALBEDO_TABLE_F32 } from '../sheenReference';

export { FADE_CURVE_SAMPLES, MAX_LIGHTS, MAX_REGIONS };

/** The model's own maps (issue 15 item 5), each with a `Transform` (KHR_texture_transform) and a `Channel` (UV set) uniform. */
export const MODEL_MAP_NAMES = ['modelMap', 'modelNormalMap', 'modelMetalRoughMap', 'modelAoMap', 'modelSheenColorMap', 'modelSheenRoughnessMap'] as const;
export type ModelMapName = (typeof MODEL_MAP_NAMES)[number];

/** Per model map: the texture, its transform and its UV set (built by one loop in createFugitiveUniforms). */
type ModelMapUniforms = { [K in ModelMapName]: { value: Texture | null } }
  & { [K in ModelMapName as `${K}Transform`]: { value: Matrix3 } }
  & { [K in ModelMapName as `${K}Channel`]: { value: number } };

export interface FugitiveUniforms extends ModelMapUniforms {
  [name: string]: { value: unknown };
  // Maps. The atlas and mockup diffuse are sRGB (decoded by the GPU), the rest linear.
  atlasMap: { value: Texture | null };
  segmentationMap: { value: Texture | null };
  mockupDiffuseMap: { value: Texture | null };
  mockupNormalMap: { value: Texture | null };
  mockupSpecularMap: { value: Texture | null };
  mockupRoughnessMap: { value: Texture | null };
  // Colour management.
  atlasWhiteBalance: { value: Matrix3 };
  /** Issue 14: applied to the radiance before exposure; identity = 'camera', a CAT to D65 = 'eye' (viewAdaptationMatrixRgb). */
  viewAdaptation: { value: Matrix3 };
  exposure: { value: number };
  // Fibre defaults for texels outside every region.
  fibreSpecular: { value: Vector3 };
  fibreF0: { value: number };
  fibreRoughness: { value: Vector3 };
  /** Issue 18: linear RGB sheen colour and perceptual sheen roughness outside the regions (colour 0: no sheen). */
  fibreSheen: { value: Vector4 };
  /** Per region slot, the same packing (4 floats each). */
  regionSheen: { value: Float32Array };
  /** Issue 18: the sheen lobe's albedo table (sheenReference.ts), one array shared by every material. */
  sheenAlbedoTable: { value: Float32Array };
  /** Issue 18: the PMREM cube map of the gallery room (read under the `environment` feature) and its tint x intensity. */
  envMap: { value: Texture | null };
  environmentColour: { value: Vector3 };
  /** Issue 18: the room's diffuse light E(n)/pi as 9 SH coefficients (vec3[9]), tint x intensity folded in (roomSh.ts). */
  environmentDiffuseSh: { value: Float32Array };
  // Region slots (MAX_REGIONS each).
  regionLabel: { value: Int32Array };
  regionMockupLayer: { value: Int32Array };
  regionUvRepeat: { value: Float32Array };
  regionRotationRangeDeg: { value: Float32Array };
  /** 0: B = rotation 0..1 onto regionRotationRangeDeg; 1: B, A = doubled-angle vector. */
  regionRotationEncoding: { value: Int32Array };
  /** Per slot, column-major mat3: the region's RGB albedo relit for the key light (relightMatrix); identity by default. */
  regionAlbedoMatrix: { value: Float32Array };
  /** Per slot, column-major mat3 applied to the captured atlas colour before the colour transfer; identity by default. */
  regionTransferMatrix: { value: Float32Array };
  regionSourceMeanLab: { value: Float32Array };
  regionSourceSdLab: { value: Float32Array };
  regionTargetMeanLab: { value: Float32Array };
  regionTargetSdLab: { value: Float32Array };
  regionOverlayColour: { value: Float32Array };
  /**
   * Issue 14: per-texel restoration along the region's fading curve (spectral modes, fadeRestore.ts):
   * the slot it applies to (-1: none), the curve (rgb albedo, share in .w), the scan-to-curve
   * calibration, the object's dose ratio at t and the region's mean share (a black texel's).
   */
  fadeCurveSlot: { value: number };
  fadeCurve: { value: Float32Array };
  /** The curve's share table (fadeRestore.ts's shareTableOf) as an R32F texture, made by setFadeCurve; null until then. */
  fadeShareTable: { value: DataTexture | null };
  /** The table's chromaticity window: origin r, origin g, side. */
  fadeShareWindow: { value: Vector3 };
  fadeCurveCalibration: { value: Vector3 };
  fadeCurveDoseRatio: { value: number };
  fadeCurveMeanShare: { value: number };
  // Lights (MAX_LIGHTS each) and the ambient term.
  lightCount: { value: number };
  lightType: { value: Int32Array };
  lightColour: { value: Float32Array };
  lightPosition: { value: Float32Array };
  lightAxis: { value: Float32Array };
  lightFalloff: { value: Float32Array };
  ambientSky: { value: Vector3 };
  ambientGround: { value: Vector3 };
  ambientUp: { value: Vector3 };
  // Issue 15 item 5: the model's own glTF material (feature modelPbr, modelPbr.glsl; bound by modelMaterial.ts).
  modelBaseColorFactor: { value: Vector4 };
  /** metallic, roughness, normal scale, occlusion strength. */
  modelPbrFactors: { value: Vector4 };
  modelNormalYSign: { value: number };
  /** Linear sheen colour, sheen roughness (KHR_materials_sheen); colour 0: none. */
  modelSheenFactor: { value: Vector4 };
}

/** Silk-like defaults: weak white sheen, F0 of a dielectric fibre (n ≈ 1.55), moderately rough. */
export const FIBRE_DEFAULTS = Object.freeze({
  specularLinear: [0.25, 0.25, 0.25] as const,
  f0: 0.046,
  alphaX: 0.35,
  alphaY: 0.35,
  rotationRad: 0,
});

/** Fresh uniforms: no lights, no regions, identity white balance, exposure 1. */
export function createFugitiveUniforms(): FugitiveUniforms {
  const regionOverlayColour = new Float32Array([
    1, 0.2, 0.6,
    0.2, 0.9, 1,
    1, 0.85, 0.1,
    0.6, 0.3, 1,
  ]);
  return {
    atlasMap: { value: null },
    segmentationMap: { value: null },
    mockupDiffuseMap: { value: null },
    mockupNormalMap: { value: null },
    mockupSpecularMap: { value: null },
    mockupRoughnessMap: { value: null },
    atlasWhiteBalance: { value: new Matrix3() },
    viewAdaptation: { value: new Matrix3() },
    exposure: { value: 1 },
    fibreSpecular: { value: new Vector3(...FIBRE_DEFAULTS.specularLinear) },
    fibreF0: { value: FIBRE_DEFAULTS.f0 },
    fibreRoughness: { value: new Vector3(FIBRE_DEFAULTS.alphaX, FIBRE_DEFAULTS.alphaY, FIBRE_DEFAULTS.rotationRad) },
    fibreSheen: { value: new Vector4(0, 0, 0, 0.5) },
    regionSheen: { value: new Float32Array(MAX_REGIONS * 4) },
    sheenAlbedoTable: { value: SHEEN_ALBEDO_TABLE_F32 },
    envMap: { value: null },
    environmentColour: { value: new Vector3() },
    environmentDiffuseSh: { value: new Float32Array(27) },
    regionLabel: { value: new Int32Array(MAX_REGIONS) },
    regionMockupLayer: { value: new Int32Array(MAX_REGIONS).fill(-1) },
    regionUvRepeat: { value: new Float32Array(MAX_REGIONS * 2).fill(1) },
    regionRotationRangeDeg: { value: new Float32Array([0, 180, 0, 180, 0, 180, 0, 180]) },
    regionRotationEncoding: { value: new Int32Array(MAX_REGIONS) },
    regionAlbedoMatrix: { value: new Float32Array(Array.from({ length: MAX_REGIONS }, () => [1, 0, 0, 0, 1, 0, 0, 0, 1]).flat()) },
    regionTransferMatrix: { value: new Float32Array(Array.from({ length: MAX_REGIONS }, () => [1, 0, 0, 0, 1, 0, 0, 0, 1]).flat()) },
    regionSourceMeanLab: { value: new Float32Array(MAX_REGIONS * 3) },
    regionSourceSdLab: { value: new Float32Array(MAX_REGIONS * 3).fill(1) },
    regionTargetMeanLab: { value: new Float32Array(MAX_REGIONS * 3) },
    regionTargetSdLab: { value: new Float32Array(MAX_REGIONS * 3).fill(1) },
    regionOverlayColour: { value: regionOverlayColour },
    fadeCurveSlot: { value: -1 },
    fadeCurve: { value: new Float32Array(FADE_CURVE_SAMPLES * 4) },
    fadeShareTable: { value: null },
    fadeShareWindow: { value: new Vector3(0, 0, 1) },
    fadeCurveCalibration: { value: new Vector3(1, 1, 1) },
    fadeCurveDoseRatio: { value: 1 },
    fadeCurveMeanShare: { value: 1 },
    lightCount: { value: 0 },
    lightType: { value: new Int32Array(MAX_LIGHTS) },
    lightColour: { value: new Float32Array(MAX_LIGHTS * 3) },
    lightPosition: { value: new Float32Array(MAX_LIGHTS * 3) },
    lightAxis: { value: new Float32Array(MAX_LIGHTS * 3) },
    lightFalloff: { value: new Float32Array(MAX_LIGHTS * 3) },
    ambientSky: { value: new Vector3() },
    ambientGround: { value: new Vector3() },
    ambientUp: { value: new Vector3(0, 1, 0) },
    modelBaseColorFactor: { value: new Vector4(1, 1, 1, 1) },
    modelPbrFactors: { value: new Vector4(1, 1, 1, 1) },
    modelNormalYSign: { value: -1 },
    modelSheenFactor: { value: new Vector4(0, 0, 0, 0) },
    ...Object.fromEntries(MODEL_MAP_NAMES.flatMap((n) => [[n, { value: null }], [`${n}Transform`, { value: new Matrix3() }], [`${n}Channel`, { value: 0 }]])),
  } as FugitiveUniforms;
}
