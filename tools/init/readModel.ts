// Reads a model for `fadeatlas init` into one glTF-Transform Document, whatever it came as: GLB,
// glTF (+ .bin + images) or OBJ (+ .mtl + images), with every extension the browser path reads
// (texture transform, Draco, meshopt, materials variants, sheen, ...), decoders registered.
import { readFile } from 'node:fs/promises';
import { extname } from 'node:path';
import type { Document } from '@gltf-transform/core';
import { KHRDracoMeshCompression, EXTMeshoptCompression } from '@gltf-transform/extensions';
import { modelIo } from '../modelIo';
import { readObj } from './readObj';
import { InitError } from './initError';

export { modelIo } from '../modelIo';

export type ModelKind = 'glb' | 'gltf' | 'obj';

export function modelKindOf(path: string): ModelKind {
  const ext = extname(path).toLowerCase();
  if (ext === '.glb') return 'glb';
  if (ext === '.gltf') return 'gltf';
  if (ext === '.obj') return 'obj';
  throw new InitError(`${path}: init reads .glb, .gltf and .obj models, not "${ext || 'no extension'}"`);
}

/** The model as a Document; compression extensions are decoded on read and dropped, so a rewrite needs no encoder. */
export async function readModel(path: string): Promise<{ document: Document; kind: ModelKind }> {
  const kind = modelKindOf(path);
  let document: Document;
  try {
    if (kind === 'obj') document = await readObj(path);
    else {
      const nodeIo = await modelIo();
      document = kind === 'glb' ? await nodeIo.readBinary(new Uint8Array(await readFile(path))) : await nodeIo.read(path);
    }
  } catch (e) {
    if (e instanceof InitError) throw e;
    throw new InitError(`${path}: is not a readable ${kind.toUpperCase()} (${(e as Error).message})`);
  }
  for (const ext of document.getRoot().listExtensionsUsed()) {
    if (ext.extensionName === KHRDracoMeshCompression.EXTENSION_NAME || ext.extensionName === EXTMeshoptCompression.EXTENSION_NAME) ext.dispose();
  }
  return { document, kind };
}
