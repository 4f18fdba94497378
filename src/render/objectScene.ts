// Builds the three.js scene graph of one object from its validated manifest: the glTF model, its
// atlas, the segmentation atlas (baked, or segmented in a Worker when the object has none yet),
// the mockups' SVBRDF maps and one FugitiveMaterial per mesh (plus a twin for the compare view).
// Everything it creates is released by dispose(); no decoded pixels are kept once uploaded.
import {
  DataTexture,
  Group,
  Mesh,
  RedFormat,
  Texture,
  UnsignedByteType,
  type BufferGeometry,
  type Material,
  type WebGLRenderer,
} from 'three';
import type { MockupSpec, ObjectManifest } from '../dataset';
import { decodeSegmentationPng, type RegionRule } from '../segmentation';
import { applyMatrix3ToRgba8 } from './whiteBalancePixels';
import { loadGltf, configureTexture } from './loaders';
import { fetchBytes, decodeImage, decodeBitmap, bitmapRgba, toRgba8, imageKind } from './imagePixels';
import {
  FugitiveMaterial,
  packMockupTextures,
  bindMockupTextures,
  uvRepeatForPhysicalSize,
  whiteBalanceMatrix,
  type MockupMapImages,
  type MockupTextureArrays,
  type CaptureIlluminant,
} from './material';
import { regionLabStats, type RegionLabStats } from './colourTransfer';
import { fibreDefaultsFrom } from './fibreDefaults';
import { runJob } from '../workers/client';
import type { SegmentationJob, SegmentationJobResult } from '../workers/segmentation.worker';

export interface MeshArrays {
  positions: Float32Array;
  uvs: Float32Array;
  indices: Uint32Array;
}

export interface MockupEntry {
  spec: MockupSpec;
  layer: number;
  uvRepeat: [number, number];
  /** CIELAB statistics of its diffuse map (the "keep pattern" target). */
  diffuseStats: RegionLabStats;
}

export interface ObjectScene {
  id: string;
  title: string;
  manifest: ObjectManifest;
  baseUrl: URL;
  root: Group;
  meshes: Mesh[];
  /** One per textured mesh; `compareMaterials[i]` is its twin for the right side of the wipe. */
  materials: FugitiveMaterial[];
  compareMaterials: FugitiveMaterial[];
  atlas: Texture;
  atlasSize: { width: number; height: number };
  labels: { data: Uint8Array; texture: DataTexture; baked: boolean };
  /** Statistics per label id (index 0 = not fugitive): of the atlas as captured, and white-balanced. */
  capturedStats: RegionLabStats[];
  balancedStats: RegionLabStats[];
  mockups: MockupEntry[];
  mesh: MeshArrays;
  /** The atlas's RGBA bytes, only when opened with keepAtlasPixels (curator mode). */
  atlasRgba: Uint8Array | null;
  /** The capture white balance (linear sRGB, three.js Matrix3 elements). */
  whiteBalance: ArrayLike<number>;
  /** Replaces the segmentation labels (same size) and re-measures the region statistics. */
  setLabels(labels: Uint8Array): void;
  dispose(): void;
}

export class AssetError extends Error {
  constructor(readonly asset: string, reason: string) {
    super(`${asset}: ${reason}`);
    this.name = 'AssetError';
  }
}

async function guarded<T>(asset: string, load: () => Promise<T>): Promise<T> {
  try {
    return await load();
  } catch (e) {
    if (e instanceof AssetError) throw e;
    const reason = (e as Error)?.message || (e instanceof Event ? 'the file could not be fetched or decoded' : String(e));
    throw new AssetError(asset, reason);
  }
}

