// "Bring your own object", from a model as it was exported: when a drop holds no object.json but one
// model (.glb, .gltf + files, .obj + .mtl + images), `fadeatlas init` runs on it in a Worker (the
// same core as the CLI, src/init) and the object folder it makes is served from memory like a dropped one.
import { MODEL_EXTENSIONS, DEFAULT_ATLAS_SIZE } from '../init/constants';
import type { InitCoreOptions, InitRerunOptions } from '../init';
import type { ObjectManifest } from '../dataset';
import { registerVirtualFolder } from '../render/virtualFiles';
import { initInWorker, type InitJobResult } from '../workers/initJob';
import { USER_ERROR_PREFIX } from '../workers/protocol';
import { STRINGS } from '../ui/strings';
import { ObjectLoadError } from './objectSource';
import type { DroppedFile } from './droppedObject';

const isModel = (path: string): boolean => MODEL_EXTENSIONS.some((e) => path.toLowerCase().endsWith(e));

/** The one model of a drop without object.json; null when the drop holds an object.json (an object folder). Throws when it holds none or several. */
export function droppedModel(files: DroppedFile[]): DroppedFile | null {
  if (files.some((f) => f.path.split('/').pop() === 'object.json')) return null;
  const models = files.filter((f) => isModel(f.path));
  if (models.length === 0) throw new ObjectLoadError([STRINGS.noObjectInDrop(files.length)]);
  if (models.length > 1) throw new ObjectLoadError([STRINGS.severalModels(models.map((m) => m.path))]);
  return models[0];
}

export interface MadeObject {
  manifest: ObjectManifest;
  baseUrl: URL;
  result: InitJobResult;
}

export type { InitRerunOptions };

/** The drop's defaults: as the CLI's (2048 atlas, seed 1), gutter 4. */
export const DROP_INIT_DEFAULTS: InitCoreOptions = { atlasSize: DEFAULT_ATLAS_SIZE, fugitive: [], gutterPx: 4, seed: 1 };

/** Runs init on `model` (with the drop's other files beside it) in a Worker; registers the folder it makes. */
export async function initDroppedModel(files: DroppedFile[], model: DroppedFile, onProgress: (fraction: number, stage?: string) => void, options: InitRerunOptions = {}): Promise<MadeObject> {
  const slash = model.path.lastIndexOf('/');
  const folder = slash >= 0 ? model.path.slice(0, slash + 1) : '';
  // Only the model's folder (and below) can be named by it: the rest of the drop stays on the page.
  const mine = files.filter((f) => f.path.startsWith(folder));
  const read = await Promise.all(mine.map(async (f) => ({ path: f.path, bytes: new Uint8Array(await f.file.arrayBuffer()) })));
  const job = initInWorker(
    {
      model: model.path,
      files: read,
      options: { ...DROP_INIT_DEFAULTS, ...options },
      decoderBase: new URL('decoders/', document.baseURI).href,
    },
    onProgress,
  );
  let result: InitJobResult;
  try {
    result = await job.promise;
  } catch (e) {
    const message = String((e as Error)?.message ?? e);
    throw new ObjectLoadError([message.startsWith(USER_ERROR_PREFIX) ? message.slice(USER_ERROR_PREFIX.length) : `${model.path}: init failed (${message})`]);
  }
  const map = new Map<string, Blob>();
  for (const f of result.files) map.set(f.path, new Blob([f.bytes as BlobPart], { type: f.path.endsWith('.json') ? 'application/json' : f.path.endsWith('.png') ? 'image/png' : 'model/gltf-binary' }));
  return { manifest: result.manifest, baseUrl: registerVirtualFolder(map), result };
}
