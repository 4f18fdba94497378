// window.fadeatlas: what kiosk controllers and tests drive the app through (README "Automation
// API"). Every call goes through the same state transitions as the visitor's controls.
import { collectStats, gpuBreakdown } from '../render/stats';
import { DEFAULT_ADAPTATION, DEFAULT_KEY_LIGHT } from '../render/modes';
import type { Viewer } from '../render/viewer';
import { virtualFolderCount } from '../render/virtualFiles';
import type { KioskController } from '../ui/kiosk';
import type { AppStateSnapshot, DebugHooks, FadeatlasApi } from './api';
import type { AppState } from './appState';
import type { Store } from './store';
import type { ObjectSession } from './objectSession';
import type { ReferenceSwitch } from './referenceMaterial';
import { setAdaptation, setCompareFromApi, setLightFromApi, setModeFromApi, setTimeFromApi } from './actions';
import { formatUrlState, type UrlState } from './urlState';
import { frameColourfulness, nextFramePixels } from './readBack';
import type { Stage } from './stage';

export interface ApiParts {
  ready: Promise<void>;
  firstFrame: Promise<number>;
  store: Store<AppState>;
  viewer: Viewer;
  session: ObjectSession;
  stage: Stage;
  reference: ReferenceSwitch;
  listObjects: FadeatlasApi['listObjects'];
  kiosk(): KioskController | null;
  /** The curator workbench's mount and unmount (debug; teardown tests). */
  curator: { mount(): Promise<void>; unmount(): void; mounted(): boolean };
}

export function snapshotOf(s: AppState, viewer: Viewer): AppStateSnapshot {
  return {
    state: s.page,
    objectId: s.object?.scene.id ?? null,
    objectTitle: s.object?.scene.title ?? null,
    mode: s.appearance.mode,
    diffuseOnly: s.appearance.diffuseOnly,
    timeYears: s.appearance.timeYears,
    light: { ...s.appearance.light },
    adaptation: { ...s.appearance.adaptation },
    camera: { position: viewer.camera.position.toArray(), target: viewer.controls.target.toArray(), fovDeg: viewer.camera.fov },
    errors: [...s.errors],
  };
}

/** The link's object: the `?object=` it was opened by (an index id or a path); a dropped one's id. */
function linkObject(s: AppState): string | undefined {
  const o = s.object;
  if (!o) return undefined;
  return o.pickerValue.startsWith('dropped:') ? o.scene.id : o.pickerValue;
}

export function shareUrlOf(s: AppState, viewer: Viewer): string {
  const a = s.appearance;
  const u: UrlState = {
    object: linkObject(s),
    mode: a.mode,
    photo: a.photoId ?? undefined,
    diffuse: a.diffuseOnly || undefined,
    t: a.timeYears,
    kelvin: a.light.kelvin,
    spd: typeof a.light.spd === 'string' ? a.light.spd : undefined,
    adaptation: a.adaptation,
    camera: {
      position: viewer.camera.position.toArray() as [number, number, number],
      target: viewer.controls.target.toArray() as [number, number, number],
    },
  };
  const c = s.compare;
  if (c) u.compare = { mode: c.mode, t: c.timeYears, photo: c.photoId ?? undefined, split: c.split };
  return `${location.origin}${location.pathname}?${formatUrlState(u)}`;
}

