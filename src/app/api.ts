// The automation API on window.fadeatlas: kiosk controllers and tests drive the app through it.
// Names are a contract (README "Automation API"); extend, never rename.
export type ModeName = 'original' | 'mockup' | 'spectral' | 'reference' | 'future';
export type PageState = 'loading' | 'ready' | 'error';

export interface LightSetting {
  kelvin: number;
  intensity: number;
  type: 'spot' | 'directional' | 'point';
}

export interface AppStateSnapshot {
  state: PageState;
  objectId: string | null;
  objectTitle: string | null;
  mode: ModeName;
  diffuseOnly: boolean;
  timeYears: number;
  light: LightSetting;
  camera: { position: number[]; target: number[]; fovDeg: number };
  errors: string[];
}

export interface RenderStats {
  frameMs: number;
  drawCalls: number;
  triangles: number;
  textures: number;
  geometries: number;
  gpuBytesEstimate: number;
  jsHeapBytes: number | null;
}

export interface ObjectListing {
  id: string;
  title: string;
  path: string;
}

export interface FadeatlasApi {
  ready: Promise<void>;
  getState(): AppStateSnapshot;
  listObjects(): ObjectListing[];
  loadObject(id: string): Promise<void>;
  stats(): RenderStats;
  /** Renders one frame now and resolves when it is on screen. */
  frame(): Promise<void>;
}

declare global {
  interface Window {
    fadeatlas: FadeatlasApi;
  }
}
