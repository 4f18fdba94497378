// Loads an object and its spectral evidence through a caller-supplied `fetchBytes`, so the same
// code runs in the browser (fetch), in a Worker and in the CLI (fs): no DOM and no fetch here.
// Every failure becomes a ManifestError naming the manifest field at fault and the file.

import { assertCubeWithinLimit, CubeFormatError, parseEnviHeader, readEnvi, readSpectraCsv, readTiffCube } from '../spectral';
import type { HyperCube, SpectraTable } from '../spectral';
import { indexPath, keyPath, quote } from './checks';
import { DEFAULT_BUDGET, type ResourceBudget } from './budget';
import { ManifestError } from './manifestError';
import { parseObjectJson } from './parseObjectJson';
import { objectFolderOf, resolveAssetPath } from './resolveAssetPath';
import type { HyperspectralSpec, ObjectManifest, Problem, SpectraSpec } from './types';

/** Reads a file: a URL or a path, as the caller's environment understands it. Rejects when it cannot. */
export type FetchBytes = (path: string) => Promise<Uint8Array>;

export interface LoadedObject {
  manifest: ObjectManifest;
  warnings: Problem[];
  /** The object's folder, ending in "/" (or "" for the current folder); assets resolve against it. */
  folder: string;
  objectJsonPath: string;
}

export interface LoadedSpectraSeries {
  column: string;
  ageingHours: number;
  /** Reflectance at `wavelengthsNm` of the table. */
  values: Float64Array;
}

export interface LoadedSpectra {
  spec: SpectraSpec;
  wavelengthsNm: Float64Array;
  /** In the manifest's `series` order (not the CSV's column order). */
  series: LoadedSpectraSeries[];
  /** Per-dye endmember tables, by dye id, when the manifest names any. */
  dyes: Map<string, SpectraTable>;
}

const FILE_PATH = '(file)';

export async function fetchOrThrow(fetchBytes: FetchBytes, url: string, field: string, file: string): Promise<Uint8Array> {
  try {
    return await fetchBytes(url);
  } catch (e) {
    throw new ManifestError([{ path: field, message: `could not read ${quote(file)}: ${errorText(e)}` }], file);
  }
}

export function errorText(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

export function decodeUtf8(bytes: Uint8Array, field: string, file: string): string {
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new ManifestError([{ path: field, message: `${quote(file)} is not valid UTF-8 text` }], file);
  }
}

/** Fetches, parses and validates an object.json; throws a ManifestError listing every problem. */
export async function loadObject(fetchBytes: FetchBytes, objectJsonPath: string): Promise<LoadedObject> {
  const bytes = await fetchOrThrow(fetchBytes, objectJsonPath, FILE_PATH, objectJsonPath);
  const result = parseObjectJson(decodeUtf8(bytes, FILE_PATH, objectJsonPath));
  if (!result.ok) throw new ManifestError(result.problems, objectJsonPath);
  return { manifest: result.manifest, warnings: result.warnings, folder: objectFolderOf(objectJsonPath), objectJsonPath };
}

/** Problems when a spectra table lacks columns its manifest entry names (`spectra[i].series[j].column`). */
export function missingSeriesColumns(spec: SpectraSpec, table: SpectraTable, specPath: string): Problem[] {
  const names = new Set(table.series.map((s) => s.name));
  const problems: Problem[] = [];
  spec.series.forEach((entry, j) => {
    if (!names.has(entry.column)) {
      const known = [...names].slice(0, 12).map((n) => quote(n)).join(', ');
      problems.push({
        path: keyPath(indexPath(keyPath(specPath, 'series'), j), 'column'),
        message: `column ${quote(entry.column)} is not in ${quote(spec.path)} (its columns: ${known || 'none'})`,
      });
    }
  });
  return problems;
}

async function readTable(fetchBytes: FetchBytes, folder: string, relative: string, field: string, budget: Readonly<ResourceBudget>): Promise<SpectraTable> {
  const url = resolveAssetPath(folder, relative);
  const text = decodeUtf8(await fetchOrThrow(fetchBytes, url, field, relative), field, relative);
  try {
    return readSpectraCsv(text, { maxCells: budget.maxCsvCells });
  } catch (e) {
    throw new ManifestError([{ path: field, message: `${quote(relative)}: ${errorText(e)}` }], relative);
  }
}

/**
 * Reads every spectra CSV (and dye CSV) the manifest names, checks each has the columns its
 * `series` lists, and gathers all failures into one ManifestError.
 */
