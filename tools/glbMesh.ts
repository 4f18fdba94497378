// Reads the triangles of a GLB/glTF in Node for the CLI: positions, texture coordinates and
// indices of every primitive, merged, in model units. Uses @gltf-transform/core (a dev tool).
import { NodeIO } from '@gltf-transform/core';

export interface MeshData {
  positions: Float32Array;
  uvs: Float32Array;
  indices: Uint32Array;
  triangles: number;
}

export class MeshReadError extends Error {
  constructor(readonly file: string, reason: string) {
    super(`${file}: ${reason}`);
    this.name = 'MeshReadError';
  }
}

export async function readMeshData(bytesOrPath: Uint8Array | string, name = 'model'): Promise<MeshData> {
  const io = new NodeIO();
  let doc;
  try {
    doc = typeof bytesOrPath === 'string' ? await io.read(bytesOrPath) : await io.readBinary(bytesOrPath);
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
  return {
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
