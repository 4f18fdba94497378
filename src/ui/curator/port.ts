// What the curator workbench (loaded only with ?curator=1) needs of the running app, and nothing
// more: the app implements this port (src/app/curatorMount.ts), so ui/ never imports app/ and
// either side can change behind it.
import type { ObjectManifest } from '../../dataset';
import type { DisplayConditions } from '../../spectral';
import type { Viewer } from '../../render/viewer';
import type { ObjectScene } from '../../render/objectScene';
import type { LabStats } from '../../render/colourTransfer';
import type { AdaptationSetting, AppearanceState, LightSetting, ModeName } from '../../render/modes';

/** The init options a curator sees and can change (a part of src/init's InitCoreOptions; ui does not import init). */
export interface InitRunOptions {
  variant?: string;
  uv?: number;
  /** A fresh UV layout (xatlas). */
  unwrap?: boolean;
  atlasSize: number;
  metresPerUnit?: number;
}
export type InitRerunOptions = Partial<InitRunOptions>;

/** The model init made the open object from (a drop in this session): what init can run again with. */
export interface MadeModelInfo {
  /** The model's path in the drop. */
  name: string;
  objectId: string;
  variants: string[];
  /** UV sets every primitive of the model has. */
  uvSets: number[];
  /** The options the open object was made with. */
  options: InitRunOptions;
}


/** The open object's spectral model, as far as the curator reads it. */
export interface CuratorSpectral {
  todayDoseLuxHours: number;
  statsAt(regionIndex: number, tYears: number, light: LightSetting): LabStats | null;
}

export interface CuratorPort {
  viewer: Viewer;
  /** The element the curator panel mounts into (beside the canvas). */
  container: HTMLElement;
  current(): ObjectScene | null;
  spectral(): CuratorSpectral | null;
  appearance(): Readonly<AppearanceState>;
  /** Merges into the appearance state; the view follows. */
  setAppearance(patch: Partial<AppearanceState>): void;
  /** As the automation API's: throws on an unknown mode or a bad value. */
  setMode(mode: ModeName, options?: { photoId?: string; mockupId?: string }): void;
  setTime(years: number): void;
  setLight(light: Partial<LightSetting>): void;
  setAdaptation(adaptation: AdaptationSetting): void;
  colourfulness(): Promise<{ object: number; frame: number }>;
  /** A link that reopens what is shown. */
  shareUrl(): string;
  /** Called after every successful object load (and once now, if one is open); returns the unsubscribe. */
  onObjectChange(fn: (scene: ObjectScene) => void): () => void;
  /** Replaces the open object's segmentation labels, re-measures the regions and redraws. */
  setLabels(labels: Uint8Array): void;
  /** Replaces the open object's manifest (edited rules) without reloading its assets. */
  setManifest(manifest: ObjectManifest): void;
  requestRender(): void;
  /** Shows (or clears, with []) messages in the page's alert element. */
  alert(lines: string[]): void;
  /** The display conditions the timeline reads years at (object.json's until the curator changes them). */
  display(): DisplayConditions;
  /** Sets them: the timeline, the spectral target and the mockup choice follow once the timeline is rebuilt (the promise resolves then). Throws a RangeError on bad values. */
  setDisplay(display: DisplayConditions): Promise<void>;
  /** The open object's model, where init made it from a drop in this session; else null. */
  madeModel(): MadeModelInfo | null;
  /** Runs init again on that model with these options and opens what it makes (the page's progress line shows it); rejects as a drop would. */
  rerunInit(options: InitRerunOptions): Promise<void>;
}
