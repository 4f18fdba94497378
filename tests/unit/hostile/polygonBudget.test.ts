// A photo polygon of 300k points (issue #17: it blocked the page 12.6 s while filled) is refused
// by validation, naming the field and the figure; one at the limit is accepted.
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { DEFAULT_BUDGET, validateObject } from '../../../src/dataset';
import { cpuNowMs } from './cpuTime';

const example = JSON.parse(readFileSync(new URL('../../fixtures/manifests/example.json', import.meta.url), 'utf8')) as { photos: { region: number[][] }[] };

function withRegionPoints(n: number): unknown {
  const m = structuredClone(example);
  // A circle of n points inside a 1000 x 1000 photo.
  m.photos[0].region = Array.from({ length: n }, (_, i) => [500 + 400 * Math.cos((2 * Math.PI * i) / n), 500 + 400 * Math.sin((2 * Math.PI * i) / n)]);
  return m;
}

describe('polygon budget', () => {
  it('refuses a 300k-point photo region by name, quickly', () => {
    const t0 = cpuNowMs();
    const result = validateObject(withRegionPoints(300_000));
    const ms = cpuNowMs() - t0;
    expect(result.ok).toBe(false);
    const problem = (result as { problems: { path: string; message: string }[] }).problems.find((p) => p.path === 'photos[0].region');
    expect(problem?.message).toBe(`a polygon may have at most ${DEFAULT_BUDGET.maxPolygonVertices} points (the budget's maxPolygonVertices), got 300000`);
    expect(ms).toBeLessThan(1000);
  });

  it('accepts a polygon at the limit', () => {
    expect(validateObject(withRegionPoints(DEFAULT_BUDGET.maxPolygonVertices)).ok).toBe(true);
  });
});
