// Opening objects: from the index (or an `?object=` path) or from dropped files. The new object is
// built beside the open one and replaces it only once everything it carries has loaded; a failed
// load shows why and keeps the object already open. Also the open object's in-place edits (the
// curator's labels, rules and display conditions).
import { doseLuxHoursPerYear, type DisplayConditions } from '../spectral';
import { displayOf, type ObjectManifest } from '../dataset';
import { openObjectScene, type ObjectScene } from '../render/objectScene';
import type { GpuCopyPreference } from '../render/gpuTextures';
import { releaseVirtualFolder } from '../render/virtualFiles';
import type { Viewer } from '../render/viewer';
import { STRINGS } from '../ui/strings';
import type { AppState, OpenObject } from './appState';
import type { Store } from './store';
import { objectOpened } from './actions';
import { loadEvidence, summarise, targetsOf, type EvidenceOutcome } from './evidence';
import { fetchManifest, resolveObjectRequest, ObjectLoadError, type IndexEntry } from './objectSource';
import { openDroppedFiles, type DroppedFile } from './droppedObject';
import { droppedModel, initDroppedModel, type InitRerunOptions, type MadeObject } from './droppedModel';
import { modeChoicesFor, timelineFor } from './timeline';

export interface ObjectSessionOptions {
  viewer: Viewer;
  store: Store<AppState>;
  index: () => readonly IndexEntry[];
  /** Open objects with their CPU copies kept (the curator edits them). A dropped model makes it true from then on (it opens in the curator). */
  editable: boolean;
  gpuCopies: GpuCopyPreference;
  /** Called before an object's scene is disposed (to release what was made for it). */
  onClose(scene: ObjectScene): void;
  /** Frames the camera on the newly opened object. */
  frame(scene: ObjectScene): void;
  /**
   * Called once an object's manifest is read and valid, before its files are fetched and decoded; what
   * it returns (the stage's gallery environment) is awaited, beside the files, before the object is drawn.
   */
  willOpen?(): Promise<void> | void;
  /**
   * The page's first object is shown from its mesh and atlas as soon as they have loaded, in the
   * original mode, while its evidence still loads (issue 16: the first frame does not wait for the
   * spectral model): this readies its materials and the stage for that frame and frames the camera.
   */
  preview?(scene: ObjectScene): void;
  /** Called once, when the page's first object is first on screen (preview or whole). */
  firstFrame?(): void;
}

export interface ObjectSession {
  loadObject(id: string): Promise<void>;
  openDropped(files: DroppedFile[]): Promise<void>;
  /** Runs init on a dropped model in a Worker and opens the object it makes (kept in memory). */
  openModel(files: DroppedFile[], onProgress: (fraction: number, stage?: string) => void, options?: InitRerunOptions): Promise<MadeObject>;
  /** Called after every successful object load (and once now, if one is open). */
  onObjectChange(fn: (scene: ObjectScene) => void): () => void;
  readonly objectListenerCount: number;
  /** Whether the next object opens editable (keeping its CPU copies for the curator). */
  readonly editable: boolean;
  /**
   * New display conditions for the open object; throws a RangeError on values that give no light. The
   * timeline follows once rebuilt (in slices, the page drawing meanwhile): the promise resolves then.
   */
  setDisplay(display: DisplayConditions): Promise<void>;
  /** Replaces the open object's segmentation labels; the view re-applies. */
  setLabels(labels: Uint8Array): void;
  /** Replaces the open object's manifest (edited rules) without reloading its assets. */
  setManifest(manifest: ObjectManifest): void;
}

interface Prepared {
  manifest: ObjectManifest;
  baseUrl: URL;
  pickerValue: string;
  /** Opens editable whatever the session's setting (a made object opens in the curator); once it opens, later objects do too. */
  editable?: true;
}

