// Wires an object's spectral evidence into the app: reads the region's ageing series, endmember
// CSVs and HSI detail (every file problem an error naming its object.json field), builds the
// spectral timeline model (unmixing, dye kinetics, today's dose) and answers the renderer's
// question "what colour statistics at time t under this light". Evidence that reads correctly but
// cannot be modelled (no dye fades in the series) leaves the object open without the spectral modes.
import { loadDetailCube, loadSpectraForObject, ManifestError, formatProblems, displayOf, resolveInsideFolder } from '../../dataset';
import { activeBudget } from '../../render/budgetState';
import type { SpectralModel, Timeline } from '../../spectral/timeline';
import type { FadingCurve } from '../../spectral/timeline/fadingCurve';
import type { DisplayConditions, HyperCube } from '../../spectral';
import type { CubeSample } from '../../dataset';
import type { ObjectScene } from '../../render/objectScene';
import { relativeTarget, type LabStats } from '../../render/colourTransfer';
import { lightSourceOf, type LightSetting } from '../../render/modes';
import { defaultLocusForKelvin, lightSourceIlluminant, relightMatrix, type LightSource } from '../../colour';
import { fetchBytes } from '../../render/imagePixels';
import { STRINGS } from '../../ui/strings';
import type { EvidencePlugin, EvidenceSource } from './types';
import { runInSlices } from './slices';

export interface SpectralEvidence {
  /** The object's equivalent light dose today, lux-hours. */
  todayDoseLuxHours: number;
  /**
   * Target statistics of region `regionIndex` at `tYears`, or null where the model has no detail for it:
   * the shader's albedo under the light (the unadapted spectral product / the light's RGB, issue 14).
   */
  statsAt(regionIndex: number, tYears: number, light: LightSetting): LabStats | null;
}

export interface LoadedSpectralEvidence extends SpectralEvidence {
  model: SpectralModel;
  timeline: Timeline;
  regionIndex: number;
  /** Where the scan is over the browser's budget: the bake's sample the model was built on (else null). */
  sample: CubeSample | null;
  /** The detail as RGBA at tYears under a light of `kelvin` (for the visitor's detail panel). */
  imageAt(tYears: number, kelvin: number, out: Uint8ClampedArray): Uint8ClampedArray;
  /**
   * New display conditions (the curator's): the timeline's years are re-read at them, the timeline
   * rebuilt in slices (about a second of SwiftShader's main thread in one piece before). Resolves true
   * once `timeline` and the years follow them, false where a later call superseded this one.
   */
  setDisplay(display: DisplayConditions): Promise<boolean>;
  /**
   * Issue 14: the region's fading curve under the light, in the shader's albedo space, out to the
   * timeline's far end (and at least twice today's dose), with the object's dose at tYears over today's.
   * Null where the object has no dose today.
   */
  fadingCurveAt(tYears: number, light: LightSetting): (FadingCurve & { doseRatio: number }) | null;
}

export type SpectralOutcome = { evidence: LoadedSpectralEvidence | null; unavailable: string | null };

/** Reflectance lives in about 0..1.5: far outside it the header lies about the data (byte order, type, scale). */
export function implausibleReflectance(cube: HyperCube): string | null {
  const d = cube.data;
  const step = Math.max(1, Math.floor(d.length / 200_000));
  let bad = 0;
  let seen = 0;
  let max = -Infinity;
  let min = Infinity;
  for (let i = 0; i < d.length; i += step) {
    const v = d[i];
    seen++;
    if (v < -0.5 || v > 2) bad++;
    if (v > max) max = v;
    if (v < min) min = v;
  }
  if (bad / seen < 0.01) return null;
  return `${((100 * bad) / seen).toFixed(0)} % of its values lie outside the reflectance range (from ${min.toPrecision(3)} to ${max.toPrecision(3)}): check the header's byte order, data type and reflectance scale factor`;
}

/**
 * Reads and validates the spectra CSVs and the HSI cube, each file fetched once (the dataset
 * loaders validate the bytes the model then reads). Its own function, so that no closure of the
 * evidence keeps the fetched bytes (the cube alone is ~90 MB at paper scale) alive.
 */
