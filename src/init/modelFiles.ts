// Reads a model for init into one glTF-Transform Document from named bytes, whatever it came as:
// GLB, glTF (+ .bin + images, by their URIs) or OBJ (+ .mtl + images). The caller supplies the
// reader (the file system in the CLI, the dropped files in the browser) and the PlatformIO (NodeIO
// or WebIO, each with every extension and decoder the app reads), so this runs in both.
import type { Document, PlatformIO } from '@gltf-transform/core';
import { KHRDracoMeshCompression, EXTMeshoptCompression } from '@gltf-transform/extensions';
import { gltfUriPath, isDataUri } from '../dataset';
import { readObj } from './readObj';
import { InitError } from './initError';

import type { ReadFile } from './readFile';

export type { ReadFile } from './readFile';

export type ModelKind = 'glb' | 'gltf' | 'obj';

export { MODEL_EXTENSIONS } from './constants';

export function modelKindOf(name: string): ModelKind {
  const ext = /\.[^./\\]*$/.exec(name)?.[0].toLowerCase() ?? '';
  if (ext === '.glb') return 'glb';
  if (ext === '.gltf') return 'gltf';
  if (ext === '.obj') return 'obj';
  throw new InitError(`${name}: init reads .glb, .gltf and .obj models, not "${ext || 'no extension'}"`);
}

interface GltfJson {
  buffers?: { uri?: string }[];
  images?: { uri?: string }[];
}

/** A .gltf's JSON with every external buffer and image read through `read` (data: URIs are left to the reader). */
async function gltfResources(name: string, json: GltfJson, read: ReadFile): Promise<Record<string, Uint8Array>> {
  const resources: Record<string, Uint8Array> = {};
  for (const [list, items] of [['buffers', json.buffers ?? []], ['images', json.images ?? []]] as const) {
    for (const [i, item] of items.entries()) {
      const uri = item?.uri;
      if (typeof uri !== 'string' || isDataUri(uri) || uri in resources) continue;
      const p = gltfUriPath(uri);
      if ('problem' in p) throw new InitError(`${name}: ${list}[${i}].uri ${JSON.stringify(uri.slice(0, 80))} ${p.problem}`);
      const bytes = await read(p.path);
      if (!bytes) throw new InitError(`${name}: ${list}[${i}].uri names ${p.path}, which is missing (a .gltf needs its .bin and images beside it)`);
      resources[uri] = bytes;
    }
  }
  return resources;
}

/** The model as a Document; compression extensions are decoded on read and dropped, so a rewrite needs no encoder. */
export async function readModelFiles(name: string, bytes: Uint8Array, read: ReadFile, io: PlatformIO): Promise<{ document: Document; kind: ModelKind }> {
  const kind = modelKindOf(name);
  let document: Document;
  try {
    if (kind === 'obj') document = await readObj(name, new TextDecoder().decode(bytes), read);
    else if (kind === 'glb') document = await io.readBinary(bytes);
    else {
      const json = JSON.parse(new TextDecoder().decode(bytes)) as GltfJson;
      document = await io.readJSON({ json: json as never, resources: (await gltfResources(name, json, read)) as Record<string, Uint8Array<ArrayBuffer>> });
    }
  } catch (e) {
    if (e instanceof InitError) throw e;
    throw new InitError(`${name}: is not a readable ${kind.toUpperCase()} (${(e as Error).message})`);
  }
  for (const ext of document.getRoot().listExtensionsUsed()) {
    if (ext.extensionName === KHRDracoMeshCompression.EXTENSION_NAME || ext.extensionName === EXTMeshoptCompression.EXTENSION_NAME) ext.dispose();
  }
  return { document, kind };
}
