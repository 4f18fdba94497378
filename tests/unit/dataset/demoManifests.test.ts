// The generated demo objects (public/datasets/kimono and dress, written by `npm run demo`) must
// satisfy the format: valid manifests with no unknown fields, every named file present, spectra
// CSVs with the columns their series name, readable cubes and atlas images of the stated size.
// A missing demo is a failure, not a skip: `npm test` runs the generator first.

import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  assetPaths, atlasSizeProblems, loadHyperspectral, loadObject, loadSpectraForObject, parseIndexJson, pngSizePx,
  resolveAssetPath,
} from '../../../src/dataset';
import type { FetchBytes } from '../../../src/dataset';
import { DEMO_IDS, demoManifestUrl, repoRoot } from './manifestFixtures';

const fetchFile: FetchBytes = async (path) => new Uint8Array(readFileSync(new URL(path, repoRoot)));

function requireDemo(id: string): string {
  const url = demoManifestUrl(id);
  if (!existsSync(url)) {
    throw new Error(`public/datasets/${id}/object.json does not exist: run \`npm run demo\` to generate the demo objects first`);
  }
  return `public/datasets/${id}/object.json`;
}

describe.each(DEMO_IDS)('demo object %s', (id) => {
  it('is a valid manifest with no unknown fields', async () => {
    const { manifest, warnings } = await loadObject(fetchFile, requireDemo(id));
    expect(manifest.id).toBe(id);
    expect(warnings).toEqual([]);
  });

  it('has every file it names, an atlas of the stated size, and spectra with the named columns', async () => {
    const { manifest, folder } = await loadObject(fetchFile, requireDemo(id));
    const missing = assetPaths(manifest).filter((a) => !existsSync(new URL(resolveAssetPath(folder, a.path), repoRoot)));
    expect(missing).toEqual([]);
    const atlasBytes = await fetchFile(resolveAssetPath(folder, manifest.model.atlas.path));
    const size = pngSizePx(atlasBytes);
    expect(size, 'the atlas is a PNG').not.toBeNull();
    expect(atlasSizeProblems(manifest, size!.widthPx, size!.heightPx)).toEqual([]);
    const spectra = await loadSpectraForObject(fetchFile, folder, manifest);
    expect(spectra.size).toBe(manifest.spectra?.length ?? 0);
  });

  it('has readable hyperspectral cubes', async () => {
    const { manifest, folder } = await loadObject(fetchFile, requireDemo(id));
    for (const entry of manifest.hyperspectral ?? []) {
      const cube = await loadHyperspectral(fetchFile, folder, manifest, entry.id);
      expect(cube.data.length).toBe(cube.width * cube.height * cube.bands);
    }
  });
});

describe('public/datasets/index.json', () => {
  it('lists the demo objects at paths that exist', () => {
    const url = new URL('public/datasets/index.json', repoRoot);
    if (!existsSync(url)) throw new Error('public/datasets/index.json does not exist: run `npm run demo` first');
    const result = parseIndexJson(readFileSync(url, 'utf8'));
    expect(result.ok ? [] : result.problems).toEqual([]);
    if (!result.ok) return;
    for (const demo of DEMO_IDS) {
      const entry = result.index.objects.find((o) => o.id === demo);
      expect(entry, `index lists ${demo}`).toBeDefined();
      expect(existsSync(new URL(`public/datasets/${entry!.path}`, repoRoot))).toBe(true);
    }
  });
});
