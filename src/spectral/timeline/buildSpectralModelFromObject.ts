// Wires an object.json (format fadeatlas/1) into a spectral model: the region's ageing series and
// endmember CSVs, the HSI cube, the ageing dose of each step and the default display conditions.
// Which endmember is the substrate and which fibre state holds which dye is not in the format, so
// it is inferred (documented below) unless the caller says.
import { daylightSpd, namedIlluminantSpd, planckSpd } from '../../colour';
import { effectiveDose, type SpdSamples } from '../effectiveDose';
import { equivalentDose } from '../equivalentDose';
import type { HyperCube } from '../hyperCube';
import { readSpectraCsv } from '../readSpectraCsv';
import { resampleSpectrum } from '../resampleSpectrum';
import { unmix } from '../unmix';
import type { SaundersonConstants } from '../kubelkaMunk/saunderson';
import type { EndmemberInput } from './endmemberSet';
import { arealSeriesChangeRmse, holdsFromCoefficients, ksBasis, MOCKUP_DYE_SHARE, swatchUnitKs, withSeriesProduct, type KsComposition, type Mixing } from './ksDetail';
import type { TodayDoseOptions } from './estimateTodayDose';
import { buildSpectralModel, DEFAULT_DISPLAY, type AgeingSpectrumStep, type SpectralModel, type SubstrateYellowingInput } from './spectralModel';

// The parts of object.json read here, structurally (src/spectral may not import src/dataset): an
// ObjectManifest from validateObject fits these types as it is.
export interface AgeingSpec {
  illuminanceLux?: number;
  hours?: number;
  equivalence?: { hours: number; displayYears: number };
  display?: { illuminanceLux: number; hoursPerDay: number; daysPerYear: number };
  spectralWeighting?: { lamp: DoseLight; display: DoseLight; bPerNm: number; source?: string };
  substrateYellowing?: { ageYears: number; ksAt400NmPerYear: number; decayNm: number; source?: string };
}
export type DoseLight = { kelvin: number; locus: 'planckian' | 'daylight' } | { cie: string };
export interface SpectraSpec {
  id: string;
  path: string;
  series: readonly { column: string; ageingHours: number }[];
  dyes?: readonly { id: string; path: string }[];
  mixing?: 'auto' | 'kubelka-munk' | 'areal';
}
export interface RegionSpec {
  id: string;
  fugitive?: boolean;
  mockups?: readonly string[];
  spectra?: string;
  hyperspectral?: string;
}
export interface HyperspectralRef {
  id: string;
  protected?: boolean;
}
export interface ObjectManifest {
  id: string;
  regions?: readonly RegionSpec[];
  mockups?: readonly { id: string; fibre?: string }[];
  spectra?: readonly SpectraSpec[];
  ageing?: AgeingSpec;
  hyperspectral?: readonly HyperspectralRef[];
  photos?: readonly { id: string; date?: string; side?: string; protected?: boolean }[];
}

export interface LoadedSpectralAssets {
  /** CSV text of every spectra file the region names, keyed by its path as written in object.json. */
  spectraCsvTexts: Record<string, string> | ReadonlyMap<string, string>;
  /** The region's HSI cube, already read (readEnvi / readTiffCube). */
  cube: HyperCube;
}

export interface SpectralModelFromObjectOptions {
  /** Default: the first fugitive region that names both spectra and a hyperspectral detail. */
  regionId?: string;
  /** Default: the endmember named like the region's mockup fibre, else the brightest one. */
  substrateId?: string;
  /** Fugitive dyes and the dyes each fibre state holds; default inferred from the series. */
  dyes?: { dyeIds: string[]; holds: Record<string, string[]> };
  extraEndmembers?: number;
  today?: TodayDoseOptions;
  regionMask?: ArrayLike<number>;
  /** How dyes mix (buildSpectralModel's mixing); default 'auto'. */
  mixing?: 'auto' | Mixing;
  saunderson?: SaundersonConstants;
}

/** A fibre state has "appeared" in the series once it gains this much abundance over the unaged step. */
const APPEARS_ABUNDANCE = 0.02;

function csvText(texts: LoadedSpectralAssets['spectraCsvTexts'], path: string): string {
  const text = texts instanceof Map ? texts.get(path) : (texts as Record<string, string>)[path];
  if (typeof text !== 'string') throw new Error(`the spectra file ${JSON.stringify(path)} was not loaded`);
  return text;
}