/** Positions, UVs and indices of every textured mesh, merged (for tiling, area and segmentation). */
function meshArrays(meshes: Mesh[]): MeshArrays {
  const parts = meshes.map((m) => m.geometry as BufferGeometry);
  let vertices = 0;
  let indexCount = 0;
  for (const g of parts) {
    vertices += g.getAttribute('position').count;
    indexCount += g.index ? g.index.count : g.getAttribute('position').count;
  }
  const positions = new Float32Array(vertices * 3);
  const uvs = new Float32Array(vertices * 2);
  const indices = new Uint32Array(indexCount);
  let v = 0;
  let k = 0;
  for (const g of parts) {
    const p = g.getAttribute('position');
    const t = g.getAttribute('uv');
    for (let i = 0; i < p.count; i++) {
      positions[(v + i) * 3] = p.getX(i);
      positions[(v + i) * 3 + 1] = p.getY(i);
      positions[(v + i) * 3 + 2] = p.getZ(i);
      uvs[(v + i) * 2] = t.getX(i);
      uvs[(v + i) * 2 + 1] = t.getY(i);
    }
    const n = g.index ? g.index.count : p.count;
    for (let i = 0; i < n; i++) indices[k + i] = (g.index ? g.index.getX(i) : i) + v;
    v += p.count;
    k += n;
  }
  return { positions, uvs, indices };
}

function rulesOf(manifest: ObjectManifest): RegionRule[] {
  return (manifest.regions ?? []).map((r) => ({ id: r.id, boxes: r.rule.boxes, priority: r.priority ?? 0 }));
}

function labelTexture(labels: Uint8Array, width: number, height: number): DataTexture {
  const t = new DataTexture(labels, width, height, RedFormat, UnsignedByteType);
  t.unpackAlignment = 1; // one byte per texel: rows need not be 4-byte aligned
  configureTexture(t, { role: 'labels' });
  return t;
}

/** Segments the atlas in a Worker (the page stays responsive) when no segmentation atlas is baked. */
export function segmentInWorker(
  rgba: Uint8Array,
  width: number,
  height: number,
  rules: RegionRule[],
  mesh: MeshArrays,
  onProgress?: (fraction: number, stage?: string) => void,
) {
  const job: SegmentationJob = {
    rgba,
    width,
    height,
    rules,
    uvs: mesh.uvs,
    indices: mesh.indices,
    openRadius: 2,
    closeRadius: 2,
    minComponentTexels: 64,
    maxHoleTexels: 64,
    gutterPx: 8,
  };
  return runJob<SegmentationJob, SegmentationJobResult>(
    () => new Worker(new URL('../workers/segmentation.worker.ts', import.meta.url), { type: 'module' }),
    job,
    [],
    onProgress,
  );
}

async function loadMockups(manifest: ObjectManifest, baseUrl: URL): Promise<{ images: MockupMapImages[]; specs: MockupSpec[] }> {
  const specs = manifest.mockups ?? [];
  const images = await Promise.all(
    specs.map(async (m, i) => {
      const load = async (role: keyof MockupSpec['maps']) => {
        const map = m.maps[role];
        // Diffuse (and sRGB-declared specular) arrays are decoded as sRGB by the GPU.
        const srgb = role === 'diffuse' || (role === 'specular' && map.colourSpace !== 'linear');
        return guarded(`mockups[${i}].maps.${role} (${map.path})`, async () => decodeImage(await fetchBytes(new URL(map.path, baseUrl).href), map.path, srgb));
      };
      const [diffuse, normal, specular, roughness] = await Promise.all([load('diffuse'), load('normal'), load('specular'), load('roughness')]);
      return { diffuse, normal, specular, roughness, specularColourSpace: m.maps.specular.colourSpace } satisfies MockupMapImages;
    }),
  );
  return { images, specs };
}

/**
 * Packs the decoded mockup maps into texture arrays and measures what the materials need from them.
 * Its own function so that no closure of openObjectScene keeps the decoded pixels alive once uploaded.
 */
