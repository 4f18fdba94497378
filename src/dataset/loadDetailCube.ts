// The cube the app's spectral model reads for a hyperspectral detail: the scan itself when it fits
// the budget as Float32, else the bake's sample of it (unmixing.json's `sample`: every s-th pixel of
// every s-th line, an ENVI pair beside the maps), so a scan of any size opens without the browser
// ever fetching it. The sample keeps the spread of the colours (a regular grid, not a mean); the
// model built on it is said to be built on it (`sample` in the result, a note in the app).
import { readEnvi, parseEnviHeader, type HyperCube } from '../spectral';
import { indexPath, keyPath, quote } from './checks';
import { DEFAULT_BUDGET, type ResourceBudget } from './budget';
import { decodeUtf8, errorText, fetchOrThrow, loadHyperspectral, type FetchBytes } from './load';
import { ManifestError } from './manifestError';
import { relativePathProblem } from './pathRule';
import { resolveAssetPath } from './resolveAssetPath';
import type { ObjectManifest } from './types';

export interface CubeSample {
  /** One pixel in stride x stride of the scan. */
  stride: number;
  /** The scan's own size. */
  fullWidth: number;
  fullHeight: number;
  /** Float32 bytes the whole scan would have needed. */
  fullBytes: number;
}

export interface DetailCube {
  cube: HyperCube;
  /** Null: the cube is the scan itself. */
  sample: CubeSample | null;
}

interface SampleEntry {
  header: string;
  data: string;
  stride: number;
  width: number;
  height: number;
  bands: number;
}

const positiveInt = (v: unknown): v is number => Number.isSafeInteger(v) && (v as number) > 0;

/** unmixing.json's size and sample, checked enough that a bad file fails by name. */
function parseIndex(bytes: Uint8Array, field: string, file: string): { width: number; height: number; sample: SampleEntry | null } {
  let json: unknown;
  try {
    json = JSON.parse(decodeUtf8(bytes, field, file));
  } catch (e) {
    if (e instanceof ManifestError) throw e;
    throw new ManifestError([{ path: field, message: `${quote(file)} is not JSON: ${errorText(e)}` }], file);
  }
  const o = json as { width?: unknown; height?: unknown; sample?: Partial<SampleEntry> } | null;
  const bad = (what: string): never => {
    throw new ManifestError([{ path: field, message: `${quote(file)}: ${what}; run \`fadeatlas bake\` on the object again` }], file);
  };
  if (!o || typeof o !== 'object' || !positiveInt(o.width) || !positiveInt(o.height)) bad('has no positive integer "width" and "height"');
  const s = o!.sample;
  if (s === undefined) return { width: o!.width as number, height: o!.height as number, sample: null };
  if (!s || typeof s.header !== 'string' || typeof s.data !== 'string' || ![s.stride, s.width, s.height, s.bands].every(positiveInt)) {
    bad('its "sample" needs header, data, stride, width, height and bands');
  }
  for (const p of [s!.header!, s!.data!]) {
    const problem = relativePathProblem(p);
    if (problem) bad(`its sample path ${quote(p)} is not a safe relative path (${problem})`);
  }
  if (Math.ceil((o!.width as number) / s!.stride!) !== s!.width || Math.ceil((o!.height as number) / s!.stride!) !== s!.height) {
    bad(`its sample of ${s!.width} x ${s!.height} is not one pixel in ${s!.stride} of ${o!.width} x ${o!.height}`);
  }
  return { width: o!.width as number, height: o!.height as number, sample: s as SampleEntry };
}

/**
 * What loadDetailCube reads for detail `id`: the scan itself (`whole`), or the bake's sample of it
 * (its index, header and data, paths relative to the object folder). Reads only the small files
 * that decide it (the ENVI header, the bake's index). The offline precache asks the same question,
 * so a kiosk never keeps a scan the page would never fetch.
 */
export type DetailCubePlan =
  | { whole: true }
  | { whole: false; files: { index: string; header: string; data: string }; sample: SampleEntry; fullBytes: number; fullWidth: number; fullHeight: number };

