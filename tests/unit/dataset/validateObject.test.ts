// Rejection of malformed object.json manifests: one defect per case, each found at its field path
// with a plain reason; several defects found at once; the documented and minimal manifests accepted.

import { describe, expect, it } from 'vitest';
import { validateObject } from '../../../src/dataset';
import type { Problem } from '../../../src/dataset';
import { docJsonBlocks, exampleManifest, minimalManifest, type Json } from './manifestFixtures';

interface Case {
  name: string;
  mutate: (m: Json) => void;
  path: string;
  reason: string;
}

const cases: Case[] = [
  { name: 'unknown format version', mutate: (m) => { m.format = 'fadeatlas/2'; }, path: 'format', reason: 'supported: "fadeatlas/1"' },
  { name: 'format a number', mutate: (m) => { m.format = 1; }, path: 'format', reason: 'expected a string naming the format version, got number (supported: "fadeatlas/1")' },
  { name: 'format missing', mutate: (m) => { delete m.format; }, path: 'format', reason: 'missing required field' },
  { name: 'id missing', mutate: (m) => { delete m.id; }, path: 'id', reason: 'missing required field' },
  { name: 'id with a slash', mutate: (m) => { m.id = 'kimono/../x'; }, path: 'id', reason: 'must be an id' },
  { name: 'title a number', mutate: (m) => { m.title = 42; }, path: 'title', reason: 'expected a string, got number' },
  { name: 'root an array', mutate: () => undefined, path: '(root)', reason: 'expected an object, got array' },
  { name: 'model missing', mutate: (m) => { delete m.model; }, path: 'model', reason: 'missing required field' },
  { name: 'metresPerUnit zero', mutate: (m) => { m.model.metresPerUnit = 0; }, path: 'model.metresPerUnit', reason: 'must be greater than 0' },
  { name: 'metresPerUnit negative', mutate: (m) => { m.model.metresPerUnit = -2; }, path: 'model.metresPerUnit', reason: 'must be greater than 0, got -2' },
  { name: 'metresPerUnit a string', mutate: (m) => { m.model.metresPerUnit = '1'; }, path: 'model.metresPerUnit', reason: 'expected a number, got string' },
  { name: 'metresPerUnit NaN', mutate: (m) => { m.model.metresPerUnit = NaN; }, path: 'model.metresPerUnit', reason: 'expected a finite number, got NaN' },
  { name: 'atlas width zero', mutate: (m) => { m.model.atlas.widthPx = 0; }, path: 'model.atlas.widthPx', reason: 'must be at least 1' },
  { name: 'atlas height fractional', mutate: (m) => { m.model.atlas.heightPx = 10.5; }, path: 'model.atlas.heightPx', reason: 'expected an integer' },
  { name: 'atlas GPU copy not KTX2', mutate: (m) => { m.model.atlas.gpu = { astc4x4: 'atlas.png' }; }, path: 'model.atlas.gpu.astc4x4', reason: 'must be a KTX2 file (.ktx2); got "atlas.png"' },
  { name: 'atlas GPU copies empty', mutate: (m) => { m.model.atlas.gpu = {}; }, path: 'model.atlas.gpu', reason: 'names no GPU copy: give astc4x4 and/or bc7' },
  { name: 'atlas GPU copy climbs out', mutate: (m) => { m.model.atlas.gpu = { bc7: '../x.bc7.ktx2' }; }, path: 'model.atlas.gpu.bc7', reason: '".."' },
  { name: 'map GPU copy a number', mutate: (m) => { m.mockups[0].maps.diffuse.gpu = { bc7: 7 }; }, path: 'mockups[0].maps.diffuse.gpu.bc7', reason: 'expected a path string, got number' },
  { name: 'map GPU copies a string', mutate: (m) => { m.mockups[0].maps.specular.gpu = 'specular.ktx2'; }, path: 'mockups[0].maps.specular.gpu', reason: 'expected an object, got string' },
  { name: 'gltf climbs out', mutate: (m) => { m.model.gltf = '../other/model.glb'; }, path: 'model.gltf', reason: '".."' },
  { name: 'atlas absolute', mutate: (m) => { m.model.atlas.path = '/etc/passwd'; }, path: 'model.atlas.path', reason: 'not absolute' },
  { name: 'capture kelvin too low', mutate: (m) => { m.model.captureIlluminant.kelvin = 500; }, path: 'model.captureIlluminant.kelvin', reason: 'must be within 1000..25000' },
  { name: 'daylight below 4000 K', mutate: (m) => { m.model.captureIlluminant.kelvin = 3000; }, path: 'model.captureIlluminant.kelvin', reason: 'daylight locus' },
  { name: 'unknown locus', mutate: (m) => { m.model.captureIlluminant.locus = 'led'; }, path: 'model.captureIlluminant.locus', reason: 'must be one of "planckian", "daylight"' },
  { name: 'unknown illuminant name', mutate: (m) => { m.model.captureIlluminant = { name: 'D93' }; }, path: 'model.captureIlluminant.name', reason: 'must be one of "D65", "A", "E"' },
  { name: 'illuminant both forms', mutate: (m) => { m.model.captureIlluminant.name = 'D65'; }, path: 'model.captureIlluminant', reason: 'not both' },
  { name: 'segmentation encoding', mutate: (m) => { m.segmentation.encoding = 'rgb'; }, path: 'segmentation.encoding', reason: 'must be one of "label-ids"' },
  { name: 'segmentation https URL', mutate: (m) => { m.segmentation.path = 'https://evil.example/seg.png'; }, path: 'segmentation.path', reason: 'not a URL (scheme "https:")' },
  { name: 'hue above 360', mutate: (m) => { m.regions[0].rule.boxes[0].h[1] = 400; }, path: 'regions[0].rule.boxes[0].h[1]', reason: 'must be within 0..360, got 400' },
  { name: 'hue negative', mutate: (m) => { m.regions[0].rule.boxes[0].h[0] = -10; }, path: 'regions[0].rule.boxes[0].h[0]', reason: 'must be within 0..360' },
  { name: 'saturation min above max', mutate: (m) => { m.regions[0].rule.boxes[0].s = [0.8, 0.2]; }, path: 'regions[0].rule.boxes[0].s', reason: 'min (0.8) must not be above max (0.2)' },
  { name: 'value min above max', mutate: (m) => { m.regions[0].rule.boxes[0].v = [1, 0.5]; }, path: 'regions[0].rule.boxes[0].v', reason: 'must not be above max' },
  { name: 'value below 0', mutate: (m) => { m.regions[0].rule.boxes[0].v[0] = -0.1; }, path: 'regions[0].rule.boxes[0].v[0]', reason: 'must be within 0..1' },
  { name: 'saturation above 1', mutate: (m) => { m.regions[0].rule.boxes[0].s[1] = 1.5; }, path: 'regions[0].rule.boxes[0].s[1]', reason: 'must be within 0..1' },
  { name: 'hue with three numbers', mutate: (m) => { m.regions[0].rule.boxes[0].h = [1, 2, 3]; }, path: 'regions[0].rule.boxes[0].h', reason: 'expected exactly 2 items, got 3' },
  { name: 'no boxes', mutate: (m) => { m.regions[0].rule.boxes = []; }, path: 'regions[0].rule.boxes', reason: 'expected at least 1 item, got 0' },
  { name: 'fugitive a string', mutate: (m) => { m.regions[0].fugitive = 'yes'; }, path: 'regions[0].fugitive', reason: 'expected true or false, got string' },
  { name: 'priority fractional', mutate: (m) => { m.regions[0].priority = 1.5; }, path: 'regions[0].priority', reason: 'expected an integer' },
  { name: 'regions an object', mutate: (m) => { m.regions = { ground: m.regions[0] }; }, path: 'regions', reason: 'expected an array, got object' },
  { name: 'duplicate region id', mutate: (m) => { m.regions.push(structuredClone(m.regions[0])); }, path: 'regions[1].id', reason: 'duplicate region id "ground" (first used at regions[0].id)' },
  { name: 'region names a missing mockup', mutate: (m) => { m.regions[0].mockups[1] = 'silk-blue'; }, path: 'regions[0].mockups[1]', reason: 'names mockup "silk-blue", which does not exist' },
  { name: 'region lists a mockup twice', mutate: (m) => { m.regions[0].mockups[1] = m.regions[0].mockups[0]; }, path: 'regions[0].mockups[1]', reason: 'twice' },
  { name: 'region names missing spectra', mutate: (m) => { m.regions[0].spectra = 'nope'; }, path: 'regions[0].spectra', reason: 'names spectra entry "nope", which does not exist' },
  { name: 'region names missing hyperspectral', mutate: (m) => { m.regions[0].hyperspectral = 'nope'; }, path: 'regions[0].hyperspectral', reason: 'which does not exist' },
  { name: 'reference into an absent list', mutate: (m) => { delete m.spectra; }, path: 'regions[0].spectra', reason: 'the object has no spectra' },
  { name: 'too many regions for label-ids', mutate: (m) => { m.regions = Array.from({ length: 256 }, (_, i) => ({ id: `r${i}`, rule: m.regions[0].rule })); delete m.hyperspectral[0].region; }, path: 'segmentation.encoding', reason: 'at most 255 regions' },
  { name: 'mockup size negative', mutate: (m) => { m.mockups[0].sizeMm = [50, -1]; }, path: 'mockups[0].sizeMm[1]', reason: 'must be greater than 0' },
  { name: 'mockup size zero', mutate: (m) => { m.mockups[0].sizeMm[0] = 0; }, path: 'mockups[0].sizeMm[0]', reason: 'must be greater than 0, got 0' },
  { name: 'mockup ageing negative', mutate: (m) => { m.mockups[0].ageingHours = -5; }, path: 'mockups[0].ageingHours', reason: 'must be at least 0' },
  { name: 'map colour space unknown', mutate: (m) => { m.mockups[0].maps.normal.colourSpace = 'rgb'; }, path: 'mockups[0].maps.normal.colourSpace', reason: 'must be one of "srgb", "linear"' },
  { name: 'map path with backslash', mutate: (m) => { m.mockups[0].maps.diffuse.path = 'mockups\\a.png'; }, path: 'mockups[0].maps.diffuse.path', reason: 'not "\\"' },
  { name: 'roughness map missing', mutate: (m) => { delete m.mockups[0].maps.roughness; }, path: 'mockups[0].maps.roughness', reason: 'missing required field' },
  { name: 'specular channels wrong', mutate: (m) => { m.mockups[0].maps.specular.channels = ['r', 'g', 'b']; }, path: 'mockups[0].maps.specular.channels', reason: 'channels are fixed' },
  { name: 'normal encoding unknown', mutate: (m) => { m.mockups[0].maps.normal.encoding = 'signed'; }, path: 'mockups[0].maps.normal.encoding', reason: 'must be one of "unorm-tangent"' },
  { name: 'roughness channels neither layout', mutate: (m) => { m.mockups[0].maps.roughness.channels = ['ax', 'ay', 'cos2rotation']; }, path: 'mockups[0].maps.roughness.channels', reason: 'expected ["ax","ay","rotation"] or ["ax","ay","cos2rotation","sin2rotation"]' },
  { name: 'rotation range with a doubled-angle map', mutate: (m) => { m.mockups[0].maps.roughness.channels = ['ax', 'ay', 'cos2rotation', 'sin2rotation']; }, path: 'mockups[0].maps.roughness.rotationRange', reason: "applies only to the 'rotation' channel" },
  { name: 'doubled-angle roughness in HDR', mutate: (m) => { m.mockups[0].maps.roughness.channels = ['ax', 'ay', 'cos2rotation', 'sin2rotation']; delete m.mockups[0].maps.roughness.rotationRange; m.mockups[0].maps.roughness.path = 'mockups/r.hdr'; }, path: 'mockups[0].maps.roughness.path', reason: 'Radiance HDR cannot hold' },
  { name: 'rotation range reversed', mutate: (m) => { m.mockups[0].maps.roughness.rotationRange = [180, 0]; }, path: 'mockups[0].maps.roughness.rotationRange', reason: 'must be below max' },
  { name: 'duplicate mockup id', mutate: (m) => { m.mockups[1].id = m.mockups[0].id; }, path: 'mockups[1].id', reason: 'duplicate mockup id' },
  { name: 'spectra javascript: URL', mutate: (m) => { m.spectra[0].path = 'javascript:alert(1)'; }, path: 'spectra[0].path', reason: 'scheme "javascript:"' },
  { name: 'series ageing negative', mutate: (m) => { m.spectra[0].series[1].ageingHours = -1; }, path: 'spectra[0].series[1].ageingHours', reason: 'must be at least 0' },
  { name: 'series column twice', mutate: (m) => { m.spectra[0].series[1].column = 'h0'; }, path: 'spectra[0].series[1].column', reason: 'duplicate column "h0"' },
  { name: 'series names the wavelength column', mutate: (m) => { m.spectra[0].series[0].column = 'wavelength_nm'; }, path: 'spectra[0].series[0].column', reason: 'wavelength column' },
  { name: 'unknown spectra quantity', mutate: (m) => { m.spectra[0].quantity = 'absorbance'; }, path: 'spectra[0].quantity', reason: 'must be one of "reflectance"' },
  { name: 'unknown spectra mixing', mutate: (m) => { m.spectra[0].mixing = 'subtractive'; }, path: 'spectra[0].mixing', reason: 'must be one of "auto", "kubelka-munk", "areal"' },
  { name: 'duplicate spectra id', mutate: (m) => { m.spectra.push(structuredClone(m.spectra[0])); }, path: 'spectra[1].id', reason: 'duplicate spectra id' },
  { name: 'duplicate dye id', mutate: (m) => { m.spectra[0].dyes[1].id = 'indigo'; }, path: 'spectra[0].dyes[1].id', reason: 'duplicate dye id' },
  { name: 'negative ageing lux', mutate: (m) => { m.ageing.illuminanceLux = -50000; }, path: 'ageing.illuminanceLux', reason: 'must be at least 0, got -50000' },
  { name: 'negative ageing hours', mutate: (m) => { m.ageing.hours = -1; }, path: 'ageing.hours', reason: 'must be at least 0' },
  { name: 'dose without hours', mutate: (m) => { delete m.ageing.hours; }, path: 'ageing.hours', reason: 'needs both illuminanceLux and hours' },
  { name: 'ageing with neither dose nor equivalence', mutate: (m) => { m.ageing = { display: m.ageing.display }; }, path: 'ageing', reason: 'give the ageing dose' },
  { name: 'display hours per day above 24', mutate: (m) => { m.ageing.display.hoursPerDay = 25; }, path: 'ageing.display.hoursPerDay', reason: 'must be within 0..24' },
  { name: 'negative display lux', mutate: (m) => { m.ageing.display.illuminanceLux = -1; }, path: 'ageing.display.illuminanceLux', reason: 'must be at least 0' },
  { name: 'equivalence years zero', mutate: (m) => { m.ageing.equivalence.displayYears = 0; }, path: 'ageing.equivalence.displayYears', reason: 'must be greater than 0' },
  { name: 'atlasRect leaves the atlas', mutate: (m) => { m.hyperspectral[0].atlasRect = [0.9, 0.2, 0.5, 0.07]; }, path: 'hyperspectral[0].atlasRect', reason: 'u0 + du must be at most 1' },
  { name: 'atlasRect empty width', mutate: (m) => { m.hyperspectral[0].atlasRect[2] = 0; }, path: 'hyperspectral[0].atlasRect[2]', reason: 'du must be greater than 0' },
  { name: 'hyperspectral names a missing region', mutate: (m) => { m.hyperspectral[0].region = 'nowhere'; }, path: 'hyperspectral[0].region', reason: 'names region "nowhere", which does not exist' },
  { name: 'hyperspectral data: URL', mutate: (m) => { m.hyperspectral[0].data = 'data:application/octet-stream;base64,AAAA'; }, path: 'hyperspectral[0].data', reason: 'scheme "data:"' },
  { name: 'hyperspectral ENVI and TIFF', mutate: (m) => { m.hyperspectral[0].tiff = 'hsi/detail.tif'; }, path: 'hyperspectral[0]', reason: 'not both' },
  { name: 'hyperspectral header missing', mutate: (m) => { delete m.hyperspectral[0].header; }, path: 'hyperspectral[0].header', reason: 'missing required field' },
  { name: 'duplicate hyperspectral id', mutate: (m) => { m.hyperspectral.push(structuredClone(m.hyperspectral[0])); }, path: 'hyperspectral[1].id', reason: 'duplicate hyperspectral id' },
  { name: 'photo side unknown', mutate: (m) => { m.photos[0].side = 'back'; }, path: 'photos[0].side', reason: 'must be one of "front", "reverse", got "back"' },
  { name: 'photo region of two points', mutate: (m) => { m.photos[0].region = [[0, 0], [1, 1]]; }, path: 'photos[0].region', reason: 'at least 3 points, got 2' },
  { name: 'grey patch point short', mutate: (m) => { m.photos[0].greyPatch[1] = [20]; }, path: 'photos[0].greyPatch[1]', reason: 'expected exactly 2 items, got 1' },
  { name: 'photo region negative pixel', mutate: (m) => { m.photos[0].region[2][1] = -4; }, path: 'photos[0].region[2][1]', reason: 'must be at least 0' },
  { name: 'photo //host path', mutate: (m) => { m.photos[0].path = '//evil.example/x.png'; }, path: 'photos[0].path', reason: '"//host"' },
  { name: 'duplicate photo id', mutate: (m) => { m.photos.push(structuredClone(m.photos[0])); }, path: 'photos[1].id', reason: 'duplicate photo id' },
  { name: 'photo regionId dangling', mutate: (m) => { m.photos[0].regionId = 'sleeve'; }, path: 'photos[0].regionId', reason: 'names region "sleeve"' },
  { name: 'fov 180', mutate: (m) => { m.camera.fovDeg = 180; }, path: 'camera.fovDeg', reason: 'must be greater than 0 and less than 180' },
  { name: 'fov 0', mutate: (m) => { m.camera.fovDeg = 0; }, path: 'camera.fovDeg', reason: 'greater than 0' },
  { name: 'camera position a string', mutate: (m) => { m.camera.position = 'far'; }, path: 'camera.position', reason: 'expected an array, got string' },
  { name: 'camera target = position', mutate: (m) => { m.camera.target = [...m.camera.position]; }, path: 'camera.target', reason: 'must differ from position' },
  { name: 'light type unknown', mutate: (m) => { m.lights[0].type = 'laser'; }, path: 'lights[0].type', reason: 'must be one of "spot", "directional", "point", "ambient", "hemisphere"' },
  { name: 'light kelvin too high', mutate: (m) => { m.lights[0].kelvin = 30000; }, path: 'lights[0].kelvin', reason: 'must be within 1000..25000, got 30000' },
  { name: 'light intensity negative', mutate: (m) => { m.lights[1].intensity = -3; }, path: 'lights[1].intensity', reason: 'must be at least 0' },
  { name: 'spot without position', mutate: (m) => { delete m.lights[0].position; }, path: 'lights[0].position', reason: 'a spot light needs a position' },
  { name: 'penumbra above 1', mutate: (m) => { m.lights[0].penumbra = 2; }, path: 'lights[0].penumbra', reason: 'must be within 0..1' },
  { name: 'spot angle above 90', mutate: (m) => { m.lights[0].angleDeg = 120; }, path: 'lights[0].angleDeg', reason: 'at most 90' },
  { name: 'light null', mutate: (m) => { m.lights[1] = null; }, path: 'lights[1]', reason: 'expected an object, got null' },
  { name: 'description a huge string', mutate: (m) => { m.description = 'x'.repeat(100_001); }, path: 'description', reason: 'at most 100000 characters' },
];

