// Issue 15 item 5: the model's own glTF material, read off the MeshStandardMaterial /
// MeshPhysicalMaterial three.js's GLTFLoader made for a mesh, into FugitiveMaterial's modelPbr
// inputs (shaders/modelPbr.glsl). The three.js material itself is never drawn: its lights,
// environment and tone mapping are not ours. Its textures are kept (and counted by the GPU memory
// figures, which read the bound uniforms) only while a mesh draws with them.
import type { Material, Mesh, MeshPhysicalMaterial, MeshStandardMaterial, Texture } from 'three';
import { FugitiveMaterial, MODEL_PBR_BITS, MODEL_MAP_NAMES, type ModelMapName } from './material';

/** What a mesh's glTF material gives the modelPbr path. */
export interface ModelPbrSource {
  /** The modelPbr feature bits (MODEL_PBR_BITS), `on` included. */
  bits: number;
  baseColorFactor: [number, number, number, number];
  metallic: number;
  roughness: number;
  normalScale: number;
  occlusionStrength: number;
  sheen: [number, number, number, number];
  maps: Partial<Record<ModelMapName, Texture>>;
  /** The glTF material's name, for the API and reports. */
  name: string;
}

const isStandard = (m: Material | undefined): m is MeshStandardMaterial =>
  !!m && ((m as MeshStandardMaterial).isMeshStandardMaterial === true);

/**
 * The glTF metallic-roughness inputs of `mesh`'s material (as GLTFLoader built it), or null when it
 * has none (an unlit or array material: such a mesh keeps the atlas-driven material).
 */
export function modelPbrSourceOf(mesh: Mesh): ModelPbrSource | null {
  const m = mesh.material as Material | Material[];
  if (Array.isArray(m) || !isStandard(m)) return null;
  const p = m as MeshPhysicalMaterial;
  const maps: Partial<Record<ModelMapName, Texture>> = {};
  const put = (name: ModelMapName, t: Texture | null | undefined): void => {
    if (!t) return;
    maps[name] = t;
    // Named once (a texture shared by materials keeps its first name), for the GPU memory rows.
    if (!t.userData.modelMap) {
      t.userData.modelMap = name;
      t.name = `model ${m.name || 'material'} ${name.slice(5)}${t.name ? ` (${t.name})` : ''}`;
    }
  };
  put('modelMap', m.map);
  put('modelNormalMap', m.normalMap);
  // GLTFLoader sets one metallicRoughnessTexture as both maps (G roughness, B metalness).
  put('modelMetalRoughMap', m.roughnessMap ?? m.metalnessMap);
  put('modelAoMap', m.aoMap);
  const hasSheen = p.isMeshPhysicalMaterial === true && p.sheen > 0;
  if (hasSheen) {
    put('modelSheenColorMap', p.sheenColorMap);
    put('modelSheenRoughnessMap', p.sheenRoughnessMap);
  }
  let bits = MODEL_PBR_BITS.on;
  if (maps.modelMap) bits |= MODEL_PBR_BITS.map;
  if (maps.modelNormalMap) bits |= MODEL_PBR_BITS.normalMap;
  if (maps.modelMetalRoughMap) bits |= MODEL_PBR_BITS.metalRoughMap;
  if (maps.modelAoMap) bits |= MODEL_PBR_BITS.aoMap;
  if (maps.modelSheenColorMap) bits |= MODEL_PBR_BITS.sheenColorMap;
  if (maps.modelSheenRoughnessMap) bits |= MODEL_PBR_BITS.sheenRoughnessMap;
  if (Object.values(maps).some((t) => t!.channel === 1)) bits |= MODEL_PBR_BITS.uv1;
  const sheenColour: [number, number, number] = hasSheen ? [p.sheenColor.r, p.sheenColor.g, p.sheenColor.b] : [0, 0, 0];
  if (hasSheen && Math.max(...sheenColour) > 0) bits |= MODEL_PBR_BITS.sheen;
  // A channel beyond TEXCOORD_1 or a missing attribute: the mesh cannot draw its own maps faithfully.
  for (const t of Object.values(maps)) {
    const attr = t!.channel === 0 ? 'uv' : `uv${t!.channel}`;
    if (t!.channel > 1 || !mesh.geometry.getAttribute(attr)) return null;
  }
  return {
    bits,
    baseColorFactor: [m.color.r, m.color.g, m.color.b, m.opacity],
    metallic: m.metalness,
    roughness: m.roughness,
    // three.js flips normalScale.y for a mesh without tangents; the glTF scale is x's.
    normalScale: m.normalScale.x,
    occlusionStrength: m.aoMapIntensity,
    sheen: [...sheenColour, hasSheen ? p.sheenRoughness : 0],
    maps,
    name: m.name,
  };
}

/**
 * Binds `source` to `mat` and switches its modelPbr feature on, or (source null) unbinds every model
 * map and switches it off (the atlas-driven material exactly as before).
 */
export function applyModelPbr(mat: FugitiveMaterial, source: ModelPbrSource | null): void {
  const u = mat.uniforms;
  for (const name of MODEL_MAP_NAMES) {
    const t = source?.maps[name] ?? null;
    u[name].value = t;
    if (t) {
      if (t.matrixAutoUpdate) t.updateMatrix();
      (u[`${name}Transform`].value as { copy(m: unknown): void }).copy(t.matrix);
      u[`${name}Channel`].value = t.channel;
    }
  }
  if (source) {
    u.modelBaseColorFactor.value.set(...source.baseColorFactor);
    u.modelPbrFactors.value.set(source.metallic, source.roughness, source.normalScale, source.occlusionStrength);
    u.modelSheenFactor.value.set(...source.sheen);
    u.modelNormalYSign.value = mat.features.useTangent ? 1 : -1;
  }
  mat.setFeatures({ modelPbr: source ? source.bits : 0 });
}

/** The distinct textures of `sources` (a texture shared by materials, as the chair's occlusion, once). */
export function modelTextures(sources: readonly (ModelPbrSource | null)[]): Texture[] {
  const set = new Set<Texture>();
  for (const s of sources) if (s) for (const t of Object.values(s.maps)) set.add(t!);
  return [...set];
}
