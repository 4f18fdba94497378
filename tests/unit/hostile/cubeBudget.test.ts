// Hyperspectral cubes under the budget: a TIFF deflate bomb (about 1 MiB that inflates to a
// 1 GiB Float32 cube; issue #17 saw it accepted) and an ENVI header asking for a huge cube must be
// refused by name from their headers, in well under a second and without the memory they ask for.
import { describe, expect, it } from 'vitest';
import { DEFAULT_BUDGET, ManifestError, loadHyperspectral, resolveBudget, type ObjectManifest } from '../../../src/dataset';
import { tiffDeflateBomb } from '../../fixtures/bad/bombs';
import { cpuNowMs } from './cpuTime';

const manifestWith = (hyperspectral: unknown[]): ObjectManifest => ({ hyperspectral } as unknown as ObjectManifest);

async function refusal(run: () => Promise<unknown>): Promise<{ error: ManifestError; ms: number; rssGrowthMB: number }> {
  const rss0 = process.memoryUsage().rss;
  const t0 = cpuNowMs();
  try {
    await run();
  } catch (e) {
    return { error: e as ManifestError, ms: cpuNowMs() - t0, rssGrowthMB: (process.memoryUsage().rss - rss0) / 2 ** 20 };
  }
  throw new Error('was not refused');
}

describe('cube budget', () => {
  it('refuses a 1 MiB TIFF deflate bomb (a 1 GiB cube) by name, before inflating its strip', async () => {
    const tiff = await tiffDeflateBomb(16384, 16384);
    const files: Record<string, Uint8Array> = { 'obj/detail.tif': tiff };
    const fetch = async (path: string): Promise<Uint8Array> => files[path];
    const r = await refusal(() => loadHyperspectral(fetch, 'obj/', manifestWith([{ id: 'detail', tiff: 'detail.tif', sizeMm: [10, 10], region: 'r' }]), 'detail'));
    console.log(`TIFF bomb: ${(tiff.length / 1024).toFixed(0)} KiB, refused in ${r.ms.toFixed(0)} ms of CPU, RSS +${r.rssGrowthMB.toFixed(0)} MB: ${r.error.message}`);
    expect(r.error).toBeInstanceOf(ManifestError);
    expect(r.error.problems[0].path).toBe('hyperspectral[0].tiff');
    expect(r.error.message).toMatch(/16384 x 16384 x 1 would need 1073741824 bytes .* over the limit of 536870912 bytes/);
    expect(r.ms).toBeLessThan(1000);
    expect(r.rssGrowthMB).toBeLessThan(200);
  });

  it('refuses an ENVI header asking for a 4 GiB cube from 100 bytes of data, and a site may raise the limit', async () => {
    const header = 'ENVI\nsamples = 32768\nlines = 32768\nbands = 1\ndata type = 1\ninterleave = bsq\n';
    const files: Record<string, Uint8Array> = { 'obj/c.hdr': new TextEncoder().encode(header), 'obj/c.raw': new Uint8Array(100) };
    const fetch = async (path: string): Promise<Uint8Array> => files[path];
    const manifest = manifestWith([{ id: 'c', header: 'c.hdr', data: 'c.raw', sizeMm: [10, 10], region: 'r' }]);
    const r = await refusal(() => loadHyperspectral(fetch, 'obj/', manifest, 'c'));
    expect(r.error.problems[0].path).toBe('hyperspectral[0].header');
    expect(r.error.message).toMatch(/over the limit of 536870912 bytes/);
    // Raised past the cube's size, the budget no longer refuses it: the data file's length does.
    const raised = resolveBudget({ maxCubeBytes: 8 * 1024 ** 3 }).budget;
    const r2 = await refusal(() => loadHyperspectral(fetch, 'obj/', manifest, 'c', raised));
    expect(r2.error.message).not.toMatch(/over the limit/);
    expect(DEFAULT_BUDGET.maxCubeBytes).toBe(512 * 1024 ** 2);
  });
});
