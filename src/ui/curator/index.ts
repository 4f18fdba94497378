// The curator workbench (?curator=1): a lil-gui panel beside the viewport for the segmentation
// rules (live GPU preview, pick a colour, apply in a Worker, import/export), the appearance state,
// hyperspectral unmixing, readouts, the colourfulness-over-time chart and view export.
import GUI, { type Controller } from 'lil-gui';
import { Raycaster, Vector2, type Mesh, type Object3D } from 'three';
import type { CuratorHost } from '../../app/curatorHost';
import type { ObjectScene } from '../../render/objectScene';
import { regionSlots } from '../../render/appearance';
import { SegmentationPreview, MAX_PREVIEW_REGIONS } from '../../render/segmentationPreview';
import { JobCancelledError, type RunningJob } from '../../workers/client';
import type { SegmentationJobResult } from '../../workers/segmentation.worker';
import { segmentInWorker, editableParts } from '../../render/objectScene';
import { editableRegions, manifestWithRules, regionRules, type EditableRegion } from './rulesModel';
import { boxAroundHsv, DEFAULT_TOLERANCE, texelHsv, uvToTexel, type HsvTolerance } from './pickBox';
import { createProgressRow } from './progressRow';
import { downloadBlob, fileSafe } from './download';
import { mountSegmentationIo } from './segmentationIo';
import { mountAppearanceFolders } from './appearanceFolders';
import { mountUnmixPanel, type UnmixSummary } from './unmixPanel';
import { mountReadouts } from './readouts';
import { mountChart } from './colourfulnessChart';
import { injectLilGuiStyles } from './lilGuiStyles';
import { regionAreaStats, type HsvBox } from '../../segmentation';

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

/** What tests read through window.fadeatlasCurator (small, read-mostly). */
export interface CuratorDebug {
  regions(): EditableRegion[];
  /** Pixel (x, y) of the canvas (CSS px; through its centre) → atlas texel, its label and HSV, or null off the model. */
  texelAt(x: number, y: number): { u: number; v: number; x: number; y: number; label: number; hsv: [number, number, number] } | null;
  /** FNV-1a of the labels the page holds now, and their size. */
  labelsDigest(): { hash: number; width: number; height: number; counts: number[] };
  /** Changes the picked box's hue tolerance by `deltaDeg` and counts frames until pixel (x, y) changes. */
  measurePreviewLatency(x: number, y: number, tolerance: Partial<HsvTolerance>): Promise<{ frames: number; before: number[]; after: number[] }>;
  setTolerance(t: Partial<HsvTolerance>): void;
  /** Renders now and reads canvas pixel (x, y) (CSS px from the top-left), RGBA bytes. */
  pixelAt(x: number, y: number): number[];
  unmix(): UnmixSummary | null;
  applying(): Promise<void> | null;
}

declare global {
  interface Window {
    fadeatlasCurator?: CuratorDebug;
  }
}

