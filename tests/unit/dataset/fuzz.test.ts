// Fuzzing validateObject with 6,000 seeded mutations of valid manifests: it never throws, and
// every answer is either a manifest that serializes and re-validates, or problems with a path and a message.

import { describe, expect, it } from 'vitest';
import { parseObjectJson, serializeObject, validateIndex, validateObject } from '../../../src/dataset';
import type { Problem } from '../../../src/dataset';
import { fuzzCases } from './fuzzCases';
import { exampleManifest, existingDemoManifests, minimalManifest } from './manifestFixtures';

function wellFormed(problems: Problem[]): boolean {
  return problems.every((p) => typeof p.path === 'string' && p.path.length > 0 && typeof p.message === 'string' && p.message.length > 0);
}

describe('validateObject under fuzzing', () => {
  it('never throws and always answers with usable problems (6,000 cases, seed 20261212)', () => {
    const cases = fuzzCases([exampleManifest(), minimalManifest(), ...existingDemoManifests()], 6000, 20261212);
    let accepted = 0;
    let rejected = 0;
    for (const json of cases) {
      let result: ReturnType<typeof validateObject>;
      try {
        result = validateObject(json);
      } catch (e) {
        throw new Error(`validateObject threw ${(e as Error).message}`);
      }
      if (result.ok) {
        accepted++;
        expect(wellFormed(result.warnings)).toBe(true);
        // Whatever is accepted must survive the serializer and be accepted again, unchanged.
        const again = parseObjectJson(serializeObject(result.manifest));
        expect(again.ok).toBe(true);
        if (again.ok) expect(again.manifest).toEqual(result.manifest);
      } else {
        rejected++;
        expect(result.problems.length).toBeGreaterThan(0);
        expect(wellFormed(result.problems), JSON.stringify(result.problems.slice(0, 3))).toBe(true);
      }
    }
    // Both outcomes occur, so the fuzz exercises the accept path as well as the reject path.
    expect(accepted).toBeGreaterThan(100);
    expect(rejected).toBeGreaterThan(3000);
  });

  it('keeps messages short even for huge values', () => {
    const m = exampleManifest();
    m.regions[0].id = 'x'.repeat(50_000);
    m.model.gltf = `../${'y'.repeat(50_000)}`;
    const result = validateObject(m);
    expect(result.ok).toBe(false);
    if (!result.ok) for (const p of result.problems) expect(p.message.length).toBeLessThan(300);
  });

  it('validateIndex never throws on the same garbage', () => {
    const index = { format: 'fadeatlas-index/1', objects: [{ id: 'kimono', path: 'kimono/object.json', title: 'Kimono' }] };
    for (const json of fuzzCases([index], 2000, 7)) {
      const result = validateIndex(json);
      const problems = result.ok ? result.warnings : result.problems;
      expect(wellFormed(problems)).toBe(true);
    }
  });
});