export function createAutomationApi(p: ApiParts): FadeatlasApi {
  const { store, viewer, session } = p;
  const debug: DebugHooks = Object.assign(
    () => ({
      renderer: viewer.renderer,
      scene: viewer.scene,
      camera: viewer.camera,
      controls: viewer.controls,
      objectRoot: store.get().object?.scene.root,
      contextLosses: viewer.contextLosses,
      contextRestores: viewer.contextRestores,
    }),
    {
      useReferenceMaterial: async (on: boolean) => {
        const object = store.get().object;
        if (!object) return;
        await p.reference.use(object.scene, on);
        viewer.requestRender();
      },
      meshMaterials: () => {
        const scene = store.get().object?.scene;
        if (!scene) return [];
        return scene.meshes.map((m, i) => ({
          mesh: m.name,
          own: scene.ownMaterials[i],
          modelPbr: scene.materials[i].features.modelPbr,
          drawn: (m.material as { name: string }).name,
        }));
      },
      gpuAssets: () => gpuBreakdown(viewer),
      pixels: () => nextFramePixels(viewer),
      subscriptions: () => ({ store: store.subscriberCount, frame: viewer.frameListenerCount, object: session.objectListenerCount }),
      session: () => ({ droppedFolders: virtualFolderCount(), editable: session.editable }),
      mountCurator: () => p.curator.mount(),
      unmountCurator: () => p.curator.unmount(),
    },
  );
  return {
    ready: p.ready,
    firstFrame: p.firstFrame,
    getState: () => snapshotOf(store.get(), viewer),
    listObjects: p.listObjects,
    loadObject: (id) => session.loadObject(id),
    openFiles: (files) => session.openDropped(files.map((f) => ({ path: (f as File & { webkitRelativePath?: string }).webkitRelativePath || f.name, file: f }))),
    setMode: (mode, options = {}) => store.update((s) => setModeFromApi(s, mode, options)),
    setTime: (years) => store.update((s) => setTimeFromApi(s, years)),
    setLight: (light) => store.update((s) => setLightFromApi(s, light)),
    setAdaptation: (adaptation) => store.update((s) => setAdaptation(s, adaptation)),
    setDisplay: (d) => session.setDisplay(d),
    setCompare: (c) => store.update((s) => setCompareFromApi(s, c)),
    stats: () => ({ ...collectStats(viewer), environment: p.stage.environmentSource }),
    colourfulness: async () => (store.get().object ? frameColourfulness(viewer, [p.stage.plinth]) : { object: 0, frame: 0 }),
    frame: () => viewer.nextFrame({ still: true }),
    shareUrl: () => shareUrlOf(store.get(), viewer),
    kiosk: () => {
      const k = p.kiosk();
      return k ? { attracting: k.attracting, resets: k.resets } : null;
    },
    memory: () => gpuBreakdown(viewer),
    debug,
  };
}

/** The API of a page that cannot draw (no WebGL 2): it reports the error state and refuses the rest. */
export function unavailableApi(errors: string[]): FadeatlasApi {
  const fail = (): never => {
    throw new Error(errors.join(' '));
  };
  const ready = Promise.reject(new Error(errors.join(' ')));
  ready.catch(() => undefined);
  const snapshot: AppStateSnapshot = {
    state: 'error',
    objectId: null,
    objectTitle: null,
    mode: 'original',
    diffuseOnly: false,
    timeYears: 0,
    light: { ...DEFAULT_KEY_LIGHT },
    adaptation: { ...DEFAULT_ADAPTATION },
    camera: { position: [0, 0, 0], target: [0, 0, 0], fovDeg: 35 },
    errors,
  };
  const debug = Object.assign(fail, { useReferenceMaterial: fail, meshMaterials: fail, pixels: fail, gpuAssets: fail, subscriptions: fail, session: fail, mountCurator: fail, unmountCurator: fail }) as DebugHooks;
  const firstFrame = ready.then(() => 0);
  firstFrame.catch(() => undefined);
  return {
    ready,
    firstFrame,
    getState: () => ({ ...snapshot, errors: [...errors] }),
    listObjects: () => [],
    loadObject: fail,
    openFiles: fail,
    setMode: fail,
    setTime: fail,
    setLight: fail,
    setDisplay: fail,
    setAdaptation: fail,
    setCompare: fail,
    stats: fail,
    colourfulness: fail,
    frame: fail,
    shareUrl: fail,
    kiosk: () => null,
    memory: () => [],
    debug,
  };
}