async function readEvidenceFiles(source: EvidenceSource, hyperspectralId: string, csvPaths: string[]): Promise<{ cube: HyperCube; sample: CubeSample | null; texts: Map<string, string> }> {
  const manifest = source.manifest;
  const folder = source.baseUrl.href;
  const fetched = new Map<string, Promise<Uint8Array>>();
  const fetcher = (url: string): Promise<Uint8Array> => {
    let bytes = fetched.get(url);
    if (!bytes) fetched.set(url, (bytes = fetchBytes(url)));
    return bytes;
  };
  try {
    // The dataset loaders check every CSV (and the columns its series name) and the cube, naming fields.
    const budget = activeBudget();
    // A scan over the budget is never fetched: the model reads the bake's sample of it instead.
    const [, { cube, sample }] = await Promise.all([loadSpectraForObject(fetcher, folder, manifest, budget), loadDetailCube(fetcher, folder, manifest, hyperspectralId, budget)]);
    const decoder = new TextDecoder();
    const texts = new Map<string, string>();
    for (const p of csvPaths) texts.set(p, decoder.decode(await fetcher(resolveInsideFolder(source.baseUrl, p, 'spectra').href)));
    return { cube, sample, texts };
  } catch (e) {
    if (e instanceof ManifestError) throw new Error(formatProblems(e.problems));
    throw e;
  } finally {
    fetched.clear();
  }
}

async function loadSpectralEvidence(source: EvidenceSource): Promise<SpectralOutcome> {
  const manifest = source.manifest;
  const regions = manifest.regions ?? [];
  const regionIndex = regions.findIndex((r) => r.fugitive !== false && r.spectra && r.hyperspectral);
  if (regionIndex < 0) return { evidence: null, unavailable: null };
  const region = regions[regionIndex];
  const spec = manifest.spectra?.find((s) => s.id === region.spectra);
  if (!spec?.dyes?.length) return { evidence: null, unavailable: null };
  // The timeline model (and the unmixing it runs) loads only for objects that have spectral evidence;
  // its module is fetched alongside the files.
  const timelineModule = import('../../spectral/timeline');
  timelineModule.catch(() => undefined); // a file problem below is the error to report
  const { cube, sample, texts } = await readEvidenceFiles(source, region.hyperspectral!, [spec.path, ...spec.dyes.map((d) => d.path)]);
  const hsiIndex = (manifest.hyperspectral ?? []).findIndex((h) => h.id === region.hyperspectral);
  const lie = implausibleReflectance(cube);
  if (lie) throw new Error(`hyperspectral[${hsiIndex}].header (${manifest.hyperspectral![hsiIndex].header}): ${lie}`);
  const { buildSpectralModelFromObject, timelineSteps, detailColourStats, createDetailColourStats, detailImageSrgb, doseAtYears, regionFadingCurve } = await timelineModule;
  // Issue 16: the model holds the main thread in one piece; the page's first frame goes first.
  await source.firstFrame;
  let model: SpectralModel;
  let timeline: Timeline;
  // The model keeps what it needs (abundances, doses); the cube itself is not kept past this call.
  let display = displayOf(manifest);
  // User Timing entries (DevTools' Performance panel; tests/e2e/firstFrame.test.ts reads them).
  const started = performance.now();
  try {
    model = buildSpectralModelFromObject(manifest, { spectraCsvTexts: texts, cube }, { regionId: region.id });
    performance.measure('fadeatlas:spectral-model', { start: started });
    // The timeline's ~300 passes over the detail in slices: the page keeps drawing and answering meanwhile.
    const timelineStarted = performance.now();
    timeline = await runInSlices(timelineSteps(model, display));
    performance.measure('fadeatlas:spectral-timeline', { start: timelineStarted });
  } catch (e) {
    return { evidence: null, unavailable: (e as Error).message };
  }
  const out = createDetailColourStats();
  let lastKey = '';
  const curves = new Map<string, FadingCurve | null>();
  let displayCalls = 0;
  const evidence: LoadedSpectralEvidence = {
      model,
      timeline,
      regionIndex,
      sample,
      setDisplay: async (d) => {
        const mine = ++displayCalls;
        const next = await runInSlices(timelineSteps(model, d));
        if (mine !== displayCalls) return false;
        display = d;
        evidence.timeline = next;
        lastKey = '';
        curves.clear();
        return true;
      },
      fadingCurveAt(tYears: number, light: LightSetting) {
        const d0 = model.todayDoseLuxHours;
        if (!(d0 > 0)) return null;
        // Every texel's share times the dose ratio stays on the curve to the timeline's far end.
        const maxShare = Math.max(2, (1.5 * doseAtYears(model, evidence.timeline.futureYears, display)) / d0);
        const key = `${lightKey(light)}|${maxShare}`;
        let curve = curves.get(key);
        if (curve === undefined) {
          curve = regionFadingCurve(model, lightSourceIlluminant(lightSourceOf(light)), maxShare);
          if (curves.size > 64) curves.clear(); // a kelvin slider's worth of lights
          curves.set(key, curve);
        }
        return curve ? { ...curve, doseRatio: doseAtYears(model, tYears, display) / d0 } : null;
      },
      todayDoseLuxHours: model.todayDoseLuxHours,
      // The kelvin on its own locus, as the key light has it (it was Planckian at every kelvin).
      imageAt: (tYears, kelvin, buffer) => detailImageSrgb(model, tYears, display, { kelvin, locus: defaultLocusForKelvin(kelvin) }, buffer),
      statsAt(ri: number, tYears: number, light: LightSetting) {
        if (ri !== regionIndex) return null;
        const key = `${tYears}|${lightKey(light)}`;
        if (key !== lastKey) {
          detailColourStats(model, tYears, display, lightSourceIlluminant(lightSourceOf(light)), out, { adaptation: 'albedo' });
          lastKey = key;
        }
        return { meanLab: out.meanLab, sdLab: out.sdLab };
      },
  };
  return { unavailable: null, evidence };
}

