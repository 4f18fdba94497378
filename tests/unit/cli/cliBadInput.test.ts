// The CLI on bad folders: `validate` and `bake` exit non-zero with a message naming the field or
// file at fault (and zero on the same tiny object without its defect). The intact objects and the
// bad options spawn `tsx tools/cli.ts` as a user would run it (exit code and all); the refused
// folders run the CLI's main() one after another in one spawned child (tests/support/cliCases.ts):
// one process start instead of twenty (about 2 s each). The folders are written to a temporary directory.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFile } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { badAssetCases, badManifestCases, badSpectralCases, goodCases, type BadCase } from '../../fixtures/bad/badObjects';
import { writeCase } from '../../fixtures/bad/writeBadObjects';
import { runCliBatch } from '../../support/cliBatch';

const repo = fileURLToPath(new URL('../../../', import.meta.url));
const tsx = join(repo, 'node_modules/.bin/tsx');
let root: string;

interface Run {
  code: number;
  stderr: string;
}

function cli(args: string[]): Promise<Run> {
  return new Promise((ok) => {
    execFile(tsx, ['tools/cli.ts', ...args], { cwd: repo, timeout: 120_000 }, (error, _stdout, stderr) => {
      const code = error ? (typeof error.code === 'number' ? error.code : -1) : 0;
      ok({ code, stderr: String(stderr) });
    });
  });
}

const all = [...badManifestCases(), ...badAssetCases(), ...badSpectralCases(), ...goodCases()];
const byId = (id: string): BadCase => {
  const c = all.find((x) => x.id === id);
  if (!c) throw new Error(`no case ${id}`);
  return c;
};
const folderOf = (id: string): string => join(root, id.startsWith('good') ? id : `bad-${id}`);

beforeAll(() => {
  root = mkdtempSync(join(tmpdir(), 'fadeatlas-cli-bad-'));
  for (const c of all) writeCase(root, c);
  mkdirSync(join(root, 'empty-folder'));
});

afterAll(() => {
  rmSync(root, { recursive: true, force: true });
});

/** [command, case id, text the message must contain] */
const REFUSED: [string, string, string][] = [
  ['validate', 'syntax', 'invalid JSON at line'],
  ['validate', 'empty', 'invalid JSON'],
  ['validate', 'metres-negative', 'model.metresPerUnit'],
  ['validate', 'hue-range', 'regions[0].rule.boxes[0].h[1]'],
  ['validate', 'gltf-url', 'model.gltf'],
  ['validate', 'region-unknown-mockup', 'regions[0].mockups[0]'],
  ['validate', 'deep-nesting', 'description'],
  ['bake', 'format', 'format'],
  ['bake', 'atlas-size', 'model.atlas'],
  ['bake', 'atlas-undecodable', 'model.atlas.path'],
  ['bake', 'atlas-missing', 'model.atlas.path'],
  ['bake', 'glb-truncated', 'model.glb'],
  ['bake', 'glb-garbage', 'model.glb'],
  ['bake', 'glb-no-uv', 'TEXCOORD_0'],
  ['bake', 'glb-missing', 'model.glb'],
  ['bake', 'good-minimal', 'regions'],
  ['bake', 'envi-size', 'hyperspectral[0].header'],
  ['bake', 'envi-truncated', 'hyperspectral[0]'],
  ['bake', 'envi-bands', 'hyperspectral[0].header'],
  ['bake', 'dye-csv-nan', 'spectra/dye-a.csv'],
];

/** Every REFUSED run, in one child process, by `${command}:${id}`. */
let batch: Promise<Map<string, Run>> | undefined;
function refusedRuns(): Promise<Map<string, Run>> {
  batch ??= runCliBatch(REFUSED.map(([command, id]) => ({ id: `${command}:${id}`, args: [command, folderOf(id)] })), 300_000)
    .then((results) => new Map(results.map((r) => [r.id, { code: r.code, stderr: r.stderr }])));
  return batch;
}

describe('fadeatlas CLI on bad folders', () => {
  it('accepts the intact tiny objects (validate, and bake writes the segmentation atlas)', async () => {
    const [v, b, s] = await Promise.all([
      cli(['validate', folderOf('good')]),
      cli(['bake', folderOf('good'), '--gutter', '1']),
      cli(['bake', folderOf('good-spectral')]),
    ]);
    expect(v, v.stderr).toMatchObject({ code: 0 });
    expect(v.stderr).toContain('object.json is valid');
    expect(b, b.stderr).toMatchObject({ code: 0 });
    expect(existsSync(join(folderOf('good'), 'segmentation.png'))).toBe(true);
    // ... and the GPU copies of the atlas, named in object.json and on disk.
    const baked = JSON.parse(readFileSync(join(folderOf('good'), 'object.json'), 'utf8')) as { model: { atlas: { gpu?: Record<string, string> } } };
    expect(Object.keys(baked.model.atlas.gpu ?? {}).sort()).toEqual(['astc4x4', 'bc7']);
    for (const f of Object.values(baked.model.atlas.gpu!)) expect(existsSync(join(folderOf('good'), f)), f).toBe(true);
    expect(b.stderr).toMatch(/atlas: .*ΔE00 mean/);
    expect(s, s.stderr).toMatchObject({ code: 0 });
    expect(s.stderr).toContain('unmixed into 2 endmembers'); // the spectral control really unmixes
    expect(existsSync(join(folderOf('good-spectral'), 'bake/detail/abundances.f32'))).toBe(true);
  });

  it.each(REFUSED)('%s bad-%s exits non-zero naming %s', async (command, id, names) => {
    byId(id); // the case exists
    const r = (await refusedRuns()).get(`${command}:${id}`)!;
    expect(r.code, r.stderr).not.toBe(0);
    expect(r.stderr).toMatch(/^error: /m);
    expect(r.stderr).toContain(names);
    expect(r.stderr, 'a message, not a stack trace').not.toMatch(/^\s+at .+:\d+:\d+\)?$/m);
  });

  it('names the folder when it does not exist or has no object.json, and refuses bad options', async () => {
    const [missing, empty, option, level] = await Promise.all([
      cli(['validate', join(root, 'no-such-folder')]),
      cli(['validate', join(root, 'empty-folder')]),
      cli(['bake', folderOf('good'), '--open', '-1']),
      cli(['bake', folderOf('good'), '--ktx2-level', '7']),
    ]);
    expect(missing.code).not.toBe(0);
    expect(missing.stderr).toContain('no-such-folder does not exist');
    expect(empty.code).not.toBe(0);
    expect(empty.stderr).toContain('has no object.json');
    expect(option.code).not.toBe(0);
    expect(option.stderr).toContain('--open needs a whole number >= 0');
    expect(level.code).not.toBe(0);
    expect(level.stderr).toContain('--ktx2-level is 0 .. 4, got 7');
  });
});