function buildMockups(
  data: { images: MockupMapImages[]; specs: MockupSpec[] },
  mesh: MeshArrays,
  metresPerUnit: number,
): { arrays: MockupTextureArrays | null; mockups: MockupEntry[]; fibre: ReturnType<typeof fibreDefaultsFrom> } {
  if (!data.images.length) return { arrays: null, mockups: [], fibre: null };
  const arrays = packMockupTextures(data.images);
  for (const [role, t] of Object.entries(arrays)) t.name = `mockups ${role} (${data.specs.length} layers)`;
  const mockups = data.specs.map((spec, layer): MockupEntry => {
    const img = data.images[layer].diffuse;
    const stats = regionLabStats(toRgba8(img), new Uint8Array(img.width * img.height).fill(1), 1)[1];
    return {
      spec,
      layer,
      uvRepeat: uvRepeatForPhysicalSize(mesh.positions, mesh.uvs, mesh.indices, metresPerUnit, spec.sizeMm),
      diffuseStats: stats,
    };
  });
  return { arrays, mockups, fibre: fibreDefaultsFrom(data.specs, data.images) };
}

export interface OpenOptions {
  onProgress?: (fraction: number, stage?: string) => void;
  /** Keep the atlas's RGBA bytes (the curator re-segments and re-measures); otherwise dropped. */
  keepAtlasPixels?: boolean;
}

