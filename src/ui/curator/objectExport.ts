// "Export object folder (.zip)": the open object as a folder to unpack into public/datasets/<id>/:
// object.json with the curator's edited rules, and every file the object uses (assetPaths, a .gltf's
// own buffers and images), read from where the object came from (the site, or the dropped or
// init-made files in memory). The segmentation atlas, when the object names one, is the one shown.
// A detail's bake (hyperspectral[].maps: unmixing.json, its maps, sample and tiles) goes with it.
import { assetPaths, gltfUriPath, isDataUri, serializeObject, unmixingFiles, zipStore, type ObjectManifest, type ZipEntry } from '../../dataset';
import { fetchBytes } from '../../render/imagePixels';
import { editableParts, type ObjectScene } from '../../render/objectScene';
import { encodeSegmentationPng } from '../../segmentation';

/** A .gltf's external buffers and images, relative to the object's folder. */
function gltfFiles(gltfPath: string, bytes: Uint8Array): string[] {
  const dir = gltfPath.includes('/') ? gltfPath.slice(0, gltfPath.lastIndexOf('/') + 1) : '';
  const json = JSON.parse(new TextDecoder().decode(bytes)) as { buffers?: { uri?: unknown }[]; images?: { uri?: unknown }[] };
  const out: string[] = [];
  for (const item of [...(json.buffers ?? []), ...(json.images ?? [])]) {
    if (typeof item?.uri !== 'string' || isDataUri(item.uri)) continue;
    const p = gltfUriPath(item.uri);
    if ('path' in p) out.push(dir + p.path);
  }
  return out;
}

export interface ObjectFolderZip {
  name: string;
  zip: Uint8Array;
  entries: string[];
}

export async function objectFolderZip(scene: ObjectScene, edited: ObjectManifest): Promise<ObjectFolderZip> {
  const entries: ZipEntry[] = [{ path: 'object.json', bytes: new TextEncoder().encode(serializeObject(edited)) }];
  const seen = new Set(['object.json']);
  const add = async (path: string): Promise<Uint8Array> => {
    const bytes = await fetchBytes(new URL(path, scene.baseUrl).href).catch((e: Error) => {
      throw new Error(`${path}: could not be read for the export (${e.message})`);
    });
    if (!seen.has(path)) {
      seen.add(path);
      entries.push({ path, bytes });
    }
    return bytes;
  };
  for (const ref of assetPaths(edited)) {
    if (seen.has(ref.path)) continue;
    if (ref.field === 'segmentation.path') {
      const { width, height } = scene.atlasSize;
      seen.add(ref.path);
      entries.push({ path: ref.path, bytes: encodeSegmentationPng(editableParts(scene).labels, width, height) });
      continue;
    }
    const bytes = await add(ref.path);
    if (ref.field === 'model.gltf' && ref.path.toLowerCase().endsWith('.gltf')) for (const p of gltfFiles(ref.path, bytes)) if (!seen.has(p)) await add(p);
  }
  for (const h of edited.hyperspectral ?? []) {
    if (!h.maps || seen.has(h.maps)) continue;
    const bytes = await add(h.maps);
    const dir = h.maps.includes('/') ? h.maps.slice(0, h.maps.lastIndexOf('/') + 1) : '';
    let index: unknown;
    try {
      index = JSON.parse(new TextDecoder().decode(bytes));
    } catch (e) {
      throw new Error(`${h.maps}: is not JSON (${(e as Error).message}); run \`fadeatlas bake\` on the object again`);
    }
    for (const p of unmixingFiles(index, h.maps)) if (!seen.has(dir + p)) await add(dir + p);
  }
  return { name: `${edited.id}.zip`, zip: zipStore(entries), entries: entries.map((e) => e.path) };
}