function fnv1a(bytes: Uint8Array): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < bytes.length; i++) {
    h ^= bytes[i];
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

/** lil-gui rows for one box: getters and setters straight onto the HsvBox arrays. */
function boxProxy(box: HsvBox): Record<'hMin' | 'hMax' | 'sMin' | 'sMax' | 'vMin' | 'vMax', number> {
  const p = {} as Record<'hMin' | 'hMax' | 'sMin' | 'sMax' | 'vMin' | 'vMax', number>;
  const bind = (name: keyof typeof p, arr: [number, number], i: 0 | 1): void => {
    Object.defineProperty(p, name, { get: () => arr[i], set: (x: number) => (arr[i] = x), enumerable: true });
  };
  bind('hMin', box.h, 0);
  bind('hMax', box.h, 1);
  bind('sMin', box.s, 0);
  bind('sMax', box.s, 1);
  bind('vMin', box.v, 0);
  bind('vMax', box.v, 1);
  return p;
}

export function mountCurator(host: CuratorHost): void {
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

  // A 2D view of the atlas: clicking it picks the texel under the pointer.
  const atlasView = document.createElement('canvas');
  atlasView.className = 'curator-atlas';
  atlasView.width = 256;
  atlasView.height = 256;
  atlasView.tabIndex = 0;
  atlasView.setAttribute('role', 'img');
  atlasView.setAttribute('aria-label', 'The object\u2019s texture atlas: click, or move with the arrow keys and press Enter, to pick a colour');
  rulesFolder.$children.append(atlasView);
  const drawAtlasView = (): void => {
    const ctx = atlasView.getContext('2d');
    if (!ctx || !scene?.atlasRgba) return;
    const { width, height } = scene.atlasSize;
    const img = ctx.createImageData(atlasView.width, atlasView.height);
    for (let y = 0; y < atlasView.height; y++) {
      const sy = Math.min(height - 1, Math.floor(((y + 0.5) * height) / atlasView.height));
      for (let x = 0; x < atlasView.width; x++) {
        const sx = Math.min(width - 1, Math.floor(((x + 0.5) * width) / atlasView.width));
        const s = (sy * width + sx) * 4;
        const d = (y * atlasView.width + x) * 4;
        img.data[d] = scene.atlasRgba[s];
        img.data[d + 1] = scene.atlasRgba[s + 1];
        img.data[d + 2] = scene.atlasRgba[s + 2];
        img.data[d + 3] = 255;
      }
    }
    ctx.putImageData(img, 0, 0);
  };
  // Keyboard: arrows move a cross-hair over the atlas (Shift for bigger steps), Enter picks there.
  const cursor = { u: 0.5, v: 0.5, shown: false };
  const drawCursor = (): void => {
    drawAtlasView();
    if (!cursor.shown) return;
    const ctx = atlasView.getContext('2d');
    if (!ctx) return;
    const x = cursor.u * atlasView.width;
    const y = cursor.v * atlasView.height;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 1;
    ctx.strokeRect(x - 4.5, y - 4.5, 9, 9);
  };
  atlasView.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? 1 / 16 : 1 / 256;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    const m = moves[e.key];
    if (m) {
      cursor.u = Math.min(0.999, Math.max(0, cursor.u + m[0]));
      cursor.v = Math.min(0.999, Math.max(0, cursor.v + m[1]));
      cursor.shown = true;
      drawCursor();
      e.preventDefault();
    } else if (e.key === 'Enter' || e.key === ' ') {
      if (!rulesState.picking) armPick();
      pickUv(cursor.u, cursor.v);
      e.preventDefault();
    }
  });
  atlasView.addEventListener('click', (e) => {
    if (!scene?.atlasRgba) return;
    const r = atlasView.getBoundingClientRect();
    if (!rulesState.picking) armPick(); // a click on the atlas is a pick by itself
    pickUv((e.clientX - r.left) / r.width, (e.clientY - r.top) / r.height);
  });

  const regionFolders: GUI[] = [];
  const rebuildRegionFolders = (): void => {
    const open = regionFolders.map((f) => !f._closed);
    regionFolders.splice(0).forEach((f) => f.destroy());
    regions.forEach((region, ri) => {
      const f = rulesFolder.addFolder(`${ri + 1}. ${region.label}`);
      regionFolders.push(f);
      f.add(region, 'priority', -10, 10, 1).onChange(onRulesEdited);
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
  canvas.addEventListener('pointerdown', (e) => (downAt = { x: e.clientX, y: e.clientY }));
  canvas.addEventListener('pointerup', (e) => {
    if (!rulesState.picking || !downAt) return;
    const moved = Math.hypot(e.clientX - downAt.x, e.clientY - downAt.y);
    downAt = null;
    if (moved > 4) return; // an orbit drag, not a pick
    const hit = uvAt(e.clientX, e.clientY);
    if (hit) pickUv(hit.u, hit.v);
  });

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
    drawAtlasView();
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
  mountAppearanceFolders(gui, host);
  const unmixPanel = mountUnmixPanel(gui, host);
  mountReadouts(gui, host, () => scene);
  mountChart(gui, host, {
    beforeRun: () => preview.detach(),
    afterRun: () => syncPreview(),
  });

  const viewFolder = gui.addFolder('Export the view');
  const linkOut = document.createElement('input');
  linkOut.type = 'text';
  linkOut.readOnly = true;
  linkOut.className = 'curator-link';
  linkOut.setAttribute('aria-label', 'Shareable link');
  viewFolder.add({
    screenshot: () => {
      const s = host.api.getState();
      const name = `${fileSafe(s.objectId ?? 'object')}-${s.mode}-${s.timeYears.toFixed(1)}y-${Math.round(s.light.kelvin)}K.png`;
      // Render and copy in one task: the drawing buffer is not kept after it is shown.
      host.viewer.renderNow();
      canvas.toBlob((blob) => {
        if (blob) downloadBlob(name, blob);
      }, 'image/png');
    },
  }, 'screenshot').name('save screenshot (PNG)');
  viewFolder.add({
    link: async () => {
      const url = host.api.shareUrl();
      linkOut.value = url;
      try {
        await navigator.clipboard.writeText(url);
        linkOut.title = 'Copied to the clipboard';
      } catch {
        linkOut.title = 'Copy it from here (the clipboard was not available)';
        linkOut.select();
      }
    },
  }, 'link').name('copy shareable link');
  viewFolder.$children.append(linkOut);
  viewFolder.close();

  // The panel covers the right of the canvas: shift the projection so the object is centred in
  // what stays visible (a view offset keeps raycasts and read-backs consistent with the image).
  const camera = host.viewer.camera;
  const layout = { centreLeft: true };
  const centreView = (): void => {
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    const p = container.offsetWidth;
    if (layout.centreLeft && p > 0 && p < w * 0.8) camera.setViewOffset(w, h, Math.round(p / 2), 0, w, h);
    else camera.clearViewOffset();
    host.requestRender();
  };
  new ResizeObserver(centreView).observe(container);
  new ResizeObserver(centreView).observe(canvas);
  viewFolder.add(layout, 'centreLeft').name('centre the object beside the panel').onChange(centreView);
  centreView();

  [tolFolder, applyFolder, visibilityFolder].forEach((f) => f.open());
  host.onObjectChange(onObject);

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
}
