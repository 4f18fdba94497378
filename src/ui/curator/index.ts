// The curator workbench (?curator=1): a lil-gui panel beside the viewport for the segmentation
// rules (live GPU preview, pick a colour, apply in a Worker, import/export), the appearance state,
// hyperspectral unmixing, readouts, the colourfulness-over-time chart and view export.
import GUI, { type Controller } from 'lil-gui';
import { Raycaster, Vector2, type Mesh, type Object3D } from 'three';
import type { CuratorPort } from './port';
import type { ObjectScene } from '../../render/objectScene';
import { regionSlots } from '../../render/appearance';
import { SegmentationPreview, MAX_PREVIEW_REGIONS } from '../../render/segmentationPreview';
import { JobCancelledError, type RunningJob } from '../../workers/client';
import type { SegmentationJobResult } from '../../workers/segmentation.worker';
import { segmentInWorker, editableParts } from '../../render/objectScene';
import { editableRegions, manifestWithFugitive, manifestWithRules, regionRules, type EditableRegion } from './rulesModel';
import { boxAroundHsv, DEFAULT_TOLERANCE, texelHsv, uvToTexel, type HsvTolerance } from './pickBox';
import { createProgressRow } from './progressRow';
import { mountSegmentationIo } from './segmentationIo';
import { mountAppearanceFolders } from './appearanceFolders';
import { mountUnmixPanel } from './unmixPanel';
import { createAtlasView } from './atlasView';
import { mountExportView } from './exportView';
import { boxProxy } from './boxProxy';
import { fnv1a, type CuratorDebug } from './curatorDebug';
import { mountReadouts } from './readouts';
import { mountPlausibility } from './plausibilityPanel';
import { mountInitPanel } from './initPanel';
import { mountChart } from './colourfulnessChart';
import { injectLilGuiStyles } from './lilGuiStyles';
import { regionAreaStats } from '../../segmentation';

/** Tints for regions without a FugitiveMaterial slot (sRGB 0..1). */
const EXTRA_TINTS: [number, number, number][] = [
  [1, 0.15, 0.65],
  [1, 0.85, 0.1],
  [0.2, 0.9, 1],
  [0.5, 1, 0.2],
  [1, 0.5, 0.1],
  [0.6, 0.4, 1],
  [1, 1, 1],
  [0.1, 0.4, 1],
];

type PreviewView = 'off' | 'rules (live)' | 'applied mask';
type RegionVisibility = 'show' | 'isolate' | 'hide';

