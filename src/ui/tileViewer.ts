// A small zoom-and-pan viewer for the bake's tiled, mip-mapped maps (unmixing.json's `tiles`):
// it draws only the tiles of the level that matches the zoom and the part in view, fetching
// each once (a bounded cache), so a map of any size costs what the screen shows. Self-contained:
// the detail panel and the curator each mount one.
import { tilePath } from '../dataset';

export interface TileLevel {
  level: number;
  width: number;
  height: number;
  columns: number;
  rows: number;
}

export interface TileIndex {
  tileSize: number;
  /** With {map}, {level}, {x}, {y}; relative to the index file. */
  path: string;
  levels: TileLevel[];
  maps: { id: string; kind: string; range: [number, number] }[];
}

export interface TileViewer {
  element: HTMLElement;
  setMap(id: string): void;
  /** Zoom (screen px per full-resolution px) about the view's centre. */
  zoomTo(scale: number): void;
  /** Every tile URL fetched so far (for tests and the curator's readout). */
  requested(): string[];
  destroy(): void;
}

const CACHE_TILES = 192;

/** The unmixing index's tile section, checked enough that a bad file fails by name, not by NaN. */
export function parseTileIndex(json: unknown): TileIndex {
  const t = (json as { tiles?: TileIndex } | null)?.tiles;
  if (!t || !Number.isInteger(t.tileSize) || t.tileSize < 1 || typeof t.path !== 'string' || !Array.isArray(t.levels) || !t.levels.length || !Array.isArray(t.maps) || !t.maps.length) {
    throw new Error('unmixing.json has no usable "tiles" section (tileSize, path, levels, maps)');
  }
  return t;
}

export interface TileViewerOptions {
  width?: number;
  height?: number;
  label?: string;
  /**
   * The URL to load for a file's URL (default: itself). A dropped object's files are in memory, not
   * on the site: the app passes its resolver to blob: URLs, so its tiles show as a served object's do.
   */
  resolve?: (href: string) => string;
}

