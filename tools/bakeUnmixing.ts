// The unmixing step of `fadeatlas bake`: each hyperspectral detail is unmixed (FCLS) against the
// endmember spectra its region names (spectra[].dyes), streamed in blocks of lines over one worker
// thread per core (tools/stream/), so a cube of any size bakes in bounded memory. The results go to
// bake/<detail-id>/: abundances.f32 and rmse.f32, a PNG tile pyramid of every map and unmixing.json
// (what each file holds, the tile index and the statistics the app needs).
import { DEFAULT_BUDGET, type ObjectManifest, type ResourceBudget } from '../src/dataset';
import { readSpectraCsv, resampleSpectrum } from '../src/spectral';
import { ObjectFolder } from './objectFolder';
import { openBakeCube } from './stream/cubeJobs';
import { streamUnmix } from './stream/streamBake';

export interface BakeUnmixingOptions {
  /** Worker threads (default: one per core). */
  workers?: number;
  /** Float32 bytes of one block of lines (default 8 MiB). */
  blockBytes?: number;
}

/** Default block: 8 MiB of Float32 (e.g. 8 lines of 2048 x 128); 2 per thread in flight. */
export const DEFAULT_BAKE_BLOCK_BYTES = 8 * 1024 * 1024;

export async function bakeUnmixing(
  folder: string,
  manifest: ObjectManifest,
  progress: (fraction: number, stage?: string) => void,
  log: (line: string) => void,
  budget: Readonly<ResourceBudget> = DEFAULT_BUDGET,
  options: BakeUnmixingOptions = {},
): Promise<ObjectManifest> {
  // Every read and write stays inside the object's folder (no symlink out, no device).
  const access = await ObjectFolder.open(folder, Math.max(budget.maxCubeBytes, budget.maxDecompressedBytes));
  const baked = new Set<string>();
  for (const [index, detail] of (manifest.hyperspectral ?? []).entries()) {
    const region = (manifest.regions ?? []).find((r) => r.hyperspectral === detail.id);
    const spectra = manifest.spectra?.find((s) => s.id === region?.spectra);
    if (!region || !spectra?.dyes?.length) {
      log(`  ${detail.id}: no region names endmember spectra for it (regions[].spectra → spectra[].dyes); not unmixed`);
      continue;
    }
    const cube = await openBakeCube(access, manifest, index, budget, options.blockBytes ?? DEFAULT_BAKE_BLOCK_BYTES);
    try {
      const si = (manifest.spectra ?? []).indexOf(spectra);
      const endmembers = await Promise.all(
        spectra.dyes.map(async (d, di) => {
          const field = `spectra[${si}].dyes[${di}].path (${d.path})`;
          try {
            const table = readSpectraCsv(new TextDecoder().decode(await access.read(d.path, field)), { maxCells: budget.maxCsvCells });
            if (!table.series.length) throw new Error('has no spectrum column');
            return resampleSpectrum(table.wavelengthsNm, table.series[0].values, cube.wavelengths);
          } catch (e) {
            throw new Error(`${field}: ${(e as Error).message}`);
          }
        }),
      );
      const k = endmembers.length;
      const s = await streamUnmix(cube, endmembers, spectra.dyes.map((d) => d.id), access, `bake/${detail.id}`, detail.id, { workers: options.workers, progress });
      progress(1, detail.id);
      baked.add(detail.id);
      const rssMb = process.resourceUsage().maxRSS / 1024;
      log(
        `  ${detail.id}: ${cube.width} x ${cube.height} x ${cube.bands} unmixed into ${k} endmembers in ${s.seconds.toFixed(2)} s ` +
          `(${(s.pixelsPerSecond / 1e6).toFixed(2)} Mpx/s ${s.workers ? `on ${s.workers} worker threads` : "in one thread"}, blocks of ${s.linesPerBlock} lines), mean RMSE ${s.meanRmse.toExponential(2)}, peak RSS ${rssMb.toFixed(0)} MB`,
      );
    } finally {
      await cube.close();
    }
  }
  // object.json names each detail's maps, so the app's detail panel and the curator can show them.
  if (!baked.size) return manifest;
  return { ...manifest, hyperspectral: manifest.hyperspectral!.map((h) => (baked.has(h.id) ? { ...h, maps: `bake/${h.id}/unmixing.json` } : h)) };
}
