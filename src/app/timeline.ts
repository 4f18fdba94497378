// What the visitor controls offer for an open object: its timeline (from the spectral model when it
// has one, else from its date) and its mode buttons (from the mode registry and its evidence).
import { yearsFromDose, type DisplayConditions } from '../spectral';
import type { MadeFrom } from '../spectral/timeline';
import type { ObjectManifest } from '../dataset';
import { MODE_NAMES } from '../render/modes';
import { MODE_REGISTRY, type EvidenceSummary } from '../render/modeRegistry';
import { STRINGS } from '../ui/strings';
import type { ModeChoice, TimelineConfig } from '../ui/visitorPanel';
import type { LoadedSpectralEvidence } from './evidence/spectral';

const CURRENT_YEAR = new Date().getFullYear();

export function timelineFor(manifest: ObjectManifest, spectral: LoadedSpectralEvidence | null, display: DisplayConditions): TimelineConfig {
  const madeYear = Number.parseInt(manifest.date ?? '', 10);
  const madeLabel = Number.isFinite(madeYear) ? STRINGS.timeMade(String(madeYear)) : STRINGS.timeMade('?');
  const tl = spectral?.timeline;
  if (tl) {
    const s = tl.samples;
    return {
      curve: { years: s.map((x) => x.years), deltaE00: s.map((x) => x.deltaE00), lower: s.map((x) => x.deltaE00Lower), upper: s.map((x) => x.deltaE00Upper), level: tl.bandLevel },
      madeFrom: spectral ? madeFromText(spectral.model.madeFrom) : undefined,
      pastYears: Math.round(tl.pastYears * 10) / 10,
      futureYears: Math.round(tl.futureYears * 10) / 10,
      madeLabel,
      extrapolatedFromYears: tl.extrapolatedFromYears < tl.futureYears ? Math.max(-tl.pastYears, tl.extrapolatedFromYears) : null,
      noticeableAtYears: tl.noticeableAtYears,
      displayLux: display.illuminanceLux,
    };
  }
  let pastYears = Number.isFinite(madeYear) ? Math.max(1, CURRENT_YEAR - madeYear) : 30;
  if (spectral) pastYears = Math.max(0.5, yearsFromDose(display, spectral.todayDoseLuxHours));
  return {
    pastYears: Math.round(pastYears * 10) / 10,
    futureYears: Math.max(10, Math.round(pastYears)),
    madeLabel,
    extrapolatedFromYears: null,
    noticeableAtYears: null,
    displayLux: display.illuminanceLux,
  };
}

/** How "made" was placed, in the visitor's words. */
export function madeFromText(made: MadeFrom): string {
  if (made.kind === 'protected') return STRINGS.madeFromProtected(made.evidence);
  return made.kind === 'kinetics' ? STRINGS.madeFromKinetics : STRINGS.madeFromDetail;
}

const lightName = (l: { kelvin: number; locus: string } | { cie: string }): string => ('cie' in l ? `CIE ${l.cie}` : `${l.kelvin} K ${l.locus}`);

/** The "about the model" paragraphs: reciprocity always; kinetics, band and "made" where a spectral model exists. */
export function modelNotesFor(manifest: ObjectManifest, spectral: LoadedSpectralEvidence | null): string[] {
  const notes = [STRINGS.modelReciprocity];
  const w = manifest.ageing?.spectralWeighting;
  notes.push(w ? STRINGS.modelWeighting(lightName(w.lamp), lightName(w.display), w.bPerNm, w.source ?? '') : STRINGS.modelUnweighted);
  if (spectral) {
    const choice = spectral.model.mixingChoice;
    const rmse = (v: number | null): string | null => (v === null ? null : v < 1e-3 ? v.toExponential(1) : v.toFixed(4));
    if (choice.arealSeriesRmse !== null) {
      const stated = choice.requested !== 'auto';
      notes.push(choice.mixing === 'ks'
        ? STRINGS.modelMixingKs(rmse(choice.ksSeriesRmse)!, rmse(choice.arealSeriesRmse)!, !!spectral.model.ks?.composition.product, stated)
        : STRINGS.modelMixingAreal(rmse(choice.ksSeriesRmse), rmse(choice.arealSeriesRmse)!, stated));
    }
    notes.push(STRINGS.modelKinetics(spectral.model.dyes.map((c) => `${c.dyeId}: ${c.kineticsName}`).join(', ')));
    const yellowing = manifest.ageing?.substrateYellowing;
    if (yellowing) {
      notes.push(spectral.model.yellowing?.applied
        ? STRINGS.modelYellowing(yellowing.ageYears, yellowing.ksAt400NmPerYear.toExponential(1), yellowing.source ?? '')
        : STRINGS.modelYellowingNotApplied(yellowing.ageYears));
    } else notes.push(STRINGS.modelNoYellowing);
    const combined = spectral.model.today.combination;
    if (combined?.kind === 'most-pinned') {
      const mlxh = (v: number): string => `${(v / 1e6).toFixed(2)} Mlx h`;
      notes.push(STRINGS.modelDoseDisagreement(spectral.model.today.perDye.map((d) => `${d.dyeId} ${mlxh(d.doseLuxHours)}`).join(', '), combined.dyeId, mlxh(combined.weightedLuxHours)));
    }
    notes.push(STRINGS.modelBand(spectral.timeline.bandLevel));
    notes.push(madeFromText(spectral.model.madeFrom));
    const s = spectral.sample;
    if (s) notes.push(STRINGS.modelSample(s.stride, spectral.model.width, spectral.model.height, s.fullWidth, s.fullHeight, s.fullBytes));
  }
  return notes;
}

/** One button per available mode (reference: one per photo), in MODE_NAMES order. */
export function modeChoicesFor(evidence: EvidenceSummary): ModeChoice[] {
  const out: ModeChoice[] = [];
  for (const mode of MODE_NAMES) {
    const def = MODE_REGISTRY[mode];
    if (!def.available(evidence)) continue;
    const text = STRINGS.modes[mode];
    for (const c of def.choices(evidence)) {
      if (mode === 'reference' && c.photoId) {
        const p = evidence.photos.find((x) => x.id === c.photoId);
        const side = p?.side === 'reverse' ? ' (reverse)' : '';
        out.push({ mode, photoId: c.photoId, label: `${text.label} ${p?.date ?? c.photoId}${side}`, help: text.help });
      } else out.push({ mode, label: text.label, help: text.help });
    }
  }
  return out;
}

/** The button for a mode (and photo), or undefined when the object offers none. */
export function choiceFor(choices: readonly ModeChoice[], mode: string, photoId: string | null): ModeChoice | undefined {
  return choices.find((c) => c.mode === mode && (mode !== 'reference' || !photoId || c.photoId === photoId));
}
