// Builds the three.js scene graph of one object from its validated manifest: the glTF model, its
// atlas, the segmentation atlas (baked, or segmented in a Worker when the object has none yet),
// the mockups' SVBRDF maps and one FugitiveMaterial per mesh (plus a twin for the compare view).
// Everything it creates is released by dispose(); no decoded pixels are kept once uploaded.
import {
  DataTexture,
  Group,
  type CompressedTexture,
  Mesh,
  RedFormat,
  Texture,
  UnsignedByteType,
  type Material,
  type WebGLRenderer,
} from 'three';
import { regionRulesOf, TexelLedger, checkImageFile, type ObjectManifest } from '../dataset';
import { activeBudget } from './budgetState';
import { readSegmentationPng, SEGMENTATION_DEFAULTS, fugitiveGrid, footprintTouchesFugitive, fugitiveLabelsOf, type RegionRule } from '../segmentation';
import { applyModelPbr, modelPbrSourceOf, modelTextures, type ModelPbrSource } from './modelMaterial';
import { loadGltf, configureTexture } from './loaders';
import { fetchBytes, decodeColourBitmap, bitmapRgba, imageKind } from './imagePixels';
import { loadGpuCopy, pickGpuCopy, compressedArrayFromLayers, uploadAndRelease, restorePixels, type GpuFormat, type GpuCopyPreference } from './gpuTextures';
import {
  FugitiveMaterial,
  packMockupRole,
  MOCKUP_ROLES,
  bindMockupTextures,
  whiteBalanceMatrix,
  type MockupTextureArrays,
  type MockupRole,
  type CaptureIlluminant,
} from './material';
import { regionLabStatsPair, type RegionLabStats } from './colourTransfer';
import { digestOf, recallStats, rememberStats, statsKey } from './statsMemo';
import { detailRectsOf, detailSamples, regionSamples } from './regionSamples';
import { AssetError, guarded } from './assetError';
import { buildMockups, inside, loadMockupGpuRole, loadMockupLayers, loadMockups, type MockupEntry } from './objectMockups';

export { AssetError } from './assetError';
export type { MockupEntry } from './objectMockups';
export type { MeshArrays } from './meshArrays';
import { meshArrays, type MeshArrays } from './meshArrays';
import { runJob } from '../workers/client';
import type { SegmentationJob, SegmentationJobResult } from '../workers/segmentation.worker';


/** Where a texture's GPU pixels come from: a GPU copy (ASTC 4x4 or BC7 blocks) or the decoded image. */
export type TextureSource = GpuFormat | 'image';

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
  /** Which copy of the atlas the GPU samples: a block-compressed GPU copy, or the decoded PNG/JPEG/WebP. */
  atlasSource: TextureSource;
  /** `data` is null once uploaded, unless the scene is editable (curator). */
  labels: { data: Uint8Array | null; texture: DataTexture; baked: boolean };
  /** Statistics per label id (index 0, outside every region, is not measured: count 0): of the atlas as captured, and white-balanced. */
  capturedStats: RegionLabStats[];
  balancedStats: RegionLabStats[];
  /** Issue 14: per label, an even sample of the region's white-balanced texels (linear RGB; regionSamples.ts), for its relit statistics. */
  scanSamples: (Float32Array | null)[];
  /** Per label, a sample of the region's balanced texels under its hyperspectral detail (null without one). */
  detailSamples: (Float32Array | null)[];
  mockups: MockupEntry[];
  /** Which mockup arrays come from GPU copies. */
  mockupSources: Partial<Record<MockupRole, TextureSource>>;
  /** The merged mesh arrays (tiling, area statistics, re-segmentation); only when editable. */
  mesh: MeshArrays | null;
  /** The atlas's RGBA bytes, only when editable (curator mode). */
  atlasRgba: Uint8Array | null;
  /**
   * Issue 15 item 5, per entry of `meshes`: the name of the glTF material it is drawn with (its
   * footprint holds no fugitive texel), or null where it keeps the atlas-driven FugitiveMaterial.
   */
  ownMaterials: (string | null)[];
  /** Re-decides which meshes draw their own material from the current labels and manifest.regions (editable only; setLabels calls it). */
  reclassify(): void;
  /** Problems that did not stop the object opening (a GPU copy that failed and was replaced by its image). */
  warnings: string[];
  /** The capture white balance (linear sRGB, three.js Matrix3 elements). */
  whiteBalance: ArrayLike<number>;
  /** Replaces the segmentation labels (same size) and re-measures the region statistics (editable only). */
  setLabels(labels: Uint8Array): void;
  /** Uploads (and, unless editable, drops the CPU pixels of) every texture the first frame did not need. */
  uploadRest(): void;
  /**
   * After a lost WebGL context: reads again the pixels of every texture that dropped its CPU copy
   * once uploaded, and uploads them. Resolves when the scene can draw again.
   */
  restorePixels(): Promise<void>;
  dispose(): void;
}

