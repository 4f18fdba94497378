// Same seed, same bytes: every served and truth file hashed; a different seed changes the cloth.
import { createHash } from 'node:crypto';
import { mkdtempSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { DEMO_SCALES } from '../../../tools/demo/demoScale';
import { generateDemo } from '../../../tools/demo/generateDemo';

function hashTree(dir: string): Map<string, string> {
  const out = new Map<string, string>();
  const walk = (d: string): void => {
    for (const name of readdirSync(d).sort()) {
      const p = join(d, name);
      if (statSync(p).isDirectory()) walk(p);
      else out.set(relative(dir, p), createHash('sha256').update(readFileSync(p)).digest('hex'));
    }
  };
  walk(dir);
  return out;
}

function generate(seed: number): string {
  const root = mkdtempSync(join(tmpdir(), 'fadeatlas-det-'));
  generateDemo({ scale: DEMO_SCALES.test, seed, outDir: join(root, 'datasets'), truthDir: join(root, 'truth') });
  return root;
}

describe('demo generator determinism', () => {
  it('writes byte-identical files for the same seed, different ones for another seed', () => {
    const a = hashTree(generate(7));
    const b = hashTree(generate(7));
    const c = hashTree(generate(8));
    expect(a.size).toBeGreaterThan(40);
    expect([...b.keys()]).toEqual([...a.keys()]);
    for (const [file, h] of a) expect(b.get(file), file).toBe(h);
    for (const file of ['datasets/kimono/atlas.png', 'datasets/dress/atlas.png', 'datasets/kimono/hsi/detail.raw', 'datasets/dress/photos/2024-reverse.png']) {
      expect(c.get(file), file).not.toBe(a.get(file));
    }
  });
});
