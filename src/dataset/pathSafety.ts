// Decides whether an asset path named in object.json stays inside the object's folder. A manifest
// is data from elsewhere: a path must not climb out (`..`), jump to the root, name another host or
// smuggle a URL scheme (javascript:, data:) into something the app fetches.

import { LIMITS } from './shapes';

/**
 * The same rule as `relativePathProblem`, as an ECMAScript regular expression for the JSON Schema
 * (with maxLength LIMITS.pathMaxLength). The schema test checks the two agree.
 */
export const SAFE_RELATIVE_PATH_PATTERN =
  '^(?!(?:.*/)?\\.{1,2}(?:/|$))[^/\\\\:%?#\\u0000-\\u001f\\u007f]+(?:/[^/\\\\:%?#\\u0000-\\u001f\\u007f]+)*$';

const SCHEME = /^([A-Za-z][A-Za-z0-9+.-]*):/;
const CONTROL = /[\u0000-\u001f\u007f]/;

/** Returns why `path` is not a safe relative path, or null when it is. */
export function relativePathProblem(path: string): string | null {
  if (path.length === 0) return 'must not be empty';
  if (path.length > LIMITS.pathMaxLength) return `must be at most ${LIMITS.pathMaxLength} characters long`;
  const scheme = SCHEME.exec(path);
  if (scheme) return `must be a path relative to the object's folder, not a URL (scheme "${scheme[1]}:")`;
  if (path.startsWith('//')) return 'must be a path relative to the object\'s folder, not a URL ("//host")';
  if (path.startsWith('/')) return 'must be relative to the object\'s folder, not absolute (starts with "/")';
  if (path.includes('\\')) return 'must use "/" between folders, not "\\"';
  if (CONTROL.test(path)) return 'must not contain control characters';
  if (path.includes(':')) return 'must not contain ":"';
  if (path.includes('%')) return 'must not contain "%" (write file names unescaped)';
  if (path.includes('?') || path.includes('#')) return 'must not contain "?" or "#"';
  for (const segment of path.split('/')) {
    if (segment === '..') return 'must not contain ".." (it would leave the object\'s folder)';
    if (segment === '.') return 'must not contain "." segments';
    if (segment === '') return 'must not contain empty segments ("//" or a trailing "/")';
  }
  return null;
}

export function isSafeRelativePath(path: string): boolean {
  return relativePathProblem(path) === null;
}
