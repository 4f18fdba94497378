// Builds the three.js scene graph of one object from its validated manifest: the glTF model, its
// atlas, and the material that shows it. Everything it creates is released by dispose().
import { Group, Mesh, MeshStandardMaterial, type Material, type Texture, type WebGLRenderer } from 'three';
import type { ObjectManifest } from '../dataset';
import { loadGltf, loadTexture } from './loaders';

export interface ObjectScene {
  id: string;
  title: string;
  manifest: ObjectManifest;
  baseUrl: URL;
  root: Group;
  meshes: Mesh[];
  atlas: Texture;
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

export async function openObjectScene(manifest: ObjectManifest, baseUrl: URL, renderer: WebGLRenderer): Promise<ObjectScene> {
  const modelPath = manifest.model.gltf;
  const atlasPath = manifest.model.atlas.path;
  const [gltf, atlas] = await Promise.all([
    guarded(modelPath, () => loadGltf(new URL(modelPath, baseUrl).href, renderer)),
    guarded(atlasPath, () => loadTexture(new URL(atlasPath, baseUrl).href, { role: 'baseColour' })),
  ]);
  const created: { dispose(): void }[] = [atlas];
  try {
    const image = atlas.image as { width: number; height: number };
    const { widthPx, heightPx } = manifest.model.atlas;
    if ((widthPx && image.width !== widthPx) || (heightPx && image.height !== heightPx)) {
      throw new AssetError(atlasPath, `is ${image.width} x ${image.height} px but object.json says ${widthPx} x ${heightPx}`);
    }
    const meshes: Mesh[] = [];
    gltf.scene.traverse((o) => {
      if ((o as Mesh).isMesh) meshes.push(o as Mesh);
    });
    const textured = meshes.filter((m) => m.geometry.getAttribute('uv'));
    if (meshes.length === 0) throw new AssetError(modelPath, 'contains no mesh');
    if (textured.length === 0) throw new AssetError(modelPath, 'has no texture coordinates (TEXCOORD_0), so the atlas cannot be applied');
    const material = new MeshStandardMaterial({ map: atlas, roughness: 0.85, metalness: 0 });
    created.push(material);
    for (const mesh of meshes) {
      created.push(mesh.geometry);
      const old = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
      old.forEach((m: Material) => m.dispose());
      if (mesh.geometry.getAttribute('uv')) mesh.material = material;
    }
    const root = new Group();
    root.name = `object:${manifest.id}`;
    const scale = manifest.model.metresPerUnit ?? 1;
    gltf.scene.scale.setScalar(scale);
    root.add(gltf.scene);
    return {
      id: manifest.id,
      title: manifest.title,
      manifest,
      baseUrl,
      root,
      meshes,
      atlas,
      dispose: () => created.forEach((c) => c.dispose()),
    };
  } catch (e) {
    created.forEach((c) => c.dispose());
    throw e;
  }
}
