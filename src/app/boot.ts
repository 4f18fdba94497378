// Composition root: builds the viewer, the app state and its one view-sync subscriber, the visitor
// controls, the object session, the automation API, and kiosk or curator mode when asked for;
// then opens the requested object. Each part lives in its own module; this file only joins them.
import { Viewer } from '../render/viewer';
import { parseQuality } from '../render/adaptiveQuality';
import { setActiveBudget } from '../render/budgetState';
import type { GpuCopyPreference } from '../render/gpuTextures';
import type { ObjectScene } from '../render/objectScene';
import { STRINGS } from '../ui/strings';
import { createVisitorPanel } from '../ui/visitorPanel';
import { createDetailPanel } from '../ui/detailPanel';
import { createAboutPanel } from '../ui/aboutPanel';
import type { KioskController } from '../ui/kiosk';
import { chooseMode, openingAppearance, scrubTime, setDiffuseOnly, setKelvin, setSplit, toggleCompare } from './actions';
import { initialState } from './appState';
import { createAutomationApi, unavailableApi } from './automationApi';
import { createCompareWipe } from './compareWipe';
import { createCuratorMount } from './curatorMount';
import { installDropTarget } from './dropTarget';
import { droppedModel, type InitRerunOptions } from './droppedModel';
import type { MadeModels } from './curatorMount';
import type { DroppedFile } from './droppedObject';
import { createInitStatus } from './initStatus';
import { startKioskMode } from './kioskMode';
import { fetchIndex, type IndexEntry } from './objectSource';
import { createObjectPicker } from './objectPicker';
import { createObjectSession } from './objectSession';
import { applyStaticStrings, element, pageElements, setPageState } from './pageShell';
import { createReferenceSwitch } from './referenceMaterial';
import { createStage } from './stage';
import { createStore } from './store';
import { applyUrlState, parseUrlState } from './urlState';
import { createViewSync } from './viewSync';
import { noTargets } from './evidence';
import { applyAppearance } from '../render/appearance';
import { displayOf } from '../dataset';

