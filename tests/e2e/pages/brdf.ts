// Browser half of the BRDF correctness test: renders a flat patch and a sphere with FugitiveMaterial
// (uniform SVBRDF from 1x1 textures, known lights, exposure 1) into an RGBA8 target, reads the 8-bit
// sRGB output back, and reads the geometry each pixel was shaded with (debug outputs, float target)
// so tests/e2e/brdf.test.ts can evaluate the CPU reference on exactly those pixels.
import {
  DataTexture,
  FloatType,
  Mesh,
  OrthographicCamera,
  NearestFilter,
  NoColorSpace,
  PerspectiveCamera,
  PlaneGeometry,
  RGBAFormat,
  Scene,
  SphereGeometry,
  SRGBColorSpace,
  UnsignedByteType,
  WebGLRenderer,
  WebGLRenderTarget,
  type BufferGeometry,
} from 'three';
import {
  FugitiveMaterial,
  packMockupTextures,
  bindMockupTextures,
  setLights,
  setRegion,
  whiteBalanceMatrix,
  type FugitiveDebugOutput,
  type FugitiveMode,
  type FugitiveToneMapping,
  type LightParams,
  setViewAdaptation,
  MODEL_PBR_BITS,
} from '../../../src/render/material';
import { relightMatrix, viewAdaptationMatrixRgb } from '../../../src/colour';

const WIDTH = 160;
const HEIGHT = 120;

/** A uniform SVBRDF as the bytes of its four 1x1 maps (docs/object-format.md packing). */
export interface SurfaceBytes {
  diffuseSrgb8: [number, number, number];
  specularSrgb8: [number, number, number];
  f0Byte: number;
  roughnessBytes: [number, number, number]; // ax, ay, rotation
  normalBytes: [number, number, number];
  rotationRangeDeg: [number, number];
  /** Issue 14: the roughness map as RGBA with the doubled-angle vector (roughnessBytes[2] is then B, rotationAlphaByte A). */
  rotationEncoding?: 'angle' | 'doubledAngle';
  rotationAlphaByte?: number;
  /** 2 x 2 maps (RGBA roughness, RGB normal, row by row), tiled so finely that every pixel samples their 1 x 1 mip level. */
  roughness2x2?: number[];
  normal2x2?: number[];
  uvRepeat?: number;
  diffuseColourSpace?: 'srgb' | 'linear';
}

export interface BrdfScene {
  name: string;
  mode: FugitiveMode;
  useTangent: boolean;
  toneMapping: FugitiveToneMapping;
  exposure: number;
  surface: SurfaceBytes;
  /** The atlas texel (sRGB 8-bit): the diffuse in 'today' and the source of 'transfer'. */
  atlasSrgb8: [number, number, number];
  captureIlluminant?: { name: 'A' | 'D65' } | { kelvin: number; locus: 'planckian' | 'daylight' };
  /** Issue 14: row-major radiance matrix ('eye' adaptation) and region albedo matrix (relightMatrix). */
  viewAdaptation?: number[];
  albedoMatrix?: number[];
  transfer?: { sourceMeanLab: [number, number, number]; sourceSdLab: [number, number, number]; targetMeanLab: [number, number, number]; targetSdLab: [number, number, number] };
  lights: LightParams[];
  camera: { position: [number, number, number]; target: [number, number, number]; fovDeg: number };
  /**
   * Issue 15 item 5: draw the model's own glTF metallic-roughness material (feature modelPbr) instead:
   * base = (baseMapSrgb8, sRGB-decoded, or else the white-balanced atlas texel) x baseColorFactor;
   * occlusion from a 1 x 1 map (R byte, linear) at the given strength.
   */
  modelPbr?: { baseColorFactor: [number, number, number]; metallic: number; roughness: number; baseMapSrgb8?: [number, number, number]; occlusion?: { byte: number; strength: number } };
}