function pickRegion(manifest: ObjectManifest, regionId: string | undefined): RegionSpec {
  const regions = manifest.regions ?? [];
  if (regionId !== undefined) {
    const r = regions.find((x) => x.id === regionId);
    if (!r) throw new Error(`object ${manifest.id} has no region ${JSON.stringify(regionId)}`);
    if (!r.spectra) throw new Error(`region ${JSON.stringify(regionId)} names no spectra (ageing series)`);
    return r;
  }
  const r = regions.find((x) => x.fugitive !== false && x.spectra && x.hyperspectral);
  if (!r) throw new Error(`object ${manifest.id} has no fugitive region with both spectra and a hyperspectral detail`);
  return r;
}

/** A dose light's SPD: a CIE table, or a Planckian / daylight SPD at 1 nm over 300-830 nm. */
export function doseLightSpd(light: DoseLight): SpdSamples {
  if ('cie' in light) return namedIlluminantSpd(light.cie);
  const grid = Float64Array.from({ length: 531 }, (_, i) => 300 + i);
  return { wavelengthsNm: grid, values: light.locus === 'daylight' ? daylightSpd(light.kelvin, grid) : planckSpd(light.kelvin, grid) };
}

/**
 * Dose (lx h) of an accelerated-ageing time, from the object's ageing block. With
 * spectralWeighting, lux x hours under the lamp become the display light's lux hours that do the
 * same damage (CIE 157:2004, effectiveDose); a stated equivalence is taken as it is (it already
 * says what the ageing is worth on display).
 */
export function ageingDoseLuxHours(ageing: AgeingSpec | undefined, hours: number): number {
  if (ageing?.illuminanceLux !== undefined) {
    const plain = equivalentDose({ illuminanceLux: ageing.illuminanceLux }, hours);
    const w = ageing.spectralWeighting;
    return w ? effectiveDose(plain, doseLightSpd(w.lamp), doseLightSpd(w.display), w.bPerNm) : plain;
  }
  if (ageing?.equivalence) {
    const display = ageing.display ?? DEFAULT_DISPLAY;
    return equivalentDose({ hours: ageing.equivalence.hours, displayYears: ageing.equivalence.displayYears, display }, hours);
  }
  throw new Error('ageing: neither illuminanceLux nor an equivalence is given, so the ageing steps have no light dose');
}

/** object.json's yellowing (K/S per year falling exponentially from 400 nm) on the cube's bands. */
export function substrateYellowingOf(ageing: AgeingSpec | undefined, wavelengthsNm: ArrayLike<number>): SubstrateYellowingInput | undefined {
  const y = ageing?.substrateYellowing;
  if (!y) return undefined;
  const w = Float64Array.from(wavelengthsNm);
  return { wavelengthsNm: w, ksPerYear: Float64Array.from(w, (l) => y.ksAt400NmPerYear * Math.exp(-(l - 400) / y.decayNm)), ageYears: y.ageYears, source: y.source };
}

function seriesSteps(spec: SpectraSpec, text: string, ageing: AgeingSpec | undefined): AgeingSpectrumStep[] {
  const table = readSpectraCsv(text);
  return spec.series.map((s) => {
    const column = table.series.find((c) => c.name === s.column);
    if (!column) throw new Error(`${spec.path}: no column ${JSON.stringify(s.column)} (has ${table.series.map((c) => c.name).join(', ')})`);
    return { doseLuxHours: ageingDoseLuxHours(ageing, s.ageingHours), wavelengthsNm: table.wavelengthsNm, values: column.values };
  });
}

/**
 * Dye composition from the series, when not given: the unaged mockup is mostly one fibre state M.
 * If no other dyed state appears while it ages, M is a single dye holding itself (the dress). If
 * some do (the kimono's yellow-only and indigo-only fibre as the green loses one dye or the other),
 * those are the dyes, each holding itself, and M holds them all (an over-dyed fibre).
 */