export async function openObjectScene(
  manifest: ObjectManifest,
  baseUrl: URL,
  renderer: WebGLRenderer,
  options: OpenOptions = {},
): Promise<ObjectScene> {
  const modelPath = manifest.model.gltf;
  const atlasPath = manifest.model.atlas.path;
  const segPath = manifest.segmentation?.path;
  const [gltf, atlasBitmap, segBytes, mockupData] = await Promise.all([
    guarded(modelPath, () => loadGltf(new URL(modelPath, baseUrl).href, renderer)),
    guarded(atlasPath, async () => {
      const bytes = await fetchBytes(new URL(atlasPath, baseUrl).href);
      const kind = imageKind(bytes, atlasPath);
      if (kind === 'exr' || kind === 'hdr') throw new Error('an atlas must be an 8-bit sRGB image (PNG, JPEG or WebP), not a float image');
      return decodeBitmap(bytes, `image/${kind}`);
    }),
    segPath ? guarded(segPath, () => fetchBytes(new URL(segPath, baseUrl).href)) : Promise.resolve(null),
    loadMockups(manifest, baseUrl),
  ]);
  const created: { dispose(): void }[] = [];
  const keep = <T extends { dispose(): void }>(x: T): T => {
    created.push(x);
    return x;
  };
  try {
    const width = atlasBitmap.width;
    const height = atlasBitmap.height;
    const { widthPx, heightPx } = manifest.model.atlas;
    if ((widthPx && width !== widthPx) || (heightPx && height !== heightPx)) {
      throw new AssetError(atlasPath, `is ${width} x ${height} px but object.json says ${widthPx} x ${heightPx}`);
    }
    const meshes: Mesh[] = [];
    gltf.scene.traverse((o) => {
      if ((o as Mesh).isMesh) meshes.push(o as Mesh);
    });
    if (meshes.length === 0) throw new AssetError(modelPath, 'contains no mesh');
    const textured = meshes.filter((m) => m.geometry.getAttribute('uv'));
    if (textured.length === 0) throw new AssetError(modelPath, 'has no texture coordinates (TEXCOORD_0), so the atlas cannot be applied');
    for (const m of meshes) {
      m.geometry.name ||= `${modelPath} ${m.name || 'mesh'}`;
      keep(m.geometry);
    }
    const mesh = meshArrays(textured);

    // The atlas pixels are read once, for the segmentation (if needed) and the colour statistics.
    const rgba = bitmapRgba(atlasBitmap);
    let labels: Uint8Array;
    const baked = segBytes !== null;
    if (segBytes) {
      const decoded = guardedSync(segPath!, () => decodeSegmentationPng(segBytes));
      if (decoded.width !== width || decoded.height !== height) {
        throw new AssetError(segPath!, `is ${decoded.width} x ${decoded.height} px but the atlas ${atlasPath} is ${width} x ${height}: they must share one UV space`);
      }
      labels = decoded.labels;
    } else {
      const job = segmentInWorker(rgba.slice(), width, height, rulesOf(manifest), mesh, options.onProgress);
      labels = (await job.promise).labels;
    }
    const regionCount = manifest.regions?.length ?? 0;
    // No stated capture light: the atlas is taken as already balanced to D65 (identity).
    const wb = whiteBalanceMatrix((manifest.model.captureIlluminant ?? { name: 'D65' }) as CaptureIlluminant);
    const capturedStats = regionLabStats(rgba, labels, regionCount);
    const balancedStats = regionLabStats(applyMatrix3ToRgba8(rgba, wb.elements), labels, regionCount);

    const atlas = keep(new Texture(atlasBitmap));
    atlas.name = `atlas ${atlasPath}`;
    configureTexture(atlas, { role: 'baseColour' });
    const labelTex = keep(labelTexture(labels, width, height));
    labelTex.name = `segmentation ${segPath ?? '(segmented on load)'}`;

    const { arrays, mockups, fibre } = buildMockups(mockupData, mesh, manifest.model.metresPerUnit ?? 1);
    if (arrays) for (const t of Object.values(arrays)) keep(t);
    const materials: FugitiveMaterial[] = [];
    const compareMaterials: FugitiveMaterial[] = [];
    for (const m of meshes) {
      const old = Array.isArray(m.material) ? m.material : [m.material];
      old.forEach((x: Material) => x.dispose());
      if (!m.geometry.getAttribute('uv')) continue;
      const useTangent = !!m.geometry.getAttribute('tangent');
      const make = () => {
        const mat = keep(new FugitiveMaterial({ useTangent }));
        mat.uniforms.atlasMap.value = atlas;
        mat.uniforms.segmentationMap.value = labelTex;
        mat.uniforms.atlasWhiteBalance.value.copy(wb);
        if (arrays) bindMockupTextures(mat, arrays);
        if (fibre) {
          mat.uniforms.fibreSpecular.value.set(...fibre.specularLinear);
          mat.uniforms.fibreF0.value = fibre.f0;
          mat.uniforms.fibreRoughness.value.set(fibre.alphaX, fibre.alphaY, fibre.rotationRad);
        }
        return mat;
      };
      const primary = make();
      m.material = primary;
      materials.push(primary);
      compareMaterials.push(make());
    }

    const root = new Group();
    root.name = `object:${manifest.id}`;
    let scene: ObjectScene;
    gltf.scene.scale.setScalar(manifest.model.metresPerUnit ?? 1);
    root.add(gltf.scene);
    scene = {
      id: manifest.id,
      title: manifest.title,
      manifest,
      baseUrl,
      root,
      meshes: textured,
      materials,
      compareMaterials,
      atlas,
      atlasSize: { width, height },
      labels: { data: labels, texture: labelTex, baked },
      capturedStats,
      balancedStats,
      mockups,
      mesh,
      atlasRgba: options.keepAtlasPixels ? rgba : null,
      whiteBalance: wb.elements,
      setLabels: (next: Uint8Array) => {
        if (next.length !== width * height) throw new RangeError(`labels: ${next.length} texels for a ${width} x ${height} atlas`);
        if (!scene.atlasRgba) throw new Error('setLabels needs the atlas pixels (open with keepAtlasPixels)');
        scene.labels.data.set(next);
        scene.labels.texture.needsUpdate = true;
        scene.capturedStats = regionLabStats(scene.atlasRgba, next, regionCount);
        scene.balancedStats = regionLabStats(applyMatrix3ToRgba8(scene.atlasRgba, wb.elements), next, regionCount);
      },
      dispose: () => {
        created.forEach((c) => c.dispose());
        atlasBitmap.close();
      },
    };
    return scene;
  } catch (e) {
    created.forEach((c) => c.dispose());
    atlasBitmap.close();
    throw e;
  }
}

function guardedSync<T>(asset: string, fn: () => T): T {
  try {
    return fn();
  } catch (e) {
    throw new AssetError(asset, (e as Error).message);
  }
}