/** The CPU-side arrays of a scene opened with `editable: true` (the curator's); throws otherwise. */
export function editableParts(scene: ObjectScene): { labels: Uint8Array; mesh: MeshArrays; atlasRgba: Uint8Array } {
  const { labels, mesh, atlasRgba } = scene;
  if (!labels.data || !mesh || !atlasRgba) throw new Error(`${scene.id} was opened for viewing, not editing (its CPU copies are dropped)`);
  return { labels: labels.data, mesh, atlasRgba };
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
    ...SEGMENTATION_DEFAULTS,
  };
  return runJob<SegmentationJob, SegmentationJobResult>(
    () => new Worker(new URL('../workers/segmentation.worker.ts', import.meta.url), { type: 'module' }),
    job,
    [],
    onProgress,
  );
}

/** Re-reads what an uploaded-and-released scene dropped: the atlas, baked labels and mockup arrays. */
async function reloadPixels(
  manifest: ObjectManifest,
  baseUrl: URL,
  renderer: WebGLRenderer,
  atlas: { texture: Texture; source: TextureSource },
  labels: DataTexture | null,
  arrays: MockupTextureArrays | null,
  sources: Partial<Record<MockupRole, TextureSource>>,
  alive: () => boolean,
): Promise<void> {
  // A scene closed while its pixels were being read must not upload anything again.
  const put = (texture: Texture, from: Parameters<typeof restorePixels>[1]): void => {
    if (alive()) restorePixels(texture, from, renderer);
    else if ((from as ImageBitmap).close) (from as ImageBitmap).close();
  };
  const atlasPath = manifest.model.atlas.path;
  if (atlas.source !== 'image') {
    const fresh = await loadGpuCopy(inside(baseUrl, manifest.model.atlas.gpu![atlas.source]!), atlas.source);
    put(atlas.texture, fresh);
  } else {
    const bytes = await fetchBytes(inside(baseUrl, atlasPath));
    put(atlas.texture, await decodeColourBitmap(bytes, atlasPath));
  }
  if (labels) put(labels, (await readSegmentationPng(await fetchBytes(inside(baseUrl, manifest.segmentation!.path)))).labels);
  if (arrays) {
    const specs = manifest.mockups ?? [];
    const needImages = MOCKUP_ROLES.some((r) => sources[r] === 'image');
    const data = needImages ? await loadMockups(manifest, baseUrl) : null;
    for (const role of MOCKUP_ROLES) {
      const source = sources[role]!;
      if (source !== 'image') {
        const layers = await loadMockupLayers(specs, role, source, baseUrl);
        put(arrays[role], compressedArrayFromLayers(layers));
        layers.forEach((t) => t.dispose());
      } else {
        put(arrays[role], packMockupRole(data!.images, role));
      }
    }
  }
}

export interface OpenOptions {
  onProgress?: (fraction: number, stage?: string) => void;
  /**
   * Keep what editing needs (curator mode): the atlas's RGBA bytes, the labels, the mesh arrays and
   * every texture's CPU copy. Otherwise each texture's pixels are dropped once it is uploaded (the
   * atlas at once, the rest on first use or uploadRest()); restorePixels() reads them again after a
   * lost context; the arrays are not kept.
   */
  editable?: boolean;
  /** Which GPU copies (block-compressed KTX2s) to sample; default the best this GPU supports. */
  gpuCopies?: GpuCopyPreference;
}

