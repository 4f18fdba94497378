// Seeded generator of mutated manifests for the fuzz and schema-agreement tests: deletes fields,
// changes types, inserts NaN / Infinity / -1 / huge numbers, long strings, ".." paths, markup,
// nested garbage and duplicate ids. The same seed gives the same cases on every run.

import type { Json } from './manifestFixtures';

import { mulberry32 } from '../../support/prng';

/** Deep copy that tolerates the non-JSON garbage (functions, symbols, bigint) the fuzz inserts. */
function copy(value: Json): Json {
  if (Array.isArray(value)) return value.map(copy);
  if (value !== null && typeof value === 'object') {
    const out: Json = {};
    for (const key of Object.keys(value)) out[key] = copy(value[key]);
    return out;
  }
  return value;
}

function deepGarbage(depth: number): Json {
  let value: Json = 'bottom';
  for (let i = 0; i < depth; i++) value = i % 2 ? [value] : { nested: value };
  return value;
}

const GARBAGE: (() => Json)[] = [
  () => NaN, () => Infinity, () => -Infinity, () => -1, () => 0, () => -0, () => 1e308, () => -1e308, () => 2 ** 53 + 1,
  () => 0.5, () => 360.0001, () => 25001, () => 999,
  () => '', () => 'x'.repeat(20_000), () => '..', () => '../../etc/passwd', () => '/abs/path.png', () => 'a\\b.png',
  () => 'https://evil.example/x.png', () => '//evil.example/x', () => 'javascript:alert(1)', () => 'data:text/html,<b>x</b>',
  () => '<img src=x onerror=alert(1)>', () => 'a/./b', () => 'a%2e%2e/b', () => '\u0000', () => '\u202e', () => 'ground',
  () => 'silk-green-unaged', () => 'front', () => 'spot', () => 'srgb',
  () => null, () => true, () => false, () => [], () => {}, () => [1, 2], () => [1, 2, 3], () => [[0, 0], [1, 0]],
  () => ({ id: 'ground' }), () => deepGarbage(40), () => deepGarbage(300), () => undefined,
  () => BigInt(1), () => () => 1, () => Symbol('s'), () => new Array(3),
];

interface Slot {
  parent: Json;
  key: string | number;
}

function slots(root: Json): Slot[] {
  const out: Slot[] = [];
  const walk = (value: Json, depth: number): void => {
    if (depth > 12 || value === null || typeof value !== 'object') return;
    const keys = Array.isArray(value) ? value.map((_, i) => i) : Object.keys(value);
    for (const key of keys) {
      out.push({ parent: value, key });
      walk(value[key], depth + 1);
    }
  };
  walk(root, 0);
  return out;
}

function mutateOnce(root: Json, random: () => number): Json {
  const all = slots(root);
  if (all.length === 0) return GARBAGE[Math.floor(random() * GARBAGE.length)]();
  const { parent, key } = all[Math.floor(random() * all.length)];
  const roll = random();
  if (roll < 0.2) {
    if (Array.isArray(parent)) parent.splice(key as number, 1);
    else delete parent[key];
  } else if (roll < 0.65) {
    parent[key] = GARBAGE[Math.floor(random() * GARBAGE.length)]();
  } else if (roll < 0.75) {
    // Duplicate an array entry (duplicate ids) or add an unknown field beside the slot.
    if (Array.isArray(parent)) parent.push(copy(parent[key as number]));
    else parent[`extra${Math.floor(random() * 100)}`] = GARBAGE[Math.floor(random() * GARBAGE.length)]();
  } else if (roll < 0.85) {
    const v = parent[key];
    parent[key] = typeof v === 'number' ? String(v) : typeof v === 'string' ? v.length : Array.isArray(v) ? { ...v } : [v];
  } else if (roll < 0.95) {
    const v = parent[key];
    if (typeof v === 'number') parent[key] = [-v, v * 1e6, v + 0.5, -1, v * 2][Math.floor(random() * 5)];
    else if (typeof v === 'string') parent[key] = [`../${v}`, `${v}/..`, `/${v}`, v.toUpperCase(), `${v}<script>`][Math.floor(random() * 5)];
    else parent[key] = null;
  } else {
    return GARBAGE[Math.floor(random() * GARBAGE.length)]();
  }
  return root;
}

/** `count` mutated copies of the bases, each with 1 to 4 mutations (some left valid by chance). */
export function fuzzCases(bases: readonly Json[], count: number, seed: number): Json[] {
  const random = mulberry32(seed);
  const cases: Json[] = [];
  for (let n = 0; n < count; n++) {
    let value: Json = copy(bases[n % bases.length]);
    const mutations = 1 + Math.floor(random() * 4);
    for (let k = 0; k < mutations; k++) value = mutateOnce(value, random);
    cases.push(value);
  }
  return cases;
}