// A turquoise dye at four strengths on cotton, single-constant Kubelka-Munk (the relight fit's family).
const TURQUOISE = (() => {
  const wavelengthsNm = Array.from({ length: 81 }, (_, i) => 380 + 5 * i);
  const ks = (r: number) => ((1 - r) * (1 - r)) / (2 * r);
  const km = (k: number) => 1 + k - Math.sqrt(k * k + 2 * k);
  const band = (w: number) => Math.exp(-0.5 * ((w - 622) / 38) ** 2) + 0.32 * Math.exp(-0.5 * ((w - 425) / 30) ** 2);
  const spectra = [5, 3, 1.5, 0].map((c) => wavelengthsNm.map((w) => km(ks(0.85) + c * band(w))));
  return { wavelengthsNm, spectra };
})();

const baseSurface: SurfaceBytes = {
  diffuseSrgb8: [180, 120, 80],
  specularSrgb8: [255, 255, 255],
  f0Byte: 5, // 0.0196
  roughnessBytes: [77, 77, 0], // ax = ay = 0.302
  normalBytes: [128, 128, 255],
  rotationRangeDeg: [0, 180],
};

const front = { position: [0, 1.1, 2.4] as [number, number, number], target: [0, 0.15, 0] as [number, number, number], fovDeg: 40 };
const grazingCamera = { position: [0.1, 0.09, 2.6] as [number, number, number], target: [0, 0.12, 0] as [number, number, number], fovDeg: 40 };

/** A warm spot, a cool directional fill and a daylight ambient (the first and the model-pbr-metal scenes). */
const stageRig: BrdfScene['lights'] = [
  { type: 'spot', kelvin: 3500, intensity: 9, position: [1.2, 2.2, 1.6], target: [0, 0, 0], angleDeg: 35, penumbra: 0.3 },
  { type: 'directional', kelvin: 6600, intensity: 1.2, position: [-2, 3, 1], target: [0, 0, 0] },
  { type: 'ambient', kelvin: 6500, intensity: 0.12 },
];

