// What the timeline UI needs, as numbers: how far back "made" lies and how far ahead the slider
// runs (in years at the display conditions), where the measured ageing range ends, when the fade
// becomes noticeable (CIEDE2000 of the mean colour against today crossing a JND), and samples.
// Labels ("made 1992", "+10 years at 50 lux") are the UI's business.
import type { IlluminantOption } from '../../colour';
import { yearsFromDose, type DisplayConditions } from '../displayDose';
import { createDetailColourStats, detailColourBand, detailColourStats } from './detailColourStats';
import type { SpectralModel } from './spectralModel';
import { yearsSinceMade } from './timelineDose';

export interface TimelineSample {
  years: number;
  doseLuxHours: number;
  deltaE00: number;
  /** The band of deltaE00 at bandLevel (detailColourBand): where the mockup series' noise allows it. */
  deltaE00Lower: number;
  deltaE00Upper: number;
  extrapolated: boolean;
}

export interface Timeline {
  /** Years from "made" (dose 0) to today at the display conditions. */
  pastYears: number;
  futureYears: number;
  /** Where the mockup's measured dose range ends, in years from today (negative: already passed). */
  extrapolatedFromYears: number;
  /** First future time the mean colour differs from today's by jndDeltaE; null if not within range. */
  noticeableAtYears: number | null;
  todayDoseLuxHours: number;
  jndDeltaE: number;
  /** Coverage of the samples' deltaE00 bands (default 0.95). */
  bandLevel: number;
  /** Per dye, the kinetic family its curve follows past the last ageing step. */
  kinetics: { dyeId: string; family: string }[];
  display: DisplayConditions;
  samples: TimelineSample[];
}

export interface TimelineOptions {
  /** Just-noticeable CIEDE2000 (default 1.6). */
  jndDeltaE?: number;
  /** Default: the larger of 10 years, the past span and the time to the end of the measured range. */
  futureYears?: number;
  /** Samples over [-pastYears, futureYears], today included (default 101). */
  sampleCount?: number;
  /** Light for the ΔE00 (default D65). */
  light?: IlluminantOption;
  /** Coverage of the ΔE00 band (default 0.95). */
  bandLevel?: number;
}

const BAND_STRIDE = 5;

/** Interpolates the band's offsets from deltaE00 (lower and upper) over the samples left NaN. */
function fillBandGaps(samples: TimelineSample[]): void {
  let prev = 0;
  for (let i = 1; i < samples.length; i++) {
    if (Number.isNaN(samples[i].deltaE00Lower)) continue;
    const a = samples[prev];
    const b = samples[i];
    for (let j = prev + 1; j < i; j++) {
      const s = samples[j];
      const t = (s.years - a.years) / (b.years - a.years);
      const lo = (1 - t) * (a.deltaE00 - a.deltaE00Lower) + t * (b.deltaE00 - b.deltaE00Lower);
      const hi = (1 - t) * (a.deltaE00Upper - a.deltaE00) + t * (b.deltaE00Upper - b.deltaE00);
      s.deltaE00Lower = Math.max(0, s.deltaE00 - lo);
      s.deltaE00Upper = s.deltaE00 + hi;
    }
    prev = i;
  }
}

export function buildTimeline(model: SpectralModel, display: DisplayConditions = model.display, options: TimelineOptions = {}): Timeline {
  const steps = timelineSteps(model, display, options);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/**
 * buildTimeline one sample at a time: the generator yields after each sample's statistics (and each
 * few bisection steps) and returns the timeline, so a page can build it in slices between frames
 * (a K/S timeline costs some 300 passes over the detail: about a second on a slow CPU) instead of
 * blocking its main thread. Nothing is scheduled here; the caller decides when to go on.
 */
export function* timelineSteps(model: SpectralModel, display: DisplayConditions = model.display, options: TimelineOptions = {}): Generator<void, Timeline, void> {
  const jnd = options.jndDeltaE ?? 1.6;
  if (!(jnd > 0)) throw new RangeError(`jndDeltaE must be > 0, got ${jnd}`);
  const light = options.light ?? 'D65';
  const pastYears = yearsSinceMade(model, display);
  const extrapolatedFromYears = yearsFromDose(display, model.maxMeasuredDoseLuxHours - model.todayDoseLuxHours);
  const futureYears = options.futureYears ?? Math.max(10, pastYears, extrapolatedFromYears);
  if (!(futureYears >= 0 && Number.isFinite(futureYears))) throw new RangeError(`futureYears must be finite and >= 0, got ${futureYears}`);
  const count = Math.max(3, Math.round(options.sampleCount ?? 101));
  const bandLevel = options.bandLevel ?? 0.95;
  if (!(bandLevel > 0 && bandLevel < 1)) throw new RangeError(`bandLevel must be within (0, 1), got ${bandLevel}`);

  const stats = createDetailColourStats();
  const deltaAt = (years: number): number => detailColourStats(model, years, display, light, stats).deltaE00VsToday;

  const years: number[] = [];
  for (let i = 0; i < count; i++) years.push(-pastYears + ((pastYears + futureYears) * i) / (count - 1));
  if (!years.includes(0)) years.push(0);
  years.sort((a, b) => a - b);
  // The band costs two more passes and a bootstrap percentile per time: it is computed at every
  // BAND_STRIDE-th sample (and today and the ends) and its offsets from the central ΔE00
  // interpolated between them (the band is smooth in time).
  const samples: TimelineSample[] = [];
  for (let i = 0; i < years.length; i++) {
    const y = years[i];
    detailColourStats(model, y, display, light, stats);
    const sample = { years: y, doseLuxHours: stats.doseLuxHours, deltaE00: stats.deltaE00VsToday, extrapolated: stats.extrapolated };
    if (i % BAND_STRIDE !== 0 && i !== years.length - 1 && y !== 0) samples.push({ ...sample, deltaE00Lower: NaN, deltaE00Upper: NaN });
    else {
      const band = detailColourBand(model, y, display, light, bandLevel, {}, stats);
      samples.push({ ...sample, deltaE00Lower: band.lower, deltaE00Upper: band.upper });
    }
    yield;
  }
  fillBandGaps(samples);

  // First future crossing of the JND, refined by bisection between the bracketing samples.
  let noticeableAtYears: number | null = null;
  for (let i = 1; i < samples.length; i++) {
    const prev = samples[i - 1];
    const cur = samples[i];
    if (cur.years <= 0 || cur.deltaE00 < jnd) continue;
    let lo = Math.max(0, prev.years);
    let hi = cur.years;
    for (let it = 0; it < 40 && hi - lo > 1e-6 * Math.max(1, hi); it++) {
      const mid = 0.5 * (lo + hi);
      if (deltaAt(mid) >= jnd) hi = mid;
      else lo = mid;
      if (it % 2 === 1) yield;
    }
    noticeableAtYears = hi;
    break;
  }
  return {
    pastYears,
    futureYears,
    extrapolatedFromYears,
    noticeableAtYears,
    todayDoseLuxHours: model.todayDoseLuxHours,
    jndDeltaE: jnd,
    bandLevel,
    kinetics: model.dyes.map((c) => ({ dyeId: c.dyeId, family: c.kineticsName })),
    display: { ...display },
    samples,
  };
}
