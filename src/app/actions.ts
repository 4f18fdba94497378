// What the visitor's controls, the automation API and the kiosk do to the app state, as pure
// functions from one state to the next. The page follows the state through one subscriber
// (viewSync.ts), so no caller has to remember which widgets to refresh.
import { cctFromXyMcCamy, lightWhiteXyz, xyzToXy } from '../colour';
import { defaultAppearance, isModeName, MODE_NAMES, type AdaptationSetting, type LightSetting, type ModeName } from '../render/modes';
import { MODE_REGISTRY, timelineMode } from '../render/modeRegistry';
import type { AppState, CompareState, OpenObject } from './appState';
import type { CompareSetting, ModeOptions } from './api';

/** A visitor pressed a mode button: the timeline jumps where the mode reads time. */
export function chooseMode(s: AppState, mode: ModeName, photoId: string | null = null): AppState {
  const t = s.object ? MODE_REGISTRY[mode].enterTime(s.appearance.timeYears, s.object.timeline) : mode === 'original' ? 0 : s.appearance.timeYears;
  return { ...s, appearance: { ...s.appearance, mode, photoId, timeYears: t } };
}

/** The timeline moved: away from "today" the original mode gives way to the restored/faded one. */
export function scrubTime(s: AppState, years: number): AppState {
  let mode = s.appearance.mode;
  if (mode === 'original' && Math.abs(years) > 0.05 && s.object) mode = timelineMode(s.object.summary);
  return { ...s, appearance: { ...s.appearance, timeYears: years, mode } };
}

/** A colour temperature on its own locus (the slider), or a preset's named spectrum. */
export function setKelvin(s: AppState, kelvin: number, spd?: string): AppState {
  const { spd: _drop, ...rest } = s.appearance.light;
  void _drop;
  return { ...s, appearance: { ...s.appearance, light: { ...rest, kelvin, ...(spd ? { spd } : {}) } } };
}

export function setAdaptation(s: AppState, adaptation: AdaptationSetting): AppState {
  if (adaptation?.mode !== 'camera' && !(adaptation?.mode === 'eye' && (adaptation.transform === 'cat16' || adaptation.transform === 'bradford'))) {
    throw new Error(`adaptation must be { mode: 'camera' } or { mode: 'eye', transform: 'cat16' | 'bradford' }, got ${JSON.stringify(adaptation)}`);
  }
  if (adaptation.mode === 'eye' && adaptation.degree !== undefined && !(adaptation.degree >= 0 && adaptation.degree <= 1)) {
    throw new Error(`adaptation.degree must be 0..1, got ${adaptation.degree}`);
  }
  return { ...s, appearance: { ...s.appearance, adaptation: { ...adaptation } } };
}

export function setDiffuseOnly(s: AppState, on: boolean): AppState {
  return { ...s, appearance: { ...s.appearance, diffuseOnly: on } };
}

/** The compare button: today on the right; from the original mode, the restored past on the left. */
export function toggleCompare(s: AppState, on: boolean): AppState {
  const compare: CompareState | null = on ? { mode: 'original', timeYears: 0, photoId: null, split: 0.5 } : null;
  let appearance = s.appearance;
  if (on && appearance.mode === 'original' && s.object) {
    appearance = { ...appearance, mode: timelineMode(s.object.summary), timeYears: -s.object.timeline.pastYears };
  }
  return { ...s, compare, appearance };
}

export function setSplit(s: AppState, fraction: number): AppState {
  if (!s.compare) return s;
  return { ...s, compare: { ...s.compare, split: Math.min(0.98, Math.max(0.02, fraction)) } };
}

/** A mode the open object cannot show: the message names the evidence it lacks. */
export class ModeUnavailableError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ModeUnavailableError';
  }
}

/** Refuses an unknown mode, one the open object has no evidence for, and a photo it does not have. */
function checkMode(s: AppState, mode: ModeName, photoId?: string | null): void {
  if (!isModeName(mode)) throw new Error(`unknown mode "${String(mode)}" (one of ${MODE_NAMES.join(', ')})`);
  const o = s.object;
  if (!o) return;
  const def = MODE_REGISTRY[mode];
  if (!def.available(o.summary)) throw new ModeUnavailableError(`mode "${mode}" is not available for ${o.scene.title}: it needs ${def.needs}`);
  if (mode === 'reference' && photoId && !o.summary.photos.some((p) => p.id === photoId)) {
    throw new ModeUnavailableError(`${o.scene.title} has no photo "${photoId}" (photos: ${o.summary.photos.map((p) => p.id).join(', ')})`);
  }
}

