// The core of `fadeatlas init`, with no file system: a model's bytes (and a reader for the files it
// names) in; the object folder's files (object.json, atlas.png, model.glb) out, in memory. The CLI
// (tools/init) writes them to disk; the browser's init worker hands them to the curator.
import { encode } from 'fast-png';
import { getBounds, type PlatformIO, type Primitive } from '@gltf-transform/core';
import { serializeObject, validateObject, formatProblems, loadObject, ManifestError, modelSizeWarning, type ObjectManifest } from '../dataset';
import { readModelFiles, type ModelKind, type ReadFile } from './modelFiles';
import { baseColourSource, variantNames, type BaseColourSource } from './baseColourSource';
import { uvSetsOf, uvSetStats, chooseUvSet, fits, type UvSetStats } from './uvSets';
import { bakeAtlas } from './bakeAtlas';
import { imageSignature, type DecodeImage } from './image';
import { modelSheen, primitiveArea } from './modelSheen';

/** Above this share of the surface, fully metallic materials get a warning: a garment is no metal. */
export const METAL_SURFACE_WARN_SHARE = 0.5;
import { proposeRegions, type Proposal } from './proposeRegions';
import { moveUvSetToZero, dropBaseColour, relaxForReaders } from './rewriteModel';
import { InitError } from './initError';
import { layOutPages } from './pageLayout';
import { unwrapPrimitives, type Unwrapper } from './unwrap';

export interface InitCoreOptions {
  id?: string;
  title?: string;
  uv?: number;
  /** A fresh UV layout even where a set fits (`--uv new`). */
  unwrap?: boolean;
  variant?: string;
  atlasSize: number;
  fugitive: string[];
  metresPerUnit?: number;
  gutterPx: number;
  seed: number;
}

export { DEFAULT_ATLAS_SIZE } from './constants';

/** What a curator may change when init runs again on a dropped model (the rest stays the drop's defaults). */
export type InitRerunOptions = Partial<Pick<InitCoreOptions, 'variant' | 'uv' | 'unwrap' | 'atlasSize' | 'metresPerUnit'>>;

export interface InitDeps {
  /** NodeIO or WebIO, with every extension and the Draco and meshopt decoders registered. */
  io: PlatformIO;
  decodeImage: DecodeImage;
  /** xatlas, for models without a UV set that holds one atlas (absent: such a model is an error saying so). */
  unwrap?: Unwrapper;
}

export interface InitResult {
  id: string;
  kind: ModelKind;
  manifest: ObjectManifest;
  /** The object folder: object.json, atlas.png, model.glb. */
  files: Map<string, Uint8Array>;
  atlas: 'kept' | 'baked';
  uvSet: number;
  uvStats: UvSetStats[];
  proposal: Proposal;
  coverage: Uint8Array;
  rgba: Uint8Array;
  warnings: string[];
  /** The bounding box's largest side in metres. */
  sizeM: number;
  /** The model's KHR_materials_variants names (for a variant picker). */
  variants: string[];
  /** The UV sets every primitive of the model has (before any fresh layout). */
  modelUvSets: number[];
}

/** Stages of a run, for a progress bar: a fraction of the whole and what is being done. */
export type InitProgress = (fraction: number, stage: string) => void;

function slug(s: string): string {
  const t = s.toLowerCase().replace(/[^a-z0-9._-]+/g, '-').replace(/^[^a-z0-9]+/, '').replace(/-+$/, '');
  return (t || 'object').slice(0, 128);
}

/** "a/b/SheenChair.gltf" -> "SheenChair". */
export function modelStem(name: string): string {
  const base = name.split(/[\\/]/).pop() ?? name;
  return base.replace(/\.[^.]*$/, '') || base;
}

/** The texture the model already uses as its one atlas, or null when the base colour has to be baked. */
function keptAtlas(sources: BaseColourSource[], set: number, prims: Primitive[]): BaseColourSource | null {
  const first = sources[0];
  if (!first?.texture) return null;
  for (const [i, s] of sources.entries()) {
    if (s.texture !== first.texture || !s.identityTransform || s.texCoord !== set) return null;
    if (s.factor[0] !== 1 || s.factor[1] !== 1 || s.factor[2] !== 1) return null;
    if (prims[i].getAttribute('COLOR_0')) return null;
  }
  return first;
}

/**
 * Runs init on the model `name` (its bytes; the files it names through `read`). Logs what it does
 * as the CLI prints it (up to the proposed regions); throws an InitError naming what is wrong.
 */