export function createObjectSession(o: ObjectSessionOptions): ObjectSession {
  const { viewer, store } = o;
  let generation = 0;
  const listeners = new Set<(scene: ObjectScene) => void>();
  const update = (fn: (s: AppState) => AppState): void => store.update(fn);
  let editable = o.editable;
  let firstShown = false;
  /** The scene on screen as a preview (the page's first object, its evidence still loading), if any. */
  let previewing: ObjectScene | null = null;
  const endPreview = (scene: ObjectScene): void => {
    if (previewing !== scene) return;
    viewer.scene.remove(scene.root);
    previewing = null;
  };
  const markFirstFrame = (): void => {
    if (firstShown) return;
    firstShown = true;
    o.firstFrame?.();
  };

  async function build(scene: ObjectScene, evidence: Promise<EvidenceOutcome>, pickerValue: string): Promise<{ object: OpenObject; notes: string[] }> {
    let outcome;
    try {
      outcome = await evidence;
    } catch (e) {
      scene.dispose();
      throw e;
    }
    const display = displayOf(scene.manifest);
    const summary = summarise(scene, outcome.evidence);
    const object: OpenObject = {
      scene,
      pickerValue,
      display,
      evidence: outcome.evidence,
      summary,
      // The display conditions can change while the object is open (the curator's): read them live.
      targets: targetsOf(scene, outcome.evidence, () => (store.get().object?.scene === scene ? store.get().object!.display : display)),
      timeline: timelineFor(scene.manifest, outcome.evidence.spectral, display),
      choices: modeChoicesFor(summary),
      revision: 0,
    };
    const notes = [...outcome.notes, ...(scene.warnings.length ? [STRINGS.gpuCopyReplaced, ...scene.warnings] : [])];
    return { object, notes };
  }

  async function open(prepare: () => Promise<Prepared>): Promise<void> {
    const mine = ++generation;
    const before = store.get();
    const previous = before.object;
    const wasReady = before.page === 'ready';
    update((s) => ({ ...s, page: 'loading' }));
    // A dropped or made object's files, served from memory: released if it does not open.
    let prepared: Prepared | undefined;
    let shown = false;
    // The page's first frame, where this object may be the one it shows (a preview): the evidence's
    // main-thread work waits for it. Resolved at once for an object that replaces another.
    let firstFrameDone!: () => void;
    const firstFrame = new Promise<void>((ok) => (firstFrameDone = ok));
    if (previous || firstShown || !o.preview) firstFrameDone();
    try {
      prepared = await prepare();
      const { manifest, baseUrl, pickerValue } = prepared;
      update((s) => ({ ...s, loadingTitle: manifest.title }));
      const stageReady = o.willOpen?.();
      // The scene and the evidence load side by side: the spectral model and the photographs read
      // only their own files, so their fetching and modelling overlap the mesh's and the atlas's.
      const sceneLoad = openObjectScene(manifest, baseUrl, viewer.renderer, { editable: prepared.editable ?? editable, gpuCopies: o.gpuCopies });
      const evidenceLoad = loadEvidence({ manifest, baseUrl, scene: sceneLoad, firstFrame });
      evidenceLoad.catch(() => undefined); // a scene that fails fails the open below; build reports an evidence failure
      const scene = await sceneLoad;
      await stageReady;
      // The page's first object (none shown yet) goes on screen now, from its mesh and atlas; an
      // object that replaces another waits for its evidence, so that the one open stays until the
      // new one has loaded whole (or failed).
      const previewed = !previous && !firstShown && mine === generation && !!o.preview;
      if (previewed) {
        previewing = scene;
        viewer.scene.add(scene.root);
        o.preview!(scene);
        await viewer.nextFrame();
        markFirstFrame();
      }
      firstFrameDone();
      let built: Awaited<ReturnType<typeof build>>;
      try {
        built = await build(scene, evidenceLoad, pickerValue);
      } catch (e) {
        endPreview(scene);
        throw e;
      }
      const { object, notes } = built;
      if (mine !== generation) {
        endPreview(scene);
        scene.dispose(); // a newer request won; this one is dropped
        releaseVirtualFolder(baseUrl);
        return;
      }
      // The curator workbench mounts on a made object and stays: what opens next is edited too.
      if (prepared.editable) editable = true;
      if (previous) {
        o.onClose(previous.scene);
        viewer.scene.remove(previous.scene.root);
        previous.scene.dispose();
        releaseVirtualFolder(previous.scene.baseUrl);
      }
      // A first object still previewed when a later request opens whole leaves the stage to it.
      if (previewing && previewing !== scene) viewer.scene.remove(previewing.root);
      previewing = null;
      viewer.scene.add(scene.root);
      shown = true;
      update((s) => objectOpened(s, object, notes));
      // A previewed object was framed for its first frame; the visitor may have turned it since.
      if (!previewed) o.frame(scene);
      for (const fn of listeners) fn(scene);
      await viewer.nextFrame();
      markFirstFrame();
      // What the first frame did not sample goes to the GPU once that frame is on screen, so no
      // later mode change stalls and the decoded pixels are dropped before the visitor does anything.
      await new Promise((resolve) => setTimeout(resolve, 0));
      if (mine === generation) scene.uploadRest();
      update((s) => ({ ...s, page: 'ready', loadingTitle: null }));
    } catch (e) {
      firstFrameDone();
      if (prepared && !shown) releaseVirtualFolder(prepared.baseUrl);
      const reason = e instanceof ObjectLoadError ? e.lines : [String((e as Error)?.message ?? e)];
      const lines = [STRINGS.loadFailed, ...reason];
      if (previous) lines.push(STRINGS.keptPrevious);
      update((s) => ({ ...s, errors: lines, loadingTitle: null, page: wasReady || previous ? 'ready' : 'error' }));
      throw e;
    }
  }

  /** The open object replaced by `fn(object)` (the view re-applies what changed). */
  const edit = (fn: (object: OpenObject) => OpenObject): void =>
    update((s) => (s.object ? { ...s, object: fn(s.object) } : s));

  return {
    loadObject: (id) =>
      open(async () => {
        const entry = resolveObjectRequest(id, [...o.index()]);
        update((s) => ({ ...s, loadingTitle: entry.title }));
        const { manifest, baseUrl } = await fetchManifest(entry);
        return { manifest, baseUrl, pickerValue: entry.id };
      }),
    openDropped: (files) =>
      open(async () => {
        const dropped = await openDroppedFiles(files);
        return { manifest: dropped.manifest, baseUrl: dropped.baseUrl, pickerValue: `dropped:${dropped.manifest.id}` };
      }),
    async openModel(files, onProgress, options) {
      let made: MadeObject | undefined;
      await open(async () => {
        const model = droppedModel(files);
        if (!model) throw new ObjectLoadError([STRINGS.noObjectInDrop(files.length)]);
        update((s) => ({ ...s, loadingTitle: STRINGS.initRunning(model.path) }));
        made = await initDroppedModel(files, model, onProgress, options);
        // The made object opens in the curator workbench, which edits its pixels.
        return { manifest: made.manifest, baseUrl: made.baseUrl, pickerValue: `dropped:${made.manifest.id}`, editable: true };
      });
      return made!;
    },
    onObjectChange(fn) {
      listeners.add(fn);
      const current = store.get().object;
      if (current) fn(current.scene);
      return () => listeners.delete(fn);
    },
    get objectListenerCount() {
      return listeners.size;
    },
    get editable() {
      return editable;
    },
    setDisplay(d) {
      const current = store.get().object;
      if (!current) return Promise.resolve();
      // doseLuxHoursPerYear throws a RangeError naming a bad field; 0 lux would make years meaningless.
      if (!(doseLuxHoursPerYear(d) > 0)) throw new RangeError('display conditions must give some light (lux, hours/day and days/year above 0)');
      const display = { illuminanceLux: d.illuminanceLux, hoursPerDay: d.hoursPerDay, daysPerYear: d.daysPerYear };
      const apply = (): void => {
        // Still the same object (another may have opened meanwhile).
        if (store.get().object?.scene !== current.scene) return;
        edit((obj) => ({ ...obj, display, timeline: timelineFor(obj.scene.manifest, obj.evidence.spectral, display), revision: obj.revision + 1 }));
      };
      const spectral = current.evidence.spectral;
      if (!spectral) {
        apply();
        return Promise.resolve();
      }
      // Display and timeline change together, once the timeline is rebuilt; a later call wins.
      return spectral.setDisplay(display).then((applied) => {
        if (applied) apply();
      });
    },
    setLabels(labels) {
      const current = store.get().object;
      if (!current) return;
      current.scene.setLabels(labels);
      edit((obj) => ({ ...obj, revision: obj.revision + 1 }));
    },
    setManifest(manifest) {
      const current = store.get().object;
      if (!current) return;
      current.scene.manifest = manifest;
      // A region's fugitive flag decides which meshes draw their own material (editable scenes: the curator's).
      if (current.scene.labels.data) current.scene.reclassify();
      edit((obj) => ({ ...obj, revision: obj.revision + 1 }));
    },
  };
}