function inferDyes(series: SeriesOnBands): { dyes: { dyeIds: string[]; holds: Record<string, string[]> }; rmse: number } {
  const { endmembers, spectra, first } = series;
  const substrateId = endmembers[series.substrateIndex].id;
  const bands = spectra[0].length;
  const data = new Float32Array(spectra.length * bands);
  spectra.forEach((v, i) => data.set(v, i * bands));
  const k = endmembers.length;
  const { abundances } = unmix({ width: spectra.length, height: 1, bands, wavelengths: series.wavelengths, data }, endmembers.map((e) => e.values), { method: 'fcls' });
  const change = arealSeriesChangeRmse(spectra, abundances, endmembers.map((e) => e.values), first);
  const meanRmse = change.reduce((a, b) => a + b, 0) / change.length;
  let main = -1;
  endmembers.forEach((e, j) => {
    if (e.id === substrateId) return;
    if (main < 0 || abundances[first * k + j] > abundances[first * k + main]) main = j;
  });
  const appeared = endmembers
    .map((e, j) => ({ e, j }))
    .filter(({ e, j }) => {
      if (e.id === substrateId || j === main) return false;
      for (let i = 0; i < spectra.length; i++) if (abundances[i * k + j] - abundances[first * k + j] > APPEARS_ABUNDANCE) return true;
      return false;
    })
    .map(({ e }) => e.id);
  const mainId = endmembers[main].id;
  if (appeared.length === 0) return { dyes: { dyeIds: [mainId], holds: { [mainId]: [mainId] } }, rmse: meanRmse };
  const holds: Record<string, string[]> = { [mainId]: appeared };
  for (const id of appeared) holds[id] = [id];
  return { dyes: { dyeIds: appeared, holds }, rmse: meanRmse };
}

interface SeriesOnBands {
  wavelengths: Float64Array;
  endmembers: { id: string; values: Float64Array }[];
  substrateIndex: number;
  spectra: Float64Array[];
  /** Index of the unaged (lowest-dose) step. */
  first: number;
}

function seriesOnBands(cube: HyperCube, endmembers: EndmemberInput[], substrateId: string, steps: AgeingSpectrumStep[]): SeriesOnBands {
  return {
    wavelengths: cube.wavelengths,
    endmembers: endmembers.map((e) => ({ id: e.id, values: resampleSpectrum(e.wavelengthsNm, e.values, cube.wavelengths) })),
    substrateIndex: endmembers.findIndex((e) => e.id === substrateId),
    spectra: steps.map((s) => resampleSpectrum(s.wavelengthsNm, s.values, cube.wavelengths)),
    first: steps.reduce((best, s, i) => (s.doseLuxHours < steps[best].doseLuxHours ? i : best), 0),
  };
}

/**
 * The Kubelka-Munk composition from the swatches and the series: the basis dyes are the swatches
 * whose K/S is not the sum of others' (ksBasis: the kimono's green is its yellow plus its indigo);
 * the fugitive dyes are the basis dyes the unaged mockup holds; each swatch holds the fugitive dyes
 * of its recipe. Also the series' reflectance RMSE in K/S, for the choice of mixing. Null when no
 * swatch carries a dye.
 */
function inferKsDyes(series: SeriesOnBands, saunderson: SaundersonConstants | undefined): { dyes: { dyeIds: string[]; holds: Record<string, string[]> }; rmse: number } | null {
  const { endmembers, substrateIndex, spectra } = series;
  const { basis, coefficients } = ksBasis(endmembers, substrateIndex, saunderson);
  if (basis.length === 0) return null;
  const substrate = endmembers[substrateIndex].values;
  const all: KsComposition = {
    basisEndmembers: basis,
    basisIds: basis.map((j) => endmembers[j].id),
    unitKs: basis.map((j) => swatchUnitKs(endmembers[j].values, substrate, saunderson)),
    fugitiveBasis: [],
  };
  const { amounts, rmse } = withSeriesProduct(all, spectra, series.first, substrate, saunderson);
  const unaged = amounts[series.first].subarray(0, basis.length);
  const max = Math.max(...unaged);
  if (!(max > 0)) return null;
  const fugitiveBasis = basis.map((_, i) => i).filter((i) => unaged[i] >= MOCKUP_DYE_SHARE * max);
  const composition = { ...all, fugitiveBasis };
  return {
    dyes: { dyeIds: fugitiveBasis.map((i) => all.basisIds[i]), holds: holdsFromCoefficients(endmembers, composition, coefficients) },
    rmse: rmse.reduce((a, b) => a + b, 0) / rmse.length,
  };
}

