// A scan over the browser's budget: the app models the bake's sample of it and never fetches it.
// The demo dress's detail tiled 3 x 3 (312 x 408 x 128, 65 MB as Float32) is baked by the bake's own
// code; with the budget at 32 MiB, loadDetailCube (what the app's spectral plug-in calls) returns the
// sample (one pixel in 2 x 2) without reading the scan's data file. The model built on the sample is
// compared with the model built on the dress's own whole detail: today's dose and the region's
// colour statistics (mean and spread, CIELAB) from made to the future must agree, since a sample on
// a grid keeps the spread of the colours. Also: within the budget the scan is read whole; a stale
// bake and an over-budget scan with no bake are refused by name, before the data is fetched, and a
// scan that fits never reads the bake's index.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { deltaE2000 } from '../../../src/colour';
import { ManifestError, loadDetailCube, planDetailCube, resolveBudget, type FetchBytes, type ObjectManifest } from '../../../src/dataset';
import { writeEnvi, type HyperCube } from '../../../src/spectral';
import { buildSpectralModelFromObject, buildTimeline, detailColourStats, type SpectralModel } from '../../../src/spectral/timeline';
import { bakeUnmixing } from '../../../tools/bakeUnmixing';
import { loadDemoObject, type DemoObject } from '../spectral-timeline/demoObjects';
import { tiledCube } from '../../fixtures/tiledCube';

const TILES = 3;
let root: string;
let dress: DemoObject;
let manifest: ObjectManifest;
const budget = resolveBudget({ maxCubeBytes: 32 * 1024 * 1024 }).budget;

function fsFetch(folder: string): { fetchBytes: FetchBytes; requested: string[] } {
  const requested: string[] = [];
  return {
    requested,
    fetchBytes: async (path) => {
      requested.push(path.slice(folder.length));
      return new Uint8Array(readFileSync(path));
    },
  };
}

const hsi = (m: ObjectManifest) => m.hyperspectral![0];

beforeAll(async () => {
  root = mkdtempSync(join(tmpdir(), 'fadeatlas-bake-sample-'));
  dress = loadDemoObject('dress');
  const m = dress.manifest as unknown as ObjectManifest;
  for (const [path, text] of Object.entries(dress.texts)) {
    mkdirSync(dirname(join(root, path)), { recursive: true });
    writeFileSync(join(root, path), text);
  }
  // int16 x 10000, as the demo writes it: the tiled scan decodes to exactly the dress's values.
  const files = writeEnvi(tiledCube(dress.cube, TILES), { interleave: 'bil', dataType: 2, reflectanceScaleFactor: 10000 });
  mkdirSync(dirname(join(root, hsi(m).header!)), { recursive: true });
  writeFileSync(join(root, hsi(m).header!), files.header);
  writeFileSync(join(root, hsi(m).data!), new Uint8Array(files.data));
  manifest = await bakeUnmixing(root, m, () => undefined, () => undefined, resolveBudget({}).budget, { workers: 2, blockBytes: 4 << 20 });
  writeFileSync(join(root, 'object.json'), JSON.stringify(manifest));
}, 240_000);
afterAll(() => rmSync(root, { recursive: true, force: true }));

