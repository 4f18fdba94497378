// Loading through a caller-supplied fetchBytes (here an in-memory folder): object.json parsed and
// validated, spectra CSVs checked for the columns the manifest names, ENVI cubes read, and every
// failure thrown as a ManifestError that names the manifest field.

import { encode } from 'fast-png';
import { describe, expect, it } from 'vitest';
import {
  ManifestError, assetPaths, atlasSizeProblems, loadHyperspectral, loadObject, loadSpectraForObject, pngSizePx,
} from '../../../src/dataset';
import type { FetchBytes } from '../../../src/dataset';
import { writeEnvi } from '../../../src/spectral';
import { exampleManifest, type Json } from './manifestFixtures';

const utf8 = (text: string): Uint8Array => new TextEncoder().encode(text);

function folder(files: Record<string, Uint8Array | string>): { fetchBytes: FetchBytes; requested: string[] } {
  const requested: string[] = [];
  const fetchBytes: FetchBytes = async (path) => {
    requested.push(path);
    const file = files[path];
    if (file === undefined) throw new Error(`404 ${path}`);
    return typeof file === 'string' ? utf8(file) : file;
  };
  return { fetchBytes, requested };
}

const WAVELENGTHS = [400, 500, 600, 700];
const H0 = [0.1, 0.2, 0.3, 0.4];
const H259 = [0.15, 0.25, 0.35, 0.45];
const ageingCsv = `wavelength_nm,h0,h259\n${WAVELENGTHS.map((w, i) => `${w},${H0[i]},${H259[i]}`).join('\n')}\n`;
const dyeCsv = `wavelength_nm,reflectance\n${WAVELENGTHS.map((w) => `${w},0.5`).join('\n')}\n`;

function cubeFiles(): { header: string; data: Uint8Array } {
  const width = 3;
  const height = 2;
  const bands = 4;
  const data = new Float32Array(width * height * bands);
  for (let i = 0; i < data.length; i++) data[i] = i / 100;
  const files = writeEnvi({ width, height, bands, wavelengths: Float64Array.from(WAVELENGTHS), data }, { interleave: 'bil' });
  return { header: files.header, data: new Uint8Array(files.data) };
}

function kimonoFolder(manifest: Json = exampleManifest()): ReturnType<typeof folder> {
  const cube = cubeFiles();
  return folder({
    'datasets/kimono/object.json': JSON.stringify(manifest),
    'datasets/kimono/spectra/silk-green-ageing.csv': ageingCsv,
    'datasets/kimono/spectra/dye-indigo.csv': dyeCsv,
    'datasets/kimono/spectra/dye-yellow.csv': dyeCsv,
    'datasets/kimono/hsi/detail.hdr': cube.header,
    'datasets/kimono/hsi/detail.raw': cube.data,
  });
}

async function rejection(promise: Promise<unknown>): Promise<ManifestError> {
  try {
    await promise;
  } catch (e) {
    expect(e).toBeInstanceOf(ManifestError);
    return e as ManifestError;
  }
  throw new Error('expected a ManifestError');
}

describe('loadObject', () => {
  it('fetches, parses and validates, and gives the object folder', async () => {
    const { fetchBytes, requested } = kimonoFolder();
    const loaded = await loadObject(fetchBytes, 'datasets/kimono/object.json');
    expect(requested).toEqual(['datasets/kimono/object.json']);
    expect(loaded.manifest.id).toBe('kimono');
    expect(loaded.folder).toBe('datasets/kimono/');
    expect(loaded.warnings).toEqual([]);
  });

  it('throws every validation problem at once, naming the file', async () => {
    const m = exampleManifest();
    m.camera.fovDeg = 0;
    m.lights[0].type = 'laser';
    const e = await rejection(loadObject(kimonoFolder(m).fetchBytes, 'datasets/kimono/object.json'));
    expect(e.problems.map((p) => p.path)).toEqual(['camera.fovDeg', 'lights[0].type']);
    expect(e.file).toBe('datasets/kimono/object.json');
    expect(e.message).toContain('camera.fovDeg: must be greater than 0');
  });

  it('reports a JSON syntax error with its line, a missing file and bad UTF-8', async () => {
    const broken = folder({ 'o/object.json': '{\n  "format": "fadeatlas/1",\n  "id": }', 'o/latin1.json': new Uint8Array([0x7b, 0xe9, 0x7d]) });
    const syntax = await rejection(loadObject(broken.fetchBytes, 'o/object.json'));
    expect(syntax.problems[0].message).toContain('line 3, column 9');
    const missing = await rejection(loadObject(broken.fetchBytes, 'o/none.json'));
    expect(missing.problems[0].message).toContain('could not read "o/none.json": 404 o/none.json');
    const latin1 = await rejection(loadObject(broken.fetchBytes, 'o/latin1.json'));
    expect(latin1.problems[0].message).toContain('not valid UTF-8');
  });
});

