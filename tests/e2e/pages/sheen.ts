// Browser half of the sheen check (issue 18): a patch and a sphere with FugitiveMaterial, uniform
// surface from 1x1 maps plus a sheen (region slot or fibre default), seen at grazing angles; reads
// the 8-bit output and the geometry of every pixel so tests/e2e/sheen.test.ts can shade them on the
// CPU. Then the gallery environment: the mean radiance of the room as a white diffuser sees it, and
// an anisotropic, sheened scene with it on (no NaN, brighter than without).
import {
  CubeCamera, DataTexture, FloatType, Mesh, NearestFilter, NoColorSpace, NoToneMapping, PerspectiveCamera, PlaneGeometry, RGBAFormat, Scene,
  SphereGeometry, SRGBColorSpace, UnsignedByteType, WebGLCubeRenderTarget, WebGLRenderer, WebGLRenderTarget,
} from 'three';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';
import { LightProbeGenerator } from 'three/addons/lights/LightProbeGenerator.js';
import {
  FugitiveMaterial, packMockupTextures, bindMockupTextures, setLights, setRegion, setFibreSheen, whiteBalanceMatrix,
  type FugitiveDebugOutput, type FugitiveMode, type LightParams,
} from '../../../src/render/material';
import { prefilterGalleryEnvironment, setEnvironment } from '../../../src/render/galleryEnvironment';
import { evalShDiffuse, ROOM_RADIANCE_SH, shDiffuseCoefficients } from '../../../src/render/roomSh';

const WIDTH = 160;
const HEIGHT = 120;

export interface SheenScene {
  name: string;
  mode: FugitiveMode;
  useTangent: boolean;
  diffuseSrgb8: [number, number, number];
  specularSrgb8: [number, number, number];
  f0Byte: number;
  roughnessBytes: [number, number, number];
  /** Linear RGB colour and roughness; in 'today' mode the fibre default's, else region slot 0's. */
  sheen: { colour: [number, number, number]; roughness: number };
  lights: LightParams[];
  camera: { position: [number, number, number]; target: [number, number, number]; fovDeg: number };
}

const grazing = { position: [0.1, 0.09, 2.6] as [number, number, number], target: [0, 0.12, 0] as [number, number, number], fovDeg: 40 };
const low = { position: [0.3, 0.35, 2.2] as [number, number, number], target: [0.2, 0.2, 0] as [number, number, number], fovDeg: 40 };

