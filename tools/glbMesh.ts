// Reads the triangles of a GLB/glTF in Node for the CLI: positions, texture coordinates and
// indices of every primitive, merged, in model units. Uses @gltf-transform/core with the tools'
// one reader setup (modelIo.ts: every extension the app reads, Draco and meshopt decoded), so
// `bake` and `validate` read a raw export (KHR_texture_transform, Draco, ...) as `init` and the app do.
// The file passes the app's own checks first (inspectGltf, the path rule on its URIs), and its
// external buffers are read by the caller's confined reader, never by gltf-transform from disk.
import { getBounds } from '@gltf-transform/core';
import { modelIo } from './modelIo';
import { DEFAULT_BUDGET, formatProblems, gltfUriPath, gltfUriProblems, inspectGltf, isDataUri, type ResourceBudget } from '../src/dataset';

export interface MeshData {
  positions: Float32Array;
  uvs: Float32Array;
  indices: Uint32Array;
  triangles: number;
  /** The default scene's bounding box in model units, node transforms applied (every mesh, textured or not). */
  bounds: { min: [number, number, number]; max: [number, number, number] } | null;
}

export class MeshReadError extends Error {
  constructor(readonly file: string, reason: string) {
    super(`${file}: ${reason}`);
    this.name = 'MeshReadError';
  }
}

export interface ReadMeshOptions {
  budget?: Readonly<ResourceBudget>;
  /** Reads a file the glTF names, by its path relative to the glTF's folder (decoded, checked by the path rule). */
  readResource?: (path: string) => Promise<Uint8Array>;
}

export async function readMeshData(bytes: Uint8Array, name = 'model', options: ReadMeshOptions = {}): Promise<MeshData> {
  let summary;
  try {
    summary = inspectGltf(bytes, options.budget ?? DEFAULT_BUDGET);
  } catch (e) {
    throw new MeshReadError(name, (e as Error).message);
  }
  const uriProblems = gltfUriProblems(summary.json);
  if (uriProblems.length) throw new MeshReadError(name, `names a file outside its folder: ${formatProblems(uriProblems)}`);
  const resources: Record<string, Uint8Array> = {};
  if (summary.bin) resources['@glb.bin'] = summary.bin;
  const json = summary.json as { buffers?: { uri?: string }[]; images?: { uri?: string }[] };
  for (const buffer of json.buffers ?? []) {
    if (typeof buffer.uri !== 'string' || isDataUri(buffer.uri)) continue;
    const target = gltfUriPath(buffer.uri);
    if (!('path' in target) || !options.readResource) throw new MeshReadError(name, `has an external buffer ${buffer.uri.slice(0, 80)} and no folder to read it from`);
    resources[buffer.uri] = await options.readResource(target.path);
  }
  // Images play no part in the mesh: they are not read at all.
  for (const image of json.images ?? []) if (typeof image.uri === 'string' && !isDataUri(image.uri)) resources[image.uri] = new Uint8Array(0);
  const io = await modelIo();
  let doc;
  try {
    doc = await io.readJSON({ json: summary.json as never, resources: resources as Record<string, Uint8Array<ArrayBuffer>> });
  } catch (e) {
    throw new MeshReadError(name, `is not a readable glTF/GLB (${(e as Error).message})`);
  }
  const pos: ArrayLike<number>[] = [];
  const uv: ArrayLike<number>[] = [];
  const idx: Uint32Array[] = [];
  let vertexBase = 0;
  let anyUv = false;
  for (const mesh of doc.getRoot().listMeshes()) {
    for (const prim of mesh.listPrimitives()) {
      const p = prim.getAttribute('POSITION');
      const t = prim.getAttribute('TEXCOORD_0');
      if (!p) continue;
      if (!t) continue; // untextured parts (a stand) do not take part in the atlas
      anyUv = true;
      pos.push(p.getArray() ?? []);
      uv.push(t.getArray() ?? []);
      const ind = prim.getIndices()?.getArray();
      const n = p.getCount();
      const local = new Uint32Array(ind ? ind.length : n);
      for (let i = 0; i < local.length; i++) local[i] = (ind ? ind[i] : i) + vertexBase;
      idx.push(local);
      vertexBase += n;
    }
  }
  if (!anyUv) throw new MeshReadError(name, 'has no texture coordinates (TEXCOORD_0), so it has no atlas to segment');
  const indices = concat(Uint32Array, idx);
  const scene = doc.getRoot().getDefaultScene() ?? doc.getRoot().listScenes()[0];
  const box = scene ? getBounds(scene) : null;
  const bounds = box && box.min.every(Number.isFinite) && box.max.every(Number.isFinite)
    ? { min: [...box.min] as [number, number, number], max: [...box.max] as [number, number, number] }
    : null;
  return {
    bounds,
    positions: concat(Float32Array, pos),
    uvs: concat(Float32Array, uv),
    indices,
    triangles: indices.length / 3,
  };
}

function concat<T extends Float32Array | Uint32Array>(Ctor: { new (n: number): T }, parts: ArrayLike<number>[]): T {
  const out = new Ctor(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}
