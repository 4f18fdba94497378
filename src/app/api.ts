// The automation API on window.fadeatlas: kiosk controllers and tests drive the app through it.
// Names are a contract (README "Automation API"); extend, never rename.
import type { AdaptationSetting, LightSetting, ModeName } from '../render/modes';
import type { RenderStats } from '../render/stats';

export type { AdaptationSetting, LightSetting, ModeName, RenderStats };
export type PageState = 'loading' | 'ready' | 'error';

export interface AppStateSnapshot {
  state: PageState;
  objectId: string | null;
  objectTitle: string | null;
  mode: ModeName;
  diffuseOnly: boolean;
  timeYears: number;
  light: LightSetting;
  /** How colours are adapted to the light ('eye' by default: see README "Lights and adaptation"). */
  adaptation: AdaptationSetting;
  camera: { position: number[]; target: number[]; fovDeg: number };
  errors: string[];
}

export interface ObjectListing {
  id: string;
  title: string;
  path: string;
}

export interface ModeOptions {
  /** Reference mode: which photo (object.json photos[].id); default the first. */
  photoId?: string;
  /** Any mode's diffuse colour alone, unlit. */
  diffuseOnly?: boolean;
  /** Tint each segmented region (for checking the segmentation). */
  overlay?: boolean;
  /** Mockup mode: the mockup's own maps ('replace') or the atlas pattern with its colour statistics. */
  mockupVariant?: 'replace' | 'keepPattern';
  /** Mockup mode: a fixed mockup (object.json mockups[].id) instead of the timeline's choice. */
  mockupId?: string;
}

export interface CompareSetting {
  mode: ModeName;
  timeYears?: number;
  photoId?: string;
  /** 0..1 of the width where the wipe is; default 0.5. */
  split?: number;
}

export interface DebugHooks {
  (): { renderer: unknown; scene: unknown; camera: unknown; controls: unknown; objectRoot: unknown; contextLosses: number; contextRestores: number };
  /** Swaps the object's FugitiveMaterial for three.js's MeshPhysicalMaterial with anisotropy (the benchmark's baseline). */
  useReferenceMaterial(on: boolean): Promise<void>;
  /** Draws the next frame at full resolution and returns its pixels (RGBA, rows from the top, base64). */
  pixels(): Promise<{ width: number; height: number; rgbaBase64: string }>;
  /**
   * Issue 15 item 5: per textured mesh of the open object, its name, the glTF material it draws with
   * (null: the atlas-driven FugitiveMaterial, its footprint touches a fugitive region) and the material's
   * modelPbr feature bits (MODEL_PBR_BITS; 0 off) as drawn now.
   */
  meshMaterials(): { mesh: string; own: string | null; modelPbr: number; drawn: string }[];
  /** GPU bytes per live texture and geometry (as memory()). */
  gpuAssets(): { name: string; kind: 'texture' | 'geometry'; bytes: number }[];
  /** Live subscriptions: to the app state, to the viewer's frames and to object changes (teardown tests). */
  subscriptions(): { store: number; frame: number; object: number };
  /** Dropped folders held in memory, and whether the next object opens editable (leak tests). */
  session(): { droppedFolders: number; editable: boolean };
  /** Mounts the curator workbench (as ?curator=1 does, on the open object) and unmounts it. */
  mountCurator(): Promise<void>;
  unmountCurator(): void;
}

export interface FadeatlasApi {
  /** The first object with all its evidence loaded (page state 'ready'). */
  ready: Promise<void>;
  /**
   * performance.now() when the page's first object was first on screen: its mesh and atlas in the
   * original mode, drawn before its evidence (the spectral model) has loaded. Rejects as `ready` does
   * when the page cannot show it.
   */
  firstFrame: Promise<number>;
  getState(): AppStateSnapshot;
  listObjects(): ObjectListing[];
  loadObject(id: string): Promise<void>;
  /** Opens an object from files (an object folder's, paths from webkitRelativePath or the name). */
  openFiles(files: File[]): Promise<void>;
  setMode(mode: ModeName, options?: ModeOptions): void;
  /** Years relative to today; negative = past. */
  setTime(years: number): void;
  /** The key light: `{ kelvin }` on its own locus, or `{ spd }` (a CIE name such as 'LED-B2', or a measured `{ wavelengthsNm, values }`), plus intensity and type. */
  setLight(light: Partial<LightSetting>): void;
  /** 'camera' (the light's cast shows) or 'eye' (CAT16 or Bradford to the light's white; degree 0..1, default from the display illuminance). */
  setAdaptation(adaptation: AdaptationSetting): void;
  /** Display conditions (lux, hours/day, days/year) the timeline's years are read at. */
  setDisplay(display: { illuminanceLux: number; hoursPerDay: number; daysPerYear: number }): Promise<void>;
  /** The before/after wipe: the current state on the left, this one on the right (null: off). */
  setCompare(state: CompareSetting | null): void;
  /** Render counters, memory estimates, adaptive quality, and where the gallery environment came from ('file', 'prefiltered' in the page where the file could not be read, null while none is ready). */
  stats(): RenderStats & { environment: 'file' | 'prefiltered' | null };
  /** Hasler & Suesstrunk colourfulness of the rendered object alone (masked) and of the whole frame. */
  colourfulness(): Promise<{ object: number; frame: number }>;
  /** Renders one frame now and resolves when it is on screen. */
  frame(): Promise<void>;
  /** A link that reopens the current object, mode, time, light, camera and comparison. */
  shareUrl(): string;
  /** Kiosk status, or null outside kiosk mode. */
  kiosk(): { attracting: boolean; resets: number } | null;
  /** GPU memory estimate per live texture and geometry, largest first. */
  memory(): { name: string; kind: 'texture' | 'geometry'; bytes: number }[];
  /** For benchmarks and tests, not a stable contract: the three.js objects behind the view, plus hooks. */
  debug: DebugHooks;
}

declare global {
  interface Window {
    fadeatlas: FadeatlasApi;
  }
}
