// Lists every file a manifest names, with the field that names it, so a tool can check that a
// dataset folder is complete (or copy it) and report a missing file at its manifest field.

import type { GpuCopies, ObjectManifest } from './types';

export interface AssetReference {
  /** Manifest field path, e.g. "mockups[0].maps.normal.path". */
  field: string;
  /** Relative to the object's folder. */
  path: string;
}

export function assetPaths(manifest: ObjectManifest): AssetReference[] {
  const out: AssetReference[] = [];
  const add = (field: string, path: string | undefined): void => {
    if (path !== undefined) out.push({ field, path });
  };
  const addGpu = (field: string, copies: GpuCopies | undefined): void => {
    add(`${field}.astc4x4`, copies?.astc4x4);
    add(`${field}.bc7`, copies?.bc7);
  };
  add('model.gltf', manifest.model.gltf);
  add('model.atlas.path', manifest.model.atlas.path);
  addGpu('model.atlas.gpu', manifest.model.atlas.gpu);
  add('segmentation.path', manifest.segmentation?.path);
  manifest.mockups?.forEach((m, i) => {
    for (const kind of ['diffuse', 'normal', 'specular', 'roughness'] as const) {
      add(`mockups[${i}].maps.${kind}.path`, m.maps[kind].path);
      addGpu(`mockups[${i}].maps.${kind}.gpu`, m.maps[kind].gpu);
    }
  });
  manifest.spectra?.forEach((s, i) => {
    add(`spectra[${i}].path`, s.path);
    s.dyes?.forEach((d, j) => add(`spectra[${i}].dyes[${j}].path`, d.path));
  });
  manifest.hyperspectral?.forEach((h, i) => {
    add(`hyperspectral[${i}].header`, h.header);
    add(`hyperspectral[${i}].data`, h.data);
    add(`hyperspectral[${i}].tiff`, h.tiff);
  });
  manifest.photos?.forEach((p, i) => add(`photos[${i}].path`, p.path));
  return out;
}
