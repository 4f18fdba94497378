// Plausibility warnings for the open object (issue 15, item 6), computed in the browser from what
// it loaded, by the same pure checks and thresholds as `fadeatlas validate` / `bake`
// (src/dataset/plausibility.ts): metresPerUnit against the model's bounds in the three.js scene,
// the UV set of the geometry against 0..1, and the hyperspectral detail's colour today (its cube,
// read again from the folder, the mean reflectance under D65: cubeMeanLab, as the CLI computes it,
// whether or not the spectral model could be built from it) against its region's white-balanced
// atlas mean. The GPU copies' cost is the bake's (it transcodes and compares); the browser does
// not re-measure it.
import type GUI from 'lil-gui';
import { Box3 } from 'three';
import type { CuratorPort } from './port';
import type { ObjectScene } from '../../render/objectScene';
import { deltaE2000 } from '../../colour';
import {
  DETAIL_COLOUR_MAX_DE00, cubeMeanLab, detailColourWarning, loadDetailCube, modelSizeWarning, plausibilityWarnings, uvRangeWarning, uvsOutsideUnitSquare,
  type Problem,
} from '../../dataset';
import { fetchBytes } from '../../render/imagePixels';
import { activeBudget } from '../../render/budgetState';

/** The model's warnings for a scene (size, UVs) and the figures they were judged on, for the curator to read either way. */
export function modelPlausibility(scene: ObjectScene): { warnings: Problem[]; figures: string[] } {
  const metresPerUnit = scene.manifest.model.metresPerUnit ?? 1;
  // The app scales the model by metresPerUnit: the scene's box is in metres, the check wants file units.
  scene.root.updateMatrixWorld(true);
  const box = new Box3();
  for (const m of scene.meshes) box.expandByObject(m);
  const extent = box.isEmpty() ? [0, 0, 0] : [box.max.x - box.min.x, box.max.y - box.min.y, box.max.z - box.min.z].map((v) => v / metresPerUnit);
  const uvParts: ArrayLike<number>[] = [];
  for (const m of scene.meshes) {
    const uv = m.geometry.getAttribute('uv');
    if (uv) uvParts.push(uv.array as ArrayLike<number>);
  }
  const uvs = new Float32Array(uvParts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of uvParts) {
    uvs.set(p, o);
    o += p.length;
  }
  const uvCount = uvsOutsideUnitSquare(uvs);
  return {
    warnings: plausibilityWarnings(modelSizeWarning(extent, metresPerUnit), uvRangeWarning(uvs)),
    figures: [`size: ${+(Math.max(...extent) * metresPerUnit).toPrecision(3)} m across at metresPerUnit ${metresPerUnit}`, `UVs: ${uvCount.outside} of ${uvCount.total} outside 0..1`],
  };
}

// One check per open object: the cube is read again only for a new object (or "check again"), not
// every time the workbench mounts.
const detailChecks = new WeakMap<ObjectScene, Promise<{ warnings: Problem[]; figures: string[] }>>();
function detailPlausibilityOnce(scene: ObjectScene, again: boolean): Promise<{ warnings: Problem[]; figures: string[] }> {
  let check = again ? undefined : detailChecks.get(scene);
  if (!check) {
    check = detailPlausibility(scene);
    detailChecks.set(scene, check);
    check.catch(() => detailChecks.delete(scene));
  }
  return check;
}

/** Each hyperspectral detail's colour today (its cube's mean under D65) against its region's atlas mean. */
export async function detailPlausibility(scene: ObjectScene): Promise<{ warnings: Problem[]; figures: string[] }> {
  const manifest = scene.manifest;
  const regions = manifest.regions ?? [];
  const found: (Problem | null)[] = [];
  const figures: string[] = [];
  for (const [index, entry] of (manifest.hyperspectral ?? []).entries()) {
    const ri = regions.findIndex((r) => (entry.region !== undefined ? r.id === entry.region : r.hyperspectral === entry.id));
    const atlas = scene.balancedStats[ri + 1];
    if (ri < 0 || !atlas || atlas.count === 0) continue;
    const { cube } = await loadDetailCube(fetchBytes, scene.baseUrl.href, manifest, entry.id, activeBudget());
    const detailLab = cubeMeanLab(cube);
    found.push(detailColourWarning({ index, detailId: entry.id, regionId: regions[ri].id, detailLab, regionLab: atlas.meanLab }));
    figures.push(`hyperspectral[${index}]: ΔE00 ${deltaE2000(detailLab, atlas.meanLab).toFixed(1)} between the detail today and region "${regions[ri].id}" (flagged above ${DETAIL_COLOUR_MAX_DE00})`);
  }
  return { warnings: plausibilityWarnings(...found), figures };
}

/** Shown while the hyperspectral detail is read to compare its colour. */
export const CHECKING_DETAIL = 'checking the hyperspectral detail…';

export function mountPlausibility(gui: GUI, host: CuratorPort): () => void {
  const folder = gui.addFolder('Plausibility');
  const out = document.createElement('div');
  out.className = 'curator-readout curator-plausibility';
  out.setAttribute('aria-live', 'polite');
  const figuresOut = document.createElement('div');
  figuresOut.className = 'curator-readout curator-plausibility-figures';
  const lines = (el: HTMLElement, texts: string[]): void => el.replaceChildren(...texts.map((t) => Object.assign(document.createElement('div'), { textContent: t })));
  let shown = 0;
  const show = async (again = false): Promise<void> => {
    const scene = host.current();
    if (!scene) return;
    const mine = ++shown;
    const render = (warnings: Problem[], figures: string[]): void => {
      if (mine !== shown) return; // a newer object or check
      lines(out, warnings.length ? warnings.map((w) => `warning: ${w.path}: ${w.message}`) : ['no plausibility warnings']);
      lines(figuresOut, figures);
    };
    const model = modelPlausibility(scene);
    if (!scene.manifest.hyperspectral?.length) return render(model.warnings, model.figures);
    // The model's findings at once; the detail's once its cube is read (seconds, on a slow device).
    lines(out, [...model.warnings.map((w) => `warning: ${w.path}: ${w.message}`), CHECKING_DETAIL]);
    lines(figuresOut, model.figures);
    try {
      const detail = await detailPlausibilityOnce(scene, again);
      render([...model.warnings, ...detail.warnings], [...model.figures, ...detail.figures]);
    } catch (e) {
      render(model.warnings, [...model.figures, `hyperspectral: the detail could not be read to compare its colour (${(e as Error)?.message ?? e})`]);
    }
  };
  folder.add({ check: () => void show(true) }, 'check').name('check again');
  folder.$children.append(out, figuresOut);
  const off = host.onObjectChange(() => void show());
  return off;
}
