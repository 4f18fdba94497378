// `fadeatlas timeline <object>`: the spectral timeline the app builds for an object, on the command
// line: how the dyes are read (Kubelka-Munk concentrations or areas, and why), each dye's kinetics,
// today's dose, where "made" comes from, and the predicted change at 10, 25, 50 and 100 years with
// its band. The same pure modules and the same dataset loaders (budget, path rule) as the browser.
import { dirname } from 'node:path';
import { displayOf, loadDetailCube, loadObject, loadSpectraForObject, type ObjectManifest, type ResourceBudget } from '../src/dataset';
import { yearsFromDose } from '../src/spectral';
import { buildSpectralModelFromObject, DYE_DISAGREEMENT_FACTOR, detailColourBand, detailColourStats, type MadeFrom, type SpectralModel } from '../src/spectral/timeline';
import type { ObjectFolder } from './objectFolder';

export interface TimelineReport {
  id: string;
  region: string;
  mixing: SpectralModel['mixingChoice'];
  changeProduct: boolean;
  dyes: { id: string; kinetics: string; todayDoseLuxHours: number }[];
  todayDoseLuxHours: number;
  /** The dye that placed today alone, where the dyes disagreed (null: their weighted mean). */
  todayFromDye: string | null;
  /** Years of display at the object's display conditions that today's dose stands for. */
  todayYears: number;
  madeFrom: MadeFrom;
  /** The substrate's yellowing with age, where object.json gives it: the age at the scan and whether the model applies it (K/S only). */
  yellowing: { ageYears: number; applied: boolean } | null;
  /** The last dose the ageing series measured: beyond it the kinetics are extrapolated. */
  maxMeasuredDoseLuxHours: number;
  /** Predicted CIEDE2000 of the region's mean against today (D65), with the kinetics' 95 % band. */
  predictions: { years: number; deltaE00: number; lower: number; upper: number; extrapolated: boolean }[];
  /** The cube was read through the bake's sample (the whole scan is over the budget). */
  sampled: boolean;
}

export const REPORT_YEARS = [10, 25, 50, 100] as const;

export class TimelineReportError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'TimelineReportError';
  }
}

export async function timelineReport(objectJson: string, access: ObjectFolder, budget: Readonly<ResourceBudget>): Promise<TimelineReport> {
  const fetcher = access.fetcher();
  const folder = dirname(objectJson);
  const { manifest } = await loadObject(fetcher, objectJson);
  const region = (manifest.regions ?? []).find((r) => r.fugitive !== false && r.spectra && r.hyperspectral);
  if (!region) throw new TimelineReportError(`${manifest.id}: no fugitive region names both spectra and a hyperspectral detail, so there is no spectral timeline`);
  const spec = (manifest.spectra ?? []).find((s) => s.id === region.spectra);
  if (!spec?.dyes?.length) throw new TimelineReportError(`${manifest.id}: spectra ${JSON.stringify(region.spectra)} names no endmember CSVs (dyes[]), which the timeline needs`);
  // The loaders check every CSV, its columns and the cube against the budget, naming fields.
  const [, { cube, sample }] = await Promise.all([
    loadSpectraForObject(fetcher, folder, manifest, budget),
    loadDetailCube(fetcher, folder, manifest, region.hyperspectral!, budget),
  ]);
  const texts: Record<string, string> = {};
  const decoder = new TextDecoder();
  for (const path of [spec.path, ...spec.dyes.map((d) => d.path)]) texts[path] = decoder.decode(await access.read(path, `spectra ${JSON.stringify(spec.id)}`));
  const model = buildSpectralModelFromObject(manifest as ObjectManifest & Parameters<typeof buildSpectralModelFromObject>[0], { spectraCsvTexts: texts, cube }, { regionId: region.id });
  const display = displayOf(manifest);
  const predictions = REPORT_YEARS.map((years) => {
    const stats = detailColourStats(model, years, display);
    const band = detailColourBand(model, years, display, 'D65', 0.95, {}, stats);
    return { years, deltaE00: stats.deltaE00VsToday, lower: band.lower, upper: band.upper, extrapolated: stats.extrapolated };
  });
  return {
    id: manifest.id,
    region: region.id,
    mixing: model.mixingChoice,
    changeProduct: !!model.ks?.composition.product,
    dyes: model.dyes.map((c, d) => ({ id: c.dyeId, kinetics: c.kineticsName, todayDoseLuxHours: model.today.perDye[d].doseLuxHours })),
    todayDoseLuxHours: model.todayDoseLuxHours,
    todayFromDye: model.today.combination?.kind === 'most-pinned' ? model.today.combination.dyeId : null,
    todayYears: yearsFromDose(display, model.todayDoseLuxHours),
    madeFrom: model.madeFrom,
    yellowing: model.yellowing ? { ageYears: model.yellowing.ageYearsToday, applied: model.yellowing.applied } : null,
    maxMeasuredDoseLuxHours: model.maxMeasuredDoseLuxHours,
    predictions,
    sampled: sample !== null,
  };
}

const mlxh = (v: number): string => (Number.isFinite(v) ? `${(v / 1e6).toFixed(2)} Mlx h` : 'never reached');
const rmse = (v: number | null): string => (v === null ? 'n/a' : v < 1e-3 ? v.toExponential(1) : v.toFixed(4));

/** The report as lines for a person. */
export function timelineReportLines(r: TimelineReport): string[] {
  const m = r.mixing;
  const how = m.mixing === 'ks' ? 'Kubelka-Munk concentrations inside the fibre' : 'areas of fibre states side by side';
  const why = m.requested !== 'auto' ? 'as object.json asks' : 'it reproduces the ageing series better';
  const made = r.madeFrom.kind === 'protected' ? `light-protected evidence (${r.madeFrom.evidence})` : r.madeFrom.kind === 'kinetics' ? 'the unaged mockup, by the kinetics run back' : "the detail's best-kept part";
  return [
    `${r.id}: region ${r.region}; dyes read as ${how} (${why}: series RMSE K/S ${rmse(m.ksSeriesRmse)}, areal ${rmse(m.arealSeriesRmse)}${m.ksUnavailable ? `; K/S: ${m.ksUnavailable}` : ''})${r.changeProduct ? '; a change product learnt from the series' : ''}`,
    `  dyes: ${r.dyes.map((d) => `${d.id} (${d.kinetics}, its own dose ${mlxh(d.todayDoseLuxHours)})`).join(', ')}`,
    `  today: ${mlxh(r.todayDoseLuxHours)}${r.todayFromDye ? ` (from ${r.todayFromDye} alone: the dyes disagree by more than ${DYE_DISAGREEMENT_FACTOR}x)` : ''}, ${r.todayYears.toFixed(1)} years at the object's display conditions; the ageing series measured to ${mlxh(r.maxMeasuredDoseLuxHours)}`,
    `  made: from ${made}${r.yellowing ? (r.yellowing.applied ? `, without the substrate's yellowing (a term of its own; ${r.yellowing.ageYears} years old at the scan)` : `; the substrate's yellowing (${r.yellowing.ageYears} years) left out: it is a K/S term and the dyes mix by areas`) : ''}`,
    `  predicted change against today (CIEDE2000, D65, 95 % band): ${r.predictions.map((p) => `+${p.years} y ${p.deltaE00.toFixed(2)} (${p.lower.toFixed(2)}-${p.upper.toFixed(2)})${p.extrapolated ? ' extrapolated' : ''}`).join('; ')}`,
    ...(r.sampled ? ["  (the detail was read through the bake's sample: the whole scan is over the budget)"] : []),
  ];
}
