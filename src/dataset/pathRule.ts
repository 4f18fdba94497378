// The one path rule for every URI an object names: object.json's fields, the glTF's own buffer
// and image URIs, and the names in a dropped folder. A path must be relative, stay inside the
// object's folder, carry no leading or trailing whitespace and no control characters, and the
// resolved URL must still start with the folder (checked after resolution, not only before).

import { ManifestError } from './manifestError';
import { LIMITS } from './shapes';
import type { Problem } from './types';

/** The characters no segment may hold: separators, URL syntax and C0/DEL controls. */
const SEGMENT_CHARS = '[^/\\\\:%?#\\u0000-\\u001f\\u007f]';
/** The same, less whitespace: a segment's first and last character. */
const SEGMENT_EDGE = '[^/\\\\:%?#\\u0000-\\u001f\\u007f\\s]';
const SEGMENT = `${SEGMENT_EDGE}(?:${SEGMENT_CHARS}*${SEGMENT_EDGE})?`;

/**
 * The same rule as `relativePathProblem`, as an ECMAScript regular expression for the JSON Schema
 * (with maxLength LIMITS.pathMaxLength). The schema test checks the two agree.
 */
export const SAFE_RELATIVE_PATH_PATTERN = `^(?!(?:.*/)?\\.{1,2}(?:/|$))${SEGMENT}(?:/${SEGMENT})*$`;

const SCHEME = /^([A-Za-z][A-Za-z0-9+.-]*):/;
const CONTROL = /[\u0000-\u001f\u007f]/;
// A URL parser trims leading and trailing spaces (" ../x" climbs a level), and a name that ends
// in a space is a different file on some systems: whitespace may only sit inside a segment.
const EDGE_SPACE = /^\s|\s$/;

/** Returns why `path` is not a safe relative path, or null when it is. */
export function relativePathProblem(path: string): string | null {
  if (path.length === 0) return 'must not be empty';
  if (path.length > LIMITS.pathMaxLength) return `must be at most ${LIMITS.pathMaxLength} characters long`;
  if (CONTROL.test(path)) return 'must not contain control characters';
  if (EDGE_SPACE.test(path)) return 'must not start or end with whitespace';
  const scheme = SCHEME.exec(path);
  if (scheme) return `must be a path relative to the object's folder, not a URL (scheme "${scheme[1]}:")`;
  if (path.startsWith('//')) return 'must be a path relative to the object\'s folder, not a URL ("//host")';
  if (path.startsWith('/')) return 'must be relative to the object\'s folder, not absolute (starts with "/")';
  if (path.includes('\\')) return 'must use "/" between folders, not "\\"';
  if (path.includes(':')) return 'must not contain ":"';
  if (path.includes('%')) return 'must not contain "%" (write file names unescaped)';
  if (path.includes('?') || path.includes('#')) return 'must not contain "?" or "#"';
  for (const segment of path.split('/')) {
    if (segment === '..') return 'must not contain ".." (it would leave the object\'s folder)';
    if (segment === '.') return 'must not contain "." segments';
    if (segment === '') return 'must not contain empty segments ("//" or a trailing "/")';
    if (EDGE_SPACE.test(segment)) return 'must not have whitespace at the start or end of a folder or file name';
  }
  return null;
}

export function isSafeRelativePath(path: string): boolean {
  return relativePathProblem(path) === null;
}

/** A short quoted form of a path for messages (hostile paths can be long). */
function quotePath(path: string): string {
  const text = JSON.stringify(path.length > 80 ? `${path.slice(0, 77)}...` : path);
  return text;
}

/** The folder URL with a trailing "/", its query and fragment dropped. */
export function folderHref(folder: URL | string): string {
  const url = new URL(typeof folder === 'string' ? folder : folder.href);
  url.search = '';
  url.hash = '';
  return url.href.endsWith('/') ? url.href : `${url.href}/`;
}

/** Whether `href` names something inside the folder (not the folder itself), with no query or fragment. */
export function isInsideFolder(folder: URL | string, href: string): boolean {
  const base = folderHref(folder);
  let url: URL;
  try {
    url = new URL(href);
  } catch {
    return false;
  }
  return url.search === '' && url.hash === '' && url.href.startsWith(base) && url.href.length > base.length;
}

/**
 * Resolves `relative` against the object's folder URL by the path rule, and checks the result
 * still starts with the folder. Throws a ManifestError naming `field` otherwise.
 */
export function resolveInsideFolder(folder: URL | string, relative: string, field = '(asset path)'): URL {
  const problem = relativePathProblem(relative);
  if (problem !== null) {
    throw new ManifestError([{ path: field, message: `unsafe path ${quotePath(relative)}: ${problem}` }]);
  }
  const base = folderHref(folder);
  const url = new URL(relative, base);
  if (!isInsideFolder(base, url.href)) {
    throw new ManifestError([{ path: field, message: `path ${quotePath(relative)} resolves to ${quotePath(url.href)}, outside the object's folder ${quotePath(base)}` }]);
  }
  return url;
}

/** Whether a glTF URI is embedded data (`data:`), which names no file and makes no request. */
export function isDataUri(uri: string): boolean {
  return /^data:/i.test(uri);
}

/**
 * The glTF's relative URI as the file path it names (glTF URIs are RFC 3986 references, so
 * "my%20file.bin" names "my file.bin"), or a reason why it breaks the path rule.
 */
export function gltfUriPath(uri: string): { path: string } | { problem: string } {
  if (uri.length > LIMITS.pathMaxLength) return { problem: `must be at most ${LIMITS.pathMaxLength} characters long` };
  // One leading "./" names the same file (exporters write it: the Khronos SheenChair does); any
  // other "." segment is still refused.
  if (uri.startsWith('./')) uri = uri.slice(2);
  // Checked before decoding too: "%20../" must not become a whitespace-edged or escaping path,
  // and a raw space at either end is what the browser would trim.
  const raw = relativePathProblem(uri.replace(/%/g, 'x'));
  if (raw !== null) return { problem: raw };
  let decoded: string;
  try {
    decoded = decodeURIComponent(uri);
  } catch {
    return { problem: 'has a malformed %-escape' };
  }
  const problem = relativePathProblem(decoded);
  return problem === null ? { path: decoded } : { problem: `${problem} (after %-decoding)` };
}

/**
 * Every buffer and image URI of a glTF's JSON that breaks the path rule, with its field
 * (`buffers[0].uri`). `data:` URIs are embedded content and pass; a GLB's BIN buffer has no URI.
 */
export function gltfUriProblems(json: unknown): Problem[] {
  const problems: Problem[] = [];
  if (typeof json !== 'object' || json === null) return problems;
  for (const list of ['buffers', 'images'] as const) {
    const items = (json as Record<string, unknown>)[list];
    if (items === undefined) continue;
    if (!Array.isArray(items)) {
      problems.push({ path: list, message: 'must be an array' });
      continue;
    }
    items.forEach((item, i) => {
      if (typeof item !== 'object' || item === null) return;
      const uri = (item as Record<string, unknown>).uri;
      if (uri === undefined) return;
      const path = `${list}[${i}].uri`;
      if (typeof uri !== 'string') {
        problems.push({ path, message: 'must be a string' });
        return;
      }
      if (isDataUri(uri)) return;
      const result = gltfUriPath(uri);
      if ('problem' in result) problems.push({ path, message: `unsafe URI ${quotePath(uri)}: ${result.problem}` });
    });
  }
  return problems;
}