export async function boot(): Promise<void> {
  setPageState('loading');
  applyStaticStrings();
  const page = pageElements();
  const params = new URLSearchParams(location.search);
  const kioskMode = params.get('kiosk') === '1';
  const curatorMode = params.get('curator') === '1';
  // ?gpuCopies=off|astc4x4|bc7 (diagnosis and tests): which block-compressed copies to sample.
  const g = params.get('gpuCopies');
  const gpuCopies: GpuCopyPreference = g === 'off' || g === 'astc4x4' || g === 'bc7' ? g : 'auto';

  let viewer: Viewer;
  try {
    // ?quality=auto|full|0.25..1: adaptive resolution while the view moves; a kiosk aims at 60 fps.
    viewer = new Viewer(page.canvas, { quality: parseQuality(params.get('quality')), frameBudgetMs: kioskMode ? 1000 / 60 : 1000 / 30 });
  } catch (e) {
    const lines = [`${STRINGS.webglMissing} (${(e as Error).message})`];
    page.alertBox.textContent = lines.join('\n');
    page.alertBox.hidden = false;
    setPageState('error');
    window.fadeatlas = unavailableApi(lines);
    return;
  }

  const store = createStore(initialState());
  const stage = createStage(viewer);
  const reference = createReferenceSwitch();
  let index: IndexEntry[] = [];
  let kiosk: KioskController | null = null;
  const resetView = (scene: ObjectScene | undefined = store.get().object?.scene): void => {
    if (scene) viewer.frameObject(scene.root, scene.manifest.camera ? { ...scene.manifest.camera } : undefined);
  };
  let firstFrameOk!: (at: number) => void;
  let firstFrameFail!: (e: unknown) => void;
  const firstFrame = new Promise<number>((ok, fail) => ((firstFrameOk = ok), (firstFrameFail = fail)));
  firstFrame.catch(() => undefined);
  const session = createObjectSession({
    viewer,
    store,
    index: () => index,
    editable: curatorMode,
    gpuCopies,
    onClose: (scene) => reference.release(scene),
    frame: resetView,
    // The manifest is valid: the gallery environment (read at boot) is awaited beside the object's files.
    willOpen: () => stage.prepare(store.get().appearance.light),
    // The first object on screen before its evidence: the scan alone, in the original mode, under the key light.
    preview: (scene) => {
      const appearance = openingAppearance(store.get(), scene.manifest);
      applyAppearance(scene, scene.materials, appearance, noTargets(), displayOf(scene.manifest).illuminanceLux);
      stage.sync(appearance.light, scene);
      resetView(scene);
    },
    firstFrame: () => firstFrameOk(performance.now()),
  });
  const act = (fn: Parameters<typeof store.update>[0]): void => store.update(fn);
  const panel = createVisitorPanel(page.controls, {
    onMode: (c) => act((s) => chooseMode(s, c.mode, c.photoId ?? null)),
    onTime: (years) => act((s) => scrubTime(s, years)),
    onKelvin: (kelvin, spd) => act((s) => setKelvin(s, kelvin, spd)),
    onResetView: () => resetView(),
    onCompare: (on) => act((s) => toggleCompare(s, on)),
    onDiffuseOnly: (on) => act((s) => setDiffuseOnly(s, on)),
  });
  const detail = createDetailPanel(page.controls);
  const about = createAboutPanel(page.controls);
  const wipe = createCompareWipe(page.viewport, viewer, (f) => act((s) => setSplit(s, f)), () => store.get().compare?.split ?? null);
  const picker = createObjectPicker(page.picker, (id) => void session.loadObject(id).catch(() => undefined));
  const sync = createViewSync({ viewer, page, panel, detail, about, wipe, picker, stage });
  store.subscribe(sync);
  sync(store.get(), null);

  let readyOk!: () => void;
  let readyFail!: (e: unknown) => void;
  const ready = new Promise<void>((ok, fail) => ((readyOk = ok), (readyFail = fail)));
  ready.catch(() => undefined); // the page shows the error; an unawaited ready must not be "unhandled"
  // The model init last made an object of (a drop), kept so the curator can run init on it again
  // with other options; rerun is set once the drop target is installed.
  const made: MadeModels = { last: null, rerun: async () => { throw new Error('no model was dropped'); } };
  const curator = createCuratorMount({ viewer, viewport: page.viewport, store, session, api: () => api, made });
  const api = createAutomationApi({
    ready,
    firstFrame,
    store,
    viewer,
    session,
    stage,
    reference,
    listObjects: () => index.map((e) => ({ id: e.id, title: e.title, path: e.path })),
    kiosk: () => kiosk,
    curator,
  });
  window.fadeatlas = api;

  // After a lost WebGL context the open object (and the gallery environment) read their dropped pixels again before drawing.
  viewer.onContextRestore = async () => {
    try {
      await Promise.all([store.get().object?.scene.restorePixels(), stage.restore()]);
    } catch (e) {
      store.update((s) => ({ ...s, errors: [STRINGS.restoreFailed, String((e as Error)?.message ?? e)] }));
      throw e;
    }
  };

  try {
    // The gallery environment's file is read now, beside the page's index and the object's record
    // (issue 16: prefiltering the room in the page was about a third of the first frame on a software
    // rasteriser; that is now only the fallback where the file cannot be read).
    void stage.prepare(store.get().appearance.light);
    const site = await fetchIndex();
    index = site.entries;
    setActiveBudget(site.budget); // before any object is read
    picker.setEntries(index);
    if (kioskMode) element<HTMLElement>('open-files-label').hidden = true;
    else {
      const initStatus = createInitStatus(page.viewport);
      // A model alone is made into an object by init (in a Worker) and opened in the curator
      // workbench, to tune its regions and export the folder; the curator may run it again.
      const runInit = async (files: DroppedFile[], options?: InitRerunOptions): Promise<void> => {
        let name = '';
        try {
          name = droppedModel(files)?.path ?? '';
        } catch {
          // none or several models: openModel says so in the alert, keeping the open object
        }
        if (name) initStatus.start(name);
        try {
          const result = await session.openModel(files, (f, stage) => initStatus.progress(f, stage), options);
          initStatus.done(name, result.result.ms, result.manifest.regions?.length ?? 0, result.result.warnings);
          made.last = { files, name, objectId: result.manifest.id, variants: result.result.variants, uvSets: result.result.uvSets, options: result.result.options };
        } catch (e) {
          initStatus.fail();
          throw e;
        }
      };
      made.rerun = async (options) => {
        if (!made.last) throw new Error('no model was dropped in this session');
        await runInit(made.last.files, options);
      };
      // An object folder opens as it is; a model alone goes through init.
      const openFiles = async (files: DroppedFile[]): Promise<void> => {
        if (files.some((f) => f.path.split('/').pop() === 'object.json')) return session.openDropped(files);
        await runInit(files);
        try {
          await curator.mount();
        } catch (e) {
          store.update((st) => ({ ...st, errors: [STRINGS.curatorFailed, String((e as Error)?.message ?? e)] }));
          throw e;
        }
      };
      installDropTarget(element<HTMLInputElement>('open-files'), (files) => void openFiles(files).catch(() => undefined));
    }
    const url = parseUrlState(location.search);
    const first = url.object ?? index[0]?.id;
    if (!first) throw new Error(STRINGS.noObjects);
    await session.loadObject(first);
    applyUrlState(url, api, viewer);
    if (kioskMode) kiosk = startKioskMode({ params, viewer, store, session, indexIds: index.map((e) => e.id), gpuCopies, resetView: () => resetView() });
    if (curatorMode) await curator.mount();
    readyOk();
  } catch (e) {
    if (!store.get().errors.length) store.update((s) => ({ ...s, errors: [String((e as Error)?.message ?? e)] }));
    store.update((s) => ({ ...s, page: 'error' }));
    readyFail(e);
    firstFrameFail(e); // no effect once the first frame was shown
  }
}
