// The CLI on hostile folders: image bombs, a glTF whose buffer climbs out of the folder or names
// /dev/zero, symlinks out (read and write), a FIFO, a 30 M vertex GLB and a lying BIN chunk. Each
// must be refused by name within a second or two, in a child process whose peak RSS stays a few
// hundred MB, and nothing outside the object's folder may be read or written.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { tinyManifest, tinyObjectFiles } from '../../fixtures/bad/badObjects';
import { glbBinClaim, glbHugeAccessor, gltfWithBufferUri, writePngBomb } from '../../fixtures/bad/bombs';
import { runCliBatch, type CliCaseResult } from '../../support/cliBatch';

let root: string;
let outside: string;

/** [id, command, what the refusal must say] */
const CASES: [string, 'validate' | 'bake', RegExp][] = [
  ['png-bomb-atlas', 'bake', /model\.atlas\.path: atlas\.png refused: the atlas atlas\.png \(30000 x 30000\) needs 900000000 .*maxImagePixels/],
  ['gltf-escape', 'bake', /buffers\[0\]\.uri: unsafe URI "\.\.\/\.\.\/\.\.\/secret\.bin": must not contain "\.\."/],
  ['gltf-escape-validate', 'validate', /buffers\[0\]\.uri: unsafe URI "\.\.\/\.\.\/\.\.\/secret\.bin"/],
  ['gltf-dev-zero', 'bake', /buffers\[0\]\.uri: unsafe URI "\/dev\/zero": must be relative to the object's folder, not absolute/],
  ['glb-30m-vertices', 'bake', /accessors\[0\]\.count of the model needs 30000000 .*maxVertices/],
  ['glb-bin-claim', 'bake', /truncated GLB \(a chunk at byte \d+ claims 2147483632 bytes/],
  ['atlas-symlink-out', 'bake', /model\.atlas\.path: atlas\.png leads outside the object's folder/],
  ['atlas-dev-zero', 'bake', /model\.atlas\.path: atlas\.png leads outside the object's folder \(to \/dev\/zero\)/],
  ['atlas-fifo', 'bake', /model\.atlas\.path: atlas\.png is not a regular file/],
  ['segmentation-through-symlink', 'bake', /segmentation\.path: out leads outside the object's folder/],
  ['good', 'bake', /wrote out\/segmentation\.png/],
];

function write(folder: string, files: Record<string, string | Uint8Array>): void {
  for (const [path, content] of Object.entries(files)) {
    mkdirSync(join(folder, path, '..'), { recursive: true });
    writeFileSync(join(folder, path), content);
  }
}

beforeAll(async () => {
  root = mkdtempSync(join(tmpdir(), 'fadeatlas-hostile-cli-'));
  outside = join(root, 'outside');
  mkdirSync(outside);
  writeFileSync(join(outside, 'secret.bin'), new Uint8Array(64));
  writeFileSync(join(outside, 'atlas.png'), tinyObjectFiles(tinyManifest('x'))['atlas.png']);
  const base = (id: string, edit?: (m: Record<string, unknown>) => void): string => {
    const m = tinyManifest(id);
    edit?.(m);
    const folder = join(root, 'objects', id);
    write(folder, tinyObjectFiles(m));
    return folder;
  };
  const bomb = base('png-bomb-atlas', (m) => Object.assign((m.model as Record<string, unknown>).atlas as object, { widthPx: 30000, heightPx: 30000 }));
  const bytes = await writePngBomb(join(bomb, 'atlas.png'), 30000, 30000);
  console.log(`30000² grey PNG bomb: ${(bytes / 1024).toFixed(0)} KiB on disk`);
  for (const [id, uri] of [['gltf-escape', '../../../secret.bin'], ['gltf-escape-validate', '../../../secret.bin'], ['gltf-dev-zero', '/dev/zero']]) {
    const folder = base(id, (m) => ((m.model as Record<string, unknown>).gltf = 'model.gltf'));
    writeFileSync(join(folder, 'model.gltf'), gltfWithBufferUri(uri).gltf);
  }
  writeFileSync(join(base('glb-30m-vertices'), 'model.glb'), glbHugeAccessor(30_000_000));
  writeFileSync(join(base('glb-bin-claim'), 'model.glb'), glbBinClaim(0x7ffffff0));
  for (const [id, target] of [['atlas-symlink-out', join(outside, 'atlas.png')], ['atlas-dev-zero', '/dev/zero']]) {
    const folder = base(id);
    rmSync(join(folder, 'atlas.png'));
    symlinkSync(target, join(folder, 'atlas.png'));
  }
  const fifo = base('atlas-fifo');
  rmSync(join(fifo, 'atlas.png'));
  execFileSync('mkfifo', [join(fifo, 'atlas.png')]);
  const seg = base('segmentation-through-symlink', (m) => (m.segmentation = { path: 'out/segmentation.png', encoding: 'label-ids' }));
  symlinkSync(outside, join(seg, 'out'));
  base('good', (m) => (m.segmentation = { path: 'out/segmentation.png', encoding: 'label-ids' }));
}, 60_000);

afterAll(() => {
  rmSync(root, { recursive: true, force: true });
});

function runAll(): Promise<CliCaseResult[]> {
  return runCliBatch(CASES.map(([id, command]) => ({ id, args: [command, join(root, 'objects', id), ...(command === 'bake' ? ['--no-ktx2', '--no-unmix'] : [])] })));
}

describe('the CLI on hostile folders', () => {
  it('refuses each by name, fast and in bounded memory, touching nothing outside the folder', async () => {
    const results = await runAll();
    expect(results.map((r) => r.id)).toEqual(CASES.map((c) => c[0]));
    for (const [i, r] of results.entries()) {
      console.log(`${r.id.padEnd(30)} exit ${r.code}  ${r.ms.toFixed(0).padStart(5)} ms  peak RSS so far ${r.maxRssMB.toFixed(0)} MB  ${r.stderr.trim().split('\n').pop()}`);
      expect(r.stderr, r.id).toMatch(CASES[i][2]);
      expect(r.code, r.id).toBe(r.id === 'good' ? 0 : 1);
      expect(r.ms, r.id).toBeLessThan(2000);
    }
    // The high-water mark of the whole child, after every case: a few hundred MB at most
    // (before: a 30000² atlas took bake to 7 GB, /dev/zero to 18 GB).
    expect(results[results.length - 1].maxRssMB).toBeLessThan(400);
    // Nothing was written through the symlink: the outside folder holds what it held.
    expect(readdirSync(outside).sort()).toEqual(['atlas.png', 'secret.bin']);
  }, 150_000);
});
