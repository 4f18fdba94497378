// Files a curator dropped on the page, served to the loaders as if they were on the site: each
// drop gets a folder URL under this origin (never fetched from the network); fetchBytes and
// three.js's loading manager resolve URLs under it to the dropped File objects (blob: URLs).
// A URL under the drop root that names no dropped file is refused, never fetched from the server.
import { DefaultLoadingManager } from 'three';
import { relativePathProblem } from '../dataset';

const DROP_ROOT = '__dropped__/';

const folders = new Map<string, Map<string, Blob>>();
const blobUrls = new Map<string, string>();
let drops = 0;

/** Registers dropped files (keyed by path relative to the object's folder); returns the folder URL. */
export function registerVirtualFolder(files: Map<string, Blob>): URL {
  const base = new URL(`${DROP_ROOT}${++drops}/`, document.baseURI);
  // Only names that pass the path rule are served: a dropped " ../x" or "a\\b" is simply absent.
  const safe = new Map<string, Blob>();
  for (const [path, blob] of files) if (relativePathProblem(path) === null) safe.set(path, blob);
  folders.set(base.href, safe);
  return base;
}

/** How many dropped folders are registered (the open object's, if it was dropped; leak tests). */
export function virtualFolderCount(): number {
  return folders.size;
}

/** Whether a URL lies under the drop root (any drop, open or closed): such a URL is never fetched. */
export function isDroppedUrl(url: string): boolean {
  return url.startsWith(new URL(DROP_ROOT, document.baseURI).href);
}

/** Frees a dropped folder's blob URLs (when its object is closed). */
export function releaseVirtualFolder(base: URL): void {
  const files = folders.get(base.href);
  if (!files) return;
  for (const path of files.keys()) {
    const href = new URL(path, base).href;
    const blob = blobUrls.get(href);
    if (blob) URL.revokeObjectURL(blob);
    blobUrls.delete(href);
  }
  folders.delete(base.href);
}

/** The dropped Blob behind a URL, or undefined when the URL is not under a dropped folder. */
export function virtualFile(url: string): Blob | undefined {
  for (const [base, files] of folders) {
    if (!url.startsWith(base)) continue;
    let rel: string;
    try {
      rel = decodeURIComponent(url.slice(base.length).split(/[?#]/)[0]);
    } catch {
      throw new Error(`${url.slice(base.length, base.length + 80)} is not among the dropped files`);
    }
    const file = files.get(rel);
    if (!file) throw new Error(`${rel.slice(0, 80)} is not among the dropped files`);
    return file;
  }
  if (isDroppedUrl(url)) throw new Error('names a file outside the dropped folder (dropped files are never fetched)');
  return undefined;
}

/** URL a loader can fetch: a blob: URL for dropped files, the URL itself otherwise. */
export function fetchableUrl(url: string): string {
  const file = virtualFile(url);
  if (!file) return url;
  let blob = blobUrls.get(url);
  if (!blob) {
    blob = URL.createObjectURL(file);
    blobUrls.set(url, blob);
  }
  return blob;
}

DefaultLoadingManager.setURLModifier((url) => {
  try {
    return fetchableUrl(url);
  } catch {
    // Neither the URL itself (it would reach the server) nor a throw (some loaders call this
    // outside a promise): a data: URL that fails to load as any format.
    return 'data:,';
  }
});