describe('a scan over the budget', () => {
  it('is modelled from the bake sample, never fetched, and the model agrees with the whole detail', async () => {
    expect(hsi(manifest).maps).toBe('bake/detail/unmixing.json');
    const { fetchBytes, requested } = fsFetch(root + '/');
    const { cube, sample } = await loadDetailCube(fetchBytes, root + '/', manifest, 'detail', budget);
    expect(requested).not.toContain(hsi(manifest).data);
    expect(requested).toContain('bake/detail/sample.f32');
    expect(sample).toEqual({ stride: 2, fullWidth: 104 * TILES, fullHeight: 136 * TILES, fullBytes: 104 * TILES * 136 * TILES * 128 * 4 });
    expect([cube.width, cube.height, cube.bands]).toEqual([156, 204, 128]);

    const build = (c: HyperCube): SpectralModel => buildSpectralModelFromObject(dress.manifest, { spectraCsvTexts: dress.texts, cube: c });
    const whole = build(dress.cube);
    const sampled = build(cube);
    const doseRatio = sampled.todayDoseLuxHours / whole.todayDoseLuxHours;
    const tl = buildTimeline(whole);
    const lines: string[] = [`today's dose: sample / whole ${doseRatio.toFixed(4)}`];
    let worstMean = 0;
    let worstSd = 0;
    for (const t of [-tl.pastYears, -tl.pastYears / 2, 0, tl.futureYears / 2, tl.futureYears]) {
      const a = detailColourStats(whole, t);
      const b = detailColourStats(sampled, t);
      const dE = deltaE2000(a.meanLab, b.meanLab);
      const sd = Math.max(...[0, 1, 2].map((c) => Math.abs(b.sdLab[c] - a.sdLab[c]) / Math.max(a.sdLab[c], 0.5)));
      worstMean = Math.max(worstMean, dE);
      worstSd = Math.max(worstSd, sd);
      lines.push(`t ${t.toFixed(1)} y: mean ΔE00 ${dE.toFixed(3)}, sd L*a*b* whole ${Array.from(a.sdLab, (v) => v.toFixed(2)).join('/')} sample ${Array.from(b.sdLab, (v) => v.toFixed(2)).join('/')}`);
    }
    console.log(`[bake sample] ${lines.join('\n  ')}`);
    expect(Math.abs(doseRatio - 1)).toBeLessThan(0.05);
    expect(worstMean).toBeLessThan(0.5);
    expect(worstSd).toBeLessThan(0.1);
  });

  it('is read whole when the budget allows it, and refused by name when there is no bake or the bake is stale', async () => {
    const { fetchBytes, requested } = fsFetch(root + '/');
    const whole = await loadDetailCube(fetchBytes, root + '/', manifest, 'detail', resolveBudget({}).budget);
    expect(whole.sample).toBeNull();
    expect([whole.cube.width, whole.cube.height]).toEqual([312, 408]);
    expect(requested).toContain(hsi(manifest).data);
    // A scan that fits opens without the bake's index (offline kiosks do not cache bake/).
    expect(requested).not.toContain('bake/detail/unmixing.json');

    const unbaked = { ...manifest, hyperspectral: [{ ...hsi(manifest), maps: undefined }] } as ObjectManifest;
    const probe = fsFetch(root + '/');
    const e1 = await loadDetailCube(probe.fetchBytes, root + '/', unbaked, 'detail', budget).then(() => null, (e: unknown) => e);
    expect(e1).toBeInstanceOf(ManifestError);
    expect((e1 as ManifestError).problems[0].path).toBe('hyperspectral[0].header');
    expect((e1 as Error).message).toMatch(/over the limit of 33554432 bytes.*fadeatlas bake/);
    expect(probe.requested).not.toContain(hsi(manifest).data); // refused from the header alone

    const header = readFileSync(join(root, hsi(manifest).header!), 'utf8');
    writeFileSync(join(root, 'stale.hdr'), header.replace(/lines = \d+/, 'lines = 400'));
    const stale = { ...manifest, hyperspectral: [{ ...hsi(manifest), header: 'stale.hdr' }] } as ObjectManifest;
    const e2 = await loadDetailCube(fsFetch(root + '/').fetchBytes, root + '/', stale, 'detail', budget).then(() => null, (e: unknown) => e);
    expect((e2 as ManifestError).problems[0].path).toBe('hyperspectral[0].maps');
    expect((e2 as Error).message).toMatch(/baked from a 312 x 408 scan, but "stale.hdr" says 312 x 400 x 128; run `fadeatlas bake`/);
  });

  it('plans the same reads for the offline precache, reading only the header and the bake index', async () => {
    // The kiosk's precache keeps what the page would fetch: over the budget the sample, not the scan.
    const over = fsFetch(root + '/');
    const plan = await planDetailCube(over.fetchBytes, root + '/', manifest, 'detail', budget);
    expect(plan.whole).toBe(false);
    if (plan.whole) return;
    expect(plan.files).toEqual({ index: 'bake/detail/unmixing.json', header: 'bake/detail/sample.hdr', data: 'bake/detail/sample.f32' });
    expect(over.requested.sort()).toEqual([hsi(manifest).header, 'bake/detail/unmixing.json'].sort());
    // What loadDetailCube then reads is exactly those files and the header it decided on.
    const load = fsFetch(root + '/');
    await loadDetailCube(load.fetchBytes, root + '/', manifest, 'detail', budget);
    expect(new Set(load.requested)).toEqual(new Set([hsi(manifest).header, plan.files.index, plan.files.header, plan.files.data]));
    // Within the budget: the scan itself, decided from its header alone.
    const fits = fsFetch(root + '/');
    expect(await planDetailCube(fits.fetchBytes, root + '/', manifest, 'detail', resolveBudget({}).budget)).toEqual({ whole: true });
    expect(fits.requested).toEqual([hsi(manifest).header]);
  });
});