export async function openObjectScene(
  manifest: ObjectManifest,
  baseUrl: URL,
  renderer: WebGLRenderer,
  options: OpenOptions = {},
): Promise<ObjectScene> {
  const modelPath = manifest.model.gltf;
  const atlasPath = manifest.model.atlas.path;
  const gpuCopies = options.gpuCopies ?? 'auto';
  const atlasCopy = pickGpuCopy(manifest.model.atlas.gpu, renderer, gpuCopies);
  const atlasCopyField = atlasCopy ? `model.atlas.gpu.${atlasCopy.format} (${atlasCopy.path})` : '';
  const segPath = manifest.segmentation?.path;
  const warnings: string[] = [];
  // Every texture of this object counts against one total, checked from headers before decoding.
  const budget = activeBudget();
  const ledger = new TexelLedger(budget);
  const { widthPx, heightPx } = manifest.model.atlas;
  const [gltf, { bitmap: atlasBitmap, digest: atlasDigest }, atlasGpu, segBytes, mockupData] = await Promise.all([
    guarded(modelPath, () => loadGltf(inside(baseUrl, modelPath), renderer)),
    guarded(atlasPath, async () => {
      const bytes = await fetchBytes(inside(baseUrl, atlasPath));
      // Any image format the app reads (an unknown one refused by its signature and name). OpenEXR and
      // Radiance HDR atlases are read as colour maps (clamped, sRGB-encoded), as bake reads them.
      imageKind(bytes, atlasPath);
      const header = checkImageFile(bytes, budget, 'the atlas');
      if (header.width !== widthPx || header.height !== heightPx) {
        throw new Error(`is ${header.width} x ${header.height} px but object.json says ${widthPx} x ${heightPx}`);
      }
      ledger.add(header.width * header.height, 'the atlas');
      const [bitmap, digest] = await Promise.all([decodeColourBitmap(bytes, atlasPath), digestOf(bytes)]);
      return { bitmap, digest };
    }),
    atlasCopy
      ? guarded(atlasCopyField, () => loadGpuCopy(inside(baseUrl, atlasCopy.path), atlasCopy.format)).catch((e: Error) => {
          warnings.push(`${e.message}; the atlas image ${atlasPath} is used instead`);
          return null;
        })
      : Promise.resolve(null),
    segPath
      ? guarded(segPath, async () => {
          // The label image's size is checked from its header, before it is decoded.
          const bytes = await fetchBytes(inside(baseUrl, segPath));
          const header = checkImageFile(bytes, budget, 'the segmentation');
          if (header.width !== widthPx || header.height !== heightPx) {
            throw new Error(`is ${header.width} x ${header.height} px but the atlas ${atlasPath} is ${widthPx} x ${heightPx}: they must share one UV space`);
          }
          ledger.add(header.width * header.height, 'the segmentation');
          return bytes;
        })
      : Promise.resolve(null),
    loadMockups(manifest, baseUrl, ledger),
  ]);
  const created: { dispose(): void }[] = [];
  const keep = <T extends { dispose(): void }>(x: T): T => {
    created.push(x);
    return x;
  };
  let gpuAtlas: CompressedTexture | null = atlasGpu;
  try {
    const width = atlasBitmap.width;
    const height = atlasBitmap.height;
    if ((widthPx && width !== widthPx) || (heightPx && height !== heightPx)) {
      throw new AssetError(atlasPath, `is ${width} x ${height} px but object.json says ${widthPx} x ${heightPx}`);
    }
    if (gpuAtlas && (gpuAtlas.image.width !== width || gpuAtlas.image.height !== height)) {
      warnings.push(`${atlasCopyField}: is ${gpuAtlas.image.width} x ${gpuAtlas.image.height} px but the atlas ${atlasPath} is ${width} x ${height}; the atlas image is used instead`);
      gpuAtlas.dispose();
      gpuAtlas = null;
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

    const regionCount = manifest.regions?.length ?? 0;
    // No stated capture light: the atlas is taken as already balanced to D65 (identity).
    const wb = whiteBalanceMatrix((manifest.model.captureIlluminant ?? { name: 'D65' }) as CaptureIlluminant);
    const baked = segBytes !== null;
    const rects = detailRectsOf(manifest);
    const key = statsKey(atlasDigest, baked ? await digestOf(segBytes) : null, wb.elements, regionCount, JSON.stringify(rects));
    const recalled = recallStats(key);
    const editable = options.editable ?? false;
    // The atlas pixels are read once, for the segmentation (if needed), the colour statistics (unless
    // these very files were measured before) and the curator's edits.
    const rgba = recalled && !editable ? null : bitmapRgba(atlasBitmap);
    let labels: Uint8Array;
    if (segBytes) {
      const decoded = await guarded(segPath!, () => readSegmentationPng(segBytes));
      if (decoded.width !== width || decoded.height !== height) {
        throw new AssetError(segPath!, `is ${decoded.width} x ${decoded.height} px but the atlas ${atlasPath} is ${width} x ${height}: they must share one UV space`);
      }
      labels = decoded.labels;
    } else {
      const job = segmentInWorker(rgba!.slice(), width, height, regionRulesOf(manifest, { requireSome: false }), mesh, options.onProgress);
      labels = (await job.promise).labels;
    }
    const measured = recalled ?? {
      ...regionLabStatsPair(rgba!, labels, regionCount, wb.elements, 1),
      samples: regionSamples(rgba!, labels, regionCount, wb.elements),
      detailSamples: detailSamples(rgba!, labels, width, height, regionCount, rects, wb.elements),
    };
    if (!recalled) rememberStats(key, measured);
    const { captured: capturedStats, balanced: balancedStats } = measured;
    const scanSamples = measured.samples ?? regionSamples(rgba ?? bitmapRgba(atlasBitmap), labels, regionCount, wb.elements);
    const detailSamplesByLabel = measured.detailSamples ?? detailSamples(rgba ?? bitmapRgba(atlasBitmap), labels, width, height, regionCount, rects, wb.elements);

    let atlas: Texture;
    if (gpuAtlas) {
      atlas = keep(gpuAtlas);
      atlas.name = `atlas ${atlasCopy!.path} (${atlasCopy!.format})`;
      configureTexture(atlas, { role: 'baseColour' });
      atlas.generateMipmaps = false; // the file carries its mip chain; compressed levels cannot be generated
      atlasBitmap.close(); // read once for the statistics; the GPU samples the compressed copy
    } else {
      atlas = keep(new Texture(atlasBitmap));
      atlas.name = `atlas ${atlasPath}`;
      configureTexture(atlas, { role: 'baseColour' });
    }
    const atlasSource: TextureSource = gpuAtlas ? atlasCopy!.format : 'image';
    const labelTex = keep(labelTexture(labels, width, height));
    labelTex.name = `segmentation ${segPath ?? '(segmented on load)'}`;

    const compressed: Partial<Record<MockupRole, Texture>> = {};
    const mockupSources: Partial<Record<MockupRole, TextureSource>> = {};
    const firstDiffuse = mockupData.images[0]?.diffuse;
    if (firstDiffuse) {
      const roles = await Promise.all(MOCKUP_ROLES.map((role) => loadMockupGpuRole(mockupData.specs, role, baseUrl, renderer, firstDiffuse, warnings, gpuCopies)));
      roles.forEach((t, k) => {
        if (!t) return;
        compressed[MOCKUP_ROLES[k]] = t.texture;
        mockupSources[MOCKUP_ROLES[k]] = t.format;
      });
    }
    const { arrays, mockups, fibre } = buildMockups(mockupData, compressed, mesh, manifest.model.metresPerUnit ?? 1);
    if (arrays) for (const t of Object.values(arrays)) keep(t);
    if (arrays) for (const role of MOCKUP_ROLES) mockupSources[role] ??= 'image';
    const materials: FugitiveMaterial[] = [];
    const compareMaterials: FugitiveMaterial[] = [];
    // Issue 15 item 5: each textured mesh's own glTF material, and whether its UV footprint touches a
    // fugitive label (then it keeps the atlas-driven material, exactly as before).
    const ownSources: (ModelPbrSource | null)[] = textured.map((m) => modelPbrSourceOf(m));
    const footprints = textured.map((m) => {
      const uv = m.geometry.getAttribute('uv');
      const uvs = new Float32Array(uv.count * 2);
      for (let i = 0; i < uv.count; i++) {
        uvs[2 * i] = uv.getX(i);
        uvs[2 * i + 1] = uv.getY(i);
      }
      return { uvs, indices: m.geometry.index ? m.geometry.index.array : null };
    });
    const classify = (labelData: Uint8Array, regions: ObjectManifest['regions']): (ModelPbrSource | null)[] => {
      const grid = fugitiveGrid(labelData, width, height, fugitiveLabelsOf(regions ?? []), 4);
      return ownSources.map((s, i) => (s && !footprintTouchesFugitive(footprints[i], grid) ? s : null));
    };
    const own = classify(labels, manifest.regions);
    // Their textures count against the object's budget (and, bound as uniforms, in the GPU memory
    // figures); a viewing scene keeps only those a mesh draws with, an editable one all of them (its
    // labels may change).
    const usedTextures = modelTextures(editable ? ownSources : own);
    for (const t of usedTextures) {
      const img = t.image as { width?: number; height?: number } | null;
      ledger.add((img?.width ?? 0) * (img?.height ?? 0), `the model's texture ${t.name || t.uuid}`);
      keep(t);
      keep({ dispose: () => (t.image as ImageBitmap | null)?.close?.() });
    }
    for (const m of meshes) {
      const old = Array.isArray(m.material) ? m.material : [m.material];
      // The three.js materials are never drawn (their textures, where used, are kept above).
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
      const twin = make();
      const source = own[materials.length];
      applyModelPbr(primary, source);
      applyModelPbr(twin, source);
      m.material = primary;
      materials.push(primary);
      compareMaterials.push(twin);
    }
    if (!editable) for (let i = 0; i < ownSources.length; i++) if (!own[i]) ownSources[i] = null; // not used again

    // Visitor and kiosk: every texture goes to the GPU now and its CPU copy is dropped (the labels
    // only when they can be read again from the baked file).
    const releasedLabels = !editable && baked;
    // The atlas now (the first frame samples it); the labels and mockup arrays on first use or when
    // uploadRest() runs, right after the first frame, so the object appears sooner.
    const rest: Texture[] = [...(releasedLabels ? [labelTex] : []), ...(arrays ? Object.values(arrays) : [])];
    if (!editable) {
      uploadAndRelease(atlas, renderer);
      for (const t of rest) uploadAndRelease(t, renderer, false);
    }

    const root = new Group();
    root.name = `object:${manifest.id}`;
    let scene: ObjectScene;
    let disposed = false;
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
      atlasSource,
      labels: { data: releasedLabels ? null : labels, texture: labelTex, baked },
      capturedStats,
      balancedStats,
      scanSamples,
      detailSamples: detailSamplesByLabel,
      mockups,
      mockupSources,
      mesh: editable ? mesh : null,
      atlasRgba: editable ? rgba : null,
      ownMaterials: own.map((s) => (s ? s.name || '(unnamed glTF material)' : null)),
      reclassify: () => {
        if (!scene.labels.data) throw new Error('reclassify needs an editable scene (open with editable: true)');
        const next = classify(scene.labels.data, scene.manifest.regions);
        next.forEach((s, i) => {
          applyModelPbr(materials[i], s);
          applyModelPbr(compareMaterials[i], s);
        });
        scene.ownMaterials = next.map((s) => (s ? s.name || '(unnamed glTF material)' : null));
      },
      warnings,
      whiteBalance: wb.elements,
      setLabels: (next: Uint8Array) => {
        if (next.length !== width * height) throw new RangeError(`labels: ${next.length} texels for a ${width} x ${height} atlas`);
        if (!scene.atlasRgba || !scene.labels.data) throw new Error('setLabels needs an editable scene (open with editable: true)');
        scene.labels.data.set(next);
        scene.labels.texture.needsUpdate = true;
        ({ captured: scene.capturedStats, balanced: scene.balancedStats } = regionLabStatsPair(scene.atlasRgba, next, regionCount, wb.elements, 1));
        scene.scanSamples = regionSamples(scene.atlasRgba, next, regionCount, wb.elements);
        scene.detailSamples = detailSamples(scene.atlasRgba, next, width, height, regionCount, rects, wb.elements);
        scene.reclassify();
      },
      uploadRest: () => {
        if (!editable && !disposed) for (const t of rest) if (!t.userData.released) renderer.initTexture(t);
      },
      restorePixels: () =>
        editable
          ? Promise.resolve()
          : reloadPixels(manifest, baseUrl, renderer, { texture: atlas, source: atlasSource }, releasedLabels ? labelTex : null, arrays, mockupSources, () => !disposed),
      dispose: () => {
        disposed = true;
        created.forEach((c) => c.dispose());
        if (!gpuAtlas) (atlas.image as ImageBitmap | null)?.close?.();
      },
    };
    return scene;
  } catch (e) {
    created.forEach((c) => c.dispose());
    atlasBitmap.close();
    gpuAtlas?.dispose();
    throw e;
  }
}

