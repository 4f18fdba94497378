// Wires an object's spectral evidence into the app: reads the region's ageing series, endmember
// CSVs and HSI detail, builds the spectral timeline model (unmixing, dye kinetics, today's dose)
// and answers the renderer's question "what colour statistics at time t under this light".
import { loadHyperspectral } from '../dataset';
import { buildSpectralModelFromObject, buildTimeline, detailColourStats, createDetailColourStats, type SpectralModel, type Timeline } from '../spectral/timeline';
import type { ObjectScene } from '../render/objectScene';
import { fetchBytes } from '../render/imagePixels';
import { displayOf, type SpectralEvidence } from './targets';
import type { LightSetting } from './api';

export interface LoadedSpectralEvidence extends SpectralEvidence {
  model: SpectralModel;
  timeline: Timeline;
  regionIndex: number;
}

/** Null when the object has no fugitive region with both an ageing series and a detail cube. */
export async function loadSpectralEvidence(scene: ObjectScene): Promise<LoadedSpectralEvidence | null> {
  const manifest = scene.manifest;
  const regions = manifest.regions ?? [];
  const regionIndex = regions.findIndex((r) => r.fugitive !== false && r.spectra && r.hyperspectral);
  if (regionIndex < 0) return null;
  const region = regions[regionIndex];
  const spec = manifest.spectra?.find((s) => s.id === region.spectra);
  if (!spec?.dyes?.length) return null;
  const url = (p: string) => new URL(p, scene.baseUrl).href;
  const decoder = new TextDecoder();
  const paths = [spec.path, ...spec.dyes.map((d) => d.path)];
  const [texts, cube] = await Promise.all([
    Promise.all(paths.map(async (p) => [p, decoder.decode(await fetchBytes(url(p)))] as const)),
    loadHyperspectral((p) => fetchBytes(new URL(p, document.baseURI).href), scene.baseUrl.pathname, manifest, region.hyperspectral!),
  ]);
  const model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: new Map(texts), cube }, { regionId: region.id });
  const display = displayOf(manifest);
  const timeline = buildTimeline(model, display);
  const out = createDetailColourStats();
  let lastKey = '';
  return {
    model,
    timeline,
    regionIndex,
    todayDoseLuxHours: model.todayDoseLuxHours,
    statsAt(ri: number, tYears: number, light: LightSetting) {
      if (ri !== regionIndex) return null;
      const key = `${tYears}|${light.kelvin}`;
      if (key !== lastKey) {
        detailColourStats(model, tYears, display, { kelvin: light.kelvin, locus: 'planckian' }, out);
        lastKey = key;
      }
      return { meanLab: out.meanLab, sdLab: out.sdLab };
    },
  };
}
