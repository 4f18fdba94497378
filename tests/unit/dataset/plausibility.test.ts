// Issue 15, item 6: the plausibility checks (src/dataset/plausibility.ts) on figures computed here,
// and the CLI printing them: validate and bake warn (exit 0) as `warning: <field>: <message>`, and
// validate --json carries them. The demo objects must not warn.
import { describe, expect, it } from 'vitest';
import { copyFileSync, cpSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  DETAIL_COLOUR_MAX_DE00, GPU_COPY_MAX_MEAN_DE00, detailColourWarning, gpuCopyWarning, modelSizeWarning, uvRangeWarning, uvsOutsideUnitSquare,
} from '../../../src/dataset';
import { deltaE2000, srgb8ToLab } from '../../../src/colour';
import { main } from '../../../tools/cli';
import { runInit } from '../../../tools/init';
import { newDoc, quad, solidPng, writeGlb } from '../../support/modelFixtures';

const tmp = (): string => mkdtempSync(join(tmpdir(), 'fadeatlas-plausible-'));
const root = new URL('../../../', import.meta.url);
const demo = (id: string): string => fileURLToPath(new URL(`public/datasets/${id}`, root));

/** Runs the CLI, capturing stderr and stdout. */
async function cli(args: string[]): Promise<{ code: number; err: string; out: string }> {
  const err: string[] = [];
  const out: string[] = [];
  const e = process.stderr.write;
  const o = process.stdout.write;
  process.stderr.write = ((s: string) => (err.push(String(s)), true)) as typeof process.stderr.write;
  process.stdout.write = ((s: string) => (out.push(String(s)), true)) as typeof process.stdout.write;
  try {
    return { code: await main(args), err: err.join(''), out: out.join('') };
  } finally {
    process.stderr.write = e;
    process.stdout.write = o;
  }
}

describe('modelSizeWarning', () => {
  it('SheenCloth: 7.2 cm in file units at metresPerUnit 1 warns, with the size and a metresPerUnit that fits', () => {
    // The sample's largest side, 0.0721 file units (init on ../shared/data: tests/unit/init/khronos.test.ts).
    const w = modelSizeWarning([0.0721, 0.05, 0.01], 1);
    expect(w?.path).toBe('model.metresPerUnit');
    expect(w?.message).toMatch(/is 0\.0721 m across \(0\.0721 file units x metresPerUnit 1\)/);
    // 0.2 / 0.0721 = 2.77 and 3 / 0.0721 = 41.6; no common unit fits, so the geometric middle
    expect(w?.message).toMatch(/metresPerUnit 2\.77\.\.41\.6 would make it so, e.g\. 11 \(0\.793 m\)/);
  });

  it('a model in millimetres read as metres suggests 0.001 (mm); a plausible size does not warn', () => {
    const w = modelSizeWarning([1400, 600, 300], 1);
    expect(w?.message).toMatch(/is 1400 m across/);
    expect(w?.message).toMatch(/e\.g\. 0\.001 \(mm: 1\.4 m\)/);
    expect(modelSizeWarning([1400, 600, 300], 0.001)).toBeNull();
    expect(modelSizeWarning([0.2, 0, 0], 1)).toBeNull(); // the bounds are inclusive
    expect(modelSizeWarning([3, 1, 1], 1)).toBeNull();
    expect(modelSizeWarning([3.01, 1, 1], 1)).not.toBeNull();
    expect(modelSizeWarning([0, 0, 0], 1)?.path).toBe('model.gltf');
  });
});

describe('uvRangeWarning', () => {
  it('counts the texcoords outside 0..1 and their share; 1.00001 (exporter rounding) and 1.000122 (Draco, 12 bits) are inside', () => {
    const uvs = new Float32Array([0, 0, 1, 1, 0.5, 0.5, 1.00001, -0.00001, 1.5, 0.5, 0.5, -0.2, -3, 7, 0.1, 0.9, 1.0001220703125, 0, 1.01, 0.5]);
    expect(uvsOutsideUnitSquare(uvs)).toEqual({ outside: 4, total: 10 });
    expect(uvRangeWarning(uvs)?.message).toMatch(/^4 of 10 texture coordinates \(TEXCOORD_0, 40\.0 %\) lie outside 0\.\.1/);
    expect(uvRangeWarning(new Float32Array([0, 0, 1, 1]))).toBeNull();
  });
});

