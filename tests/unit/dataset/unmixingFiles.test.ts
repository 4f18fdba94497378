// The files a bake's unmixing.json names: on the demo objects' own bakes, exactly the files the
// bake wrote beside it (so the curator's folder export copies a detail's whole bake); a path that
// breaks the path rule, or a tiles section without its levels, is refused by name.
import { describe, expect, it } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { unmixingFiles, type ObjectManifest } from '../../../src/dataset';

const datasets = fileURLToPath(new URL('../../../public/datasets/', import.meta.url));

function filesUnder(dir: string): string[] {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((d) => d.isFile())
    .map((d) => relative(dir, join(d.parentPath, d.name)).split('\\').join('/'));
}

describe('unmixingFiles', () => {
  it.each(['kimono', 'dress'])('lists every file the bake wrote for %s\'s detail, and nothing else', (id) => {
    const manifest = JSON.parse(readFileSync(join(datasets, id, 'object.json'), 'utf8')) as ObjectManifest;
    const baked = (manifest.hyperspectral ?? []).filter((h) => h.maps);
    expect(baked.length).toBeGreaterThan(0);
    for (const h of baked) {
      const indexFile = join(datasets, id, h.maps!);
      const dir = join(indexFile, '..');
      const listed = unmixingFiles(JSON.parse(readFileSync(indexFile, 'utf8')), h.maps!);
      const onDisk = filesUnder(dir).filter((f) => f !== 'unmixing.json');
      expect(listed.some((f) => f.startsWith('tiles/'))).toBe(true);
      expect([...listed].sort()).toEqual(onDisk.sort());
    }
  });

  it('refuses names outside the folder and a tiles section it cannot expand, naming the file', () => {
    expect(() => unmixingFiles({ abundances: { path: '../../secret.f32' } }, 'bake/d/unmixing.json')).toThrow(/^bake\/d\/unmixing\.json: abundances\.path "\.\.\/\.\.\/secret\.f32"/);
    expect(() => unmixingFiles({ tiles: { path: 'tiles/{map}/{level}/{x}_{y}.png', levels: [{ level: 0, columns: -1, rows: 1 }], maps: [{ id: 'a' }] } }, 'u.json')).toThrow(/u\.json: tiles\.levels\[0\] needs level, columns and rows/);
    expect(() => unmixingFiles({ tiles: { path: 'tiles/{map}/{level}/{x}_{y}.png', levels: [{ level: 0, columns: 1, rows: 1 }], maps: [{ id: '../up' }] } }, 'u.json')).toThrow(/u\.json: tiles \(map \.\.\/up/);
    expect(unmixingFiles({ tiles: { path: 't/{map}/{level}/{x}_{y}.png', levels: [{ level: 0, columns: 2, rows: 1 }, { level: 1, columns: 1, rows: 1 }], maps: [{ id: 'a' }] } }, 'u.json'))
      .toEqual(['t/a/0/0_0.png', 't/a/0/1_0.png', 't/a/1/0_0.png']);
  });
});
