// The one subscriber that keeps the page in step with the app state: the object's materials and
// lights, the stage, the visitor controls, the detail and about panels, the wipe, the picker, the
// live summary, the alert and the page state. Whoever changes the state (a button, the API, the
// kiosk, the curator), what the page shows follows from it here and nowhere else.
import { resolveInsideFolder } from '../dataset';
import { fetchableUrl } from '../render/virtualFiles';
import { applyAppearance } from '../render/appearance';
import { MODE_REGISTRY } from '../render/modeRegistry';
import type { ModeName } from '../render/modes';
import type { Viewer } from '../render/viewer';
import { STRINGS } from '../ui/strings';
import type { VisitorPanel } from '../ui/visitorPanel';
import type { DetailPanel } from '../ui/detailPanel';
import type { AboutPanel } from '../ui/aboutPanel';
import { modelNotesFor } from './timeline';
import { compareAppearance, type AppState, type OpenObject } from './appState';
import type { CompareWipe } from './compareWipe';
import type { ObjectPicker } from './objectPicker';
import type { Stage } from './stage';
import type { PageElements } from './pageShell';
import { setPageState } from './pageShell';
import { choiceFor } from './timeline';

export interface ViewParts {
  viewer: Viewer;
  page: PageElements;
  panel: VisitorPanel;
  detail: DetailPanel;
  about: AboutPanel;
  wipe: CompareWipe;
  picker: ObjectPicker;
  stage: Stage;
}

export function describeMode(object: OpenObject | null, mode: ModeName, photoId: string | null): string {
  if (mode === 'reference') {
    const photos = object?.scene.manifest.photos;
    const p = photos?.find((x) => x.id === photoId) ?? photos?.[0];
    return `${STRINGS.modes.reference.label} ${p?.date ?? ''}`.trim();
  }
  return STRINGS.modes[mode].label;
}

function sameCompareLook(a: AppState['compare'], b: AppState['compare']): boolean {
  return a === b || (!!a && !!b && a.mode === b.mode && a.timeYears === b.timeYears && a.photoId === b.photoId);
}

export function createViewSync(v: ViewParts): (state: AppState, previous: AppState | null) => void {
  const { viewer, page, panel, detail, about, wipe, picker, stage } = v;
  return (s, p) => {
    if (s.page !== p?.page) setPageState(s.page);
    if (s.errors !== p?.errors) {
      page.alertBox.textContent = s.errors.join('\n');
      page.alertBox.hidden = s.errors.length === 0;
    }
    const o = s.object;
    if (o && o !== p?.object) {
      const m = o.scene.manifest;
      if (o.scene !== p?.object?.scene) {
        page.meta.textContent = [m.date, m.accession].filter(Boolean).join(' · ');
        page.meta.title = m.credits ?? '';
        about.show(m, modelNotesFor(m, o.evidence.spectral));
        const hsi = m.hyperspectral?.find((h) => h.id === m.regions?.[o.evidence.spectral?.regionIndex ?? -1]?.hyperspectral);
        detail.show(o.evidence.spectral, hsi?.sizeMm ?? null);
        const mapped = hsi?.maps ? hsi : m.hyperspectral?.find((h) => h.maps);
        // A dropped object's tiles are read from the drop (blob: URLs), never fetched from the site.
        detail.showMaps(mapped?.maps ? resolveInsideFolder(o.scene.baseUrl, mapped.maps, 'hyperspectral[].maps') : null, fetchableUrl);
      }
      if (o.choices !== p?.object?.choices) panel.setModes(o.choices, o.choices[0]);
      if (o.timeline !== p?.object?.timeline) panel.configureTimeline(o.timeline);
    }
    // The picker shows the open object, also after a failed load left it pointing elsewhere.
    if (o && (o !== p?.object || s.page !== p?.page)) picker.show(o.pickerValue, o.scene.title);

    const a = s.appearance;
    if (o) {
      const looksChanged = a !== p?.appearance || o !== p?.object || !sameCompareLook(s.compare, p?.compare ?? null);
      if (looksChanged) {
        applyAppearance(o.scene, o.scene.materials, a, o.targets, o.display.illuminanceLux);
        const cmp = compareAppearance(s);
        if (cmp) applyAppearance(o.scene, o.scene.compareMaterials, cmp, o.targets, o.display.illuminanceLux);
        stage.sync(a.light, o.scene);
      }
      const choice = choiceFor(o.choices, a.mode, a.photoId);
      if (choice) panel.setActive(choice);
    }
    panel.setTime(a.timeYears);
    panel.setKelvin(a.light.kelvin, typeof a.light.spd === 'string' ? a.light.spd : undefined);
    panel.setDiffuseOnly(a.diffuseOnly);
    panel.setCompare(!!s.compare);

    const when = panel.timeLabel(a.timeYears);
    const detailShown = !!o && MODE_REGISTRY[a.mode].showsDetail;
    detail.setVisible(detailShown);
    if (detailShown && (a !== p?.appearance || o !== p?.object)) detail.update(a.timeYears, a.light.kelvin, when);

    if (s.page === 'loading' && s.loadingTitle) page.summary.textContent = STRINGS.summaryLoading(s.loadingTitle);
    else if (o) page.summary.textContent = STRINGS.summaryState(o.scene.title, describeMode(o, a.mode, a.photoId), when, Math.round(a.light.kelvin));

    const c = s.compare;
    wipe.sync(
      o && c
        ? {
            split: c.split,
            scene: o.scene,
            left: `${describeMode(o, a.mode, a.photoId)} · ${when}`,
            right: `${describeMode(o, c.mode, c.photoId)} · ${panel.timeLabel(c.timeYears)}`,
          }
        : null,
    );
    viewer.requestRender();
  };
}