export async function planDetailCube(
  fetchBytes: FetchBytes, objectFolder: string, manifest: ObjectManifest, id: string, budget: Readonly<ResourceBudget> = DEFAULT_BUDGET,
): Promise<DetailCubePlan> {
  const entries = manifest.hyperspectral ?? [];
  const i = entries.findIndex((h) => h.id === id);
  const entry = entries[i];
  const whole = { whole: true } as const;
  if (!entry?.maps) return whole;
  const entryPath = indexPath('hyperspectral', i);
  const mapsField = keyPath(entryPath, 'maps');
  const readIndex = async () => parseIndex(await fetchOrThrow(fetchBytes, resolveAssetPath(objectFolder, entry.maps!), mapsField, entry.maps!), mapsField, entry.maps!);
  // A scan that fits is read whole (exact), and the bake's index is not needed to open the object
  // (offline, or a folder copied without bake/). The ENVI header is small: it says whether it fits.
  let scan: { width: number; height: number; bands: number; header: string } | null = null;
  if (entry.header !== undefined) {
    const headerField = keyPath(entryPath, 'header');
    const text = decodeUtf8(await fetchOrThrow(fetchBytes, resolveAssetPath(objectFolder, entry.header), headerField, entry.header), headerField, entry.header);
    try {
      const h = parseEnviHeader(text);
      scan = { width: h.samples, height: h.lines, bands: h.bands, header: entry.header };
    } catch (e) {
      throw new ManifestError([{ path: headerField, message: `${quote(entry.header)}: ${errorText(e)}` }], entry.header);
    }
    if (scan.width * scan.height * scan.bands * 4 <= budget.maxCubeBytes) return whole;
  }
  // A TIFF's size is in the file: the index says it, and where the index cannot be read the TIFF
  // reader applies the budget itself.
  const index = scan ? await readIndex() : await readIndex().catch(() => null);
  if (!index) return whole;
  const bands = scan?.bands ?? index.sample?.bands ?? 0;
  const fullBytes = (scan?.width ?? index.width) * (scan?.height ?? index.height) * bands * 4;
  // No sample (a bake before it had one): the whole read, whose refusal says to bake again.
  if (!index.sample || fullBytes <= budget.maxCubeBytes) return whole;
  if (scan && (scan.width !== index.width || scan.height !== index.height || scan.bands !== index.sample.bands)) {
    throw new ManifestError([{ path: mapsField, message: `${quote(entry.maps)} was baked from a ${index.width} x ${index.height} scan, but ${quote(scan.header)} says ${scan.width} x ${scan.height} x ${scan.bands}; run \`fadeatlas bake\` on the object again` }], entry.maps);
  }
  const dir = entry.maps.slice(0, entry.maps.lastIndexOf('/') + 1);
  return {
    whole: false,
    files: { index: entry.maps, header: dir + index.sample.header, data: dir + index.sample.data },
    sample: index.sample,
    fullBytes,
    fullWidth: index.width,
    fullHeight: index.height,
  };
}

/**
 * The scan `id` when it fits `budget.maxCubeBytes` as Float32; else, where the bake wrote one
 * (`hyperspectral[].maps`), its sample; else the budget's refusal (which says to bake).
 */
export async function loadDetailCube(
  fetchBytes: FetchBytes, objectFolder: string, manifest: ObjectManifest, id: string, budget: Readonly<ResourceBudget> = DEFAULT_BUDGET,
): Promise<DetailCube> {
  const plan = await planDetailCube(fetchBytes, objectFolder, manifest, id, budget);
  if (plan.whole) return { cube: await loadHyperspectral(fetchBytes, objectFolder, manifest, id, budget), sample: null };
  const i = (manifest.hyperspectral ?? []).findIndex((h) => h.id === id);
  const mapsField = keyPath(indexPath('hyperspectral', i), 'maps');
  const s = plan.sample;
  const sampleField = `${mapsField} (sample)`;
  const [headerBytes, dataBytes] = await Promise.all([
    fetchOrThrow(fetchBytes, resolveAssetPath(objectFolder, plan.files.header), sampleField, plan.files.header),
    fetchOrThrow(fetchBytes, resolveAssetPath(objectFolder, plan.files.data), sampleField, plan.files.data),
  ]);
  let cube: HyperCube;
  try {
    cube = readEnvi(decodeUtf8(headerBytes, sampleField, plan.files.header), dataBytes, { maxBytes: budget.maxCubeBytes });
  } catch (e) {
    throw new ManifestError([{ path: sampleField, message: `${quote(plan.files.header)}: ${errorText(e)}` }], plan.files.header);
  }
  if (cube.width !== s.width || cube.height !== s.height || cube.bands !== s.bands) {
    throw new ManifestError([{ path: mapsField, message: `${quote(plan.files.index)} was baked from a ${plan.fullWidth} x ${plan.fullHeight} scan, but its sample ${quote(plan.files.header)} is ${cube.width} x ${cube.height} x ${cube.bands}, not ${s.width} x ${s.height} x ${s.bands}; run \`fadeatlas bake\` on the object again` }], plan.files.index);
  }
  return { cube, sample: { stride: s.stride, fullWidth: plan.fullWidth, fullHeight: plan.fullHeight, fullBytes: plan.fullBytes } };
}
