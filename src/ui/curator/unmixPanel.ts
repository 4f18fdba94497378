// Spectral endmembers and unmixing (paper Figure 5): loads an object's hyperspectral detail, unmixes
// it (FCLS) against the endmember spectra its region names, in up to 4 Web Workers, and shows each
// endmember's abundance map and the RMSE map with a colour scale.
import type GUI from 'lil-gui';
import type { CuratorPort } from './port';
import { resolveInsideFolder, type ObjectManifest } from '../../dataset';
import { fetchableUrl } from '../../render/virtualFiles';
import { fetchBytes as readBytes } from '../../render/imagePixels';
import { openTileViewer, type TileViewer } from '../tileViewer';
import { loadCuratorCube } from './croppedCube';
import { activeBudget } from '../../render/budgetState';
import { nfindr, readSpectraCsv, resampleSpectrum, type HyperCube } from '../../spectral';
import { JobCancelledError } from '../../workers/client';
import { createProgressRow } from './progressRow';
import { mapCanvas } from './colourScale';
import { unmixInWorkers, type UnmixMaps } from './unmixRunner';

export interface UnmixSummary {
  detail: string;
  width: number;
  height: number;
  endmembers: string[];
  workers: number;
  seconds: number;
  sumMin: number;
  sumMax: number;
  meanRmse: number;
}

/** The detail's endmembers: the dye spectra of the region that names the detail (as the bake does). */
function endmemberSpecs(manifest: ObjectManifest, detailId: string): { id: string; path: string }[] {
  const region = (manifest.regions ?? []).find((r) => r.hyperspectral === detailId);
  const spectra = manifest.spectra?.find((s) => s.id === region?.spectra);
  return spectra?.dyes ?? [];
}

function summarise(detail: string, ids: string[], maps: UnmixMaps): UnmixSummary {
  let sumMin = Infinity;
  let sumMax = -Infinity;
  let rmse = 0;
  const pixels = maps.width * maps.height;
  for (let p = 0; p < pixels; p++) {
    let s = 0;
    for (let j = 0; j < maps.k; j++) s += maps.abundances[p * maps.k + j];
    if (s < sumMin) sumMin = s;
    if (s > sumMax) sumMax = s;
    rmse += maps.rmse[p];
  }
  return { detail, width: maps.width, height: maps.height, endmembers: ids, workers: maps.workers, seconds: maps.seconds, sumMin, sumMax, meanRmse: rmse / pixels };
}

