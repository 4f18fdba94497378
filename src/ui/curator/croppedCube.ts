// The curator's cube for live unmixing: a dropped scan within the budget is read whole; a larger
// one is read through the streaming reader as a centred window that fits the budget (the bake
// unmixes the whole scan), and the note says so. Served objects load as before (budget applies).
import { loadHyperspectral, resolveInsideFolder, type ObjectManifest, type ResourceBudget } from '../../dataset';
import { virtualFile } from '../../render/virtualFiles';
import { blobSource, collectTiles, openEnvi, openTiff, parseEnviHeader, type CubeWindow, type HyperCube } from '../../spectral';

export interface CuratorCube {
  cube: HyperCube;
  /** Set when only a window of the scan was read. */
  note: string | null;
  window: CubeWindow | null;
}

const mib = (bytes: number): string => `${(bytes / 2 ** 20).toFixed(0)} MiB`;

/** The largest centred window of width x height x bands whose Float32 cube fits `limit` bytes. */
export function centredWindow(width: number, height: number, bands: number, limit: number): CubeWindow | null {
  if (width * height * bands * 4 <= limit) return null;
  const pixels = Math.max(1, Math.floor(limit / (4 * bands)));
  const side = Math.max(1, Math.floor(Math.sqrt(pixels)));
  const w = Math.min(width, side);
  const h = Math.min(height, Math.max(1, Math.floor(pixels / w)));
  return { x0: Math.floor((width - w) / 2), y0: Math.floor((height - h) / 2), width: w, height: h };
}

export async function loadCuratorCube(
  fetchBytes: (url: string) => Promise<Uint8Array>, baseUrl: URL, manifest: ObjectManifest, detailId: string, budget: Readonly<ResourceBudget>,
): Promise<CuratorCube> {
  const i = (manifest.hyperspectral ?? []).findIndex((h) => h.id === detailId);
  const entry = manifest.hyperspectral?.[i];
  const dataPath = entry?.tiff ?? entry?.data;
  const blob = entry && dataPath ? virtualFile(resolveInsideFolder(baseUrl, dataPath, `hyperspectral[${i}]`).href) : undefined;
  if (!entry || !blob) return { cube: await loadHyperspectral(fetchBytes, baseUrl.href, manifest, detailId, budget), note: null, window: null };
  const source = blobSource(blob);
  const limit = budget.maxCubeBytes;
  if (entry.tiff !== undefined) {
    const probe = await openTiff(source, { maxCubeBytes: limit });
    const window = centredWindow(probe.width, probe.height, probe.bands, limit);
    const s = window ? await openTiff(source, { maxCubeBytes: limit, window }) : probe;
    const cube = await collectTiles(s.tiles(), s.window.width, s.window.height, s.bands, s.wavelengths);
    return { cube, window, note: window ? noteFor(probe.width, probe.height, probe.bands, window, limit) : null };
  }
  const headerBlob = virtualFile(resolveInsideFolder(baseUrl, entry.header, `hyperspectral[${i}].header`).href);
  const header = parseEnviHeader(headerBlob ? await headerBlob.text() : new TextDecoder().decode(await fetchBytes(resolveInsideFolder(baseUrl, entry.header).href)));
  const window = centredWindow(header.samples, header.lines, header.bands, limit);
  const s = openEnvi(header, source, { window: window ?? undefined });
  const cube = await collectTiles(s.tiles(), s.window.width, s.window.height, s.bands, s.wavelengths);
  return { cube, window, note: window ? noteFor(header.samples, header.lines, header.bands, window, limit) : null };
}

function noteFor(width: number, height: number, bands: number, w: CubeWindow, limit: number): string {
  return (
    `The scan is ${width} x ${height} x ${bands} (${mib(width * height * bands * 4)} as Float32), over this page's limit of ${mib(limit)}: ` +
    `unmixing the centred ${w.width} x ${w.height} window (x ${w.x0}–${w.x0 + w.width - 1}, y ${w.y0}–${w.y0 + w.height - 1}), read from the dropped file by the streaming reader. ` +
    '`fadeatlas bake` unmixes the whole scan.'
  );
}
