// Writes a manifest back as stable, pretty JSON: keys in the order docs/object-format.md shows
// (unknown keys after them, in their own order), and whatever fits in 100 columns on one line.
// The curator tools save through this, so a saved file diffs cleanly against the generated one.

import { hasOwn, isRecord } from './checks';
import { SHAPES, shapeFor } from './shapes';
import type { ObjectIndex, ObjectManifest } from './types';

const LINE_WIDTH = 100;

/** A copy of `value` with its keys in the order of `kind` (an entry of SHAPES or UNIONS), recursively. */
function ordered(value: unknown, kind: string | undefined): unknown {
  if (Array.isArray(value)) return value.map((item) => ordered(item, kind));
  if (!isRecord(value)) return value;
  const shape = kind === undefined ? undefined : SHAPES[shapeFor(kind, value)];
  const out: Record<string, unknown> = {};
  const put = (key: string, child: unknown): void => {
    Object.defineProperty(out, key, { value: child, enumerable: true, writable: true, configurable: true });
  };
  const keys = shape ? [...shape.keys.filter((k) => hasOwn(value, k)), ...Object.keys(value).filter((k) => !shape.keys.includes(k))] : Object.keys(value);
  for (const key of keys) {
    if (value[key] === undefined) continue;
    const childKind = shape && shape.keys.includes(key) ? shape.nested?.[key] : undefined;
    put(key, ordered(value[key], childKind));
  }
  return out;
}

function inline(value: unknown): string {
  if (Array.isArray(value)) return `[${value.map(inline).join(', ')}]`;
  if (isRecord(value)) {
    const keys = Object.keys(value);
    return keys.length === 0 ? '{}' : `{ ${keys.map((k) => `${JSON.stringify(k)}: ${inline(value[k])}`).join(', ')} }`;
  }
  return JSON.stringify(value) ?? 'null';
}

function write(value: unknown, indent: string, prefixLength: number): string {
  if (!Array.isArray(value) && !isRecord(value)) return JSON.stringify(value) ?? 'null';
  // The document itself always opens over several lines; anything else that fits stays on one.
  if (indent !== '' || prefixLength !== 0) {
    const one = inline(value);
    if (indent.length + prefixLength + one.length < LINE_WIDTH) return one;
  }
  const inner = `${indent}  `;
  if (Array.isArray(value)) {
    if (value.length === 0) return '[]';
    return `[\n${value.map((item) => inner + write(item, inner, 0)).join(',\n')}\n${indent}]`;
  }
  const keys = Object.keys(value);
  if (keys.length === 0) return '{}';
  const lines = keys.map((key) => {
    const prefix = `${JSON.stringify(key)}: `;
    return inner + prefix + write(value[key], inner, prefix.length);
  });
  return `{\n${lines.join(',\n')}\n${indent}}`;
}

export function serializeObject(manifest: ObjectManifest): string {
  return `${write(ordered(manifest, 'ObjectManifest'), '', 0)}\n`;
}

export function serializeIndex(index: ObjectIndex): string {
  return `${write(ordered(index, 'ObjectIndex'), '', 0)}\n`;
}
