// The CLI's side of the plausibility warnings (src/dataset/plausibility.ts holds the checks and
// their thresholds): it measures what the checks compare from the object's files — the model's
// bounds and UVs, the hyperspectral detail's mean reflectance, its region's texels in the atlas.
import { dirname } from 'node:path';
import {
  cubeMeanLab, detailColourWarning, formatProblems, loadDetailCube, ManifestError, modelSizeWarning, plausibilityWarnings, uvRangeWarning,
  type ObjectManifest, type Problem, type ResourceBudget,
} from '../src/dataset';
import { regionLabStatsPair } from '../src/render/colourTransfer';
import { whiteBalanceMatrix, type CaptureIlluminant } from '../src/render/material/whiteBalance';
import type { MeshData } from './glbMesh';
import type { ObjectFolder } from './objectFolder';

/** metresPerUnit against the model's bounds, and the atlas UV set against 0..1. */
export function modelWarnings(mesh: MeshData, manifest: ObjectManifest): Problem[] {
  const b = mesh.bounds;
  const extent = b ? [b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]] : [0, 0, 0];
  return plausibilityWarnings(modelSizeWarning(extent, manifest.model.metresPerUnit ?? 1), uvRangeWarning(mesh.uvs));
}

/**
 * Each hyperspectral detail's colour today against its region's in the atlas (the labels a bake
 * wrote or just made; white-balanced as the app measures regions). A detail that names no region,
 * or whose region has no texels, is not compared; one whose cube cannot be read within the budget
 * (a scan over it before the bake wrote its sample) is not compared either, and `note` says so.
 */
export async function detailWarnings(
  access: ObjectFolder, objectJson: string, manifest: ObjectManifest, atlas: Uint8Array, labels: Uint8Array, budget: Readonly<ResourceBudget>,
  note: (line: string) => void,
): Promise<Problem[]> {
  const entries = manifest.hyperspectral ?? [];
  if (!entries.length) return [];
  const regions = manifest.regions ?? [];
  const wb = whiteBalanceMatrix((manifest.model.captureIlluminant ?? { name: 'D65' }) as CaptureIlluminant);
  const { balanced } = regionLabStatsPair(atlas, labels, regions.length, wb.elements, 1);
  const found: (Problem | null)[] = [];
  for (const [index, entry] of entries.entries()) {
    const regionIndex = regions.findIndex((r) => (entry.region !== undefined ? r.id === entry.region : r.hyperspectral === entry.id));
    const stats = balanced[regionIndex + 1];
    if (regionIndex < 0 || !stats || stats.count === 0) continue;
    let cube;
    try {
      // Within the budget only (a scan over it is read as the bake's sample, once unmixing wrote one).
      ({ cube } = await loadDetailCube(access.fetcher(), dirname(objectJson), manifest, entry.id, budget));
    } catch (e) {
      const reason = e instanceof ManifestError ? formatProblems(e.problems) : (e as Error).message;
      note(`hyperspectral[${index}]: its colour is not compared with its region's: ${reason}`);
      continue;
    }
    found.push(detailColourWarning({ index, detailId: entry.id, regionId: regions[regionIndex].id, detailLab: cubeMeanLab(cube), regionLab: stats.meanLab }));
  }
  return plausibilityWarnings(...found);
}