export function createTileViewer(indexUrl: URL, index: TileIndex, options: TileViewerOptions = {}): TileViewer {
  const element = document.createElement('div');
  element.className = 'tile-viewer';
  const canvas = document.createElement('canvas');
  canvas.width = options.width ?? 320;
  canvas.height = options.height ?? 240;
  canvas.tabIndex = 0;
  canvas.setAttribute('role', 'img');
  canvas.style.touchAction = 'none';
  canvas.style.cursor = 'grab';
  const bar = document.createElement('div');
  bar.className = 'tile-viewer-bar';
  const select = document.createElement('select');
  select.setAttribute('aria-label', 'map');
  for (const m of index.maps) select.append(new Option(m.kind === 'rmse' ? 'RMSE' : `abundance: ${m.id}`, m.id));
  const button = (text: string, title: string, fn: () => void): HTMLButtonElement => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.title = title;
    b.addEventListener('click', fn);
    return b;
  };
  const readout = document.createElement('span');
  bar.append(select, button('−', 'zoom out', () => zoomAbout(0.5)), button('+', 'zoom in', () => zoomAbout(2)), button('fit', 'whole map', () => fit()), readout);
  element.append(canvas, bar);

  const full = index.levels[0];
  const ctx = canvas.getContext('2d')!;
  const cache = new Map<string, HTMLImageElement>();
  const requested: string[] = [];
  let map = index.maps[0].id;
  // View: full-resolution pixel at the canvas's top-left, and screen px per full-resolution px.
  let ox = 0;
  let oy = 0;
  let scale = 1;
  let frame = 0;
  let destroyed = false;

  const urlOf = (level: number, x: number, y: number): string =>
    new URL(tilePath(index.path, encodeURIComponent(map), level, x, y), indexUrl).href;

  const resolve = options.resolve ?? ((href: string) => href);
  const tileImage = (url: string): HTMLImageElement | null => {
    let img = cache.get(url);
    if (img) {
      // Re-insert: the Map's order is the least-recently-used order.
      cache.delete(url);
      cache.set(url, img);
      return img.complete && img.naturalWidth > 0 ? img : null;
    }
    img = new Image();
    img.decoding = 'async';
    img.onload = () => schedule();
    try {
      img.src = resolve(url);
    } catch {
      img.src = 'data:,'; // a tile the drop lacks: drawn as missing, never fetched from the server
    }
    requested.push(url);
    cache.set(url, img);
    while (cache.size > CACHE_TILES) cache.delete(cache.keys().next().value!);
    return null;
  };

  const draw = (): void => {
    frame = 0;
    if (destroyed) return;
    const T = index.tileSize;
    // The coarsest level whose pixels are still at least one screen pixel each.
    const wanted = Math.floor(Math.log2(1 / scale));
    const L = index.levels[Math.max(0, Math.min(index.levels.length - 1, wanted))];
    const f = 2 ** L.level; // full-resolution pixels per level pixel
    ctx.imageSmoothingEnabled = scale < 1;
    ctx.fillStyle = '#222';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    const span = T * f; // full-resolution pixels per tile
    const tx0 = Math.max(0, Math.floor(ox / span));
    const ty0 = Math.max(0, Math.floor(oy / span));
    const tx1 = Math.min(L.columns - 1, Math.floor((ox + canvas.width / scale) / span));
    const ty1 = Math.min(L.rows - 1, Math.floor((oy + canvas.height / scale) / span));
    for (let ty = ty0; ty <= ty1; ty++) {
      for (let tx = tx0; tx <= tx1; tx++) {
        const img = tileImage(urlOf(L.level, tx, ty));
        if (!img) continue;
        ctx.drawImage(img, (tx * span - ox) * scale, (ty * span - oy) * scale, img.naturalWidth * f * scale, img.naturalHeight * f * scale);
      }
    }
    readout.textContent = `${Math.round(scale * 100)} %, level ${L.level}`;
    canvas.setAttribute('aria-label', `${options.label ?? 'map'} ${select.selectedOptions[0]?.text ?? ''}, ${full.width} x ${full.height} pixels, ${readout.textContent}`);
  };
  const schedule = (): void => {
    if (!frame && !destroyed) frame = requestAnimationFrame(draw);
  };
  const clampView = (): void => {
    const vw = canvas.width / scale;
    const vh = canvas.height / scale;
    ox = vw >= full.width ? (full.width - vw) / 2 : Math.max(0, Math.min(full.width - vw, ox));
    oy = vh >= full.height ? (full.height - vh) / 2 : Math.max(0, Math.min(full.height - vh, oy));
  };
  const setScale = (next: number, cx: number, cy: number): void => {
    const fitScale = Math.min(canvas.width / full.width, canvas.height / full.height);
    const s = Math.max(Math.min(fitScale, 1), Math.min(32, next));
    ox += cx / scale - cx / s;
    oy += cy / scale - cy / s;
    scale = s;
    clampView();
    schedule();
  };
  const zoomAbout = (factor: number): void => setScale(scale * factor, canvas.width / 2, canvas.height / 2);
  const fit = (): void => {
    scale = Math.min(canvas.width / full.width, canvas.height / full.height);
    clampView();
    schedule();
  };

  const onWheel = (e: WheelEvent): void => {
    e.preventDefault();
    const r = canvas.getBoundingClientRect();
    setScale(scale * (e.deltaY < 0 ? 1.25 : 0.8), ((e.clientX - r.left) * canvas.width) / r.width, ((e.clientY - r.top) * canvas.height) / r.height);
  };
  let drag: { x: number; y: number } | null = null;
  const onDown = (e: PointerEvent): void => {
    drag = { x: e.clientX, y: e.clientY };
    canvas.setPointerCapture(e.pointerId);
    canvas.style.cursor = 'grabbing';
  };
  const onMove = (e: PointerEvent): void => {
    if (!drag) return;
    const r = canvas.getBoundingClientRect();
    ox -= ((e.clientX - drag.x) * canvas.width) / r.width / scale;
    oy -= ((e.clientY - drag.y) * canvas.height) / r.height / scale;
    drag = { x: e.clientX, y: e.clientY };
    clampView();
    schedule();
  };
  const onUp = (): void => {
    drag = null;
    canvas.style.cursor = 'grab';
  };
  const onKey = (e: KeyboardEvent): void => {
    const step = 64 / scale;
    if (e.key === '+' || e.key === '=') zoomAbout(2);
    else if (e.key === '-') zoomAbout(0.5);
    else if (e.key === 'ArrowLeft') ox -= step;
    else if (e.key === 'ArrowRight') ox += step;
    else if (e.key === 'ArrowUp') oy -= step;
    else if (e.key === 'ArrowDown') oy += step;
    else return;
    e.preventDefault();
    clampView();
    schedule();
  };
  const onSelect = (): void => {
    map = select.value;
    schedule();
  };
  canvas.addEventListener('wheel', onWheel, { passive: false });
  canvas.addEventListener('pointerdown', onDown);
  canvas.addEventListener('pointermove', onMove);
  canvas.addEventListener('pointerup', onUp);
  canvas.addEventListener('pointercancel', onUp);
  canvas.addEventListener('keydown', onKey);
  select.addEventListener('change', onSelect);
  fit();

  return {
    element,
    setMap(id) {
      if (!index.maps.some((m) => m.id === id)) throw new Error(`no map ${JSON.stringify(id)}; maps: ${index.maps.map((m) => m.id).join(', ')}`);
      select.value = id;
      onSelect();
    },
    zoomTo(s) {
      setScale(s, canvas.width / 2, canvas.height / 2);
    },
    requested: () => requested.slice(),
    destroy() {
      destroyed = true;
      if (frame) cancelAnimationFrame(frame);
      canvas.removeEventListener('wheel', onWheel);
      canvas.removeEventListener('pointerdown', onDown);
      canvas.removeEventListener('pointermove', onMove);
      canvas.removeEventListener('pointerup', onUp);
      canvas.removeEventListener('pointercancel', onUp);
      canvas.removeEventListener('keydown', onKey);
      select.removeEventListener('change', onSelect);
      for (const img of cache.values()) img.onload = null;
      cache.clear();
      element.remove();
    },
  };
}

/** Fetches an unmixing.json and mounts its viewer; the URL of the index is the base of its tiles. */
export async function openTileViewer(indexUrl: URL, options: TileViewerOptions = {}): Promise<TileViewer> {
  const r = await fetch(options.resolve ? options.resolve(indexUrl.href) : indexUrl);
  if (!r.ok) throw new Error(`${indexUrl.pathname}: HTTP ${r.status}`);
  return createTileViewer(indexUrl, parseTileIndex(await r.json()), options);
}
