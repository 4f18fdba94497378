// Composition root: builds the viewer, reads the object index, opens the requested object, wires
// the visitor controls (and kiosk mode) to the appearance state, and publishes window.fadeatlas.
// A failed object load shows why and keeps the object already open.
import {
  AmbientLight,
  Color,
  CylinderGeometry,
  DataTexture,
  DoubleSide,
  LinearMipmapLinearFilter,
  Mesh,
  MeshBasicMaterial,
  MeshPhysicalMaterial,
  MeshStandardMaterial,
  RGBAFormat,
  RepeatWrapping,
  SpotLight,
  Vector2,
  type Object3D,
  type Texture,
} from 'three';
import { lightColourLinearSrgb, colourfulness as measureColourfulness } from '../colour';
import { yearsFromDose } from '../spectral';
import { Viewer } from '../render/viewer';
import { openObjectScene, type ObjectScene } from '../render/objectScene';
import { applyAppearance, type AppearanceState } from '../render/appearance';
import type { FugitiveMaterial } from '../render/material';
import { STRINGS, type ModeKey } from '../ui/strings';
import { createVisitorPanel, type ModeChoice, type TimelineConfig } from '../ui/visitorPanel';
import { startKiosk, kioskOptionsFromUrl, type KioskController } from '../ui/kiosk';
import { createDetailPanel } from '../ui/detailPanel';
import { createAboutPanel } from '../ui/aboutPanel';
import { fetchIndex, fetchManifest, resolveObjectRequest, ObjectLoadError, type IndexEntry } from './objectSource';
import { createTargets, displayOf, loadPhotoStats, DEFAULT_DISPLAY, type SpectralEvidence } from './targets';
import { doseLuxHoursPerYear, type DisplayConditions } from '../spectral';
import { loadSpectralEvidence, type LoadedSpectralEvidence } from './spectralEvidence';
import { parseUrlState, formatUrlState, type UrlState } from './urlState';
import { filesFromDataTransfer, filesFromInput, openDroppedFiles, type DroppedFile } from './droppedObject';
import { releaseVirtualFolder } from '../render/virtualFiles';
import type { ObjectManifest } from '../dataset';
import type { AppStateSnapshot, FadeatlasApi, LightSetting, ModeName, PageState, RenderStats } from './api';
import type { TargetProvider } from '../render/appearance';
import { collectStats, gpuBreakdown } from '../render/stats';
import { decodeImage, fetchBytes, toRgba8 } from '../render/imagePixels';
import { supportedGpuFormat, type GpuCopyPreference } from '../render/gpuTextures';
import type { CuratorHost } from './curatorHost';

interface OpenObject {
  scene: ObjectScene;
  /** Display conditions the timeline reads years at: object.json's, or what the curator set. */
  display: DisplayConditions;
  /** The picker entry it came from (an index id), or a dropped object's own. */
  pickerValue: string;
  targets: TargetProvider;
  spectral: SpectralEvidence | null;
  timeline: TimelineConfig;
}

interface CompareState {
  mode: ModeName;
  timeYears: number;
  photoId: string | null;
  split: number;
}

const CURRENT_YEAR = new Date().getFullYear();

function setPageState(state: PageState): void {
  document.documentElement.dataset.state = state;
}

function element<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html lacks #${id}`);
  return el as T;
}

/** The page's static text comes from the strings file too, so one file translates everything. */
function applyStaticStrings(): void {
  document.documentElement.lang = STRINGS.language;
  const set = (selector: string, text: string): void => {
    const el = document.querySelector(selector);
    if (el) el.textContent = text;
  };
  set('.skip-link', STRINGS.skipToControls);
  set('#loading', STRINGS.loading);
  set('#object-picker-label', STRINGS.objectLabel);
  set('#open-files-label span', STRINGS.openFiles);
  set('.drop-hint', STRINGS.dropHint);
  document.getElementById('controls')?.setAttribute('aria-label', STRINGS.controlsLabel);
}

/**
 * three.js's own physically based material with anisotropy on the same mesh, atlas and weave normal
 * map, lit by the stage lights: the baseline FugitiveMaterial's frame time is compared against.
 */
