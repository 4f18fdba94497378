// The per-region appearance material of the app: a RawShaderMaterial (GLSL ES 3.00) over our own
// shader files that evaluates the paper's BRDF (eqs. 2-7) under our own lights. Features are
// defines, so switching a mode recompiles once; everything else is a uniform.
//
// Texture packing (docs/object-format.md, 13 SVBRDF channels in 4 maps, one array layer per mockup):
//   mockupDiffuseMap   RGB diffuse rho_d, sRGB (colorSpace SRGBColorSpace, decoded by the GPU)
//   mockupNormalMap    XYZ tangent-space normal stored 0.5 n + 0.5 (NoColorSpace)
//   mockupSpecularMap  RGB specular rho_s (sRGB or linear as the manifest declares), A = Schlick F0 (linear)
//   mockupRoughnessMap R = GGX ax, G = ay (0..1), B = rotation 0..1 onto rotationRangeDeg (NoColorSpace)
// The anisotropy axis is the UV tangent (atlas u direction) turned by the rotation towards +v.
// atlasMap: photogrammetry atlas, sRGB. segmentationMap: 8-bit label ids, NearestFilter, no mipmaps.
import { GLSL3, RawShaderMaterial, DoubleSide, type Side } from 'three';
import { createFugitiveUniforms, type FugitiveUniforms } from './fugitiveUniforms';
import { FADE_CURVE_SAMPLES, MAX_LIGHTS, MAX_REGIONS } from './limits';
import { FUGITIVE_FRAGMENT_SHADER, FUGITIVE_VERTEX_SHADER } from './shaderChunks';

/** today: the scan's colour with fibre defaults; mockup: regions take their mockup's 13 channels;
 * transfer: regions keep their surface but their colour moves to target statistics (spectral, reference). */
export type FugitiveMode = 'today' | 'mockup' | 'transfer';
export type FugitiveToneMapping = 'none' | 'pbrNeutral';
/** Debug outputs (float render targets): the UV frame before normal mapping, or the linear radiance. */
export type FugitiveDebugOutput = 'none' | 'position' | 'normal' | 'tangent' | 'bitangent' | 'radiance';

export interface FugitiveFeatures {
  mode: FugitiveMode;
  toneMapping: FugitiveToneMapping;
  /** The geometry has a `tangent` attribute (glTF TANGENT / computeTangents); else per-pixel frames. */
  useTangent: boolean;
  /** Output the diffuse colour alone, unlit. */
  diffuseOnly: boolean;
  /** Tint the fugitive regions (segmentation check). */
  overlay: boolean;
  debugOutput: FugitiveDebugOutput;
  /**
   * Issue 18: the gallery environment's image-based light, with the PMREM's last mip level
   * (ENVMAP_MAX_LOD); 0 = off (the paper's reproduction: spot plus ambient only).
   */
  environmentMaxLod: number;
  /** Issue 18: evaluate the sheen layer (off when the object states no sheen anywhere: no cost). */
  sheen: boolean;
  /**
   * Issue 14, today's mode: relight the scan's fugitive regions through their spectra (the slots'
   * albedo matrices), one nearest label texel per fragment; off (no cost)
   * for an object without spectral evidence. Ignored in the other modes, which relight per region anyway.
   */
  relightScan: boolean;
  /**
   * Issue 14, the spectral modes: the spectral region (fadeCurveSlot) is restored texel by texel along
   * its fading curve, and every other slot shows its atlas colour through its transfer matrix alone
   * (the white balance), without the statistics transfer: SwiftShader runs both sides of a branch, so
   * the transfer would cost every fugitive fragment. Only in the transfer mode.
   */
  fadeCurve: boolean;
  /**
   * Issue 15 item 5: 0 = the atlas-driven material; otherwise MODEL_PBR_BITS: this mesh holds no
   * fugitive texel and is drawn with its own glTF material's inputs (modelPbr.glsl, bound by
   * src/render/modelMaterial.ts), under the same lights, in every mode.
   */
  modelPbr: number;
}

/** The modelPbr feature's bits: on, then one per map the glTF material has, TEXCOORD_1 read, sheen stated. */
export const MODEL_PBR_BITS = Object.freeze({
  on: 1,
  map: 2,
  normalMap: 4,
  metalRoughMap: 8,
  aoMap: 16,
  sheenColorMap: 32,
  sheenRoughnessMap: 64,
  uv1: 128,
  sheen: 256,
});
const MODEL_PBR_DEFINES: [number, string][] = [
  [MODEL_PBR_BITS.map, 'MODEL_MAP'],
  [MODEL_PBR_BITS.normalMap, 'MODEL_NORMALMAP'],
  [MODEL_PBR_BITS.metalRoughMap, 'MODEL_MRMAP'],
  [MODEL_PBR_BITS.aoMap, 'MODEL_AOMAP'],
  [MODEL_PBR_BITS.sheenColorMap, 'MODEL_SHEENCOLORMAP'],
  [MODEL_PBR_BITS.sheenRoughnessMap, 'MODEL_SHEENROUGHNESSMAP'],
  [MODEL_PBR_BITS.uv1, 'MODEL_UV1'],
];

