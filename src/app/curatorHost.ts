// What the curator workbench (src/ui/curator, loaded only with ?curator=1) may reach in the running
// app: the viewer, the open object, the appearance state and a few mutations. It is the one seam
// between the visitor app and the curator tools, so both can change behind it.
import type { ObjectManifest } from '../dataset';
import type { Viewer } from '../render/viewer';
import type { ObjectScene } from '../render/objectScene';
import type { AppearanceState } from '../render/appearance';
import type { SpectralEvidence } from './targets';
import type { FadeatlasApi } from './api';
import type { DisplayConditions } from '../spectral';

export interface CuratorHost {
  viewer: Viewer;
  api: FadeatlasApi;
  /** The element the curator panel mounts into (beside the canvas). */
  container: HTMLElement;
  current(): ObjectScene | null;
  spectral(): SpectralEvidence | null;
  appearance(): Readonly<AppearanceState>;
  /** Merges into the appearance state and redraws. */
  setAppearance(patch: Partial<AppearanceState>): void;
  /** Called after every successful object load (and once now, if one is open). */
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
  /** Sets them: the timeline, the spectral target and the mockup choice follow. Throws a RangeError on bad values. */
  setDisplay(display: DisplayConditions): void;
}