export const spectralEvidence: EvidencePlugin<LoadedSpectralEvidence> = {
  kind: 'spectral',
  // Its own files only: it reads and models them while the scene loads.
  load: async (source) => {
    const { evidence, unavailable } = await loadSpectralEvidence(source);
    return { evidence, notes: unavailable ? [STRINGS.spectralUnavailable, unavailable] : [] };
  },
  // Relative transfer: the scan's region (white-balanced to D65 and relit, as the original mode shows it) moved
  // by the model's change between today and t, both in the shader's albedo space under the light
  // (issue 14: the unadapted product / the light's RGB, not a D65-adapted colour the shader re-tints),
  // so "today" in the spectral modes is the scan exactly, under every light, as the original mode.
  target: (evidence, { scene }) => {
    const todayByLight = new Map<string, LabStats>();
    const copy = (s: LabStats): LabStats => ({ meanLab: [...s.meanLab] as [number, number, number], sdLab: [...s.sdLab] as [number, number, number] });
    const relit = new Map<string, number[]>();
    const spectra = evidence.model.endmembers.map((e) => e.values);
    return {
      spectral: (regionIndex, tYears, light, relitScan) => {
        const balanced = scene.balancedStats[regionIndex + 1];
        if (!balanced || balanced.count === 0) return null;
        const scan = relitScan ?? balanced;
        const key = lightKey(light);
        let today = todayByLight.get(key);
        if (!today) {
          const s = evidence.statsAt(regionIndex, 0, light);
          if (!s) return null;
          today = copy(s);
          if (todayByLight.size > 64) todayByLight.clear(); // a kelvin slider's worth of lights
          todayByLight.set(key, today);
        }
        const at = evidence.statsAt(regionIndex, tYears, light);
        return at ? relativeTarget(scan, today, at) : null;
      },
      fadingCurve: (regionIndex, tYears, light) => (regionIndex === evidence.regionIndex ? evidence.fadingCurveAt(tYears, light) : null),
      // The RGB maps of the modelled region (mockups, reference photos) relit through its endmember
      // spectra: any mix of them is relit exactly where the fit is (reflectance is linear in abundance).
      // mapLight: the light the map was captured under (a mockup's stated light; default D65, a
      // balanced map): the fit then white-balances and relights at once, exactly for the spectra.
      relight: (regionIndex, light, mapLight) => {
        if (regionIndex !== evidence.regionIndex) return null;
        const key = `${lightSourceKey(light)}|${mapLight ? lightSourceKey(mapLight) : 'D65'}`;
        let m = relit.get(key);
        if (!m) {
          m = relightMatrix(evidence.model.wavelengthsNm, spectra, light, mapLight ? { mapLight } : {});
          if (relit.size > 64) relit.clear(); // a kelvin slider's worth of lights
          relit.set(key, m);
        }
        return m;
      },
    };
  },
};


// Measured SPDs have no name: each distinct array object gets its own number for the cache keys.
const spdIds = new WeakMap<object, number>();
let nextSpdId = 0;
function spdKey(spd: string | object): string {
  if (typeof spd === 'string') return `name:${spd.toUpperCase()}`;
  let id = spdIds.get(spd);
  if (id === undefined) spdIds.set(spd, (id = nextSpdId++));
  return `measured:${id}`;
}

function lightKey(light: LightSetting): string {
  return light.spd !== undefined ? spdKey(light.spd) : `K:${light.kelvin}`;
}

function lightSourceKey(light: LightSource): string {
  if ('kelvin' in light) return `K:${light.kelvin}:${light.locus ?? defaultLocusForKelvin(light.kelvin)}`;
  return spdKey('name' in light ? light.name : light.spd);
}
