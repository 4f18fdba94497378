// Issue 14, item 5: every capture states its light. A mockup's and a photo's captureIlluminant and a
// photo's grey-card reflectance are checked like the atlas's (impossible ones are errors naming the
// field); a missing one is a warning naming the field, and the object still opens.
import { describe, expect, it } from 'vitest';
import { validateObject, type Problem } from '../../../src/dataset';
import { exampleManifest, type Json } from './manifestFixtures';

function result(mutate: (m: Json) => void): { problems: Problem[]; warnings: Problem[] } {
  const m = exampleManifest();
  mutate(m);
  const r = validateObject(m);
  return r.ok ? { problems: [], warnings: r.warnings } : { problems: r.problems, warnings: [] };
}

const errors: { name: string; mutate: (m: Json) => void; path: string; reason: string }[] = [
  { name: 'mockup kelvin too low', mutate: (m) => { m.mockups[0].captureIlluminant = { kelvin: 500, locus: 'planckian' }; }, path: 'mockups[0].captureIlluminant.kelvin', reason: 'must be within 1000..25000, got 500' },
  { name: 'mockup daylight below 4000 K', mutate: (m) => { m.mockups[1].captureIlluminant = { kelvin: 3000, locus: 'daylight' }; }, path: 'mockups[1].captureIlluminant.kelvin', reason: 'daylight locus' },
  { name: 'mockup locus missing', mutate: (m) => { m.mockups[0].captureIlluminant = { kelvin: 5000 }; }, path: 'mockups[0].captureIlluminant.locus', reason: 'missing required field' },
  { name: 'mockup unknown name', mutate: (m) => { m.mockups[0].captureIlluminant = { name: 'F11' }; }, path: 'mockups[0].captureIlluminant.name', reason: 'must be one of "D65", "A", "E"' },
  // Issue 14: the CIE LED and FL names are accepted (below); a name in another case is given its spelling.
  { name: 'mockup LED name in lower case', mutate: (m) => { m.mockups[0].captureIlluminant = { name: 'led-b2' }; }, path: 'mockups[0].captureIlluminant.name', reason: 'must be spelt as the CIE does: "LED-B2", got "led-b2"' },
  { name: 'photo unknown LED name lists every name', mutate: (m) => { m.photos[0].captureIlluminant = { name: 'LED-B9' }; }, path: 'photos[0].captureIlluminant.name', reason: '"FL2", "FL3", "FL4"' },
  { name: 'model unknown name', mutate: (m) => { m.model.captureIlluminant = { name: 'LED' }; }, path: 'model.captureIlluminant.name', reason: '"LED-B1", "LED-B2", "LED-B3", "LED-B4", "LED-B5", "LED-BH1", "LED-RGB1", "LED-V1", "LED-V2", got "LED"' },
  { name: 'mockup capture light a string', mutate: (m) => { m.mockups[0].captureIlluminant = '5000K'; }, path: 'mockups[0].captureIlluminant', reason: 'expected an object, got string' },
  { name: 'grey card reflectance 0', mutate: (m) => { m.photos[0].greyCardReflectance = 0; }, path: 'photos[0].greyCardReflectance', reason: 'must be greater than 0' },
  { name: 'grey card reflectance 18 (a percentage)', mutate: (m) => { m.photos[0].greyCardReflectance = 18; }, path: 'photos[0].greyCardReflectance', reason: 'got 18' },
  { name: 'grey card reflectance without a card', mutate: (m) => { delete m.photos[0].greyPatch; m.photos[0].greyCardReflectance = 0.18; }, path: 'photos[0].greyCardReflectance', reason: 'give greyPatch too' },
  { name: 'photo capture kelvin too high', mutate: (m) => { m.photos[0].captureIlluminant = { kelvin: 40000, locus: 'daylight' }; }, path: 'photos[0].captureIlluminant.kelvin', reason: 'must be within 1000..25000' },
];

describe('capture illuminants of mockups and photos', () => {
  it.each(errors)('$name -> $path', ({ mutate, path, reason }) => {
    const { problems } = result(mutate);
    expect(problems.length, JSON.stringify(problems)).toBeGreaterThan(0);
    const hit = problems.find((p) => p.path === path);
    expect(hit, `${path} in ${JSON.stringify(problems)}`).toBeDefined();
    expect(hit!.message).toContain(reason);
  });

  it('accepts every CIE illuminant the lights accept as a capture light (LED and FL series, D50) for the atlas, a mockup and a photo', () => {
    for (const name of ['LED-B2', 'LED-BH1', 'LED-V2', 'FL2', 'FL3.15', 'FL11', 'D50']) {
      const r = result((m) => {
        m.model.captureIlluminant = { name };
        m.mockups[0].captureIlluminant = { name };
        m.photos[0].captureIlluminant = { name };
      });
      expect(r, name).toEqual({ problems: [], warnings: [] });
    }
  });

  it('names a mockup without its capture light (a warning: the object still opens, read as D65)', () => {
    const { problems, warnings } = result((m) => { delete m.mockups[1].captureIlluminant; });
    expect(problems).toEqual([]);
    expect(warnings).toEqual([{ path: 'mockups[1].captureIlluminant', message: expect.stringContaining('not stated') }]);
  });

  it('names a photo with neither a grey card nor a stated light, and accepts either alone', () => {
    const neither = result((m) => { delete m.photos[0].greyPatch; });
    expect(neither.problems).toEqual([]);
    expect(neither.warnings).toEqual([{ path: 'photos[0].captureIlluminant', message: expect.stringContaining('neither a grey card') }]);
    const stated = result((m) => { delete m.photos[0].greyPatch; m.photos[0].captureIlluminant = { kelvin: 3200, locus: 'planckian' }; });
    expect(stated).toEqual({ problems: [], warnings: [] });
    const card = result((m) => { m.photos[0].greyCardReflectance = 0.2; m.photos[0].captureIlluminant = { name: 'A' }; });
    expect(card).toEqual({ problems: [], warnings: [] });
  });
});
