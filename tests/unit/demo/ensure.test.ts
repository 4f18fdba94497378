// The staleness rules of `npm run demo`: the input hash covers exactly the generator's import
// closure, and a missing stamp, a changed hash or a deleted output file each trigger regeneration.
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { demoInputHash, generatorSources, staleReason } from '../../../tools/demo/ensure';
import { testScaleFixture } from './generatedFixture';

const root = fileURLToPath(new URL('../../../', import.meta.url));

describe('ensure', () => {
  it('hashes the import closure of the generator, pure modules included, scratch files not', () => {
    const files = generatorSources(root).map((f) => f.slice(root.length).split('\\').join('/'));
    for (const f of ['tools/demo/generateObject.ts', 'tools/demo/glb.ts', 'src/demo-data/rceFits.ts', 'src/spectral/writeEnvi.ts', 'src/colour/spectrumToXyz.ts']) {
      expect(files).toContain(f);
    }
    expect(files.some((f) => f.includes('/scratch/') || f.startsWith('tests/'))).toBe(false);
    expect(demoInputHash(root, 'demo', 1)).toBe(demoInputHash(root, 'demo', 1));
    expect(demoInputHash(root, 'demo', 1)).not.toBe(demoInputHash(root, 'demo', 2));
    expect(demoInputHash(root, 'demo', 1)).not.toBe(demoInputHash(root, 'paper', 1));
  });

  it('reports missing stamp, changed inputs and missing files; null when up to date', () => {
    const fx = testScaleFixture();
    const dir = mkdtempSync(join(tmpdir(), 'fadeatlas-stamp-'));
    const stamp = join(dir, 'stamp.json');
    expect(staleReason(root, fx.outDir, fx.truthDir, stamp, 'abc')).toBe('no stamp');
    mkdirSync(dir, { recursive: true });
    writeFileSync(stamp, JSON.stringify({ hash: 'abc', scale: 'test', seed: fx.seed, objects: ['kimono', 'dress'] }));
    expect(staleReason(root, fx.outDir, fx.truthDir, stamp, 'abc')).toBeNull();
    expect(staleReason(root, fx.outDir, fx.truthDir, stamp, 'def')).toBe('generator inputs changed');
    // The fixture is shared by every unit file in this worker (the unit project does not isolate files):
    // the file is put back.
    const photo = join(fx.outDir, 'dress', 'photos', '2024-reverse.png');
    const bytes = readFileSync(photo);
    rmSync(photo);
    try {
      expect(staleReason(root, fx.outDir, fx.truthDir, stamp, 'abc')).toBe('dress/photos/2024-reverse.png missing');
    } finally {
      writeFileSync(photo, bytes);
    }
  });
});