const scenes: BrdfScene[] = [
  {
    name: 'iso-f0-0.02',
    mode: 'mockup', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: baseSurface, atlasSrgb8: [128, 128, 128],
    lights: stageRig,
    camera: front,
  },
  {
    name: 'aniso-f0-0.9',
    mode: 'mockup', useTangent: true, toneMapping: 'none', exposure: 1,
    surface: {
      diffuseSrgb8: [60, 70, 90],
      specularSrgb8: [230, 220, 200],
      f0Byte: 230, // 0.902
      roughnessBytes: [26, 128, 43], // ax 0.102, ay 0.502, rotation 43/255 of 180 deg = 30.35 deg
      // A unit normal (to 8 bits): (150, 110, 240) was 0.91 long, which Toksvig now reads as filtered spread.
      normalBytes: [152, 108, 251],
      rotationRangeDeg: [0, 180],
    },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'spot', kelvin: 6600, intensity: 8, position: [-1, 2, 2], target: [0.3, 0.2, 0], angleDeg: 40, penumbra: 0.5 },
      { type: 'point', kelvin: 2700, intensity: 1.5, position: [1.2, 0.8, 1.2], decay: 2 },
      { type: 'hemisphere', kelvin: 9000, intensity: 0.1, groundKelvin: 3000, groundIntensity: 0.05 },
    ],
    camera: front,
  },
  {
    name: 'aniso-derivative-frame',
    mode: 'mockup', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: {
      diffuseSrgb8: [90, 140, 110],
      specularSrgb8: [255, 255, 255],
      f0Byte: 10,
      roughnessBytes: [160, 20, 200], // ax 0.63, ay 0.078, rotation 141 deg
      normalBytes: [110, 140, 245],
      rotationRangeDeg: [0, 180],
    },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'directional', kelvin: 5000, intensity: 3, position: [0.5, 1, 2], target: [0, 0, 0] },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: front,
  },
  {
    name: 'grazing-f0-0.02',
    mode: 'mockup', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: { ...baseSurface, roughnessBytes: [51, 90, 0] },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'directional', kelvin: 6600, intensity: 6, position: [0, 0.15, -2], target: [0, 0, 0] },
      { type: 'directional', kelvin: 3500, intensity: 4, position: [-3, 0.25, 0], target: [0, 0, 0] },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: grazingCamera,
  },
  {
    name: 'grazing-f0-0.9',
    mode: 'mockup', useTangent: true, toneMapping: 'none', exposure: 1,
    surface: { ...baseSurface, diffuseSrgb8: [40, 40, 40], f0Byte: 230, roughnessBytes: [20, 60, 128] },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'directional', kelvin: 6600, intensity: 2, position: [0, 0.15, -2], target: [0, 0, 0] },
      { type: 'spot', kelvin: 3500, intensity: 6, position: [-2.5, 0.2, 0.3], target: [0, 0, 0], angleDeg: 25, penumbra: 0.2 },
      { type: 'ambient', kelvin: 6500, intensity: 0.15 },
    ],
    camera: grazingCamera,
  },
  {
    name: 'pbr-neutral-exposure-2',
    mode: 'mockup', useTangent: false, toneMapping: 'pbrNeutral', exposure: 2,
    surface: baseSurface, atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'spot', kelvin: 3500, intensity: 12, position: [1.2, 2.2, 1.6], target: [0, 0, 0], angleDeg: 35, penumbra: 0.3 },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: front,
  },
  {
    name: 'today-white-balance-A',
    mode: 'today', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: baseSurface, atlasSrgb8: [200, 150, 90], captureIlluminant: { name: 'A' },
    lights: [
      { type: 'directional', kelvin: 6600, intensity: 2.5, position: [1, 2, 2], target: [0, 0, 0] },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: front,
  },
  {
    name: 'transfer-lab',
    mode: 'transfer', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: baseSurface, atlasSrgb8: [150, 120, 100],
    // The region's colour becomes target + (atlas Lab - source mean) * target sd / source sd, which
    // the test recomputes on the CPU from the atlas bytes; exercises the shader's sRGB-XYZ-Lab chunk both ways.
    transfer: { sourceMeanLab: [48, 4, 20], sourceSdLab: [2, 4, 3], targetMeanLab: [55, -30, -10], targetSdLab: [3, 1, 2] },
    lights: [
      { type: 'directional', kelvin: 5000, intensity: 2.5, position: [1, 2, 2], target: [0, 0, 0] },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: front,
  },
  // Issue 14 shader corrections, each against the CPU twin.
  {
    // The patch seen from below: its back face, lit from below, with mesh tangents (this frame was mirrored).
    name: 'back-face-mesh-tangents',
    mode: 'mockup', useTangent: true, toneMapping: 'none', exposure: 1,
    surface: { ...baseSurface, diffuseSrgb8: [70, 90, 120], f0Byte: 200, roughnessBytes: [20, 110, 43], normalBytes: [152, 108, 251] },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'directional', kelvin: 6600, intensity: 3, position: [0.8, -2, 1.2], target: [0, 0, 0] },
      { type: 'spot', kelvin: 3500, intensity: 6, position: [-1, -1.5, 1.5], target: [0, 0, 0], angleDeg: 40, penumbra: 0.4 },
      { type: 'ambient', kelvin: 6500, intensity: 0.12 },
    ],
    camera: { position: [0.2, -1.2, 2.3], target: [0, -0.1, 0], fovDeg: 40 },
  },
  {
    name: 'back-face-derivative-frame',
    mode: 'mockup', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: { ...baseSurface, diffuseSrgb8: [70, 90, 120], f0Byte: 200, roughnessBytes: [20, 110, 43], normalBytes: [152, 108, 251] },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'directional', kelvin: 6600, intensity: 3, position: [0.8, -2, 1.2], target: [0, 0, 0] },
      { type: 'spot', kelvin: 3500, intensity: 6, position: [-1, -1.5, 1.5], target: [0, 0, 0], angleDeg: 40, penumbra: 0.4 },
      { type: 'ambient', kelvin: 6500, intensity: 0.12 },
    ],
    camera: { position: [0.2, -1.2, 2.3], target: [0, -0.1, 0], fovDeg: 40 },
  },
  {
    // A coherent doubled-angle axis at 30 deg (bytes of 0.5 + 0.5 (cos 60, sin 60)), sharp highlights.
    name: 'doubled-angle-30deg',
    mode: 'mockup', useTangent: true, toneMapping: 'none', exposure: 1,
    surface: { ...baseSurface, diffuseSrgb8: [60, 70, 90], f0Byte: 230, roughnessBytes: [26, 128, 191], rotationEncoding: 'doubledAngle', rotationAlphaByte: 238, normalBytes: [128, 128, 255] },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'spot', kelvin: 6600, intensity: 8, position: [-1, 2, 2], target: [0.3, 0.2, 0], angleDeg: 40, penumbra: 0.5 },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: front,
  },
  {
    // Warp (0 deg) and weft (90 deg) texels and normals tilted four ways, minified to their 1 x 1 mip:
    // the axes cancel (an isotropic lobe, not a 45 deg one) and the short mean normal widens it (Toksvig).
    name: 'mip-filtered-weave',
    mode: 'mockup', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: {
      ...baseSurface, diffuseSrgb8: [90, 110, 70], f0Byte: 200, roughnessBytes: [26, 128, 255], rotationEncoding: 'doubledAngle', rotationAlphaByte: 128,
      roughness2x2: [26, 128, 255, 128, 26, 128, 0, 128, 26, 128, 0, 128, 26, 128, 255, 128],
      normal2x2: [218, 128, 218, 38, 128, 218, 128, 218, 218, 128, 38, 218],
      uvRepeat: 1000,
    },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'spot', kelvin: 6600, intensity: 8, position: [-1, 2, 2], target: [0.3, 0.2, 0], angleDeg: 40, penumbra: 0.5 },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: front,
  },
  {
    // Lights given as spectra (constant-luminance colours: a 3000 K Planckian key, a CIE LED-B1 fill, a
    // daylight ambient), the region's RGB albedo relit by a 3x3 fitted to turquoise spectra, and the
    // eye adapted to the key light by CAT16.
    name: 'spectral-lights-eye-cat16',
    mode: 'mockup', useTangent: true, toneMapping: 'none', exposure: 1,
    surface: { ...baseSurface, diffuseSrgb8: [70, 150, 160], f0Byte: 40, roughnessBytes: [60, 90, 30] },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'spot', kelvin: 3000, source: { kelvin: 3000 }, intensity: 6, position: [1.2, 2.2, 1.6], target: [0, 0, 0], angleDeg: 35, penumbra: 0.3 },
      { type: 'directional', kelvin: 2700, source: { spd: 'LED-B1' }, intensity: 1, position: [-2, 3, 1], target: [0, 0, 0] },
      { type: 'ambient', kelvin: 6500, source: { kelvin: 6500 }, intensity: 0.1 },
    ],
    viewAdaptation: viewAdaptationMatrixRgb({ kelvin: 3000 }, { mode: 'eye', transform: 'cat16' }),
    albedoMatrix: relightMatrix(TURQUOISE.wavelengthsNm, TURQUOISE.spectra, { kelvin: 3000 }),
    camera: front,
  },
  {
    // A diffuse map declared linear: its bytes are linear reflectance, not sRGB codes.
    name: 'linear-diffuse',
    mode: 'mockup', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: { ...baseSurface, diffuseSrgb8: [40, 90, 160], diffuseColourSpace: 'linear' },
    atlasSrgb8: [128, 128, 128],
    lights: [
      { type: 'directional', kelvin: 5000, intensity: 3, position: [0.5, 1, 2], target: [0, 0, 0] },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: front,
  },
  {
    // Issue 15 item 5: a near metal drawn by its own material: little diffuse, its highlights the base colour's.
    name: 'model-pbr-metal',
    mode: 'today', useTangent: false, toneMapping: 'none', exposure: 1,
    surface: baseSurface, atlasSrgb8: [200, 170, 120],
    modelPbr: { baseColorFactor: [0.9, 0.8, 0.7], metallic: 0.85, roughness: 0.35 }, // not 1: the test wants no black pixel, and a metal facing only the ambient is black
    lights: stageRig,
    camera: front,
  },
  {
    // A dielectric with its own base-colour map and occlusion, in mockup mode with a region slot on
    // the label the whole surface carries: the model's material ignores the mode (nothing fades there).
    name: 'model-pbr-dielectric-ao',
    mode: 'mockup', useTangent: true, toneMapping: 'pbrNeutral', exposure: 1.5,
    surface: { ...baseSurface, diffuseSrgb8: [30, 200, 40] }, atlasSrgb8: [128, 128, 128],
    modelPbr: { baseColorFactor: [1, 0.9, 0.8], metallic: 0, roughness: 0.6, baseMapSrgb8: [180, 120, 80], occlusion: { byte: 100, strength: 0.8 } },
    lights: [
      { type: 'directional', kelvin: 5000, intensity: 2.5, position: [0.5, 1, 2], target: [0, 0, 0] },
      { type: 'hemisphere', kelvin: 9000, intensity: 0.3, groundKelvin: 3000, groundIntensity: 0.15 },
    ],
    camera: front,
  },
];