function problemsOf(json: unknown): Problem[] {
  const result = validateObject(json);
  return result.ok ? [] : result.problems;
}

describe('validateObject rejects malformed manifests', () => {
  it('has at least 30 single-defect cases', () => {
    expect(cases.length).toBeGreaterThanOrEqual(30);
  });

  it.each(cases)('$name -> $path', ({ name, mutate, path, reason }) => {
    const manifest = name === 'root an array' ? [exampleManifest()] : exampleManifest();
    mutate(manifest);
    const result = validateObject(manifest);
    expect(result.ok).toBe(false);
    const problems = problemsOf(manifest);
    const atPath = problems.filter((p) => p.path === path);
    expect(atPath, `no problem at ${path}; got ${JSON.stringify(problems)}`).not.toHaveLength(0);
    expect(atPath.map((p) => p.message).join(' | ')).toContain(reason);
  });

  it('reports several defects at once', () => {
    const m = exampleManifest();
    m.format = 'fadeatlas/9';
    m.model.atlas.widthPx = -1;
    m.regions[0].rule.boxes[0].h[1] = 400;
    m.regions[0].spectra = 'missing';
    m.mockups[1].id = 'silk-green-unaged';
    m.photos[0].path = '../x.png';
    m.lights[0].kelvin = 30000;
    m.camera.fovDeg = 'wide';
    const paths = problemsOf(m).map((p) => p.path);
    expect(paths).toEqual(expect.arrayContaining([
      'format', 'model.atlas.widthPx', 'regions[0].rule.boxes[0].h[1]', 'regions[0].spectra', 'mockups[1].id',
      'photos[0].path', 'lights[0].kelvin', 'camera.fovDeg',
    ]));
  });

  it('gives every problem a path and a message', () => {
    const m = exampleManifest();
    m.regions[0].rule = { boxes: [{ h: ['a', null], s: {}, v: [2, 3] }] };
    for (const p of problemsOf(m)) {
      expect(p.path.length).toBeGreaterThan(0);
      expect(p.message.length).toBeGreaterThan(0);
    }
    expect(problemsOf(m).map((p) => p.path)).toEqual([
      'regions[0].rule.boxes[0].h[0]', 'regions[0].rule.boxes[0].h[1]', 'regions[0].rule.boxes[0].s',
      'regions[0].rule.boxes[0].v[0]', 'regions[0].rule.boxes[0].v[1]',
    ]);
  });

  it('does not report references into a list that is itself broken', () => {
    const m = exampleManifest();
    m.mockups = 'none';
    expect(problemsOf(m)).toEqual([{ path: 'mockups', message: 'expected an array, got string' }]);
  });
});