export function mountUnmixPanel(gui: GUI, host: CuratorPort): { summary(): UnmixSummary | null; dispose(): void } {
  const folder = gui.addFolder('Spectral endmembers and unmixing');
  const note = document.createElement('p');
  note.className = 'curator-note';
  const progress = createProgressRow();
  const maps = document.createElement('div');
  maps.className = 'curator-maps';
  let summary: UnmixSummary | null = null;
  let running: { cancel(): void } | null = null;
  const SOURCES = ['object.json dyes', 'N-FINDR (from the cube)'] as const;
  const state = { detail: '', source: SOURCES[0] as (typeof SOURCES)[number], k: 4 };
  let detailIds: string[] = [];
  // The bake's maps of the whole scan (hyperspectral[].maps), in a tile viewer.
  let baked: TileViewer | null = null;
  const showBaked = (scene: { baseUrl: URL; manifest: ObjectManifest }, detail: string): void => {
    baked?.destroy();
    baked = null;
    const entry = scene.manifest.hyperspectral?.find((h) => h.id === detail);
    if (!entry?.maps) return;
    const url = resolveInsideFolder(scene.baseUrl, entry.maps, 'hyperspectral[].maps');
    // A dropped object's tiles come from the drop (blob: URLs), as its other files do.
    openTileViewer(url, { width: 280, height: 200, label: `baked maps of ${detail}`, resolve: fetchableUrl }).then(
      (v) => {
        if (host.current()?.baseUrl !== scene.baseUrl) return v.destroy();
        baked = v;
        maps.append(v.element);
      },
      (e: Error) => maps.append(Object.assign(document.createElement('p'), { className: 'curator-note', textContent: `Baked maps: ${e.message}` })),
    );
  };

  // The app's reader: a dropped object's files come from the drop (a plain fetch of them 404ed).
  const fetchBytes = async (url: string): Promise<Uint8Array> => {
    try {
      return await readBytes(url);
    } catch (e) {
      throw new Error(`${url}: ${(e as Error).message}`);
    }
  };

  const run = async (): Promise<void> => {
    const scene = host.current();
    if (!scene || running) return;
    const detail = state.detail || detailIds[0];
    if (!detail) return;
    const specs = endmemberSpecs(scene.manifest, detail);
    const extracted = state.source !== SOURCES[0];
    if (!specs.length && !extracted) {
      note.textContent = `No region names endmember spectra for “${detail}” (regions[].spectra → spectra[].dyes).`;
      return;
    }
    progress.start(`Loading ${detail}`, null);
    let cube: HyperCube;
    let endmembers: Float64Array[];
    let cropNote: string | null = null;
    try {
      // A dropped scan over the budget is read as a centred window by the streaming reader.
      const loaded = await loadCuratorCube(fetchBytes, scene.baseUrl, scene.manifest, detail, activeBudget());
      cube = loaded.cube;
      cropNote = loaded.note;
      if (cropNote) note.textContent = cropNote;
      endmembers = extracted ? [] : await Promise.all(
        specs.map(async (d) => {
          const table = readSpectraCsv(new TextDecoder().decode(await fetchBytes(resolveInsideFolder(scene.baseUrl, d.path, 'spectra').href)), { maxCells: activeBudget().maxCsvCells });
          if (!table.series.length) throw new Error(`${d.path} has no spectrum column`);
          return resampleSpectrum(table.wavelengthsNm, table.series[0].values, cube.wavelengths);
        }),
      );
    } catch (e) {
      progress.finish(`Could not load: ${(e as Error).message}`);
      host.alert([`Hyperspectral detail “${detail}”: ${(e as Error).message}`]);
      return;
    }
    let ids = specs.map((s) => s.id);
    if (extracted) {
      // N-FINDR picks k pixels of the cube itself (their spectra span the largest simplex).
      const k = Math.max(2, Math.min(8, Math.round(state.k)));
      const found = nfindr(cube, k, { seed: 1 });
      endmembers = found.endmembers;
      ids = found.pixelIndices.map((p) => `pixel (${p % cube.width}, ${Math.floor(p / cube.width)})`);
    }
    const workers = Math.max(1, Math.min(4, navigator.hardwareConcurrency || 2));
    const job = unmixInWorkers(cube, endmembers, 'fcls', workers, (f) => progress.update(f, `${workers} workers`));
    running = job;
    progress.start(`Unmixing ${cube.width} x ${cube.height} x ${cube.bands} (FCLS)`, () => job.cancel());
    try {
      const result = await job.promise;
      summary = summarise(detail, ids, result);
      let rmseMax = 0;
      for (let p = 0; p < result.rmse.length; p++) if (result.rmse[p] > rmseMax) rmseMax = result.rmse[p];
      maps.replaceChildren(
        ...ids.map((id, j) => mapCanvas(result.abundances, result.k, j, result.width, result.height, 0, 1, `abundance: ${id}`, (x) => x.toFixed(1))),
        mapCanvas(result.rmse, 1, 0, result.width, result.height, 0, rmseMax, 'RMSE', (x) => x.toExponential(1)),
      );
      if (baked) maps.append(baked.element);
      progress.finish(
        `${cropNote ? 'window only; ' : ''}${result.workers} workers, ${result.seconds.toFixed(2)} s; abundance sums ${summary.sumMin.toFixed(3)}–${summary.sumMax.toFixed(3)}, mean RMSE ${summary.meanRmse.toExponential(2)}`,
      );
    } catch (e) {
      progress.finish(e instanceof JobCancelledError ? 'Cancelled.' : `Failed: ${(e as Error).message}`);
    } finally {
      running = null;
    }
  };

  const detailCtrl = folder.add(state, 'detail', ['']).name('detail');
  folder.add(state, 'source', [...SOURCES]).name('endmembers');
  folder.add(state, 'k', 2, 8, 1).name('k (N-FINDR)');
  const runCtrl = folder.add({ run: () => void run() }, 'run').name('load and unmix');
  const offObject = host.onObjectChange((scene) => {
    running?.cancel();
    maps.replaceChildren();
    summary = null;
    detailIds = (scene.manifest.hyperspectral ?? []).map((h) => h.id);
    state.detail = detailIds[0] ?? '';
    showBaked(scene, state.detail);
    state.k = Math.max(2, Math.min(8, endmemberSpecs(scene.manifest, state.detail).length || 4));
    folder.controllersRecursive().forEach((c) => c.updateDisplay());
    detailCtrl.options(detailIds.length ? detailIds : ['(none)']);
    detailCtrl.updateDisplay();
    detailCtrl.enable(detailIds.length > 0);
    if (detailIds.length) {
      note.textContent = `Endmembers: the spectra of the region that names the detail (${endmemberSpecs(scene.manifest, state.detail).map((d) => d.id).join(', ') || 'none'}).`;
    } else {
      note.textContent = 'This object has no hyperspectral detail.';
    }
    runCtrl.enable(detailIds.length > 0);
  });
  folder.$children.append(note, progress.element, maps);
  folder.close();
  return {
    summary: () => summary,
    dispose: () => {
      running?.cancel();
      baked?.destroy();
      offObject();
    },
  };
}
