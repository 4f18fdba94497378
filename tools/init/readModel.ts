// Reads a model for `fadeatlas init` from the file system: the browser-safe reader of src/init with
// the files beside the model as its resources and the tools' one NodeIO (every extension, Draco, meshopt).
import { readFile } from 'node:fs/promises';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import type { Document } from '@gltf-transform/core';
import { modelKindOf, readModelFiles, InitError, type ModelKind, type ReadFile } from '../../src/init';
import { modelIo } from '../modelIo';

export { modelIo } from '../modelIo';
export { modelKindOf, type ModelKind } from '../../src/init';

/** Reads files relative to `folder`; null for a missing one. */
export function folderReader(folder: string): ReadFile {
  return async (p) => {
    const full = join(folder, p);
    return existsSync(full) ? new Uint8Array(await readFile(full)) : null;
  };
}

export async function readModel(path: string): Promise<{ document: Document; kind: ModelKind }> {
  if (!existsSync(path)) throw new InitError(`${path} does not exist`);
  modelKindOf(path);
  return readModelFiles(path, new Uint8Array(await readFile(path)), folderReader(dirname(path)), await modelIo());
}
