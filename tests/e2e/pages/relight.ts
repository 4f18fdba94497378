// Browser half of tests/e2e/relightToday.test.ts (issue 14): FugitiveMaterial in today's mode with
// RELIGHT_SCAN on a flat patch seen from straight above. The atlas is 8 x 1 texels of one colour; the
// label map marks the left half as region 1 (relit through its albedo matrix), the right half not.
// No specular (fibre specular 0), no ambient: one directional
// light along the normal, so the test's CPU side can compute each half's colour.
// Also the spectral modes' per-texel restoration (issue 14): in the transfer mode with a fading curve on
// region 1, the left half shows the atlas colour restored along the curve (shaders/colourTransfer.glsl),
// which the test compares with the CPU twin (src/render/fadeRestore.ts).
import { DataTexture, Mesh, NearestFilter, NoColorSpace, OrthographicCamera, PlaneGeometry, RGBAFormat, Scene, SRGBColorSpace, UnsignedByteType, WebGLRenderer, WebGLRenderTarget } from 'three';
import { FugitiveMaterial, setFadeCurve, setLights, setRegion, whiteBalanceMatrix, type FadeCurveParams, type LightParams } from '../../../src/render/material';

const WIDTH = 160;
const HEIGHT = 40;
const TEXELS = 8;

export interface RelightCase {
  atlasSrgb8: [number, number, number];
  /** Row-major 3x3: the region's albedo matrix (relightMatrix for the light). */
  albedoMatrix: number[];
  lights: LightParams[];
  /** false: the material compiled without RELIGHT_SCAN (today's mode as before). */
  relightScan: boolean;
  /** The atlas's capture light (default D65): atlasWhiteBalance, applied before the region's relighting. */
  captureIlluminant?: { kelvin: number; locus: 'planckian' | 'daylight' };
  /** The spectral modes' restoration along this curve on region 1 (transfer mode; albedoMatrix then applies after it). */
  fade?: FadeCurveParams;
}

export interface RelightResult {
  width: number;
  height: number;
  /** Rows bottom-up (gl.readPixels order), RGBA bytes as plain numbers. */
  srgb8: number[];
}

declare global {
  interface Window {
    relightTest?: { render(c: RelightCase): RelightResult };
  }
}

function setup(): (c: RelightCase) => RelightResult {
  const canvas = document.getElementById('canvas') as HTMLCanvasElement;
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(WIDTH, HEIGHT, false);
  const target = new WebGLRenderTarget(WIDTH, HEIGHT, { type: UnsignedByteType, format: RGBAFormat, colorSpace: NoColorSpace, depthBuffer: true });
  // 4 x 1 world units over 160 x 40 px; u runs with screen x, one atlas texel per 20 px.
  const plane = new PlaneGeometry(4, 1, TEXELS, 1).rotateX(-Math.PI / 2);
  const labels = new Uint8Array(Array.from({ length: TEXELS }, (_, i) => (i < TEXELS / 2 ? 1 : 0)));
  // three.js's PlaneGeometry has v = 1 at -z (top of the screen here); the label map is one row, so v does not matter.
  const seg = new DataTexture(new Uint8Array(Array.from(labels).flatMap((l) => [l, 0, 0, 255])), TEXELS, 1, RGBAFormat, UnsignedByteType);
  seg.colorSpace = NoColorSpace;
  seg.magFilter = NearestFilter;
  seg.minFilter = NearestFilter;
  seg.needsUpdate = true;
  const material = new FugitiveMaterial();
  material.uniforms.segmentationMap.value = seg;
  material.uniforms.fibreSpecular.value.set(0, 0, 0);
  material.uniforms.fibreF0.value = 0;
  const scene = new Scene();
  scene.add(new Mesh(plane, material));
  const camera = new OrthographicCamera(-2, 2, 0.5, -0.5, 0.1, 10);
  camera.position.set(0, 5, 0);
  camera.up.set(0, 0, -1);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  return (c) => {
    const atlas = new DataTexture(new Uint8Array(Array.from({ length: TEXELS }, () => [...c.atlasSrgb8, 255]).flat()), TEXELS, 1, RGBAFormat, UnsignedByteType);
    atlas.colorSpace = SRGBColorSpace;
    atlas.needsUpdate = true;
    material.uniforms.atlasMap.value?.dispose();
    material.uniforms.atlasMap.value = atlas;
    whiteBalanceMatrix(c.captureIlluminant ?? { name: 'D65' }, material.uniforms.atlasWhiteBalance.value);
    setRegion(material, 0, { label: 1, albedoMatrix: c.albedoMatrix });
    setFadeCurve(material, 0, c.fade ?? null);
    setLights(material, c.lights);
    material.setFeatures(c.fade ? { mode: 'transfer', relightScan: false, fadeCurve: true } : { mode: 'today', relightScan: c.relightScan, fadeCurve: false });
    const bytes = new Uint8Array(WIDTH * HEIGHT * 4);
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.readRenderTargetPixels(target, 0, 0, WIDTH, HEIGHT, bytes);
    renderer.setRenderTarget(null);
    renderer.render(scene, camera);
    return { width: WIDTH, height: HEIGHT, srgb8: Array.from(bytes) };
  };
}

setTimeout(() => {
  try {
    window.relightTest = { render: setup() };
    document.documentElement.dataset.state = 'ready';
  } catch (e) {
    document.getElementById('alert')!.textContent = String((e as Error).stack ?? e);
    document.documentElement.dataset.state = 'error';
    throw e;
  }
}, 0);