export async function initCore(
  model: { name: string; bytes: Uint8Array; read: ReadFile },
  options: InitCoreOptions,
  deps: InitDeps,
  log: (line: string) => void = () => {},
  progress: InitProgress = () => {},
): Promise<InitResult> {
  const modelPath = model.name;
  const warnings: string[] = [];
  const warn = (w: string): void => { warnings.push(w); log(`warning: ${w}`); };
  progress(0, 'reading the model');
  const { document, kind } = await readModelFiles(model.name, model.bytes, model.read, deps.io);
  const root = document.getRoot();
  const stem = modelStem(modelPath);
  const id = options.id ?? slug(stem);

  const prims: Primitive[] = [];
  for (const mesh of root.listMeshes()) for (const p of mesh.listPrimitives()) if (p.getMode() === 4 && p.getAttribute('POSITION')) prims.push(p);
  if (prims.length === 0) throw new InitError(`${modelPath}: has no triangle meshes`);
  const untextured = prims.filter((p) => !p.getAttribute('TEXCOORD_0'));
  if (options.unwrap && options.uv !== undefined) throw new InitError(`--uv ${options.uv} and --uv new: name one UV set, or ask for a fresh layout`);
  const variants = variantNames(document);
  if (options.variant !== undefined && !variants.includes(options.variant)) {
    throw new InitError(`--variant ${options.variant}: the model has ${variants.length ? `the variants ${variants.map((v) => `"${v}"`).join(', ')}` : 'no KHR_materials_variants'}`);
  }
  log(`read ${modelPath} (${kind}): ${prims.length} primitives, ${root.listMaterials().length} materials, ${root.listTextures().length} textures` +
    (variants.length ? `, variants ${variants.map((v) => `"${v}"`).join(', ')} (showing ${options.variant ? `"${options.variant}"` : 'the default materials'})` : ''));
  progress(0.1, 'decoding the base-colour textures');
  const sources = await Promise.all(prims.map((p) => baseColourSource(p, options.variant, deps.decodeImage)));
  // Issue 18: the model's own sheen (KHR_materials_sheen), for the texels outside the regions.
  const areas = prims.map(primitiveArea);
  const sheen = await modelSheen(prims, sources.map((s) => s.material), deps.decodeImage, areas);
  if (sheen) {
    log(`sheen from KHR_materials_sheen of "${sheen.material}" (${(100 * sheen.share).toFixed(0)} % of the surface): colour ${sheen.sheen.colour.join(', ')} (linear), roughness ${sheen.sheen.roughness}; it applies to the whole model outside the regions`);
  }

  // glTF's metallicFactor defaults to 1: an export that states none makes every material a metal,
  // which the app draws as one (no diffuse colour) where nothing is fugitive. A few metal parts
  // (buttons, a chair's bolts) are real; most of a textile's surface is not.
  const metalNames = new Set<string>();
  let metalArea = 0;
  let totalArea = 0;
  prims.forEach((_, i) => {
    const a = areas[i];
    totalArea += a;
    const m = sources[i].material;
    if (m && m.getMetallicFactor() >= 0.5 && !m.getMetallicRoughnessTexture()) {
      metalArea += a;
      metalNames.add(m.getName() || 'unnamed');
    }
  });
  if (totalArea > 0 && metalArea / totalArea > METAL_SURFACE_WARN_SHARE) {
    const names = [...metalNames].slice(0, 4).map((n) => `"${n}"`).join(', ') + (metalNames.size > 4 ? `, and ${metalNames.size - 4} more` : '');
    warn(`${(100 * metalArea / totalArea).toFixed(0)} % of the surface has a fully metallic material (${names}: metallicFactor 0.5 or more, and no metallic-roughness map; glTF's default, when a file states none, is 1): ` +
      'where nothing is fugitive the app draws it as a metal, without diffuse colour; a textile is a dielectric: set its metallicFactor to 0 in the model');
  }

  progress(0.2, 'measuring the UV sets');
  const sets = uvSetsOf(prims);
  const uvStats = sets.map((s) => uvSetStats(prims, s));
  const describe = (s: UvSetStats): string => `${(100 * s.inRange).toFixed(1)} % of coordinates in 0..1, ${(100 * s.overlap).toFixed(1)} % of covered texels overlap, covers ${(100 * s.coverage).toFixed(1)} % of the square`;
  for (const s of uvStats) log(`  UV set ${s.set}: ${describe(s)}${fits(s) ? '' : ' (does not fit an atlas)'}`);
  // A fresh layout by xatlas where no set can hold the atlas (or none exists, or --uv new asks for one).
  const unwrap = async (why: string): Promise<UvSetStats> => {
    if (!deps.unwrap) throw new InitError(`${modelPath}: ${why}, and this init has no UV unwrapper: add a non-overlapping UV set in the modelling tool${sets.length ? ', or force one with --uv N' : ''}`);
    progress(0.2, 'unwrapping the model (a fresh UV layout)');
    const r = await unwrapPrimitives(document, prims, deps.unwrap, { atlasSize: options.atlasSize, gutterPx: options.gutterPx });
    const stats = uvSetStats(prims, r.set);
    uvStats.push(stats);
    log(`  ${why}: unwrapped ${prims.length} primitive${prims.length === 1 ? '' : 's'} with ${r.name} in ${(r.ms / 1000).toFixed(1)} s (${r.pieces} piece${r.pieces === 1 ? '' : 's'}; ${r.verticesBefore} vertices, ${r.verticesAfter} after splitting at the new seams)`);
    log(`  UV set ${stats.set} (fresh): ${describe(stats)}`);
    if (!fits(stats)) warn(`the fresh UV layout (set ${stats.set}) overlaps or leaves 0..1: ${describe(stats)}`);
    return stats;
  };
  for (const [i, prim] of prims.entries()) {
    const src = sources[i];
    if (src.texture && !prim.getAttribute(`TEXCOORD_${src.texCoord}`)) warn(`a primitive of material "${src.material?.getName() || 'unnamed'}" has a base-colour texture on UV set ${src.texCoord} but no TEXCOORD_${src.texCoord}: its texture cannot be placed, the bake reads it through the atlas's own layout`);
  }
  let chosen: UvSetStats | null;
  if (options.unwrap) {
    chosen = await unwrap('a fresh UV layout was asked for (--uv new)');
  } else if (untextured.length) {
    chosen = await unwrap(`${untextured.length} of ${prims.length} primitives have no UV set (TEXCOORD_0)`);
  } else if (options.uv !== undefined) {
    chosen = uvStats.find((s) => s.set === options.uv) ?? null;
    if (!chosen) throw new InitError(`--uv ${options.uv}: not every primitive has TEXCOORD_${options.uv} (sets on all: ${sets.join(', ') || 'none'})`);
    if (!fits(chosen)) warn(`UV set ${chosen.set} was chosen with --uv but overlaps or leaves 0..1; overlapping texels will hold the last surface drawn`);
  } else {
    chosen = chooseUvSet(uvStats);
    if (!chosen && sets.length) {
      const paged = layOutPages(document, prims, sources, sets[0], options.atlasSize, options.gutterPx);
      if (paged !== null) {
        chosen = uvSetStats(prims, paged);
        log(`  UV set ${sets[0]} holds one texture page per material: laid the ${new Set(sources.map((s) => s.material)).size} pages out side by side as UV set ${paged}`);
      }
    }
    if (!chosen) chosen = await unwrap('no UV set fits one atlas (each must lie in 0..1 with at most 5 % overlapping texels; see the figures above)');
  }
  const set = chosen.set;

  const files = new Map<string, Uint8Array>();
  let rgba: Uint8Array, width: number, height: number, coverage: Uint8Array;
  const kept = keptAtlas(sources, set, prims);
  let atlasMode: 'kept' | 'baked';
  if (kept && kept.texture) {
    progress(0.3, 'reading the atlas');
    const bytes = kept.texture.getImage()!;
    const img = await deps.decodeImage(bytes, kept.texture.getURI() || 'the base-colour texture');
    ({ width, height } = img);
    rgba = img.data;
    // coverage at the image's size, for the region proposals (only texels the mesh shows)
    coverage = bakeAtlas(prims.map((prim) => ({ prim, source: { ...kept, chain: null } })), set, width, height, 0).coverage;
    files.set('atlas.png', imageSignature(bytes) === 'png' ? bytes : encode({ width, height, data: rgba, channels: 4, depth: 8 }));
    atlasMode = 'kept';
    log(`kept the model's own atlas (${width} x ${height}, one texture on UV set ${set}, no factor or transform)`);
  } else {
    progress(0.3, `baking the base colour into a ${options.atlasSize} x ${options.atlasSize} atlas`);
    width = height = options.atlasSize;
    const t0 = performance.now();
    const baked = bakeAtlas(prims.map((prim, i) => ({ prim, source: sources[i] })), set, width, height, options.gutterPx);
    ({ rgba, coverage } = baked);
    progress(0.6, 'encoding the atlas');
    files.set('atlas.png', encode({ width, height, data: rgba, channels: 4, depth: 8 }));
    atlasMode = 'baked';
    const mats = new Set(sources.map((s) => s.material));
    log(`baked ${mats.size} materials' base colour (texture x factor x transform) into a ${width} x ${height} atlas on UV set ${set} in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  }

  progress(0.7, 'writing the model');
  moveUvSetToZero(prims, root.listMaterials(), set);
  await dropBaseColour(document);
  await relaxForReaders(document);
  files.set('model.glb', await deps.io.writeBinary(document));

  progress(0.8, 'proposing regions');
  const fugitive = new Set(options.fugitive);
  const proposal = proposeRegions(rgba, coverage, options.seed, fugitive);
  const unknownIds = options.fugitive.filter((f) => !proposal.regions.some((r) => r.id === f));
  if (unknownIds.length) throw new InitError(`--fugitive ${unknownIds.join(',')}: no such cluster (clusters: ${proposal.regions.map((r) => r.id).join(', ')})`);

  const scene = root.getDefaultScene() ?? root.listScenes()[0];
  const { min, max } = scene ? getBounds(scene) : { min: [0, 0, 0], max: [1, 1, 1] };
  const centre = [0, 1, 2].map((k) => (min[k] + max[k]) / 2) as [number, number, number];
  const radius = Math.max(1e-6, Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2);
  const metresPerUnit = options.metresPerUnit ?? 1;
  if (options.metresPerUnit === undefined && kind === 'obj') warn('an OBJ states no unit: metresPerUnit is 1; check it (--metres-per-unit)');
  const extent = [0, 1, 2].map((k) => max[k] - min[k]);
  const sizeM = Math.max(...extent) * metresPerUnit;
  // The same check (and wording) as validate and bake: src/dataset/plausibility.ts.
  const size = modelSizeWarning(extent, metresPerUnit);
  if (size) warn(`${size.path}: ${size.message}`);
  // The app scales the model by metresPerUnit (objectScene.ts), so the camera and lights are in metres too.
  const at = (dx: number, dy: number, dz: number): [number, number, number] =>
    [centre[0] + dx * radius, centre[1] + dy * radius, centre[2] + dz * radius].map((v) => +(v * metresPerUnit).toPrecision(6)) as [number, number, number];

  const manifest: ObjectManifest = {
    format: 'fadeatlas/1',
    id,
    title: options.title ?? stem,
    description: 'Made by fadeatlas init. Capture light unknown: the atlas is read as if captured under D65 until model.captureIlluminant is stated.',
    model: { gltf: 'model.glb', metresPerUnit, atlas: { path: 'atlas.png', widthPx: width, heightPx: height }, ...(sheen ? { sheen: sheen.sheen } : {}) },
    regions: proposal.regions,
    camera: { position: at(0, 0.4, 3.4), target: at(0, 0, 0), fovDeg: 35 },
    lights: [
      { type: 'spot', kelvin: 3500, intensity: 3, position: at(1.5, 2.5, 2.5), target: at(0, 0, 0), angleDeg: 30, penumbra: 0.3 },
      { type: 'ambient', kelvin: 6500, intensity: 0.15 },
    ],
  };
  const json = serializeObject(manifest);
  const checked = validateObject(JSON.parse(json));
  if (!checked.ok) throw new InitError(`internal: the object.json init made does not validate:\n${formatProblems(checked.problems)}`);
  files.set('object.json', new TextEncoder().encode(json));
  try {
    await loadObject(async (p) => {
      const b = files.get(p);
      if (!b) throw new Error(`${p} is not in the folder`);
      return b;
    }, 'object.json');
  } catch (e) {
    if (e instanceof ManifestError) throw new InitError(`internal: the folder init made does not load:\n${formatProblems(e.problems)}`);
    throw e;
  }

  log(`proposed ${proposal.regions.length} regions (k-means in CIELAB, k = ${proposal.k}; mean ΔE*ab to the centre by k: ${proposal.meanDeltaEByK.map((d) => d.toFixed(1)).join(', ')}):`);
  for (const c of proposal.clusters) {
    const b = c.rule;
    log(`  ${c.id.padEnd(4)} ${(100 * c.share).toFixed(1).padStart(5)} %  sRGB (${c.meanSrgb8.join(', ')})  h ${b.h[0]}..${b.h[1]}  s ${b.s[0]}..${b.s[1]}  v ${b.v[0]}..${b.v[1]}${fugitive.has(c.id) ? '  fugitive' : ''}`);
  }
  progress(1, 'done');
  return { id, kind, manifest, files, atlas: atlasMode, uvSet: set, uvStats, proposal, coverage, rgba, warnings, sizeM, variants, modelUvSets: sets };
}
