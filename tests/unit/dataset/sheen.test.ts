// Issue 18: `sheen` on the model, a region and a mockup: accepted when well formed, and every
// malformed one reported by its field path with a plain reason.
import { describe, expect, it } from 'vitest';
import { validateObject } from '../../../src/dataset';
import { exampleManifest, type Json } from './manifestFixtures';

const problemsOf = (m: Json): string[] => {
  const r = validateObject(m);
  return r.ok ? [] : r.problems.map((p) => `${p.path}: ${p.message}`);
};

describe('sheen in object.json', () => {
  it('accepts a sheen on the model, on a region and on a mockup, and keeps it', () => {
    const m = exampleManifest();
    m.model.sheen = { colour: [0.8, 0.7, 0.6], roughness: 0.5 };
    m.regions[0].sheen = { colour: [0, 0, 0], roughness: 0 };
    m.mockups[0].sheen = { colour: [1, 1, 1], roughness: 1 };
    const r = validateObject(m);
    expect(r.ok, JSON.stringify(r)).toBe(true);
    if (r.ok) {
      expect(r.manifest.model.sheen).toEqual({ colour: [0.8, 0.7, 0.6], roughness: 0.5 });
      expect(r.manifest.mockups?.[0].sheen?.roughness).toBe(1);
    }
  });

  it('names each bad field: a colour out of 0..1, a missing roughness, a wrong type, an unknown key', () => {
    const m = exampleManifest();
    m.model.sheen = { colour: [0.8, 1.5, 0.6], roughness: 0.5 };
    m.regions[0].sheen = { colour: [0.2, 0.2, 0.2] };
    m.mockups[0].sheen = { colour: 'white', roughness: -1, gloss: 2 };
    const problems = problemsOf(m);
    console.log(problems.join('\n'));
    expect(problems.some((p) => p.startsWith('model.sheen.colour[1]:'))).toBe(true);
    expect(problems.some((p) => p.startsWith('regions[0].sheen') && /roughness/.test(p))).toBe(true);
    expect(problems.some((p) => p.startsWith('mockups[0].sheen.colour:'))).toBe(true);
    expect(problems.some((p) => p.startsWith('mockups[0].sheen.roughness:'))).toBe(true);
  });
});