function texture1x1(rgba: number[], srgb: boolean, nearest = false): DataTexture {
  const t = new DataTexture(new Uint8Array(rgba), 1, 1, RGBAFormat, UnsignedByteType);
  t.colorSpace = srgb ? SRGBColorSpace : NoColorSpace;
  if (nearest) {
    t.magFilter = NearestFilter;
    t.minFilter = NearestFilter;
  }
  t.needsUpdate = true;
  return t;
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

export interface BrdfSceneResult {
  name: string;
  scene: BrdfScene;
  width: number;
  height: number;
  /** Rows bottom-up (gl.readPixels order), base64 of the raw bytes. */
  srgb8: string;
  positionWorld: string;
  normal: string;
  tangent: string;
  bitangent: string;
  radianceLinear: string;
}

/** Region blending check: the patch seen from straight above, diffuse-only, a 4x1 label texture. */
export interface RegionsResult {
  width: number;
  height: number;
  srgb8: string;
  /** Labels of the 4 texels, left to right (u = 0..1). */
  labels: number[];
  /** slot -> label and mockup layer (-1: keeps the atlas colour). */
  slots: { label: number; mockupLayer: number }[];
  layerDiffuseSrgb8: [number, number, number][];
  atlasSrgb8: [number, number, number];
}

declare global {
  interface Window {
    brdfTest?: { scenes: BrdfSceneResult[]; regions: RegionsResult; maxTextures: number };
  }
}

const grey1x1 = (v: number[]) => ({ width: 1, height: 1, channels: v.length, data: new Uint8Array(v) });

function renderRegions(renderer: WebGLRenderer, material: FugitiveMaterial, scene: Scene, hide: Mesh, target: WebGLRenderTarget): RegionsResult {
  const labels = [1, 2, 0, 3];
  const slots = [{ label: 1, mockupLayer: 0 }, { label: 2, mockupLayer: 1 }, { label: 3, mockupLayer: -1 }];
  const layerDiffuseSrgb8: [number, number, number][] = [[220, 40, 40], [40, 200, 60]];
  const atlasSrgb8: [number, number, number] = [100, 100, 200];
  const arrays = packMockupTextures(layerDiffuseSrgb8.map((d) => ({
    diffuse: grey1x1([...d, 255]),
    normal: grey1x1([128, 128, 255]),
    specular: grey1x1([255, 255, 255, 10]),
    roughness: grey1x1([80, 80, 0]),
  })));
  bindMockupTextures(material, arrays);
  const seg = new DataTexture(new Uint8Array(labels.flatMap((l) => [l, 0, 0, 255])), 4, 1, RGBAFormat, UnsignedByteType);
  seg.colorSpace = NoColorSpace;
  seg.magFilter = NearestFilter;
  seg.minFilter = NearestFilter;
  seg.needsUpdate = true;
  material.uniforms.segmentationMap.value = seg;
  material.uniforms.atlasMap.value = texture1x1([...atlasSrgb8, 255], true);
  whiteBalanceMatrix({ name: 'D65' }, material.uniforms.atlasWhiteBalance.value);
  slots.forEach((s, k) => setRegion(material, k, { label: s.label, mockupLayer: s.mockupLayer }));
  material.setFeatures({ mode: 'mockup', diffuseOnly: true, debugOutput: 'none', useTangent: false, toneMapping: 'none', modelPbr: 0 });
  // Straight down on the patch: screen x = world x (u), screen up = world -z (v).
  const half = 1.2, aspect = WIDTH / HEIGHT;
  const camera = new OrthographicCamera(-half, half, half / aspect, -half / aspect, 0.1, 10);
  camera.position.set(0, 5, 0);
  camera.up.set(0, 0, -1);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  hide.visible = false;
  const bytes = new Uint8Array(WIDTH * HEIGHT * 4);
  renderer.setRenderTarget(target);
  renderer.setClearColor(0x000000, 0);
  renderer.clear();
  renderer.render(scene, camera);
  renderer.readRenderTargetPixels(target, 0, 0, WIDTH, HEIGHT, bytes);
  hide.visible = true;
  material.setFeatures({ diffuseOnly: false });
  return { width: WIDTH, height: HEIGHT, srgb8: base64(bytes), labels, slots, layerDiffuseSrgb8, atlasSrgb8 };
}

function run(): void {
  const canvas = document.getElementById('canvas') as HTMLCanvasElement;
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(WIDTH, HEIGHT, false);
  if (!renderer.extensions.has('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');

  const byteTarget = new WebGLRenderTarget(WIDTH, HEIGHT, { type: UnsignedByteType, format: RGBAFormat, colorSpace: NoColorSpace, depthBuffer: true });
  const floatTarget = new WebGLRenderTarget(WIDTH, HEIGHT, { type: FloatType, format: RGBAFormat, depthBuffer: true });

  const material = new FugitiveMaterial();
  const plane = new PlaneGeometry(2.4, 2.4, 4, 4).rotateX(-Math.PI / 2);
  const sphere = new SphereGeometry(0.35, 96, 64).translate(0.55, 0.35, 0.1);
  const geometries: BufferGeometry[] = [plane, sphere];
  for (const g of geometries) g.computeTangents();
  const scene = new Scene();
  const meshes = geometries.map((g) => new Mesh(g, material));
  for (const m of meshes) scene.add(m);

  const results: BrdfSceneResult[] = [];
  const bytes = new Uint8Array(WIDTH * HEIGHT * 4);
  const floats = new Float32Array(WIDTH * HEIGHT * 4);
  const camera = new PerspectiveCamera(40, WIDTH / HEIGHT, 0.02, 20);

  for (const s of scenes) {
    const sf = s.surface;
    // 1 x 1 maps, or 2 x 2 ones (every layer takes the diffuse map's size) for the mip-filtering scene.
    const size = sf.roughness2x2 ? 2 : 1;
    const fill = (v: number[]) => new Uint8Array(Array.from({ length: size * size }, () => v).flat());
    const roughness = sf.roughness2x2
      ? { width: 2, height: 2, channels: 4, data: new Uint8Array(sf.roughness2x2) }
      : sf.rotationEncoding === 'doubledAngle'
        ? { width: 1, height: 1, channels: 4, data: new Uint8Array([...sf.roughnessBytes, sf.rotationAlphaByte ?? 128]) }
        : { width: 1, height: 1, channels: 3, data: new Uint8Array(sf.roughnessBytes) };
    const arrays = packMockupTextures([{
      diffuse: { width: size, height: size, channels: 4, data: fill([...sf.diffuseSrgb8, 255]) },
      normal: sf.normal2x2 ? { width: 2, height: 2, channels: 3, data: new Uint8Array(sf.normal2x2) } : { width: size, height: size, channels: 3, data: fill(sf.normalBytes) },
      specular: { width: size, height: size, channels: 4, data: fill([...sf.specularSrgb8, sf.f0Byte]) },
      roughness,
      specularColourSpace: 'srgb',
      diffuseColourSpace: sf.diffuseColourSpace ?? 'srgb',
    }]);
    bindMockupTextures(material, arrays);
    material.uniforms.atlasMap.value = texture1x1([...s.atlasSrgb8, 255], true);
    material.uniforms.segmentationMap.value = texture1x1([1, 0, 0, 255], false, true);
    whiteBalanceMatrix(s.captureIlluminant ?? { name: 'D65' }, material.uniforms.atlasWhiteBalance.value);
    setRegion(material, 0, {
      label: 1,
      mockupLayer: 0,
      uvRepeat: [sf.uvRepeat ?? 3, sf.uvRepeat ?? 3],
      rotationRangeDeg: sf.rotationRangeDeg,
      rotationEncoding: sf.rotationEncoding ?? 'angle',
      albedoMatrix: s.albedoMatrix,
      source: s.transfer ? { meanLab: s.transfer.sourceMeanLab, sdLab: s.transfer.sourceSdLab } : undefined,
      target: s.transfer ? { meanLab: s.transfer.targetMeanLab, sdLab: s.transfer.targetSdLab } : undefined,
    });
    setLights(material, s.lights);
    setViewAdaptation(material, s.viewAdaptation ?? [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    material.setExposure(s.exposure);
    camera.fov = s.camera.fovDeg;
    camera.position.set(...s.camera.position);
    camera.lookAt(...s.camera.target);
    camera.updateProjectionMatrix();
    camera.updateMatrixWorld();

    const mp = s.modelPbr;
    let modelPbr = 0;
    for (const k of ['modelMap', 'modelAoMap'] as const) material.uniforms[k].value = null;
    if (mp) {
      modelPbr = MODEL_PBR_BITS.on;
      material.uniforms.modelBaseColorFactor.value.set(...mp.baseColorFactor, 1);
      material.uniforms.modelPbrFactors.value.set(mp.metallic, mp.roughness, 1, mp.occlusion?.strength ?? 1);
      if (mp.baseMapSrgb8) {
        material.uniforms.modelMap.value = texture1x1([...mp.baseMapSrgb8, 255], true);
        modelPbr |= MODEL_PBR_BITS.map;
      }
      if (mp.occlusion) {
        material.uniforms.modelAoMap.value = texture1x1([mp.occlusion.byte, 0, 0, 255], false);
        modelPbr |= MODEL_PBR_BITS.aoMap;
      }
    }
    const features = { mode: s.mode, useTangent: s.useTangent, toneMapping: s.toneMapping, modelPbr };
    material.setFeatures({ ...features, debugOutput: 'none' });
    renderer.setRenderTarget(byteTarget);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.readRenderTargetPixels(byteTarget, 0, 0, WIDTH, HEIGHT, bytes);
    const result: Partial<BrdfSceneResult> = { name: s.name, scene: s, width: WIDTH, height: HEIGHT, srgb8: base64(bytes) };

    const passes: [FugitiveDebugOutput, keyof BrdfSceneResult][] = [
      ['position', 'positionWorld'], ['normal', 'normal'], ['tangent', 'tangent'], ['bitangent', 'bitangent'], ['radiance', 'radianceLinear'],
    ];
    for (const [debugOutput, key] of passes) {
      material.setFeatures({ ...features, debugOutput });
      renderer.setRenderTarget(floatTarget);
      renderer.clear();
      renderer.render(scene, camera);
      renderer.readRenderTargetPixels(floatTarget, 0, 0, WIDTH, HEIGHT, floats);
      (result as Record<string, unknown>)[key] = base64(new Uint8Array(floats.buffer.slice(0)));
    }
    results.push(result as BrdfSceneResult);

    // Also show it on the canvas, for the screenshot.
    material.setFeatures({ ...features, debugOutput: 'none' });
    renderer.setRenderTarget(null);
    renderer.setClearColor(0x202020, 1);
    renderer.clear();
    renderer.render(scene, camera);
    for (const t of Object.values(arrays)) t.dispose();
  }
  const regions = renderRegions(renderer, material, scene, meshes[1], byteTarget);
  renderer.setRenderTarget(null);
  window.brdfTest = { scenes: results, regions, maxTextures: renderer.capabilities.maxTextures };
}

// After the load event: rendering every scene on SwiftShader takes longer than page.goto waits for
// 'load'; the test waits for data-state instead.
setTimeout(() => {
  try {
    run();
    document.documentElement.dataset.state = 'ready';
  } catch (e) {
    document.getElementById('alert')!.textContent = String((e as Error).stack ?? e);
    document.documentElement.dataset.state = 'error';
    throw e;
  }
}, 0);