async function referenceMaterialFor(scene: ObjectScene): Promise<{ scene: ObjectScene; material: MeshPhysicalMaterial }> {
  const material = new MeshPhysicalMaterial({
    map: scene.atlas,
    roughness: 0.8,
    metalness: 0,
    anisotropy: 0.6,
    side: DoubleSide,
  });
  // FugitiveMaterial keeps the mockup normals in a texture array (whose CPU copy is dropped once
  // uploaded); MeshPhysicalMaterial takes a 2D map, so the baseline reads the first mockup's normal
  // map again as its own texture, tiled at the same physical size.
  const first = scene.mockups[0];
  if (first) {
    const path = first.spec.maps.normal.path;
    const image = await decodeImage(await fetchBytes(new URL(path, scene.baseUrl).href), path, false);
    const layer0 = new DataTexture(toRgba8(image), image.width, image.height, RGBAFormat);
    layer0.wrapS = layer0.wrapT = RepeatWrapping;
    layer0.repeat.set(...first.uvRepeat);
    layer0.generateMipmaps = true;
    layer0.minFilter = LinearMipmapLinearFilter;
    layer0.needsUpdate = true;
    material.normalMap = layer0;
    material.normalScale = new Vector2(1, 1);
  }
  material.name = 'reference MeshPhysicalMaterial';
  const dispose = material.dispose.bind(material);
  material.dispose = () => {
    material.normalMap?.dispose();
    dispose();
  };
  return { scene, material };
}

/** The objects a kiosk keeps offline: `?kioskObjects=a,b` (ids from the index), default all. */
function kioskObjects(params: URLSearchParams, ids: string[]): string[] {
  const wanted = (params.get('kioskObjects') ?? '').split(',').map((s) => s.trim()).filter(Boolean);
  return wanted.length ? ids.filter((id) => wanted.includes(id)) : ids;
}

function defaultAppearance(): AppearanceState {
  return {
    mode: 'original',
    photoId: null,
    diffuseOnly: false,
    overlay: false,
    timeYears: 0,
    mockupVariant: 'keepPattern',
    mockupId: null,
    light: { kelvin: 3500, intensity: 3, type: 'spot' },
    exposure: 1,
    toneMapping: 'none',
  };
}

