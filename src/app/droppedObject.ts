// "Bring your own object": a curator drops an object folder (or object.json with its files) on the
// page. The files are gathered with their paths, object.json is found and validated, and the rest
// is served to the loaders from memory (render/virtualFiles) — nothing is uploaded anywhere.
import { parseObjectJson, formatProblems, type ObjectManifest } from '../dataset';
import { registerVirtualFolder } from '../render/virtualFiles';
import { ObjectLoadError } from './objectSource';

export interface DroppedFile {
  /** Path inside the drop, '/'-separated ("kimono/atlas.png"). */
  path: string;
  file: File;
}

function readEntry(entry: FileSystemEntry, prefix: string, out: DroppedFile[]): Promise<void> {
  if (entry.isFile) {
    return new Promise((ok, fail) => (entry as FileSystemFileEntry).file((file) => {
      out.push({ path: prefix + entry.name, file });
      ok();
    }, fail));
  }
  const reader = (entry as FileSystemDirectoryEntry).createReader();
  return new Promise((ok, fail) => {
    const batch = (): void =>
      reader.readEntries(async (entries) => {
        if (entries.length === 0) return ok();
        try {
          for (const e of entries) await readEntry(e, `${prefix}${entry.name}/`, out);
          batch(); // readEntries returns at most ~100 entries a call
        } catch (err) {
          fail(err);
        }
      }, fail);
    batch();
  });
}

/** Every file of a drop (folders walked), with its path. */
export async function filesFromDataTransfer(dt: DataTransfer): Promise<DroppedFile[]> {
  const out: DroppedFile[] = [];
  const entries = [...dt.items].map((i) => i.webkitGetAsEntry?.()).filter((e): e is FileSystemEntry => !!e);
  if (entries.length) {
    for (const e of entries) await readEntry(e, '', out);
  } else {
    for (const f of [...dt.files]) out.push({ path: f.name, file: f });
  }
  return out;
}

/** Files from an <input type=file webkitdirectory multiple>. */
export function filesFromInput(list: FileList): DroppedFile[] {
  return [...list].map((f) => ({ path: (f as File & { webkitRelativePath?: string }).webkitRelativePath || f.name, file: f }));
}

export interface DroppedObject {
  manifest: ObjectManifest;
  baseUrl: URL;
  title: string;
}

/** Finds object.json (the shallowest), validates it and registers its folder's files. */
export async function openDroppedFiles(files: DroppedFile[]): Promise<DroppedObject> {
  const candidates = files.filter((f) => f.path.split('/').pop() === 'object.json').sort((a, b) => a.path.split('/').length - b.path.split('/').length);
  if (!candidates.length) {
    throw new ObjectLoadError([`The dropped files hold no object.json (got ${files.length} file${files.length === 1 ? '' : 's'}). Drop an object folder, or its object.json together with its files.`]);
  }
  const main = candidates[0];
  const folder = main.path.slice(0, main.path.length - 'object.json'.length);
  const result = parseObjectJson(await main.file.text());
  if (!result.ok) throw new ObjectLoadError([`${main.path}:`, ...formatProblems(result.problems).split('\n')]);
  const map = new Map<string, Blob>();
  for (const f of files) if (f.path.startsWith(folder)) map.set(f.path.slice(folder.length), f.file);
  return { manifest: result.manifest, baseUrl: registerVirtualFolder(map), title: result.manifest.title };
}