export async function loadSpectraForObject(
  fetchBytes: FetchBytes, objectFolder: string, manifest: ObjectManifest, budget: Readonly<ResourceBudget> = DEFAULT_BUDGET,
): Promise<Map<string, LoadedSpectra>> {
  const problems: Problem[] = [];
  const out = new Map<string, LoadedSpectra>();
  const collect = (e: unknown): void => {
    if (e instanceof ManifestError) problems.push(...e.problems);
    else problems.push({ path: FILE_PATH, message: errorText(e) });
  };
  const entries = manifest.spectra ?? [];
  await Promise.all(entries.map(async (spec, i) => {
    const specPath = indexPath('spectra', i);
    let table: SpectraTable;
    try {
      table = await readTable(fetchBytes, objectFolder, spec.path, keyPath(specPath, 'path'), budget);
    } catch (e) {
      collect(e);
      return;
    }
    const missing = missingSeriesColumns(spec, table, specPath);
    if (missing.length > 0) {
      problems.push(...missing);
      return;
    }
    const byName = new Map(table.series.map((s) => [s.name, s.values]));
    const dyes = new Map<string, SpectraTable>();
    await Promise.all((spec.dyes ?? []).map(async (dye, d) => {
      try {
        dyes.set(dye.id, await readTable(fetchBytes, objectFolder, dye.path, keyPath(indexPath(keyPath(specPath, 'dyes'), d), 'path'), budget));
      } catch (e) {
        collect(e);
      }
    }));
    out.set(spec.id, {
      spec,
      wavelengthsNm: table.wavelengthsNm,
      series: spec.series.map((s) => ({ column: s.column, ageingHours: s.ageingHours, values: byName.get(s.column)! })),
      dyes,
    });
  }));
  if (problems.length > 0) throw new ManifestError(problems);
  // Promise.all finishes in any order; give callers the manifest's order.
  return new Map(entries.filter((s) => out.has(s.id)).map((s) => [s.id, out.get(s.id)!]));
}

/** Said where a cube is over the budget: what lets the app model it anyway. */
export const OVER_BUDGET_HINT = '; `fadeatlas bake` writes a sample of it (hyperspectral[].maps) that the app models instead';

/** Reads the hyperspectral cube `id` (ENVI header + data, or a multi-band TIFF) into a HyperCube. */
export async function loadHyperspectral(
  fetchBytes: FetchBytes, objectFolder: string, manifest: ObjectManifest, id: string, budget: Readonly<ResourceBudget> = DEFAULT_BUDGET,
): Promise<HyperCube> {
  const entries: HyperspectralSpec[] = manifest.hyperspectral ?? [];
  const i = entries.findIndex((h) => h.id === id);
  if (i < 0) {
    throw new ManifestError([{ path: 'hyperspectral', message: `no hyperspectral entry with id ${quote(id)}` }]);
  }
  const entry = entries[i];
  const entryPath = indexPath('hyperspectral', i);
  if (entry.tiff !== undefined) {
    const tiffField = keyPath(entryPath, 'tiff');
    const bytes = await fetchOrThrow(fetchBytes, resolveAssetPath(objectFolder, entry.tiff), tiffField, entry.tiff);
    try {
      // The TIFF reader wants an ArrayBuffer of exactly the file, not a view into a larger one.
      return await readTiffCube(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer, { maxBytes: budget.maxCubeBytes });
    } catch (e) {
      throw new ManifestError([{ path: tiffField, message: `${quote(entry.tiff)}: ${errorText(e)}` }], entry.tiff);
    }
  }
  const headerField = keyPath(entryPath, 'header');
  const dataField = keyPath(entryPath, 'data');
  // The header first: a cube over the budget is refused before a byte of its data is fetched.
  const headerBytes = await fetchOrThrow(fetchBytes, resolveAssetPath(objectFolder, entry.header), headerField, entry.header);
  const headerText = decodeUtf8(headerBytes, headerField, entry.header);
  try {
    const h = parseEnviHeader(headerText);
    assertCubeWithinLimit(h.samples, h.lines, h.bands, budget.maxCubeBytes);
  } catch (e) {
    const hint = e instanceof CubeFormatError && e.field === 'size' ? OVER_BUDGET_HINT : '';
    throw new ManifestError([{ path: headerField, message: `${quote(entry.header)}: ${errorText(e)}${hint}` }], entry.header);
  }
  const dataBytes = await fetchOrThrow(fetchBytes, resolveAssetPath(objectFolder, entry.data), dataField, entry.data);
  try {
    return readEnvi(headerText, dataBytes, { maxBytes: budget.maxCubeBytes });
  } catch (e) {
    const field = e instanceof Error && 'field' in e && (e as { field: unknown }).field === 'data' ? dataField : headerField;
    throw new ManifestError([{ path: field, message: `${quote(entry.header)}: ${errorText(e)}` }], entry.header);
  }
}

/** Width and height from a PNG's IHDR chunk, or null when the bytes are not a PNG. */
export function pngSizePx(bytes: Uint8Array): { widthPx: number; heightPx: number } | null {
  const signature = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  if (bytes.length < 24 || signature.some((b, k) => bytes[k] !== b)) return null;
  if (String.fromCharCode(bytes[12], bytes[13], bytes[14], bytes[15]) !== 'IHDR') return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  return { widthPx: view.getUint32(16), heightPx: view.getUint32(20) };
}

/** Problems when the decoded atlas image's size differs from `model.atlas` in the manifest. */
export function atlasSizeProblems(manifest: ObjectManifest, widthPx: number, heightPx: number): Problem[] {
  const problems: Problem[] = [];
  const { atlas } = manifest.model;
  if (atlas.widthPx !== widthPx) problems.push({ path: 'model.atlas.widthPx', message: `says ${atlas.widthPx}, but ${quote(atlas.path)} is ${widthPx} pixels wide` });
  if (atlas.heightPx !== heightPx) problems.push({ path: 'model.atlas.heightPx', message: `says ${atlas.heightPx}, but ${quote(atlas.path)} is ${heightPx} pixels high` });
  return problems;
}