/** Mounts the workbench into host.container; the returned function removes all of it again. */
export function mountCurator(host: CuratorPort): () => void {
  const container = host.container;
  container.hidden = false;
  container.classList.add('curator');
  injectLilGuiStyles();
  const gui = new GUI({ container, title: 'Curator workbench', injectStyles: false });
  const preview = new SegmentationPreview();
  const canvas = host.viewer.renderer.domElement;

  let scene: ObjectScene | null = null;
  let regions: EditableRegion[] = [];
  let selected = 0;
  let tolerance: HsvTolerance = { ...DEFAULT_TOLERANCE };
  /** The last picked colour and the box it made, so tolerance edits re-centre that box. */
  let lastPick: { region: number; box: number; hsv: [number, number, number] } | null = null;
  // The rendered view until the curator edits a rule; then eq. 1 live, until Apply.
  let view: PreviewView = 'off';
  let visibility: RegionVisibility[] = [];
  /** Region i's tint: the FugitiveMaterial overlay colour of its slot, so both overlays agree. */
  let tints: [number, number, number][] = [];
  let applyJob: RunningJob<SegmentationJobResult> | null = null;
  let applyPromise: Promise<void> | null = null;

  // ---- preview ---------------------------------------------------------------------------------
  const updateTints = (): void => {
    const isolating = visibility.includes('isolate');
    for (let i = 0; i < MAX_PREVIEW_REGIONS; i++) {
      const vis = visibility[i] ?? 'hide';
      const shown = i < regions.length && (isolating ? vis === 'isolate' : vis !== 'hide');
      const [r, g, b] = tints[i] ?? EXTRA_TINTS[i % EXTRA_TINTS.length];
      preview.setTint(i, r, g, b, shown ? 0.5 : 0);
    }
    preview.setOthersBrightness(isolating ? 0.3 : 1);
  };
  const syncPreview = (): void => {
    if (!scene) return;
    preview.setRules(regionRules(regions));
    preview.setSource(view === 'applied mask' ? 'applied' : 'rules', scene.labels.texture);
    updateTints();
    if (view === 'off') preview.detach();
    else preview.attach(scene.meshes);
    host.requestRender();
  };

  const onRulesEdited = (): void => {
    if (view === 'off') {
      view = 'rules (live)';
      rulesState.view = view;
      viewCtrl.updateDisplay();
    }
    syncPreview();
  };

  // ---- rules folder ----------------------------------------------------------------------------
  const rulesFolder = gui.addFolder('Segmentation rules');
  const rulesState = {
    region: '',
    view: view as PreviewView,
    picking: false,
    pick: () => armPick(),
    hTol: tolerance.hDeg,
    sTol: tolerance.s,
    vTol: tolerance.v,
  };
  let regionLabels: string[] = [];
  const viewCtrl = rulesFolder
    .add(rulesState, 'view', ['off', 'rules (live)', 'applied mask'] satisfies PreviewView[])
    .name('overlay')
    .onChange((v: PreviewView) => {
      view = v;
      syncPreview();
    });
  const regionCtrl = rulesFolder
    .add(rulesState, 'region', [''])
    .name('picked colours go to')
    .onChange((l: string) => {
      selected = Math.max(0, regionLabels.indexOf(l));
    });
  const pickCtrl = rulesFolder.add(rulesState, 'pick').name('pick a colour (click model or atlas)');
  const onTolerance = (): void => {
    tolerance = { hDeg: rulesState.hTol, s: rulesState.sTol, v: rulesState.vTol };
    if (lastPick) {
      const box = regions[lastPick.region]?.boxes[lastPick.box];
      if (box) {
        const b = boxAroundHsv(lastPick.hsv[0], lastPick.hsv[1], lastPick.hsv[2], tolerance);
        // In place: the box rows are proxies onto these very arrays, so a redisplay is enough.
        box.h[0] = b.h[0];
        box.h[1] = b.h[1];
        box.s[0] = b.s[0];
        box.s[1] = b.s[1];
        box.v[0] = b.v[0];
        box.v[1] = b.v[1];
        for (const f of regionFolders) f.controllersRecursive().forEach((c) => c.updateDisplay());
      }
    }
    onRulesEdited();
  };
  const tolFolder = rulesFolder.addFolder('pick tolerance');
  const hTolCtrl = tolFolder.add(rulesState, 'hTol', 0, 180, 1).name('± hue (°)').onChange(onTolerance);
  const sTolCtrl = tolFolder.add(rulesState, 'sTol', 0, 1, 0.01).name('± saturation').onChange(onTolerance);
  const vTolCtrl = tolFolder.add(rulesState, 'vTol', 0, 1, 0.01).name('± value').onChange(onTolerance);
  const pickInfo = document.createElement('p');
  pickInfo.className = 'curator-note';
  pickInfo.textContent = 'Pick a colour: press the button, then click the model or the atlas below. The box goes to the selected region.';
  tolFolder.$children.append(pickInfo);

  const atlasView = createAtlasView({
    scene: () => scene,
    picking: () => rulesState.picking,
    arm: () => armPick(),
    pick: (u, v) => pickUv(u, v),
  });
  rulesFolder.$children.append(atlasView.element);


  const regionFolders: GUI[] = [];
  const rebuildRegionFolders = (): void => {
    const open = regionFolders.map((f) => !f._closed);
    regionFolders.splice(0).forEach((f) => f.destroy());
    regions.forEach((region, ri) => {
      const f = rulesFolder.addFolder(`${ri + 1}. ${region.label}`);
      regionFolders.push(f);
      f.add(region, 'priority', -10, 10, 1).onChange(onRulesEdited);
      // Whether the region fades: at once in the view (its meshes take the atlas-driven material or
      // their own glTF one) and in the exported object.json; the labels stay as they are.
      f.add(region, 'fugitive').name('fugitive (fades)').onChange(() => {
        if (scene) host.setManifest(manifestWithFugitive(scene.manifest, region.id, region.fugitive));
      });
      region.boxes.forEach((box, bi) => {
        const bf = f.addFolder(`box ${bi + 1}${box.h[0] > box.h[1] ? ' (hue wraps)' : ''}`);
        const p = boxProxy(box);
        const change = (): void => {
          bf.title(`box ${bi + 1}${box.h[0] > box.h[1] ? ' (hue wraps)' : ''}`);
          onRulesEdited();
        };
        bf.add(p, 'hMin', 0, 360, 1).name('h min (°)').decimals(1).onChange(change);
        bf.add(p, 'hMax', 0, 360, 1).name('h max (°)').decimals(1).onChange(change);
        bf.add(p, 'sMin', 0, 1, 0.01).name('s min').decimals(3).onChange(change);
        bf.add(p, 'sMax', 0, 1, 0.01).name('s max').decimals(3).onChange(change);
        bf.add(p, 'vMin', 0, 1, 0.01).name('v min').decimals(3).onChange(change);
        bf.add(p, 'vMax', 0, 1, 0.01).name('v max').decimals(3).onChange(change);
        bf.add({ remove: () => {
          region.boxes.splice(bi, 1);
          if (lastPick && lastPick.region === ri) {
            if (lastPick.box === bi) lastPick = null;
            else if (lastPick.box > bi) lastPick.box--;
          }
          rebuildRegionFolders();
          onRulesEdited();
        } }, 'remove').name('remove box');
        if (!(lastPick?.region === ri && lastPick.box === bi)) bf.close();
      });
      f.add({ add: () => {
        region.boxes.push({ h: [0, 360], s: [0, 1], v: [0, 1] });
        rebuildRegionFolders();
        onRulesEdited();
      } }, 'add').name('add box');
      if (!(open[ri] ?? ri === selected)) f.close();
    });
  };

  // ---- picking ---------------------------------------------------------------------------------
  const raycaster = new Raycaster();
  const ndc = new Vector2();
  const uvAt = (clientX: number, clientY: number): { u: number; v: number } | null => {
    if (!scene) return null;
    const r = canvas.getBoundingClientRect();
    ndc.set(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, host.viewer.camera);
    // The raycaster ignores visibility: skip hits on hidden meshes (or under hidden parents).
    const shown = (o: Object3D | null): boolean => !o || (o.visible && shown(o.parent));
    const hit = raycaster.intersectObjects(scene.meshes as Mesh[], false).find((h) => h.uv && shown(h.object));
    return hit?.uv ? { u: hit.uv.x, v: hit.uv.y } : null;
  };
  const pickUv = (u: number, v: number): void => {
    if (!scene?.atlasRgba || !rulesState.picking) return;
    rulesState.picking = false;
    pickCtrl.name('pick a colour (click model or atlas)');
    canvas.classList.remove('curator-picking');
    const { width, height } = scene.atlasSize;
    const t = uvToTexel(u, v, width, height);
    const hsv = texelHsv(scene.atlasRgba, width, t.x, t.y);
    const region = regions[selected];
    if (!region) return;
    region.boxes.push(boxAroundHsv(hsv[0], hsv[1], hsv[2], tolerance));
    lastPick = { region: selected, box: region.boxes.length - 1, hsv };
    pickInfo.textContent = `Picked texel (${t.x}, ${t.y}): H ${hsv[0].toFixed(1)}°, S ${hsv[1].toFixed(3)}, V ${hsv[2].toFixed(3)} → new box ${region.boxes.length} of “${region.label}”. The tolerance sliders now reshape it.`;
    rebuildRegionFolders();
    onRulesEdited();
  };
  const armPick = (): void => {
    rulesState.picking = !rulesState.picking;
    pickCtrl.name(rulesState.picking ? 'picking… click the model (press again to stop)' : 'pick a colour (click model or atlas)');
    canvas.classList.toggle('curator-picking', rulesState.picking);
  };
  let downAt: { x: number; y: number } | null = null;
  const onPointerDown = (e: PointerEvent): void => {
    downAt = { x: e.clientX, y: e.clientY };
  };
  const onPointerUp = (e: PointerEvent): void => {
    if (!rulesState.picking || !downAt) return;
    const moved = Math.hypot(e.clientX - downAt.x, e.clientY - downAt.y);
    downAt = null;
    if (moved > 4) return; // an orbit drag, not a pick
    const hit = uvAt(e.clientX, e.clientY);
    if (hit) pickUv(hit.u, hit.v);
  };
  canvas.addEventListener('pointerdown', onPointerDown);
  canvas.addEventListener('pointerup', onPointerUp);

  // ---- apply, regions --------------------------------------------------------------------------
  const applyFolder = gui.addFolder('Apply and regions');
  const progress = createProgressRow();
  const regionStats = document.createElement('div');
  regionStats.className = 'curator-readout';
  const visibilityFolder = applyFolder.addFolder('show / isolate / hide');
  const refreshRegionStats = (): void => {
    if (!scene) return;
    const { width, height } = scene.atlasSize;
    const { labels, mesh } = editableParts(scene);
    const stats = regionAreaStats(labels, width, height, regions.length, mesh);
    regionStats.replaceChildren();
    stats.forEach((s, i) => {
      const row = document.createElement('div');
      const swatch = document.createElement('span');
      swatch.className = 'curator-swatch';
      const [r, g, b] = tints[i] ?? EXTRA_TINTS[i % EXTRA_TINTS.length];
      swatch.style.background = `rgb(${r * 255}, ${g * 255}, ${b * 255})`;
      const text = document.createElement('span');
      text.textContent = `${regions[i]?.label ?? i + 1}: ${s.texels.toLocaleString('en')} texels, ${(100 * s.surfaceFraction).toFixed(1)}% of the surface`;
      row.append(swatch, text);
      regionStats.append(row);
    });
  };
  const apply = (): void => {
    const s = scene;
    const rgba = s?.atlasRgba;
    if (!s || !rgba || applyJob) return;
    const { width, height } = s.atlasSize;
    const job = segmentInWorker(rgba.slice(), width, height, regionRules(regions), editableParts(s).mesh, (f, stage) => progress.update(f, stage));
    applyJob = job;
    progress.start('Segmenting (eq. 1, clean-up, gutter)', () => job.cancel());
    applyPromise = job.promise.then(
      (result) => {
        applyJob = null;
        if (scene !== s) return;
        host.setLabels(result.labels);
        host.setManifest(manifestWithRules(s.manifest, regions));
        refreshRegionStats();
        progress.finish('Applied: the rendered view shows the mask (segmentation overlay on).');
        view = 'off';
        rulesState.view = view;
        syncPreview();
        host.setAppearance({ overlay: true });
        gui.controllersRecursive().forEach((c) => c.updateDisplay());
      },
      (e) => {
        applyJob = null;
        progress.finish(e instanceof JobCancelledError ? 'Cancelled; the labels are unchanged.' : `Failed: ${(e as Error).message}`);
      },
    );
  };
  applyFolder.add({ apply }, 'apply').name('apply rules (segment in a Worker)');
  applyFolder.$children.append(progress.element, regionStats);

  // ---- object changes --------------------------------------------------------------------------
  const visCtrls: Controller[] = [];
  const onObject = (next: ObjectScene): void => {
    applyJob?.cancel();
    preview.detach();
    scene = next;
    regions = editableRegions(next.manifest);
    selected = Math.max(0, regions.findIndex((r) => next.manifest.regions?.find((m) => m.id === r.id)?.fugitive !== false));
    visibility = regions.map(() => 'show');
    const slots = regionSlots(next.manifest);
    const slotColours = next.materials[0]?.uniforms.regionOverlayColour.value;
    tints = regions.map((_, i) => {
      const slot = slots.indexOf(i);
      return slot >= 0 && slotColours ? [slotColours[slot * 3], slotColours[slot * 3 + 1], slotColours[slot * 3 + 2]] : EXTRA_TINTS[i % EXTRA_TINTS.length];
    });
    lastPick = null;
    if (next.atlasRgba) preview.setAtlas(next.atlasRgba, next.atlasSize.width, next.atlasSize.height);
    const labels = regions.map((r, i) => `${i + 1}. ${r.label}`);
    regionLabels = labels;
    rulesState.region = labels[selected] ?? '';
    regionCtrl.options(labels.length ? labels : ['(no regions)']);
    visCtrls.splice(0).forEach((c) => c.destroy());
    regions.forEach((r, i) => {
      const holder = { v: 'show' as RegionVisibility };
      visCtrls.push(
        visibilityFolder.add(holder, 'v', ['show', 'isolate', 'hide'] satisfies RegionVisibility[]).name(`${i + 1}. ${r.label}`).onChange((v: RegionVisibility) => {
          visibility[i] = v;
          if (view === 'off') {
            view = 'applied mask';
            rulesState.view = view;
            viewCtrl.updateDisplay();
          }
          syncPreview();
        }),
      );
    });
    rebuildRegionFolders();
    atlasView.draw();
    refreshRegionStats();
    syncPreview();
  };

  // ---- the rest of the panel -------------------------------------------------------------------
  mountSegmentationIo(gui, host, {
    scene: () => scene,
    regions: () => regions,
    setRegions: (next) => {
      regions = next;
      lastPick = null;
      rebuildRegionFolders();
      onRulesEdited();
    },
    labelsChanged: () => {
      refreshRegionStats();
      syncPreview();
    },
  });
  const unmountAppearance = mountAppearanceFolders(gui, host);
  const unmixPanel = mountUnmixPanel(gui, host);
  mountReadouts(gui, host, () => scene);
  const unmountPlausibility = mountPlausibility(gui, host);
  const unmountInitPanel = mountInitPanel(gui, host);
  const unmountChart = mountChart(gui, host, {
    beforeRun: () => preview.detach(),
    afterRun: () => syncPreview(),
  });


  const unmountExportView = mountExportView(gui, host);

  [tolFolder, applyFolder, visibilityFolder].forEach((f) => f.open());
  const offObject = host.onObjectChange(onObject);

  const px = new Uint8Array(4);
  const readPixel = (x: number, y: number): number[] => {
    const gl = host.viewer.renderer.getContext();
    const ratio = host.viewer.pixelRatio;
    gl.readPixels(Math.floor(x * ratio), gl.drawingBufferHeight - 1 - Math.floor(y * ratio), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return Array.from(px);
  };
  window.fadeatlasCurator = {
    regions: () => regions,
    texelAt: (x, y) => {
      if (!scene) return null;
      const r = canvas.getBoundingClientRect();
      // Through the pixel's centre, where the GPU shades it: one screen pixel spans several texels.
      const hit = uvAt(r.left + x + 0.5, r.top + y + 0.5);
      if (!hit) return null;
      const t = uvToTexel(hit.u, hit.v, scene.atlasSize.width, scene.atlasSize.height);
      const hsv = scene.atlasRgba ? texelHsv(scene.atlasRgba, scene.atlasSize.width, t.x, t.y) : ([0, 0, 0] as [number, number, number]);
      return { ...hit, ...t, label: editableParts(scene).labels[t.y * scene.atlasSize.width + t.x], hsv };
    },
    labelsDigest: () => {
      const l = scene?.labels.data ?? new Uint8Array(0);
      const counts = new Array<number>(regions.length + 1).fill(0);
      for (let i = 0; i < l.length; i++) if (l[i] < counts.length) counts[l[i]]++;
      return { hash: fnv1a(l), width: scene?.atlasSize.width ?? 0, height: scene?.atlasSize.height ?? 0, counts };
    },
    pixelAt: (x, y) => {
      host.viewer.renderNow();
      return readPixel(x, y);
    },
    measurePreviewLatency: (x, y, t) => {
      const read = (): number[] => readPixel(x, y);
      return new Promise((resolve) => {
        host.viewer.renderNow();
        const before = read();
        let frames = 0;
        const off = host.viewer.onFrame(() => {
          frames++;
          const now = read();
          if (now.some((c, i) => Math.abs(c - before[i]) > 8) || frames >= 10) {
            off();
            resolve({ frames, before, after: now });
          } else host.requestRender();
        });
        // The same path as moving a tolerance slider.
        if (t.hDeg !== undefined) hTolCtrl.setValue(t.hDeg);
        if (t.s !== undefined) sTolCtrl.setValue(t.s);
        if (t.v !== undefined) vTolCtrl.setValue(t.v);
        host.requestRender();
      });
    },
    setTolerance: (t) => {
      if (t.hDeg !== undefined) hTolCtrl.setValue(t.hDeg);
      if (t.s !== undefined) sTolCtrl.setValue(t.s);
      if (t.v !== undefined) vTolCtrl.setValue(t.v);
    },
    unmix: () => unmixPanel.summary(),
    applying: () => applyPromise,
  };

  return () => {
    applyJob?.cancel();
    offObject();
    unmountAppearance();
    unmountChart();
    unmountPlausibility();
    unmountInitPanel();
    unmixPanel.dispose();
    unmountExportView();
    canvas.removeEventListener('pointerdown', onPointerDown);
    canvas.removeEventListener('pointerup', onPointerUp);
    canvas.classList.remove('curator-picking');
    preview.dispose();
    gui.destroy();
    delete window.fadeatlasCurator;
    container.classList.remove('curator');
    container.hidden = true;
    host.requestRender();
  };
}
