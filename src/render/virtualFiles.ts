// Files a curator dropped on the page, served to the loaders as if they were on the site: each
// drop gets a folder URL under this origin (never fetched from the network); fetchBytes and
// three.js's loading manager resolve URLs under it to the dropped File objects (blob: URLs).
import { DefaultLoadingManager } from 'three';

const folders = new Map<string, Map<string, Blob>>();
const blobUrls = new Map<string, string>();
let drops = 0;

/** Registers dropped files (keyed by path relative to the object's folder); returns the folder URL. */
export function registerVirtualFolder(files: Map<string, Blob>): URL {
  const base = new URL(`__dropped__/${++drops}/`, document.baseURI);
  folders.set(base.href, files);
  return base;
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
    const rel = decodeURIComponent(url.slice(base.length).split(/[?#]/)[0]);
    const file = files.get(rel);
    if (!file) throw new Error(`${rel} is not among the dropped files`);
    return file;
  }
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
    return url; // the loader reports the missing file by its own 404-like failure
  }
});