describe('validateObject accepts valid manifests', () => {
  it('accepts the minimal manifest, with no warnings', () => {
    const result = validateObject(minimalManifest());
    expect(result).toMatchObject({ ok: true, warnings: [] });
  });

  it('needs every field the minimal manifest has', () => {
    const minimal = minimalManifest();
    const leaves: [string, (m: Json) => void][] = [
      ['format', (m) => delete m.format], ['id', (m) => delete m.id], ['title', (m) => delete m.title],
      ['model.gltf', (m) => delete m.model.gltf], ['model.metresPerUnit', (m) => delete m.model.metresPerUnit],
      ['model.atlas.path', (m) => delete m.model.atlas.path], ['model.atlas.widthPx', (m) => delete m.model.atlas.widthPx],
      ['model.atlas.heightPx', (m) => delete m.model.atlas.heightPx],
    ];
    for (const [path, drop] of leaves) {
      const m = structuredClone(minimal);
      drop(m);
      expect(problemsOf(m)).toEqual([{ path, message: 'missing required field' }]);
    }
  });

  it('accepts the completed documentation example (tests/fixtures/manifests/example.json)', () => {
    const result = validateObject(exampleManifest());
    expect(result.ok ? result.warnings : result.problems).toEqual([]);
    expect(result.ok).toBe(true);
  });

  it('finds only the abridgement in the example exactly as docs/object-format.md prints it', () => {
    // The doc abridges its mockups list: the region names an aged mockup the example leaves out.
    const printed = JSON.parse(docJsonBlocks()[1]);
    expect(problemsOf(printed)).toEqual([{
      path: 'regions[0].mockups[1]',
      message: expect.stringContaining('names mockup "silk-green-aged-259h", which does not exist'),
    }]);
    // example.json is that block with the missing mockup added, and nothing else changed.
    const completed = exampleManifest();
    completed.mockups = completed.mockups.filter((x: Json) => x.id !== 'silk-green-aged-259h');
    expect(completed).toEqual(printed);
  });

  it('accepts a doubled-angle roughness map (RGBA, no rotationRange) and a linear diffuse map', () => {
    const m = exampleManifest();
    m.mockups[0].maps.roughness.channels = ['ax', 'ay', 'cos2rotation', 'sin2rotation'];
    delete m.mockups[0].maps.roughness.rotationRange;
    m.mockups[0].maps.diffuse.colourSpace = 'linear';
    const result = validateObject(m);
    expect(result.ok ? result.warnings : result.problems).toEqual([]);
  });

  it('accepts a wrapping hue box, a named illuminant, a TIFF cube and an emblem region', () => {
    const m = exampleManifest();
    m.regions[0].rule.boxes.push({ h: [340, 20], s: [0, 1], v: [0, 1] });
    m.regions.push({ id: 'emblem', fugitive: false, priority: 5, rule: { boxes: [{ h: [0, 360], s: [0, 0.1], v: [0.8, 1] }] } });
    m.model.captureIlluminant = { name: 'D65' };
    m.hyperspectral.push({ id: 'tiff-detail', tiff: 'hsi/detail.tif', sizeMm: [10, 10] });
    m.lights.push({ type: 'hemisphere', kelvin: 6500, intensity: 0.2 });
    m.description = '<img src=x onerror=alert(1)> is plain text here';
    const result = validateObject(m);
    expect(result.ok ? result.warnings : result.problems).toEqual([]);
  });

  it('warns about unknown fields without rejecting, and keeps them', () => {
    const m = exampleManifest();
    m.regions[0].colour = 'green';
    m.notes = { anything: [1, 2] };
    m['odd key'] = 1;
    const result = validateObject(m);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.warnings).toEqual([
      { path: 'notes', message: 'unknown field (ignored)' },
      { path: '["odd key"]', message: 'unknown field (ignored)' },
      { path: 'regions[0].colour', message: 'unknown field (ignored)' },
    ]);
    expect((result.manifest as unknown as Json).notes).toEqual({ anything: [1, 2] });
  });

  it('returns a copy: mutating the input afterwards does not change the manifest', () => {
    const m = exampleManifest();
    const result = validateObject(m);
    if (!result.ok) throw new Error('expected ok');
    m.regions[0].id = 'changed';
    expect(result.manifest.regions![0].id).toBe('ground');
  });

  it('keeps an own "__proto__" key as data, not as the prototype', () => {
    const m = JSON.parse(readMinimalWithProto());
    const result = validateObject(m);
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(Object.getPrototypeOf(result.manifest)).toBe(Object.prototype);
    expect((result.manifest as unknown as Json).polluted).toBeUndefined();
    expect(({} as Json).polluted).toBeUndefined();
    expect(result.warnings.map((w) => w.path)).toEqual(['__proto__']);
  });
});

function readMinimalWithProto(): string {
  const m = minimalManifest();
  return JSON.stringify(m).replace(/^\{/, '{"__proto__":{"polluted":true},');
}
