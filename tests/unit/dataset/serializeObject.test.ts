// The serializer writes a manifest back in the documented key order as pretty JSON, and a
// parse -> validate -> serialize -> parse round trip gives back the same data.

import { describe, expect, it } from 'vitest';
import { SHAPES, parseObjectJson, serializeIndex, serializeObject, validateIndex, validateObject } from '../../../src/dataset';
import type { ObjectManifest } from '../../../src/dataset';
import { docJsonBlocks, existingDemoManifests, exampleManifest, minimalManifest, readFixture, type Json } from './manifestFixtures';

function validated(json: unknown): ObjectManifest {
  const result = validateObject(json);
  if (!result.ok) throw new Error(JSON.stringify(result.problems));
  return result.manifest;
}

/** Keys of the object in the order they appear in the text (JSON.parse keeps insertion order). */
function topKeys(text: string): string[] {
  return Object.keys(JSON.parse(text));
}

describe('serializeObject', () => {
  it.each([
    ['example', () => JSON.parse(readFixture('example.json'))],
    ['minimal', () => JSON.parse(readFixture('minimal.json'))],
  ])('round-trips the %s manifest: parse -> validate -> serialize -> parse is equal', (_, load) => {
    const original: Json = load();
    const text = serializeObject(validated(original));
    const again = parseObjectJson(text);
    expect(again.ok).toBe(true);
    if (again.ok) expect(again.manifest).toEqual(original);
    expect(JSON.parse(text)).toEqual(original);
  });

  it('round-trips the demo manifests that exist', () => {
    for (const demo of existingDemoManifests()) expect(JSON.parse(serializeObject(validated(demo)))).toEqual(demo);
  });

  it('writes keys in the documented order whatever order they came in', () => {
    const shuffled: Json = {};
    const example = exampleManifest();
    for (const key of Object.keys(example).reverse()) shuffled[key] = example[key];
    shuffled.model = { atlas: example.model.atlas, captureIlluminant: example.model.captureIlluminant, metresPerUnit: 1, gltf: 'model.glb' };
    shuffled.lights = [{ penumbra: 0.3, angleDeg: 30, target: [0, 1, 0], position: [1.5, 2.5, 2], intensity: 3, kelvin: 3500, type: 'spot' }];
    const text = serializeObject(validated(shuffled));
    // The documented order is the order of the keys in the doc's own example block.
    const docOrder = Object.keys(JSON.parse(docJsonBlocks()[1]));
    expect(topKeys(text)).toEqual(docOrder);
    const parsed = JSON.parse(text);
    expect(Object.keys(parsed.model)).toEqual(['gltf', 'metresPerUnit', 'atlas', 'captureIlluminant']);
    expect(Object.keys(parsed.lights[0])).toEqual(['type', 'kelvin', 'intensity', 'position', 'target', 'angleDeg', 'penumbra']);
    expect(Object.keys(parsed.regions[0])).toEqual(Object.keys(exampleManifest().regions[0]));
  });

  it('agrees with the doc on the key order of every documented object', () => {
    // Walk the doc's example and the shape table side by side: each object's keys must appear in SHAPES order.
    const check = (value: Json, shape: string): void => {
      const known = SHAPES[shape].keys.filter((k) => k in value);
      expect(Object.keys(value), shape).toEqual(known);
      for (const [key, nested] of Object.entries(SHAPES[shape].nested ?? {})) {
        const child = value[key];
        if (child === undefined) continue;
        for (const item of Array.isArray(child) ? child : [child]) {
          const concrete = nested === 'IlluminantSpec' ? ('name' in item ? 'NamedIlluminant' : 'CctIlluminant')
            : nested === 'HyperspectralSpec' ? ('tiff' in item ? 'TiffHyperspectral' : 'EnviHyperspectral') : nested;
          check(item, concrete);
        }
      }
    };
    check(JSON.parse(docJsonBlocks()[1]), 'ObjectManifest');
    check(JSON.parse(docJsonBlocks()[0]), 'ObjectIndex');
  });

  it('keeps unknown fields, after the known ones', () => {
    const m = minimalManifest();
    const withExtra = { zzz: 1, ...m, model: { extra: true, ...m.model } };
    const parsed = JSON.parse(serializeObject(validated(withExtra)));
    expect(Object.keys(parsed)).toEqual(['format', 'id', 'title', 'model', 'zzz']);
    expect(Object.keys(parsed.model)).toEqual(['gltf', 'metresPerUnit', 'atlas', 'extra']);
  });

  it('is stable: serializing twice gives the same text, ending in one newline, 2-space indented', () => {
    const text = serializeObject(validated(exampleManifest()));
    expect(serializeObject(validated(JSON.parse(text)))).toBe(text);
    expect(text.endsWith('}\n')).toBe(true);
    expect(text.split('\n')[1]).toBe('  "format": "fadeatlas/1",');
    expect(text).toContain('"position": [0, 1.2, 3]');
    for (const line of text.split('\n')) expect(line.length).toBeLessThanOrEqual(160);
  });

  it('serializes index.json too', () => {
    const result = validateIndex(JSON.parse(docJsonBlocks()[0]));
    if (!result.ok) throw new Error('index invalid');
    const text = serializeIndex(result.index);
    expect(JSON.parse(text)).toEqual(JSON.parse(docJsonBlocks()[0]));
  });
});
