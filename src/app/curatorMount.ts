// The curator workbench's side of the app: implements the curator's port over the store, the object
// session and the API, and mounts the workbench (lazily imported) beside the canvas. Unmounting
// removes everything it added: listeners, observers, subscriptions and the panel.
import { DEFAULT_DISPLAY } from '../dataset';
import type { CuratorPort } from '../ui/curator/port';
import type { Viewer } from '../render/viewer';
import type { FadeatlasApi } from './api';
import type { AppState } from './appState';
import type { Store } from './store';
import type { ObjectSession } from './objectSession';
import type { InitRerunOptions } from './droppedModel';
import type { DroppedFile } from './droppedObject';
import type { MadeModelInfo } from '../ui/curator/port';

export interface CuratorMount {
  mount(): Promise<void>;
  unmount(): void;
  mounted(): boolean;
}

/** The model a drop made the open object from (boot.ts keeps it), and init run on it again. */
export interface MadeModels {
  last: (MadeModelInfo & { files: DroppedFile[] }) | null;
  rerun(options: InitRerunOptions): Promise<void>;
}

export function createCuratorMount(o: { viewer: Viewer; viewport: HTMLElement; store: Store<AppState>; session: ObjectSession; api: () => FadeatlasApi; made: MadeModels }): CuratorMount {
  const { viewer, store, session } = o;
  let unmountWorkbench: (() => void) | null = null;
  let container: HTMLElement | null = null;
  let mounting: Promise<void> | null = null;
  const showAlert = (lines: string[]): void => store.update((s) => ({ ...s, errors: lines }));
  return {
    mounted: () => unmountWorkbench !== null,
    mount() {
      if (unmountWorkbench) return Promise.resolve();
      mounting ??= (async () => {
        const { mountCurator } = await import('../ui/curator');
        container = document.createElement('aside');
        container.className = 'curator';
        container.setAttribute('aria-label', 'Curator workbench');
        o.viewport.append(container);
        const api = o.api();
        const port: CuratorPort = {
          viewer,
          container,
          current: () => store.get().object?.scene ?? null,
          spectral: () => store.get().object?.evidence.spectral ?? null,
          appearance: () => store.get().appearance,
          setAppearance: (patch) => store.update((s) => ({ ...s, appearance: { ...s.appearance, ...patch } })),
          setMode: (mode, options) => api.setMode(mode, options),
          setTime: (years) => api.setTime(years),
          setLight: (light) => api.setLight(light),
          setAdaptation: (adaptation) => api.setAdaptation(adaptation),
          colourfulness: () => api.colourfulness(),
          shareUrl: () => api.shareUrl(),
          onObjectChange: (fn) => session.onObjectChange(fn),
          setLabels: (labels) => session.setLabels(labels),
          setManifest: (manifest) => session.setManifest(manifest),
          requestRender: () => viewer.requestRender(),
          alert: showAlert,
          display: () => store.get().object?.display ?? DEFAULT_DISPLAY,
          setDisplay: (d) => session.setDisplay(d),
          // Only while the open object is the one the last drop made (another object may have opened since).
          madeModel: () => {
            const last = o.made.last;
            return last && store.get().object?.scene.manifest.id === last.objectId ? last : null;
          },
          rerunInit: (options) => o.made.rerun(options),
        };
        unmountWorkbench = mountCurator(port);
      })().finally(() => {
        mounting = null;
      });
      return mounting;
    },
    unmount() {
      unmountWorkbench?.();
      unmountWorkbench = null;
      container?.remove();
      container = null;
    },
  };
}