/** The years the open object's timeline shows: from "made" to its last future step. */
export function clampTime(s: AppState, years: number): number {
  const tl = s.object?.timeline;
  return tl ? Math.min(tl.futureYears, Math.max(-tl.pastYears, years)) : years;
}

/** window.fadeatlas.setMode: the mode and its options, the time as it was. */
export function setModeFromApi(s: AppState, mode: ModeName, options: ModeOptions = {}): AppState {
  checkMode(s, mode, options.photoId);
  const a = s.appearance;
  return {
    ...s,
    appearance: {
      ...a,
      mode,
      photoId: options.photoId ?? (mode === 'reference' ? a.photoId : null),
      diffuseOnly: options.diffuseOnly ?? a.diffuseOnly,
      overlay: options.overlay ?? a.overlay,
      mockupVariant: options.mockupVariant ?? a.mockupVariant,
      mockupId: options.mockupId ?? null,
    },
  };
}

export function setTimeFromApi(s: AppState, years: number): AppState {
  if (!Number.isFinite(years)) throw new Error(`setTime needs a finite number of years, got ${years}`);
  return { ...s, appearance: { ...s.appearance, timeYears: clampTime(s, years) } };
}

/**
 * window.fadeatlas.setLight: a colour temperature (on its own locus) or a spectrum (a CIE name or a
 * measured SPD, whose nominal kelvin is its CCT). A kelvin without a spectrum drops the spectrum.
 */
export function setLightFromApi(s: AppState, light: Partial<LightSetting>): AppState {
  const { spd: previous, ...current } = s.appearance.light;
  const next: LightSetting = { ...current, ...light };
  if (light.spd === undefined && light.kelvin === undefined && previous !== undefined) next.spd = previous;
  if (next.spd !== undefined) {
    // Refuses an unknown name or a malformed SPD by field (light.spd …).
    const white = lightWhiteXyz({ spd: next.spd });
    if (light.kelvin === undefined) next.kelvin = Math.round(cctFromXyMcCamy(xyzToXy(white)));
  }
  if (!(next.kelvin >= 1500 && next.kelvin <= 20000)) throw new Error(`light kelvin must be 1500-20000, got ${next.kelvin}`);
  if (!(next.intensity >= 0)) throw new Error(`light intensity must be >= 0, got ${next.intensity}`);
  if (next.environment !== undefined && !(next.environment >= 0 && next.environment <= 10)) throw new Error(`light environment must be 0-10 (0: off, the paper's reproduction), got ${next.environment}`);
  return { ...s, appearance: { ...s.appearance, light: next } };
}

export function setCompareFromApi(s: AppState, c: CompareSetting | null): AppState {
  if (c) checkMode(s, c.mode, c.photoId);
  return { ...s, compare: c ? { mode: c.mode, timeYears: clampTime(s, c.timeYears ?? 0), photoId: c.photoId ?? null, split: c.split ?? 0.5 } : null };
}

/** One step of the kiosk's attract sweep (years rounded to the timeline's step by the caller). */
export function kioskSweep(s: AppState, years: number): AppState {
  if (!s.object) return s;
  if (years === s.appearance.timeYears && s.appearance.mode !== 'original') return s;
  const mode = s.appearance.mode === 'original' ? timelineMode(s.object.summary) : s.appearance.mode;
  return { ...s, appearance: { ...s.appearance, mode, timeYears: years } };
}

/** The kiosk's idle reset: the start state, keeping the light. */
export function kioskReset(s: AppState): AppState {
  return { ...s, compare: null, appearance: { ...defaultAppearance(), light: s.appearance.light } };
}

/** A newly opened object: today in the original mode, under the object's own key light. */
/** The appearance an object opens with: the original mode, today, its own key light's kelvin (if it states one). */
export function openingAppearance(s: AppState, manifest: OpenObject['scene']['manifest']): AppState['appearance'] {
  const kelvin = manifest.lights?.find((l) => l.type !== 'ambient')?.kelvin ?? s.appearance.light.kelvin;
  return { ...s.appearance, mode: 'original', photoId: null, timeYears: 0, light: { ...s.appearance.light, kelvin } };
}

export function objectOpened(s: AppState, object: OpenObject, notes: string[]): AppState {
  return { ...s, object, compare: null, errors: notes, appearance: openingAppearance(s, object.scene.manifest) };
}
