// Composition root: builds the viewer, reads the object index, opens the requested object and
// publishes window.fadeatlas. A failed object load shows why and keeps the object already open.
import {
  AmbientLight,
  CylinderGeometry,
  Mesh,
  MeshStandardMaterial,
  SpotLight,
  type Group,
} from 'three';
import { Viewer } from '../render/viewer';
import { openObjectScene, type ObjectScene } from '../render/objectScene';
import { STRINGS } from '../ui/strings';
import { fetchIndex, fetchManifest, resolveObjectRequest, ObjectLoadError, type IndexEntry } from './objectSource';
import type { AppStateSnapshot, FadeatlasApi, LightSetting, ModeName, PageState, RenderStats } from './api';
import { collectStats } from '../render/stats';

interface AppModel {
  state: PageState;
  index: IndexEntry[];
  current: ObjectScene | null;
  mode: ModeName;
  diffuseOnly: boolean;
  timeYears: number;
  light: LightSetting;
  errors: string[];
}

function setPageState(state: PageState): void {
  document.documentElement.dataset.state = state;
}

function element<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html lacks #${id}`);
  return el as T;
}

export async function boot(): Promise<void> {
  setPageState('loading');
  const alertBox = element<HTMLDivElement>('alert');
  const picker = element<HTMLSelectElement>('object-picker');
  const meta = element<HTMLParagraphElement>('object-meta');
  const summary = element<HTMLParagraphElement>('scene-summary');
  const canvas = element<HTMLCanvasElement>('canvas');

  let resolveReady!: () => void;
  let rejectReady!: (e: unknown) => void;
  const ready = new Promise<void>((ok, fail) => {
    resolveReady = ok;
    rejectReady = fail;
  });
  ready.catch(() => undefined); // the page shows the error; an unawaited ready must not be "unhandled"

  const model: AppModel = {
    state: 'loading',
    index: [],
    current: null,
    mode: 'original',
    diffuseOnly: false,
    timeYears: 0,
    light: { kelvin: 3500, intensity: 3, type: 'spot' },
    errors: [],
  };
  let viewer: Viewer | null = null;

  const showAlert = (lines: string[]): void => {
    model.errors = lines;
    alertBox.textContent = lines.join('\n');
    alertBox.hidden = lines.length === 0;
  };

  const setState = (s: PageState): void => {
    model.state = s;
    setPageState(s);
  };

  async function loadObject(id: string): Promise<void> {
    if (!viewer) throw new Error('the viewer is not running');
    const v = viewer;
    const entry = resolveObjectRequest(id, model.index);
    const previous = model.current;
    const wasReady = model.state === 'ready';
    setState('loading');
    summary.textContent = STRINGS.summaryLoading(entry.title);
    try {
      const { manifest, baseUrl } = await fetchManifest(entry);
      const scene = await openObjectScene(manifest, baseUrl, v.renderer);
      if (previous) {
        v.scene.remove(previous.root);
        previous.dispose();
      }
      model.current = scene;
      v.scene.add(scene.root);
      v.frameObject(scene.root, manifest.camera ? { ...manifest.camera } : undefined);
      picker.value = entry.id;
      meta.textContent = [manifest.date, manifest.credits].filter(Boolean).join(' · ');
      summary.textContent = STRINGS.summaryReady(manifest.title);
      showAlert([]);
      await v.nextFrame();
      setState('ready');
    } catch (e) {
      const lines = e instanceof ObjectLoadError ? [STRINGS.loadFailed, ...e.lines] : [STRINGS.loadFailed, String((e as Error)?.message ?? e)];
      if (previous) lines.push(STRINGS.keptPrevious);
      showAlert(lines);
      if (previous && previous === model.current) {
        picker.value = previous.id;
        summary.textContent = STRINGS.summaryReady(previous.title);
      }
      setState(wasReady || previous ? 'ready' : 'error');
      v.requestRender();
      throw e;
    }
  }

  const snapshot = (): AppStateSnapshot => ({
    state: model.state,
    objectId: model.current?.id ?? null,
    objectTitle: model.current?.title ?? null,
    mode: model.mode,
    diffuseOnly: model.diffuseOnly,
    timeYears: model.timeYears,
    light: { ...model.light },
    camera: viewer
      ? {
          position: viewer.camera.position.toArray(),
          target: viewer.controls.target.toArray(),
          fovDeg: viewer.camera.fov,
        }
      : { position: [0, 0, 0], target: [0, 0, 0], fovDeg: 35 },
    errors: [...model.errors],
  });

  const api: FadeatlasApi = {
    ready,
    getState: snapshot,
    listObjects: () => model.index.map((e) => ({ id: e.id, title: e.title, path: e.path })),
    loadObject,
    stats: (): RenderStats =>
      viewer
        ? collectStats(viewer)
        : { frameMs: 0, drawCalls: 0, triangles: 0, textures: 0, geometries: 0, gpuBytesEstimate: 0, jsHeapBytes: null },
    frame: () => (viewer ? viewer.nextFrame() : Promise.resolve()),
  };
  window.fadeatlas = api;

  try {
    try {
      viewer = new Viewer(canvas);
    } catch (e) {
      throw new Error(`${STRINGS.webglMissing} (${(e as Error).message})`);
    }
    addStage(viewer);
    model.index = await fetchIndex();
    for (const entry of model.index) {
      const option = document.createElement('option');
      option.value = entry.id;
      option.textContent = entry.title;
      picker.append(option);
    }
    picker.addEventListener('change', () => {
      void loadObject(picker.value).catch(() => undefined);
    });
    const requested = new URLSearchParams(location.search).get('object');
    const first = requested ?? model.index[0]?.id;
    if (!first) throw new Error(STRINGS.noObjects);
    await loadObject(first);
    resolveReady();
  } catch (e) {
    if (!model.errors.length) showAlert([String((e as Error)?.message ?? e)]);
    setState('error');
    rejectReady(e);
  }
}

/** The display plinth and the light set that frame every object. */
function addStage(viewer: Viewer): Group | void {
  const plinth = new Mesh(
    new CylinderGeometry(0.6, 0.6, 0.04, 64),
    new MeshStandardMaterial({ color: 0x3a3d44, roughness: 0.9 }),
  );
  plinth.name = 'plinth';
  plinth.position.y = -0.02;
  viewer.scene.add(plinth);
  const spot = new SpotLight(0xffe2c0, 40, 0, Math.PI / 6, 0.4, 2);
  spot.position.set(1.5, 3, 2.5);
  spot.name = 'key-spot';
  viewer.scene.add(spot, spot.target);
  viewer.scene.add(new AmbientLight(0xffffff, 0.35));
}