/** The timeline an object offers: from its spectral model when it has one, else from its date. */
function timelineFor(scene: ObjectScene, spectral: SpectralEvidence | null, display: DisplayConditions): TimelineConfig {
  const m = scene.manifest;
  const madeYear = Number.parseInt(m.date ?? '', 10);
  const madeLabel = Number.isFinite(madeYear) ? STRINGS.timeMade(String(madeYear)) : STRINGS.timeMade('?');
  let pastYears = Number.isFinite(madeYear) ? Math.max(1, CURRENT_YEAR - madeYear) : 30;
  const tl = spectral && 'timeline' in spectral ? (spectral as LoadedSpectralEvidence).timeline : null;
  if (tl) {
    return {
      pastYears: Math.round(tl.pastYears * 10) / 10,
      futureYears: Math.round(tl.futureYears * 10) / 10,
      madeLabel,
      extrapolatedFromYears: tl.extrapolatedFromYears < tl.futureYears ? Math.max(-tl.pastYears, tl.extrapolatedFromYears) : null,
      noticeableAtYears: tl.noticeableAtYears,
      displayLux: display.illuminanceLux,
    };
  }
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

function modeChoicesFor(scene: ObjectScene, spectral: SpectralEvidence | null): ModeChoice[] {
  const S = STRINGS.modes;
  const out: ModeChoice[] = [{ mode: 'original', label: S.original.label, help: S.original.help }];
  if (scene.mockups.length) out.push({ mode: 'mockup', label: S.mockup.label, help: S.mockup.help });
  if (spectral) out.push({ mode: 'spectral', label: S.spectral.label, help: S.spectral.help });
  for (const p of scene.manifest.photos ?? []) {
    const side = p.side === 'reverse' ? ' (reverse)' : '';
    out.push({ mode: 'reference', photoId: p.id, label: `${S.reference.label} ${p.date ?? p.id}${side}`, help: S.reference.help });
  }
  if (spectral || scene.mockups.length) out.push({ mode: 'future', label: S.future.label, help: S.future.help });
  return out;
}

export async function boot(): Promise<void> {
  setPageState('loading');
  const alertBox = element<HTMLDivElement>('alert');
  const picker = element<HTMLSelectElement>('object-picker');
  const meta = element<HTMLParagraphElement>('object-meta');
  const summary = element<HTMLParagraphElement>('scene-summary');
  const canvas = element<HTMLCanvasElement>('canvas');
  const viewport = element<HTMLDivElement>('viewport');
  const controls = element<HTMLElement>('controls');
  applyStaticStrings();
  const url = parseUrlState(location.search);
  const params = new URLSearchParams(location.search);

  let resolveReady!: () => void;
  let rejectReady!: (e: unknown) => void;
  const ready = new Promise<void>((ok, fail) => {
    resolveReady = ok;
    rejectReady = fail;
  });
  ready.catch(() => undefined); // the page shows the error; an unawaited ready must not be "unhandled"

  let pageState: PageState = 'loading';
  let index: IndexEntry[] = [];
  let current: OpenObject | null = null;
  let errors: string[] = [];
  let appearance = defaultAppearance();
  let compare: CompareState | null = null;
  let viewer: Viewer | null = null;
  let kiosk: KioskController | null = null;
  let loadGeneration = 0;
  /** The benchmark's baseline material for the open object (debug.useReferenceMaterial). */
  let reference: { scene: ObjectScene; material: MeshPhysicalMaterial } | null = null;
  const curatorMode = params.get('curator') === '1';
  // ?gpuCopies=off|astc4x4|bc7 (diagnosis and tests): which block-compressed copies to sample.
  const gpuCopyParam = params.get('gpuCopies');
  const gpuCopyPreference: GpuCopyPreference = gpuCopyParam === 'off' || gpuCopyParam === 'astc4x4' || gpuCopyParam === 'bc7' ? gpuCopyParam : 'auto';
  const objectListeners = new Set<(scene: ObjectScene) => void>();

  const showAlert = (lines: string[]): void => {
    errors = lines;
    alertBox.textContent = lines.join('\n');
    alertBox.hidden = lines.length === 0;
  };
  const setState = (s: PageState): void => {
    pageState = s;
    setPageState(s);
  };

  // ---- appearance --------------------------------------------------------------------------
  const compareAppearance = (): AppearanceState | null =>
    compare ? { ...appearance, mode: compare.mode, timeYears: compare.timeYears, photoId: compare.photoId } : null;

  const describeMode = (mode: ModeName, photoId: string | null): string => {
    if (mode === 'reference') {
      const p = current?.scene.manifest.photos?.find((x) => x.id === photoId) ?? current?.scene.manifest.photos?.[0];
      return `${STRINGS.modes.reference.label} ${p?.date ?? ''}`.trim();
    }
    return STRINGS.modes[mode as ModeKey].label;
  };

  const refresh = (): void => {
    if (!current || !viewer) return;
    applyAppearance(current.scene, current.scene.materials, appearance, current.targets);
    const cmp = compareAppearance();
    if (cmp) applyAppearance(current.scene, current.scene.compareMaterials, cmp, current.targets);
    syncStageLights();
    const spectralMode = appearance.mode === 'spectral' || appearance.mode === 'future';
    detail.setVisible(spectralMode);
    if (spectralMode) detail.update(appearance.timeYears, appearance.light.kelvin, panel.timeLabel(appearance.timeYears));
    summary.textContent = STRINGS.summaryState(
      current.scene.title,
      describeMode(appearance.mode, appearance.photoId),
      panel.timeLabel(appearance.timeYears),
      Math.round(appearance.light.kelvin),
    );
    viewer.requestRender();
  };

  const setMeshMaterials = (materials: FugitiveMaterial[]): void => {
    current?.scene.meshes.forEach((m, i) => {
      m.material = materials[i];
    });
  };

  const updateSplit = (): void => {
    if (!viewer) return;
    viewport.classList.toggle('comparing', !!compare);
    if (!compare || !current) {
      viewer.setSplit(null);
      return;
    }
    const scene = current.scene;
    handle.style.left = `${compare.split * 100}%`;
    leftLabel.textContent = `${describeMode(appearance.mode, appearance.photoId)} · ${panel.timeLabel(appearance.timeYears)}`;
    rightLabel.textContent = `${describeMode(compare.mode, compare.photoId)} · ${panel.timeLabel(compare.timeYears)}`;
    viewer.setSplit({
      fraction: compare.split,
      enter: () => setMeshMaterials(scene.compareMaterials),
      leave: () => setMeshMaterials(scene.materials),
    });
  };

  // ---- the stage: plinth and three.js lights for it (the object uses FugitiveMaterial's own) ----
  const plinth = new Mesh(new CylinderGeometry(0.6, 0.6, 0.04, 64), new MeshStandardMaterial({ color: 0x3a3d44, roughness: 0.9 }));
  plinth.name = 'plinth';
  plinth.position.y = -0.02;
  const stageSpot = new SpotLight(0xffffff, 40, 0, Math.PI / 6, 0.4, 2);
  stageSpot.position.set(1.5, 3, 2.5);
  const stageAmbient = new AmbientLight(0xffffff, 0.35);
  const syncStageLights = (): void => {
    const [r, g, b] = lightColourLinearSrgb(appearance.light.kelvin);
    stageSpot.color.setRGB(r, g, b);
    stageSpot.intensity = 13 * appearance.light.intensity;
  };

  // ---- visitor controls ----------------------------------------------------------------------
  const panel = createVisitorPanel(controls, {
    onMode: (choice) => {
      appearance = { ...appearance, mode: choice.mode, photoId: choice.photoId ?? null };
      if (choice.mode === 'original') appearance.timeYears = 0;
      if ((choice.mode === 'mockup' || choice.mode === 'spectral') && appearance.timeYears >= 0 && current) {
        appearance.timeYears = -current.timeline.pastYears;
      }
      if (choice.mode === 'future' && appearance.timeYears <= 0 && current) appearance.timeYears = Math.min(10, current.timeline.futureYears);
      panel.setTime(appearance.timeYears);
      refresh();
      updateSplit();
    },
    onTime: (years) => {
      appearance.timeYears = years;
      // The timeline drives the time-dependent modes; from "today" it switches to the spectral past/future.
      if (appearance.mode === 'original' && Math.abs(years) > 0.05 && current) {
        appearance.mode = current.spectral ? 'spectral' : current.scene.mockups.length ? 'mockup' : 'original';
        const choice = choices.find((c) => c.mode === appearance.mode);
        if (choice) panel.setActive(choice);
      }
      refresh();
      updateSplit();
    },
    onKelvin: (kelvin) => {
      appearance.light = { ...appearance.light, kelvin };
      refresh();
    },
    onResetView: () => resetView(),
    onCompare: (on) => {
      compare = on ? { mode: 'original', timeYears: 0, photoId: null, split: 0.5 } : null;
      if (on && appearance.mode === 'original' && current) {
        // A useful first comparison: the restored past on the left, today on the right.
        appearance.mode = current.spectral ? 'spectral' : current.scene.mockups.length ? 'mockup' : 'original';
        appearance.timeYears = -current.timeline.pastYears;
        panel.setTime(appearance.timeYears);
        const choice = choices.find((c) => c.mode === appearance.mode);
        if (choice) panel.setActive(choice);
      }
      refresh();
      updateSplit();
    },
    onDiffuseOnly: (on) => {
      appearance.diffuseOnly = on;
      refresh();
    },
  });
  let choices: ModeChoice[] = [];
  const detail = createDetailPanel(controls);
  const about = createAboutPanel(controls);

  // The compare wipe's handle: draggable by mouse and touch, and by arrow keys.
  const handle = document.createElement('div');
  handle.className = 'compare-handle';
  handle.tabIndex = 0;
  handle.setAttribute('role', 'slider');
  handle.setAttribute('aria-label', STRINGS.compareHandle);
  handle.setAttribute('aria-valuemin', '0');
  handle.setAttribute('aria-valuemax', '100');
  const leftLabel = document.createElement('div');
  leftLabel.className = 'compare-label left';
  const rightLabel = document.createElement('div');
  rightLabel.className = 'compare-label right';
  viewport.append(handle, leftLabel, rightLabel);
  const setSplitFraction = (f: number): void => {
    if (!compare) return;
    compare.split = Math.min(0.98, Math.max(0.02, f));
    handle.setAttribute('aria-valuenow', String(Math.round(compare.split * 100)));
    updateSplit();
  };
  handle.addEventListener('pointerdown', (e) => {
    handle.setPointerCapture(e.pointerId);
    e.stopPropagation();
  });
  handle.addEventListener('pointermove', (e) => {
    if (!handle.hasPointerCapture(e.pointerId)) return;
    const r = viewport.getBoundingClientRect();
    setSplitFraction((e.clientX - r.left) / r.width);
  });
  handle.addEventListener('keydown', (e) => {
    if (!compare) return;
    if (e.key === 'ArrowLeft') setSplitFraction(compare.split - 0.05);
    else if (e.key === 'ArrowRight') setSplitFraction(compare.split + 0.05);
  });

  const resetView = (): void => {
    if (!current || !viewer) return;
    const cam = current.scene.manifest.camera;
    viewer.frameObject(current.scene.root, cam ? { ...cam } : undefined);
  };

  // ---- objects -------------------------------------------------------------------------------
  /** Selects the picker's option for `value`, adding one for a dropped object not in the index. */
  const showPickerValue = (value: string, title: string): void => {
    picker.querySelector('option[data-dropped]')?.remove();
    if (![...picker.options].some((o) => o.value === value)) {
      const option = document.createElement('option');
      option.value = value;
      option.dataset.dropped = '1';
      option.textContent = `${title} (${STRINGS.droppedObject})`;
      picker.append(option);
    }
    picker.value = value;
  };

  const openDropped = (files: DroppedFile[]): Promise<void> =>
    openObject(async () => {
      const dropped = await openDroppedFiles(files);
      return { manifest: dropped.manifest, baseUrl: dropped.baseUrl, pickerValue: `dropped:${dropped.manifest.id}` };
    });

  async function loadObject(id: string): Promise<void> {
    return openObject(async () => {
      const entry = resolveObjectRequest(id, index);
      summary.textContent = STRINGS.summaryLoading(entry.title);
      const { manifest, baseUrl } = await fetchManifest(entry);
      return { manifest, baseUrl, pickerValue: entry.id };
    });
  }

  async function openObject(prepare: () => Promise<{ manifest: ObjectManifest; baseUrl: URL; pickerValue: string }>): Promise<void> {
    if (!viewer) throw new Error('the viewer is not running');
    const v = viewer;
    const generation = ++loadGeneration;
    const previous = current;
    const wasReady = pageState === 'ready';
    setState('loading');
    try {
      const { manifest, baseUrl, pickerValue } = await prepare();
      summary.textContent = STRINGS.summaryLoading(manifest.title);
      const scene = await openObjectScene(manifest, baseUrl, v.renderer, { editable: curatorMode, gpuCopies: gpuCopyPreference });
      let photoStats;
      let spectral: SpectralEvidence | null;
      let spectralUnavailable: string | null;
      try {
        const [stats, outcome] = await Promise.all([loadPhotoStats(scene), loadSpectralEvidence(scene)]);
        photoStats = stats;
        spectral = outcome.evidence;
        spectralUnavailable = outcome.unavailable;
      } catch (e) {
        scene.dispose();
        throw e;
      }
      if (generation !== loadGeneration) {
        scene.dispose(); // a newer request won; this one is dropped
        return;
      }
      if (previous) {
        if (reference?.scene === previous.scene) {
          reference.material.dispose();
          reference = null;
        }
        v.scene.remove(previous.scene.root);
        previous.scene.dispose();
        releaseVirtualFolder(previous.scene.baseUrl);
      }
      showPickerValue(pickerValue, manifest.title);
      const display = displayOf(manifest);
      current = {
        scene,
        display,
        pickerValue,
        spectral,
        targets: createTargets(scene, photoStats, spectral, () => current?.display ?? display),
        timeline: timelineFor(scene, spectral, display),
      };
      v.scene.add(scene.root);
      meta.textContent = [manifest.date, manifest.accession].filter(Boolean).join(' · ');
      meta.title = manifest.credits ?? '';
      about.show(manifest);
      choices = modeChoicesFor(scene, spectral);
      const loaded = spectral as LoadedSpectralEvidence | null;
      const hsi = manifest.hyperspectral?.find((h) => h.id === manifest.regions?.[loaded?.regionIndex ?? -1]?.hyperspectral);
      detail.show(loaded, hsi?.sizeMm ?? null);
      panel.setModes(choices, choices[0]);
      panel.configureTimeline(current.timeline);
      appearance = { ...appearance, mode: 'original', photoId: null, timeYears: 0, light: { ...appearance.light, kelvin: manifest.lights?.find((l) => l.type !== 'ambient')?.kelvin ?? appearance.light.kelvin } };
      panel.setKelvin(appearance.light.kelvin);
      panel.setTime(0);
      compare = null;
      panel.setCompare(false);
      resetView();
      const notes = [...(spectralUnavailable ? [STRINGS.spectralUnavailable, spectralUnavailable] : []), ...(scene.warnings.length ? [STRINGS.gpuCopyReplaced, ...scene.warnings] : [])];
      showAlert(notes);
      refresh();
      updateSplit();
      for (const fn of objectListeners) fn(scene);
      await v.nextFrame();
      // What the first frame did not sample goes to the GPU once that frame is on screen, so no
      // later mode change stalls and the decoded pixels are dropped before the visitor does anything.
      await new Promise((resolve) => setTimeout(resolve, 0));
      if (generation === loadGeneration) scene.uploadRest();
      setState('ready');
    } catch (e) {
      const reason = e instanceof ObjectLoadError ? e.lines : [String((e as Error)?.message ?? e)];
      const lines = [STRINGS.loadFailed, ...reason];
      if (previous) lines.push(STRINGS.keptPrevious);
      showAlert(lines);
      if (previous) {
        showPickerValue(current?.pickerValue ?? previous.scene.id, previous.scene.title);
        summary.textContent = STRINGS.summaryReady(previous.scene.title);
      }
      setState(wasReady || previous ? 'ready' : 'error');
      v.requestRender();
      throw e;
    }
  }

  /** The curator's (or a controller's) display conditions: the timeline and targets follow. */
  function setDisplay(d: DisplayConditions): void {
    if (!current) return;
    // doseLuxHoursPerYear throws a RangeError naming a bad field; 0 lux would make years meaningless.
    if (!(doseLuxHoursPerYear(d) > 0)) throw new RangeError('display conditions must give some light (lux, hours/day and days/year above 0)');
    current.display = { illuminanceLux: d.illuminanceLux, hoursPerDay: d.hoursPerDay, daysPerYear: d.daysPerYear };
    (current.spectral as LoadedSpectralEvidence | null)?.setDisplay?.(current.display);
    current.timeline = timelineFor(current.scene, current.spectral, current.display);
    panel.configureTimeline(current.timeline);
    panel.setTime(appearance.timeYears);
    refresh();
    updateSplit();
  }

  // ---- automation API -------------------------------------------------------------------------
  const snapshot = (): AppStateSnapshot => ({
    state: pageState,
    objectId: current?.scene.id ?? null,
    objectTitle: current?.scene.title ?? null,
    mode: appearance.mode,
    diffuseOnly: appearance.diffuseOnly,
    timeYears: appearance.timeYears,
    light: { ...appearance.light },
    camera: viewer
      ? { position: viewer.camera.position.toArray(), target: viewer.controls.target.toArray(), fovDeg: viewer.camera.fov }
      : { position: [0, 0, 0], target: [0, 0, 0], fovDeg: 35 },
    errors: [...errors],
  });

  const readCanvas = (v: Viewer): { data: Uint8Array; width: number; height: number } => {
    const gl = v.renderer.getContext();
    const width = gl.drawingBufferWidth;
    const height = gl.drawingBufferHeight;
    const data = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
    return { data, width, height };
  };

  const maskMaterial = new MeshBasicMaterial({ color: 0xffffff });
  const colourfulness = async (): Promise<{ object: number; frame: number }> => {
    if (!viewer || !current) return { object: 0, frame: 0 };
    const v = viewer;
    v.renderNow();
    const frame = readCanvas(v);
    // The object's mask: the same view with the object in flat white on black, the plinth hidden.
    const background = v.renderer.getClearColor(new Color()).getHex();
    const hidden: Object3D[] = [plinth];
    hidden.forEach((o) => (o.visible = false));
    v.scene.overrideMaterial = maskMaterial;
    v.renderer.setClearColor(0x000000, 1);
    v.renderNow();
    const maskPixels = readCanvas(v);
    v.scene.overrideMaterial = null;
    v.renderer.setClearColor(background, 1);
    hidden.forEach((o) => (o.visible = true));
    v.renderNow();
    const mask = new Uint8Array(frame.width * frame.height);
    for (let i = 0; i < mask.length; i++) mask[i] = maskPixels.data[i * 4] > 127 ? 1 : 0;
    return {
      object: measureColourfulness(frame.data, frame.width, frame.height, mask),
      frame: measureColourfulness(frame.data, frame.width, frame.height),
    };
  };

  const api: FadeatlasApi = {
    ready,
    getState: snapshot,
    listObjects: () => index.map((e) => ({ id: e.id, title: e.title, path: e.path })),
    loadObject,
    openFiles: (files) => openDropped(files.map((f) => ({ path: (f as File & { webkitRelativePath?: string }).webkitRelativePath || f.name, file: f }))),
    setMode: (mode, options = {}) => {
      const valid: ModeName[] = ['original', 'mockup', 'spectral', 'reference', 'future'];
      if (!valid.includes(mode)) throw new Error(`unknown mode "${mode}" (one of ${valid.join(', ')})`);
      appearance = {
        ...appearance,
        mode,
        photoId: options.photoId ?? (mode === 'reference' ? appearance.photoId : null),
        diffuseOnly: options.diffuseOnly ?? appearance.diffuseOnly,
        overlay: options.overlay ?? appearance.overlay,
        mockupVariant: options.mockupVariant ?? appearance.mockupVariant,
        mockupId: options.mockupId ?? null,
      };
      const choice = choices.find((c) => c.mode === mode && (mode !== 'reference' || !appearance.photoId || c.photoId === appearance.photoId));
      if (choice) panel.setActive(choice);
      refresh();
      updateSplit();
    },
    setTime: (years) => {
      if (!Number.isFinite(years)) throw new Error(`setTime needs a finite number of years, got ${years}`);
      appearance.timeYears = years;
      panel.setTime(years);
      refresh();
      updateSplit();
    },
    setLight: (light) => {
      const next: LightSetting = { ...appearance.light, ...light };
      if (!(next.kelvin >= 1500 && next.kelvin <= 20000)) throw new Error(`light kelvin must be 1500-20000, got ${next.kelvin}`);
      if (!(next.intensity >= 0)) throw new Error(`light intensity must be >= 0, got ${next.intensity}`);
      appearance.light = next;
      panel.setKelvin(next.kelvin);
      refresh();
    },
    setDisplay,
    setCompare: (state) => {
      compare = state ? { mode: state.mode, timeYears: state.timeYears ?? 0, photoId: state.photoId ?? null, split: state.split ?? 0.5 } : null;
      panel.setCompare(!!compare);
      refresh();
      updateSplit();
    },
    stats: (): RenderStats =>
      viewer
        ? collectStats(viewer)
        : { frameMs: 0, drawCalls: 0, triangles: 0, textures: 0, geometries: 0, gpuBytesEstimate: 0, jsHeapBytes: null },
    colourfulness,
    frame: () => (viewer ? viewer.nextFrame() : Promise.resolve()),
    shareUrl: () => {
      const s: UrlState = {
        object: current?.scene.id,
        mode: appearance.mode,
        photo: appearance.photoId ?? undefined,
        diffuse: appearance.diffuseOnly || undefined,
        t: appearance.timeYears,
        kelvin: appearance.light.kelvin,
      };
      if (viewer) {
        s.camera = {
          position: viewer.camera.position.toArray() as [number, number, number],
          target: viewer.controls.target.toArray() as [number, number, number],
        };
      }
      if (compare) s.compare = { mode: compare.mode, t: compare.timeYears, photo: compare.photoId ?? undefined, split: compare.split };
      const q = formatUrlState(s);
      return `${location.origin}${location.pathname}?${q}`;
    },
    kiosk: () => (kiosk ? { attracting: kiosk.attracting, resets: kiosk.resets } : null),
    memory: () => (viewer ? gpuBreakdown(viewer) : []),
    debug: Object.assign(
      () => ({
        renderer: viewer?.renderer,
        scene: viewer?.scene,
        camera: viewer?.camera,
        controls: viewer?.controls,
        objectRoot: current?.scene.root,
        contextLosses: viewer?.contextLosses ?? 0,
        contextRestores: viewer?.contextRestores ?? 0,
      }),
      {
        useReferenceMaterial: async (on: boolean) => {
          if (!current) return;
          const scene = current.scene;
          if (on) {
            reference ??= await referenceMaterialFor(scene);
            scene.meshes.forEach((m) => (m.material = reference!.material));
          } else {
            setMeshMaterials(scene.materials);
          }
          viewer?.requestRender();
        },
        gpuAssets: () => (viewer ? gpuBreakdown(viewer) : []),
      },
    ),
  };
  window.fadeatlas = api;

  // ---- start ---------------------------------------------------------------------------------
  try {
    try {
      viewer = new Viewer(canvas);
    } catch (e) {
      throw new Error(`${STRINGS.webglMissing} (${(e as Error).message})`);
    }
    const v = viewer;
    // After a lost WebGL context the open object reads its dropped pixels again before drawing.
    v.onContextRestore = async () => {
      const scene = current?.scene;
      if (!scene) return;
      try {
        await scene.restorePixels();
      } catch (e) {
        showAlert([STRINGS.restoreFailed, String((e as Error)?.message ?? e)]);
        throw e;
      }
    };
    v.scene.add(plinth, stageSpot, stageSpot.target, stageAmbient);
    index = await fetchIndex();
    for (const entry of index) {
      const option = document.createElement('option');
      option.value = entry.id;
      option.textContent = entry.title;
      picker.append(option);
    }
    picker.addEventListener('change', () => {
      if (picker.selectedOptions[0]?.dataset.dropped) return;
      void loadObject(picker.value).catch(() => undefined);
    });
    if (params.get('kiosk') !== '1') {
      // Bring your own object: drop a folder (or object.json with its files) anywhere on the page.
      document.addEventListener('dragover', (e) => {
        if (!e.dataTransfer?.types.includes('Files')) return;
        e.preventDefault();
        document.documentElement.classList.add('dropping');
      });
      document.addEventListener('dragleave', (e) => {
        if (e.relatedTarget === null) document.documentElement.classList.remove('dropping');
      });
      document.addEventListener('drop', (e) => {
        document.documentElement.classList.remove('dropping');
        if (!e.dataTransfer?.files.length) return;
        e.preventDefault();
        void filesFromDataTransfer(e.dataTransfer)
          .then((files) => openDropped(files))
          .catch(() => undefined);
      });
      const openInput = element<HTMLInputElement>('open-files');
      openInput.addEventListener('change', () => {
        if (openInput.files?.length) void openDropped(filesFromInput(openInput.files)).catch(() => undefined);
        openInput.value = '';
      });
    } else {
      element<HTMLElement>('open-files-label').hidden = true;
    }
    const first = url.object ?? index[0]?.id;
    if (!first) throw new Error(STRINGS.noObjects);
    await loadObject(first);
    applyUrlState(url);
    if (params.get('kiosk') === '1') startKioskMode();
    if (curatorMode) await startCurator();
    resolveReady();
  } catch (e) {
    if (!errors.length) showAlert([String((e as Error)?.message ?? e)]);
    setState('error');
    rejectReady(e);
  }

  function applyUrlState(s: UrlState): void {
    if (!current || !viewer) return;
    if (s.mode) api.setMode(s.mode, { photoId: s.photo, diffuseOnly: s.diffuse });
    if (s.t !== undefined) api.setTime(s.t);
    if (s.kelvin !== undefined) api.setLight({ kelvin: s.kelvin });
    if (s.camera) {
      viewer.camera.position.set(...s.camera.position);
      viewer.controls.target.set(...s.camera.target);
      viewer.controls.update();
    }
    if (s.compare) api.setCompare({ mode: s.compare.mode, timeYears: s.compare.t, photoId: s.compare.photo, split: s.compare.split });
  }

  async function startCurator(): Promise<void> {
    if (!viewer) return;
    const v = viewer;
    const container = document.createElement('aside');
    container.className = 'curator';
    container.setAttribute('aria-label', 'Curator workbench');
    viewport.append(container);
    const host: CuratorHost = {
      viewer: v,
      api,
      container,
      current: () => current?.scene ?? null,
      spectral: () => current?.spectral ?? null,
      appearance: () => appearance,
      setAppearance: (patch) => {
        appearance = { ...appearance, ...patch };
        refresh();
        updateSplit();
      },
      onObjectChange: (fn) => {
        objectListeners.add(fn);
        if (current) fn(current.scene);
        return () => objectListeners.delete(fn);
      },
      setLabels: (labels) => {
        if (!current) return;
        current.scene.setLabels(labels);
        refresh();
      },
      setManifest: (manifest) => {
        if (!current) return;
        current.scene.manifest = manifest;
        refresh();
      },
      requestRender: () => v.requestRender(),
      alert: (lines) => showAlert(lines),
      display: () => current?.display ?? DEFAULT_DISPLAY,
      setDisplay,
    };
    const { mountCurator } = await import('../ui/curator');
    mountCurator(host);
  }

  function startKioskMode(): void {
    if (!viewer) return;
    const v = viewer;
    const opts = kioskOptionsFromUrl(params);
    const startObject = current?.scene.id ?? null;
    void import('./offline').then((m) => m.startOffline({ objects: kioskObjects(params, index.map((e) => e.id)), gpuFormat: supportedGpuFormat(v.renderer, gpuCopyPreference) })).catch((e) => {
      console.warn('offline precache failed', e);
    });
    kiosk = startKiosk(opts, {
      attractStart: () => {
        if (!opts.reducedMotion) v.controls.autoRotate = true;
        v.controls.autoRotateSpeed = 0.6;
      },
      attractStep: (elapsed, dt) => {
        if (!current) return;
        if (!opts.reducedMotion) v.controls.update(dt);
        // Sweep the timeline from the restored past to the future and back, one cycle per 40 s.
        const tl = current.timeline;
        const phase = (1 - Math.cos((2 * Math.PI * elapsed) / 40)) / 2;
        // The turn redraws every frame by itself; the appearance (spectral stats, detail image)
        // is recomputed only when the sweep reaches the next timeline step.
        const years = Math.round((-tl.pastYears + phase * (tl.pastYears + tl.futureYears)) * 10) / 10;
        if (years === appearance.timeYears && appearance.mode !== 'original') return;
        appearance.timeYears = years;
        if (appearance.mode === 'original') appearance.mode = current.spectral ? 'spectral' : current.scene.mockups.length ? 'mockup' : 'original';
        panel.setTime(appearance.timeYears);
        refresh();
      },
      attractStop: () => {
        v.controls.autoRotate = false;
      },
      reset: () => {
        compare = null;
        panel.setCompare(false);
        appearance = { ...defaultAppearance(), light: appearance.light };
        const done = () => {
          panel.setTime(0);
          if (choices[0]) panel.setActive(choices[0]);
          resetView();
          refresh();
          updateSplit();
        };
        if (startObject && current?.scene.id !== startObject) void loadObject(startObject).then(done, () => undefined);
        else done();
      },
    });
  }
}