const MODE_DEFINE: Record<FugitiveMode, number> = { today: 0, mockup: 1, transfer: 2 };
const TONE_DEFINE: Record<FugitiveToneMapping, number> = { none: 0, pbrNeutral: 1 };
const DEBUG_DEFINE: Record<FugitiveDebugOutput, number> = {
  none: 0, position: 1, normal: 2, tangent: 3, bitangent: 4, radiance: 5,
};

export const DEFAULT_FEATURES: Readonly<FugitiveFeatures> = Object.freeze({
  mode: 'today',
  toneMapping: 'none',
  useTangent: false,
  diffuseOnly: false,
  overlay: false,
  debugOutput: 'none',
  environmentMaxLod: 0,
  sheen: false,
  relightScan: false,
  fadeCurve: false,
  modelPbr: 0,
});

function definesFor(f: FugitiveFeatures): Record<string, string | number> {
  const d: Record<string, string | number> = {
    // Array sizes: one definition in TS, injected so the shader's arrays match the uniforms.
    MAX_LIGHTS,
    MAX_REGIONS,
    FADE_CURVE_SAMPLES,
    FUGITIVE_MODE: MODE_DEFINE[f.mode],
    TONE_MAPPING: TONE_DEFINE[f.toneMapping],
    DEBUG_OUTPUT: DEBUG_DEFINE[f.debugOutput],
  };
  if (f.useTangent) d.USE_TANGENT = '';
  if (f.diffuseOnly) d.DIFFUSE_ONLY = '';
  if (f.overlay) d.OVERLAY = '';
  if (f.sheen) d.USE_SHEEN = '';
  if (f.modelPbr & MODEL_PBR_BITS.on) {
    d.MODEL_PBR = '';
    for (const [bit, name] of MODEL_PBR_DEFINES) if (f.modelPbr & bit) d[name] = '';
    // The model's own sheen goes through the same sheen layer.
    if (f.modelPbr & MODEL_PBR_BITS.sheen) d.USE_SHEEN = '';
  }
  if (f.relightScan && f.mode === 'today') d.RELIGHT_SCAN = '';
  if (f.fadeCurve && f.mode === 'transfer') d.FADE_CURVE = '';
  if (f.environmentMaxLod > 0) {
    d.USE_ENVIRONMENT = '';
    d.ENVMAP_MAX_LOD = f.environmentMaxLod.toFixed(1);
  }
  return d;
}

export class FugitiveMaterial extends RawShaderMaterial {
  declare uniforms: FugitiveUniforms;
  readonly isFugitiveMaterial = true;
  private currentFeatures: FugitiveFeatures;

  constructor(features: Partial<FugitiveFeatures> = {}, side: Side = DoubleSide) {
    const f = { ...DEFAULT_FEATURES, ...features };
    super({
      glslVersion: GLSL3,
      vertexShader: FUGITIVE_VERTEX_SHADER,
      fragmentShader: FUGITIVE_FRAGMENT_SHADER,
      uniforms: createFugitiveUniforms(),
      defines: definesFor(f),
      side,
    });
    this.name = 'FugitiveMaterial';
    // Our shader encodes sRGB and tone maps itself; three.js must not add either.
    this.toneMapped = false;
    this.currentFeatures = f;
  }

  /** Also frees the per-material share table of the spectral modes' restoration (setFadeCurve). */
  override dispose(): void {
    this.uniforms.fadeShareTable.value?.dispose();
    this.uniforms.fadeShareTable.value = null;
    super.dispose();
  }

  get features(): Readonly<FugitiveFeatures> {
    return this.currentFeatures;
  }

  /** Changes features; recompiles (once, on the next render) only when a define actually flips. */
  setFeatures(features: Partial<FugitiveFeatures>): this {
    const next = { ...this.currentFeatures, ...features };
    const keys = Object.keys(next) as (keyof FugitiveFeatures)[];
    if (keys.some((k) => next[k] !== this.currentFeatures[k])) {
      this.currentFeatures = next;
      this.defines = definesFor(next);
      this.needsUpdate = true;
    }
    return this;
  }

  setMode(mode: FugitiveMode): this {
    return this.setFeatures({ mode });
  }

  setExposure(exposure: number): this {
    this.uniforms.exposure.value = exposure;
    return this;
  }
}