export const SHEEN_SCENES: SheenScene[] = [
  {
    // Velvet: dark red pile, a pale rough sheen, lit from behind and the side (the rim glows).
    name: 'velvet-backlit-grazing',
    mode: 'mockup', useTangent: false, diffuseSrgb8: [110, 20, 35], specularSrgb8: [60, 60, 60], f0Byte: 10, roughnessBytes: [200, 200, 0],
    sheen: { colour: [0.9, 0.55, 0.6], roughness: 0.45 },
    lights: [
      { type: 'directional', kelvin: 6600, intensity: 5, position: [0, 0.3, -2], target: [0, 0, 0] },
      { type: 'spot', kelvin: 3500, intensity: 6, position: [-2.5, 0.4, 0.5], target: [0, 0, 0], angleDeg: 30, penumbra: 0.3 },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: grazing,
  },
  {
    // Silk: the scan's colour with a fibre-default sheen, smooth (roughness 0.2), mesh tangents.
    name: 'silk-today-fibre-sheen',
    mode: 'today', useTangent: true, diffuseSrgb8: [200, 170, 90], specularSrgb8: [255, 255, 255], f0Byte: 12, roughnessBytes: [60, 110, 40],
    sheen: { colour: [0.7, 0.7, 0.65], roughness: 0.2 },
    lights: [
      { type: 'directional', kelvin: 5000, intensity: 4, position: [0.2, 0.12, -2], target: [0, 0, 0] },
      { type: 'hemisphere', kelvin: 9000, intensity: 0.12, groundKelvin: 3000, groundIntensity: 0.05 },
    ],
    camera: grazing,
  },
  {
    // The smoothest sheen the shader resolves, white, near grazing from the front: the table's steep end.
    name: 'smooth-sheen-front-low',
    mode: 'mockup', useTangent: true, diffuseSrgb8: [30, 60, 120], specularSrgb8: [200, 200, 200], f0Byte: 20, roughnessBytes: [40, 40, 0],
    sheen: { colour: [1, 1, 1], roughness: 0.07 },
    lights: [
      { type: 'spot', kelvin: 4000, intensity: 8, position: [1.4, 0.5, 1.6], target: [0, 0, 0], angleDeg: 40, penumbra: 0.5 },
      { type: 'directional', kelvin: 6600, intensity: 2, position: [-1, 0.2, -2], target: [0, 0, 0] },
      { type: 'ambient', kelvin: 6500, intensity: 0.1 },
    ],
    camera: low,
  },
];

export interface SheenSceneResult {
  name: string;
  scene: SheenScene;
  width: number;
  height: number;
  srgb8: string;
  positionWorld: string;
  normal: string;
  tangent: string;
  bitangent: string;
  radianceLinear: string;
}

export interface EnvironmentResult {
  maxLod: number;
  /** Mean linear radiance over the sphere of a white diffuser lit by the room alone (colour 1, intensity 1). */
  whiteDiffuserMean: [number, number, number];
  /** Mean sRGB bytes of the velvet scene with the environment at intensity 1, and without it. */
  withEnvironmentMean: number;
  withoutEnvironmentMean: number;
  nonFinite: number;
  /** The room's radiance SH as three.js's LightProbeGenerator projects it here, 9 x RGB. */
  roomSh: number[][];
  /** Per test normal: E(n)/pi summed directly over the cube's texels, and from the shipped ROOM_RADIANCE_SH. */
  irradiance: { normal: number[]; direct: number[]; sh: number[] }[];
}

declare global {
  interface Window {
    sheenTest?: { scenes: SheenSceneResult[]; environment: EnvironmentResult };
  }
}

function texture1x1(rgba: number[], srgb: boolean, nearest = false): DataTexture {
  const t = new DataTexture(new Uint8Array(rgba), 1, 1, RGBAFormat, UnsignedByteType);
  t.colorSpace = srgb ? SRGBColorSpace : NoColorSpace;
  if (nearest) { t.magFilter = NearestFilter; t.minFilter = NearestFilter; }
  t.needsUpdate = true;
  return t;
}

function base64(bytes: Uint8Array): string {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

/**
 * The room's diffuse light, two independent ways: three.js's LightProbeGenerator (its SH projection)
 * and a direct cosine-weighted sum over every texel of the same cube render, with each texel's
 * direction and solid angle from the OpenGL ES cube-map rules (spec 3.8.10: major axis, then
 * s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2), not from three.js.
 */
async function roomDiffuse(renderer: WebGLRenderer): Promise<Pick<EnvironmentResult, 'roomSh' | 'irradiance'>> {
  const size = 64;
  const room = new RoomEnvironment();
  const target = new WebGLCubeRenderTarget(size, { type: FloatType, format: RGBAFormat });
  const cubeCamera = new CubeCamera(0.1, 100, target); // PMREMGenerator.fromScene's near and far
  const toneMapping = renderer.toneMapping;
  renderer.toneMapping = NoToneMapping;
  cubeCamera.update(renderer, room);
  renderer.toneMapping = toneMapping;
  const probe = await LightProbeGenerator.fromCubeRenderTarget(renderer, target);
  const roomSh = probe.sh.coefficients.map((v) => [v.x, v.y, v.z]);
  // Texel (i, j) of face f: s = (i + 0.5) / size, t = (j + 0.5) / size (readPixels row 0 is t = 0).
  const dirOf = (f: number, sc: number, tc: number): number[] => {
    switch (f) {
      case 0: return [1, -tc, -sc];
      case 1: return [-1, -tc, sc];
      case 2: return [sc, 1, tc];
      case 3: return [sc, -1, -tc];
      case 4: return [sc, -tc, 1];
      default: return [-sc, -tc, -1];
    }
  };
  const normals: number[][] = [];
  for (const x of [-1, 0, 1]) for (const y of [-1, 0, 1]) for (const z of [-1, 0, 1]) {
    if (x === 0 && y === 0 && z === 0) continue;
    const l = Math.hypot(x, y, z);
    normals.push([x / l, y / l, z / l]);
  }
  const sums = normals.map(() => [0, 0, 0]);
  const px = new Float32Array(size * size * 4);
  for (let f = 0; f < 6; f++) {
    renderer.readRenderTargetPixels(target, 0, 0, size, size, px, f);
    for (let j = 0; j < size; j++) {
      for (let i = 0; i < size; i++) {
        const d = dirOf(f, ((i + 0.5) / size) * 2 - 1, ((j + 0.5) / size) * 2 - 1);
        const l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], l = Math.sqrt(l2);
        const dOmega = (4 / (size * size)) / (l2 * l); // solid angle of the texel on the unit cube face
        const o = (j * size + i) * 4;
        for (let k = 0; k < normals.length; k++) {
          const n = normals[k];
          const c = (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / l;
          if (c <= 0) continue;
          const w = c * dOmega / Math.PI;
          for (let ch = 0; ch < 3; ch++) sums[k][ch] += px[o + ch] * w;
        }
      }
    }
  }
  target.dispose();
  room.dispose();
  const coefficients = shDiffuseCoefficients(ROOM_RADIANCE_SH);
  return { roomSh, irradiance: normals.map((normal, k) => ({ normal, direct: sums[k], sh: evalShDiffuse(coefficients, normal) })) };
}

function run(): { renderer: WebGLRenderer; environment: Omit<EnvironmentResult, 'roomSh' | 'irradiance'>; results: SheenSceneResult[] } {
  const canvas = document.getElementById('canvas') as HTMLCanvasElement;
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(WIDTH, HEIGHT, false);
  const byteTarget = new WebGLRenderTarget(WIDTH, HEIGHT, { type: UnsignedByteType, format: RGBAFormat, colorSpace: NoColorSpace, depthBuffer: true });
  const floatTarget = new WebGLRenderTarget(WIDTH, HEIGHT, { type: FloatType, format: RGBAFormat, depthBuffer: true });
  const material = new FugitiveMaterial({ sheen: true });
  const geometries = [new PlaneGeometry(2.4, 2.4, 4, 4).rotateX(-Math.PI / 2), new SphereGeometry(0.35, 96, 64).translate(0.55, 0.35, 0.1)];
  for (const g of geometries) g.computeTangents();
  const scene = new Scene();
  for (const g of geometries) scene.add(new Mesh(g, material));
  const camera = new PerspectiveCamera(40, WIDTH / HEIGHT, 0.02, 20);
  const bytes = new Uint8Array(WIDTH * HEIGHT * 4);
  const floats = new Float32Array(WIDTH * HEIGHT * 4);
  const render = (target: WebGLRenderTarget, out: Uint8Array | Float32Array): void => {
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.readRenderTargetPixels(target, 0, 0, WIDTH, HEIGHT, out);
  };
  const prepare = (s: SheenScene): void => {
    bindMockupTextures(material, packMockupTextures([{
      diffuse: { width: 1, height: 1, channels: 4, data: new Uint8Array([...s.diffuseSrgb8, 255]) },
      normal: { width: 1, height: 1, channels: 3, data: new Uint8Array([128, 128, 255]) },
      specular: { width: 1, height: 1, channels: 4, data: new Uint8Array([...s.specularSrgb8, s.f0Byte]) },
      roughness: { width: 1, height: 1, channels: 3, data: new Uint8Array(s.roughnessBytes) },
      specularColourSpace: 'srgb',
    }]));
    material.uniforms.atlasMap.value = texture1x1([...s.diffuseSrgb8, 255], true);
    material.uniforms.segmentationMap.value = texture1x1([1, 0, 0, 255], false, true);
    whiteBalanceMatrix({ name: 'D65' }, material.uniforms.atlasWhiteBalance.value);
    setRegion(material, 0, { label: 1, mockupLayer: 0, uvRepeat: [3, 3], sheen: s.mode === 'today' ? undefined : s.sheen });
    setFibreSheen(material, s.mode === 'today' ? s.sheen : undefined);
    setLights(material, s.lights);
    camera.fov = s.camera.fovDeg;
    camera.position.set(...s.camera.position);
    camera.lookAt(...s.camera.target);
    camera.updateProjectionMatrix();
    camera.updateMatrixWorld();
  };

  const results: SheenSceneResult[] = [];
  for (const s of SHEEN_SCENES) {
    prepare(s);
    const features = { mode: s.mode, useTangent: s.useTangent };
    material.setFeatures({ ...features, debugOutput: 'none' });
    render(byteTarget, bytes);
    const result: Partial<SheenSceneResult> = { name: s.name, scene: s, width: WIDTH, height: HEIGHT, srgb8: base64(bytes) };
    const passes: [FugitiveDebugOutput, keyof SheenSceneResult][] = [
      ['position', 'positionWorld'], ['normal', 'normal'], ['tangent', 'tangent'], ['bitangent', 'bitangent'], ['radiance', 'radianceLinear'],
    ];
    for (const [debugOutput, key] of passes) {
      material.setFeatures({ ...features, debugOutput });
      render(floatTarget, floats);
      (result as Record<string, unknown>)[key] = base64(new Uint8Array(floats.buffer.slice(0)));
    }
    results.push(result as SheenSceneResult);
  }

  // The environment: a white diffuser (no specular, no sheen, no other light) under the room alone.
  const env = prefilterGalleryEnvironment(renderer);
  const white: SheenScene = { ...SHEEN_SCENES[0], mode: 'mockup', diffuseSrgb8: [255, 255, 255], specularSrgb8: [0, 0, 0], f0Byte: 0, sheen: { colour: [0, 0, 0], roughness: 0.5 }, lights: [], camera: low };
  prepare(white);
  setEnvironment(material, env, [1, 1, 1], 1);
  material.setFeatures({ mode: 'mockup', useTangent: false, debugOutput: 'radiance' });
  render(floatTarget, floats);
  const mean: [number, number, number] = [0, 0, 0];
  let n = 0, nonFinite = 0;
  renderer.setRenderTarget(floatTarget);
  // The sphere's pixels only (position above the plane, y > 0.02): their normals cover a hemisphere evenly.
  const pos = new Float32Array(WIDTH * HEIGHT * 4);
  material.setFeatures({ debugOutput: 'position' });
  render(floatTarget, pos);
  material.setFeatures({ debugOutput: 'radiance' });
  render(floatTarget, floats);
  for (let i = 0; i < WIDTH * HEIGHT; i++) {
    const o = i * 4;
    if (pos[o + 3] < 0.5) continue;
    for (let c = 0; c < 3; c++) if (!Number.isFinite(floats[o + c])) nonFinite++;
    if (pos[o + 1] < 0.02) continue;
    for (let c = 0; c < 3; c++) mean[c] += floats[o + c];
    n++;
  }
  for (let c = 0; c < 3; c++) mean[c] /= Math.max(n, 1);

  // The velvet, anisotropic (ax 0.1, ay 0.6) so the bent-normal path runs, with and without the room.
  const aniso: SheenScene = { ...SHEEN_SCENES[0], roughnessBytes: [26, 153, 40], useTangent: true };
  const meanBytes = (): number => {
    material.setFeatures({ mode: 'mockup', useTangent: true, debugOutput: 'none' });
    render(byteTarget, bytes);
    let sum = 0, count = 0;
    for (let i = 0; i < bytes.length; i += 4) if (bytes[i + 3] > 0) { sum += bytes[i] + bytes[i + 1] + bytes[i + 2]; count += 3; }
    return sum / Math.max(count, 1);
  };
  prepare(aniso);
  setEnvironment(material, env, [1, 0.9, 0.8], 1);
  material.setFeatures({ debugOutput: 'radiance', mode: 'mockup', useTangent: true });
  render(floatTarget, floats);
  for (let i = 0; i < floats.length; i++) if (!Number.isFinite(floats[i])) nonFinite++;
  const withEnvironmentMean = meanBytes();
  // For the screenshot.
  renderer.setRenderTarget(null);
  renderer.setClearColor(0x202020, 1);
  renderer.clear();
  renderer.render(scene, camera);
  setEnvironment(material, null, [1, 1, 1], 0);
  const withoutEnvironmentMean = meanBytes();
  renderer.setRenderTarget(null);
  return { renderer, results, environment: { maxLod: env.maxLod, whiteDiffuserMean: mean, withEnvironmentMean, withoutEnvironmentMean, nonFinite } };
}

setTimeout(async () => {
  try {
    const { renderer, results, environment } = run();
    window.sheenTest = { scenes: results, environment: { ...environment, ...(await roomDiffuse(renderer)) } };
    document.documentElement.dataset.state = 'ready';
  } catch (e) {
    document.getElementById('alert')!.textContent = String((e as Error).stack ?? e);
    document.documentElement.dataset.state = 'error';
    throw e;
  }
}, 0);
