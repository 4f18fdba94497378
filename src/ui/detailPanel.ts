// "The measured detail": the hyperspectral patch as it looks today beside how the spectral model
// shows it at the chosen time, so a visitor sees the evidence behind the spectral modes.
import { STRINGS } from './strings';
import { openTileViewer, type TileViewer } from './tileViewer';

/** What the panel draws: the detail's size and its image at a time under a light. */
export interface DetailSource {
  model: { width: number; height: number };
  imageAt(tYears: number, kelvin: number, out: Uint8ClampedArray): Uint8ClampedArray;
}

export interface DetailPanel {
  show(source: DetailSource | null, sizeMm: readonly [number, number] | null): void;
  update(tYears: number, kelvin: number, label: string): void;
  setVisible(visible: boolean): void;
  /** The bake's tiled maps of the scan (unmixing.json), or null; loaded only when shown. `resolve`: see TileViewerOptions. */
  showMaps(indexUrl: URL | null, resolve?: (href: string) => string): void;
}

export function createDetailPanel(host: HTMLElement): DetailPanel {
  const figure = document.createElement('figure');
  figure.className = 'group detail';
  figure.hidden = true;
  const caption = document.createElement('figcaption');
  caption.textContent = STRINGS.detailTitle;
  const row = document.createElement('div');
  row.className = 'detail-row';
  const make = (): { wrap: HTMLDivElement; canvas: HTMLCanvasElement; label: HTMLSpanElement } => {
    const wrap = document.createElement('div');
    const canvas = document.createElement('canvas');
    canvas.setAttribute('role', 'img');
    const label = document.createElement('span');
    wrap.append(canvas, label);
    row.append(wrap);
    return { wrap, canvas, label };
  };
  const today = make();
  const at = make();
  const note = document.createElement('p');
  note.className = 'help';
  figure.append(caption, note, row);
  host.append(figure);
  // The baked maps: a tile viewer that fetches only the tiles in view (ui/tileViewer.ts).
  const mapsFigure = document.createElement('figure');
  mapsFigure.className = 'group detail-maps';
  mapsFigure.hidden = true;
  const mapsCaption = document.createElement('figcaption');
  mapsCaption.textContent = STRINGS.detailMapsTitle;
  const mapsNote = document.createElement('p');
  mapsNote.className = 'help';
  mapsFigure.append(mapsCaption, mapsNote);
  host.append(mapsFigure);
  let mapsUrl: URL | null = null;
  let mapsResolve: ((href: string) => string) | undefined;
  let viewer: TileViewer | null = null;
  let opening: URL | null = null;
  let shown = false;
  const refreshMaps = (): void => {
    mapsFigure.hidden = !shown || !mapsUrl;
    if (mapsFigure.hidden || !mapsUrl || viewer || opening === mapsUrl) return;
    const url = (opening = mapsUrl);
    openTileViewer(url, { width: 320, height: 240, label: STRINGS.detailMapsTitle, resolve: mapsResolve }).then(
      (v) => {
        if (url !== mapsUrl) return v.destroy();
        viewer = v;
        mapsNote.textContent = '';
        mapsFigure.append(v.element);
      },
      (e: Error) => {
        if (url === mapsUrl) mapsNote.textContent = e.message;
      },
    );
  };

  let source: DetailSource | null = null;
  let buffer: Uint8ClampedArray | null = null;
  let lastKey = '';

  const draw = (canvas: HTMLCanvasElement, tYears: number, kelvin: number): void => {
    if (!source || !buffer) return;
    source.imageAt(tYears, kelvin, buffer);
    canvas.getContext('2d')!.putImageData(new ImageData(buffer as Uint8ClampedArray<ArrayBuffer>, source.model.width, source.model.height), 0, 0);
  };

  return {
    show(src, sizeMm) {
      source = src;
      lastKey = '';
      figure.hidden = !src;
      if (!src) return;
      const m = src.model;
      buffer = new Uint8ClampedArray(m.width * m.height * 4);
      for (const c of [today.canvas, at.canvas]) {
        c.width = m.width;
        c.height = m.height;
      }
      today.label.textContent = STRINGS.timeToday;
      const size = sizeMm ? STRINGS.detailSize(sizeMm[0] / 10, sizeMm[1] / 10) : '';
      today.canvas.setAttribute('aria-label', `${STRINGS.detailTitle}, ${size}, ${STRINGS.timeToday}`);
      note.textContent = size;
    },
    update(tYears, kelvin, label) {
      if (!source) return;
      const key = `${tYears}|${kelvin}`;
      if (key === lastKey) return;
      if (!lastKey || !lastKey.endsWith(`|${kelvin}`)) draw(today.canvas, 0, kelvin);
      draw(at.canvas, tYears, kelvin);
      at.label.textContent = label;
      at.canvas.setAttribute('aria-label', `${STRINGS.detailTitle}, ${label}`);
      lastKey = key;
    },
    setVisible(visible) {
      figure.hidden = !visible || !source;
      shown = visible;
      refreshMaps();
    },
    showMaps(indexUrl, resolve) {
      if (indexUrl?.href === mapsUrl?.href) return;
      mapsResolve = resolve;
      viewer?.destroy();
      viewer = null;
      opening = null;
      mapsNote.textContent = '';
      mapsUrl = indexUrl;
      refreshMaps();
    },
  };
}