describe('loadSpectraForObject', () => {
  it('reads the ageing series in manifest order with the CSV values, and the dye tables', async () => {
    const { fetchBytes } = kimonoFolder();
    const { manifest, folder: dir } = await loadObject(fetchBytes, 'datasets/kimono/object.json');
    const spectra = await loadSpectraForObject(fetchBytes, dir, manifest);
    const s = spectra.get('silk-green-ageing')!;
    expect([...s.wavelengthsNm]).toEqual(WAVELENGTHS);
    expect(s.series.map((x) => [x.column, x.ageingHours])).toEqual([['h0', 0], ['h259', 259]]);
    expect([...s.series[0].values]).toEqual(H0);
    expect([...s.series[1].values]).toEqual(H259);
    expect([...s.dyes.keys()]).toEqual(['indigo', 'yellow']);
    expect([...s.dyes.get('indigo')!.series[0].values]).toEqual([0.5, 0.5, 0.5, 0.5]);
  });

  it('rejects a CSV that lacks a column its series names, at that series', async () => {
    const m = exampleManifest();
    m.spectra[0].series.push({ column: 'h500', ageingHours: 500 });
    const { fetchBytes } = kimonoFolder(m);
    const { manifest, folder: dir } = await loadObject(fetchBytes, 'datasets/kimono/object.json');
    const e = await rejection(loadSpectraForObject(fetchBytes, dir, manifest));
    expect(e.problems).toEqual([{
      path: 'spectra[0].series[2].column',
      message: 'column "h500" is not in "spectra/silk-green-ageing.csv" (its columns: "h0", "h259")',
    }]);
  });

  it('collects a missing dye file and a malformed CSV into one error', async () => {
    const m = exampleManifest();
    m.spectra.push({ id: 'bad', path: 'spectra/bad.csv', quantity: 'reflectance', series: [{ column: 'a', ageingHours: 0 }] });
    m.spectra[0].dyes[1].path = 'spectra/missing.csv';
    const { fetchBytes } = folder({
      'k/object.json': JSON.stringify(m),
      'k/spectra/silk-green-ageing.csv': ageingCsv,
      'k/spectra/dye-indigo.csv': dyeCsv,
      'k/spectra/bad.csv': 'wavelength_nm,a\n400,abc\n',
    });
    const { manifest, folder: dir } = await loadObject(fetchBytes, 'k/object.json');
    const e = await rejection(loadSpectraForObject(fetchBytes, dir, manifest));
    expect(e.problems.map((p) => p.path).sort()).toEqual(['spectra[0].dyes[1].path', 'spectra[1].path']);
  });
});

describe('loadHyperspectral', () => {
  it('reads an ENVI cube (BIL on disk) into a pixel-interleaved HyperCube', async () => {
    const { fetchBytes, requested } = kimonoFolder();
    const { manifest, folder: dir } = await loadObject(fetchBytes, 'datasets/kimono/object.json');
    const cube = await loadHyperspectral(fetchBytes, dir, manifest, 'detail');
    expect(requested).toContain('datasets/kimono/hsi/detail.raw');
    expect([cube.width, cube.height, cube.bands]).toEqual([3, 2, 4]);
    expect([...cube.wavelengths]).toEqual(WAVELENGTHS);
    // Written as data[i] = i / 100 in BIP order, so it must read back the same way.
    const i = (1 * 3 + 2) * 4 + 3;
    expect(cube.data[i]).toBeCloseTo(i / 100, 6);
  });

  it('names the field of a missing data file, an unknown id and an unreadable TIFF', async () => {
    const m = exampleManifest();
    m.hyperspectral.push({ id: 'tiff', tiff: 'hsi/none.tif', sizeMm: [10, 10] });
    const { fetchBytes } = folder({ 'k/object.json': JSON.stringify(m), 'k/hsi/detail.hdr': cubeFiles().header });
    const { manifest, folder: dir } = await loadObject(fetchBytes, 'k/object.json');
    expect((await rejection(loadHyperspectral(fetchBytes, dir, manifest, 'detail'))).problems[0].path).toBe('hyperspectral[0].data');
    expect((await rejection(loadHyperspectral(fetchBytes, dir, manifest, 'nope'))).problems[0].message).toContain('"nope"');
    expect((await rejection(loadHyperspectral(fetchBytes, dir, manifest, 'tiff'))).problems[0].path).toBe('hyperspectral[1].tiff');
  });

  it('reports a header that does not fit its data at the header field', async () => {
    const cube = cubeFiles();
    const { fetchBytes } = folder({
      'k/object.json': JSON.stringify(exampleManifest()),
      'k/hsi/detail.hdr': cube.header,
      'k/hsi/detail.raw': cube.data.slice(0, 10),
    });
    const { manifest, folder: dir } = await loadObject(fetchBytes, 'k/object.json');
    const e = await rejection(loadHyperspectral(fetchBytes, dir, manifest, 'detail'));
    expect(e.problems[0].path).toMatch(/^hyperspectral\[0\]\.(header|data)$/);
  });
});

describe('atlas size and asset list', () => {
  it('reads a PNG size from its header and compares it with model.atlas', () => {
    const png = encode({ width: 7, height: 5, data: new Uint8Array(7 * 5), channels: 1, depth: 8 });
    expect(pngSizePx(png)).toEqual({ widthPx: 7, heightPx: 5 });
    expect(pngSizePx(utf8('not a png at all, really not'))).toBeNull();
    const m = exampleManifest();
    expect(atlasSizeProblems(m, 2048, 2048)).toEqual([]);
    expect(atlasSizeProblems(m, 2048, 1024).map((p) => p.path)).toEqual(['model.atlas.heightPx']);
  });

  it('lists every file the example names', () => {
    const list = assetPaths(exampleManifest());
    expect(list).toHaveLength(2 + 2 + 1 + 2 * 4 + 3 + 2 + 1);
    expect(list).toContainEqual({ field: 'model.atlas.gpu.bc7', path: 'atlas.bc7.ktx2' });
    expect(list).toContainEqual({ field: 'mockups[1].maps.roughness.path', path: 'mockups/silk-green-aged-259h/roughness.png' });
    expect(list).toContainEqual({ field: 'hyperspectral[0].data', path: 'hsi/detail.raw' });
  });
});