export function buildSpectralModelFromObject(
  manifest: ObjectManifest,
  loaded: LoadedSpectralAssets,
  options: SpectralModelFromObjectOptions = {},
): SpectralModel {
  const region = pickRegion(manifest, options.regionId);
  const spec = (manifest.spectra ?? []).find((s) => s.id === region.spectra);
  if (!spec) throw new Error(`region ${JSON.stringify(region.id)}: no spectra entry ${JSON.stringify(region.spectra)}`);
  if (!spec.dyes || spec.dyes.length < 2) {
    throw new Error(`spectra ${JSON.stringify(spec.id)}: the timeline needs endmember CSVs (dyes[]) for at least the substrate and one dyed fibre`);
  }
  const steps = seriesSteps(spec, csvText(loaded.spectraCsvTexts, spec.path), manifest.ageing);

  const endmembers: EndmemberInput[] = spec.dyes.map((d) => {
    const table = readSpectraCsv(csvText(loaded.spectraCsvTexts, d.path));
    if (table.series.length !== 1) throw new Error(`${d.path}: an endmember CSV holds one spectrum, found ${table.series.length} columns`);
    return { id: d.id, wavelengthsNm: table.wavelengthsNm, values: table.series[0].values };
  });

  let substrateId = options.substrateId;
  if (substrateId === undefined) {
    const fibres = new Set((manifest.mockups ?? []).filter((m) => region.mockups?.includes(m.id)).map((m) => m.fibre?.toLowerCase()));
    substrateId = endmembers.find((e) => fibres.has(e.id.toLowerCase()))?.id;
  }
  if (substrateId === undefined) {
    // The undyed fibre is the brightest material.
    const mean = (e: EndmemberInput): number => Array.from(e.values).reduce((s, v) => s + v, 0) / e.values.length;
    substrateId = endmembers.reduce((best, e) => (mean(e) > mean(best) ? e : best)).id;
  }
  // The dye composition in the mixing that reproduces the series better (K/S when every fugitive
  // dye has a swatch and K/S fits the measured steps more closely than areas of fibre states).
  // object.json's spectra entry may state it; a caller's option wins.
  const stated = spec.mixing === 'kubelka-munk' ? 'ks' : spec.mixing;
  const requested = options.mixing ?? stated ?? 'auto';
  let dyes = options.dyes;
  let ksInferred: { rmse: number } | null = null;
  if (!dyes) {
    const series = seriesOnBands(loaded.cube, endmembers, substrateId, steps);
    const ks = requested === 'areal' ? null : inferKsDyes(series, options.saunderson);
    const areal = requested === 'ks' ? null : inferDyes(series);
    ksInferred = ks;
    if (!ks && !areal) throw new Error(`spectra ${JSON.stringify(spec.id)}: mixing "kubelka-munk" needs a swatch that carries a dye, and none of ${endmembers.map((e) => e.id).join(', ')} differs from the substrate in K/S`);
    dyes = ks && (!areal || ks.rmse < areal.rmse) ? ks.dyes : areal ? areal.dyes : ks!.dyes;
  }
  // "Made": the detail's best-kept part when the detail is marked light-protected, else the unaged
  // mockup reached by running the kinetics back from today.
  const hsi = (manifest.hyperspectral ?? []).find((h) => h.id === region.hyperspectral);
  const isProtected = hsi?.protected === true;
  const today = { unfaded: isProtected ? ('percentile' as const) : ('mockup' as const), ...options.today };
  for (const e of endmembers) e.dyes = dyes.holds[e.id] ?? [];

  const model = buildSpectralModel({
    cube: loaded.cube,
    endmembers,
    dyeIds: dyes.dyeIds,
    substrateId,
    ageing: { spectra: steps },
    extraEndmembers: options.extraEndmembers,
    regionMask: options.regionMask,
    today,
    display: manifest.ageing?.display ?? DEFAULT_DISPLAY,
    protectedEvidence: isProtected && today.unfaded === 'percentile' ? `the hyperspectral detail ${JSON.stringify(hsi!.id)}` : undefined,
    mixing: requested,
    saunderson: options.saunderson,
    substrateYellowing: substrateYellowingOf(manifest.ageing, loaded.cube.wavelengths),
  });
  // Areas won with the areal dye composition, under which K/S has no swatch per dye: the choice
  // still reports how well K/S, with its own composition, reproduced the series.
  if (ksInferred && model.mixingChoice.ksSeriesRmse === null) {
    return { ...model, mixingChoice: { ...model.mixingChoice, ksSeriesRmse: ksInferred.rmse, ksUnavailable: undefined } };
  }
  return model;
}