describe('detailColourWarning and gpuCopyWarning', () => {
  const orange = srgb8ToLab([214, 110, 40]);
  const olive = srgb8ToLab([128, 128, 0]);
  it(`warns above ΔE00 ${DETAIL_COLOUR_MAX_DE00} (an orange region, an olive detail), not for the capture's few units`, () => {
    const dE = deltaE2000(orange, olive);
    expect(dE).toBeGreaterThan(30);
    const w = detailColourWarning({ index: 2, detailId: 'cube', regionId: 'seat', detailLab: olive, regionLab: orange });
    expect(w?.path).toBe('hyperspectral[2]');
    expect(w?.message).toContain(`by CIEDE2000 ${dE.toFixed(1)}, more than ${DETAIL_COLOUR_MAX_DE00}`);
    const near = srgb8ToLab([205, 112, 48]);
    expect(deltaE2000(orange, near)).toBeLessThan(DETAIL_COLOUR_MAX_DE00);
    expect(detailColourWarning({ index: 0, detailId: 'cube', regionId: 'seat', detailLab: near, regionLab: orange })).toBeNull();
  });
  it(`flags a GPU copy above mean ΔE00 ${GPU_COPY_MAX_MEAN_DE00} (the issue's 1.32, p99 4.89), not the demo atlases' 0.11`, () => {
    expect(gpuCopyWarning('model.atlas', { mean: 1.32, p99: 4.89 })).toEqual({
      path: 'model.atlas.gpu',
      message: expect.stringContaining('mean 1.32 (p99 4.89)') as unknown as string,
    });
    expect(gpuCopyWarning('model.atlas', { mean: 0.11, p99: 0.85 })).toBeNull();
  });
});

describe('the CLI prints the warnings (exit 0)', () => {
  it('the demo objects do not warn', async () => {
    for (const id of ['dress', 'kimono']) {
      const r = await cli(['validate', demo(id), '--json']);
      expect(r.code, r.err).toBe(0);
      expect(JSON.parse(r.out)).toMatchObject({ id, valid: true, warnings: [] });
      expect(r.err).not.toMatch(/warning:/);
    }
  }, 60_000);

  it('validate and bake warn on metresPerUnit and on UVs outside 0..1; --json carries both', async () => {
    const dir = tmp();
    const { doc, mesh } = newDoc();
    mesh.addPrimitive(quad(doc, 0, 1, 0, 1).setMaterial(doc.createMaterial('m').setBaseColorTexture(doc.createTexture('t').setImage(solidPng(16, 16, () => [200, 90, 30])).setMimeType('image/png'))));
    const folder = join(dir, 'obj');
    await runInit(await writeGlb(doc, dir), { out: folder, atlasSize: 16, fugitive: [], gutterPx: 2, seed: 1 }, () => {});
    // A 1 x 1 unit quad read at 1 mm a unit, and a second model whose UVs run to 1.5
    const file = join(folder, 'object.json');
    const j = JSON.parse(readFileSync(file, 'utf8'));
    j.model.metresPerUnit = 0.001;
    writeFileSync(file, JSON.stringify(j));
    const wide = newDoc();
    wide.mesh.addPrimitive(quad(wide.doc, 0, 1.5, 0, 1));
    await writeGlb(wide.doc, folder, 'model.glb');
    const v = await cli(['validate', folder, '--json']);
    expect(v.code, v.err).toBe(0);
    expect(v.err).toContain('warning: model.metresPerUnit: the model is 0.0015 m across (1.5 file units x metresPerUnit 0.001)');
    expect(v.err).toContain('warning: model.gltf: 2 of 4 texture coordinates (TEXCOORD_0, 50.0 %) lie outside 0..1');
    const report = JSON.parse(v.out) as { valid: boolean; warnings: { path: string }[] };
    expect(report.valid).toBe(true);
    expect(report.warnings.map((w) => w.path)).toEqual(['model.metresPerUnit', 'model.gltf']);
    const b = await cli(['bake', folder, '--no-ktx2']);
    expect(b.code, b.err).toBe(0);
    expect(b.err).toContain('warning: model.metresPerUnit: the model is 0.0015 m across');
    expect(b.err).toContain('warning: model.gltf: 2 of 4 texture coordinates');
  }, 60_000);

  it('validate --json reports problems too (exit 1), each with its field', async () => {
    const folder = tmp();
    cpSync(join(demo('kimono'), 'object.json'), join(folder, 'object.json'));
    const j = JSON.parse(readFileSync(join(folder, 'object.json'), 'utf8'));
    j.model.metresPerUnit = -1;
    writeFileSync(join(folder, 'object.json'), JSON.stringify(j));
    const r = await cli(['validate', folder, '--json']);
    expect(r.code).toBe(1);
    const report = JSON.parse(r.out) as { valid: boolean; problems: { path: string }[]; warnings: unknown[] };
    expect(report.valid).toBe(false);
    expect(report.problems.map((p) => p.path)).toContain('model.metresPerUnit');
    expect(report.warnings).toEqual([]);
  });

  it('bake flags a GPU copy that costs the atlas its colours (random noise), not one of smooth colour', async () => {
    let seed = 1;
    const rand = (): number => (seed = (seed * 1103515245 + 12345) & 0x7fffffff) / 0x7fffffff;
    const bakeWith = async (pixel: () => [number, number, number]): Promise<string> => {
      const dir = tmp();
      const { doc, mesh } = newDoc();
      mesh.addPrimitive(quad(doc, 0, 1, 0, 1).setMaterial(doc.createMaterial('m').setBaseColorTexture(doc.createTexture('t').setImage(solidPng(64, 64, pixel)).setMimeType('image/png'))));
      const folder = join(dir, 'obj');
      await runInit(await writeGlb(doc, dir), { out: folder, atlasSize: 64, fugitive: [], gutterPx: 2, seed: 1 }, () => {});
      const b = await cli(['bake', folder, '--ktx2-level', '0']);
      expect(b.code, b.err).toBe(0);
      return b.err;
    };
    // 4 x 4 blocks cannot hold 16 unrelated colours: UASTC level 0 costs this atlas ΔE00 ~20 on average
    const noisy = await bakeWith(() => [rand() * 255, rand() * 255, rand() * 255].map(Math.floor) as [number, number, number]);
    expect(noisy).toMatch(/warning: model\.atlas\.gpu: the GPU copies cost CIEDE2000 mean \d+\.\d\d \(p99 \d+\.\d\d\) against the image, more than 1/);
    const smooth = await bakeWith(() => [180, 120, 60]);
    expect(smooth).toMatch(/atlas: atlas\.astc4x4\.ktx2, atlas\.bc7\.ktx2/); // the copies were made
    expect(smooth).not.toMatch(/warning:/);
  }, 60_000);

  it('a hyperspectral detail of another object (the kimono\'s cube in the dress) is flagged by validate', async () => {
    const folder = join(tmp(), 'dress');
    cpSync(demo('dress'), folder, { recursive: true });
    for (const f of ['detail.hdr', 'detail.raw']) copyFileSync(join(demo('kimono'), 'hsi', f), join(folder, 'hsi', f));
    const v = await cli(['validate', folder, '--json']);
    expect(v.code, v.err).toBe(0);
    const w = (JSON.parse(v.out) as { warnings: { path: string; message: string }[] }).warnings;
    expect(w.map((x) => x.path)).toEqual(['hyperspectral[0]']);
    expect(w[0].message).toMatch(/the detail "detail" today .* differs from its region "ground" in the atlas .* by CIEDE2000 \d+\.\d, more than 10/);
    expect(v.err).toContain('warning: hyperspectral[0]: the detail "detail"');
  }, 60_000);
});
