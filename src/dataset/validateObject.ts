// Validates a parsed object.json against format `fadeatlas/1` and returns every problem at once,
// each naming its field (`regions[2].rule.boxes[0].h[1]`) and a plain reason, so a curator can fix
// a manifest in one go and the app never builds a scene from data it cannot use.

import { DEFAULT_BUDGET } from './budget';
import { canonicalIlluminantName } from '../colour';
import {
  Sink, checkUniqueIds, cloneJsonValue, describeType, expectArray, expectBoolean, expectEnum, expectId, expectInteger,
  expectNumber, expectNumberTuple, expectRelativePath, expectShape, expectString, hasOwn, indexPath, keyPath, quote,
} from './checks';
import {
  COLOUR_SPACES, ILLUMINANT_NAMES, LIGHT_TYPES, LIMITS, MAP_CHANNELS, ROUGHNESS_DOUBLED_ANGLE_CHANNELS, NORMAL_ENCODINGS, SEGMENTATION_ENCODINGS,
  SIDES, SUPPORTED_OBJECT_FORMATS, shapeFor,
} from './shapes';
import type { ObjectManifest, ObjectValidationResult } from './types';
import type { Range } from './checks';
import { NON_NEGATIVE, POSITIVE, UNIT, field, validateKelvinWithLocus, validateText, type Rec } from './validateCommon';
import { validateAgeing, validateSpectra } from './validateEvidence';
import { validateSheen } from './validateSheen';

interface Reference {
  path: string;
  id: string;
  /** Which list the id must name. */
  target: 'mockups' | 'spectra' | 'hyperspectral' | 'regions';
}

/** What one pass collects for the checks that span several lists. */
interface Collected {
  ids: Record<Reference['target'], Set<string> | undefined>;
  /** False when the list itself was malformed, so references into it are not reported twice. */
  usable: Record<Reference['target'], boolean>;
  references: Reference[];
}

export function validateObject(json: unknown): ObjectValidationResult {
  const sink = new Sink();
  const root = expectShape(sink, '', json, 'ObjectManifest');
  if (!root) return { ok: false, problems: sink.errors };

  const collected: Collected = {
    ids: { mockups: undefined, spectra: undefined, hyperspectral: undefined, regions: undefined },
    usable: { mockups: true, spectra: true, hyperspectral: true, regions: true },
    references: [],
  };

  field(root, '', 'format', (p, v) => {
    if (typeof v !== 'string') {
      sink.error(p, `expected a string naming the format version, got ${describeType(v)} (supported: ${SUPPORTED_OBJECT_FORMATS.map((f) => `"${f}"`).join(', ')})`);
    } else if (!SUPPORTED_OBJECT_FORMATS.includes(v)) {
      sink.error(p, `unsupported format version ${quote(v)}; supported: ${SUPPORTED_OBJECT_FORMATS.map((f) => `"${f}"`).join(', ')}`);
    }
  });
  field(root, '', 'id', (p, v) => expectId(sink, p, v));
  field(root, '', 'title', (p, v) => expectString(sink, p, v));
  for (const key of ['date', 'licence', 'accession']) validateText(sink, root, '', key);
  for (const key of ['description', 'credits']) validateText(sink, root, '', key, LIMITS.longTextMaxLength);

  field(root, '', 'model', (p, v) => validateModel(sink, p, v));
  field(root, '', 'segmentation', (p, v) => validateSegmentation(sink, p, v, root.regions));
  listField(sink, root, collected, 'regions', 'region', (p, v) => validateRegion(sink, p, v, collected));
  listField(sink, root, collected, 'mockups', 'mockup', (p, v) => validateMockup(sink, p, v));
  listField(sink, root, collected, 'spectra', 'spectra', (p, v) => validateSpectra(sink, p, v));
  field(root, '', 'ageing', (p, v) => validateAgeing(sink, p, v));
  listField(sink, root, collected, 'hyperspectral', 'hyperspectral', (p, v) => validateHyperspectral(sink, p, v, collected));
  field(root, '', 'photos', (p, v) => {
    const photos = expectArray(sink, p, v);
    if (!photos) return;
    const ids: { id: string; path: string }[] = [];
    photos.forEach((photo, i) => {
      const id = validatePhoto(sink, indexPath(p, i), photo, collected);
      if (id !== undefined) ids.push({ id, path: keyPath(indexPath(p, i), 'id') });
    });
    checkUniqueIds(sink, ids, 'photo');
  });
  field(root, '', 'camera', (p, v) => validateCamera(sink, p, v));
  field(root, '', 'lights', (p, v) => {
    const lights = expectArray(sink, p, v);
    lights?.forEach((light, i) => validateLight(sink, indexPath(p, i), light));
  });

  checkReferences(sink, collected);

  if (sink.errors.length > 0) return { ok: false, problems: sink.errors };
  const manifest = cloneJsonValue(sink, '', json) as ObjectManifest;
  if (sink.errors.length > 0) return { ok: false, problems: sink.errors };
  return { ok: true, manifest, warnings: sink.warnings };
}

/** An optional list of entries with ids: checks each entry, then that the ids are unique. */
function listField(
  sink: Sink, root: Rec, collected: Collected, key: 'regions' | 'mockups' | 'spectra' | 'hyperspectral', what: string,
  validateEntry: (path: string, value: unknown) => string | undefined,
): void {
  if (!hasOwn(root, key)) {
    collected.ids[key] = new Set();
    return;
  }
  const path = key;
  const items = expectArray(sink, path, root[key]);
  if (!items) {
    collected.usable[key] = false;
    return;
  }
  const ids: { id: string; path: string }[] = [];
  items.forEach((item, i) => {
    const id = validateEntry(indexPath(path, i), item);
    if (id !== undefined) ids.push({ id, path: keyPath(indexPath(path, i), 'id') });
  });
  // An entry whose id failed its own check is already reported; leave references into the list alone.
  if (ids.length < items.length) collected.usable[key] = false;
  collected.ids[key] = checkUniqueIds(sink, ids, what);
}

function checkReferences(sink: Sink, collected: Collected): void {
  const singular = { mockups: 'mockup', spectra: 'spectra entry', hyperspectral: 'hyperspectral entry', regions: 'region' } as const;
  for (const ref of collected.references) {
    const ids = collected.ids[ref.target];
    if (!ids || ids.has(ref.id) || !collected.usable[ref.target]) continue;
    const known = [...ids];
    const hint = known.length === 0 ? `the object has no ${ref.target}` : `known: ${known.slice(0, 10).map((id) => quote(id)).join(', ')}`;
    sink.error(ref.path, `names ${singular[ref.target]} ${quote(ref.id)}, which does not exist (${hint})`);
  }
}

function validateIlluminant(sink: Sink, path: string, value: unknown): void {
  if (typeof value === 'object' && value !== null && !Array.isArray(value)) {
    const record = value as Rec;
    if (hasOwn(record, 'name') && (hasOwn(record, 'kelvin') || hasOwn(record, 'locus'))) {
      sink.error(path, 'give either "name" or "kelvin" with "locus", not both');
      return;
    }
  }
  const kind = typeof value === 'object' && value !== null && !Array.isArray(value) ? shapeFor('IlluminantSpec', value as Rec) : 'CctIlluminant';
  const illuminant = expectShape(sink, path, value, kind);
  if (!illuminant) return;
  if (kind === 'NamedIlluminant') {
    field(illuminant, path, 'name', (p, v) => {
      // A CIE name in another case ('led-b2') is named with its spelling; anything else lists every name.
      const spelt = typeof v === 'string' && !ILLUMINANT_NAMES.includes(v as never) ? canonicalIlluminantName(v) : undefined;
      if (spelt) sink.error(p, `must be spelt as the CIE does: "${spelt}", got ${quote(v as string)}`);
      else expectEnum(sink, p, v, ILLUMINANT_NAMES);
    });
    return;
  }
  validateKelvinWithLocus(sink, path, illuminant);
}

/** GPU copies of an image: `astc4x4` and/or `bc7`, each a relative path to a `.ktx2` file. */
function validateGpuCopies(sink: Sink, path: string, value: unknown): void {
  const copies = expectShape(sink, path, value, 'GpuCopies');
  if (!copies) return;
  if (!Object.keys(copies).some((k) => k === 'astc4x4' || k === 'bc7')) sink.error(path, 'names no GPU copy: give astc4x4 and/or bc7');
  for (const key of ['astc4x4', 'bc7'] as const) {
    field(copies, path, key, (p, v) => {
      const rel = expectRelativePath(sink, p, v);
      if (rel !== undefined && !/\.ktx2$/i.test(rel)) sink.error(p, `a GPU copy must be a KTX2 file (.ktx2); got ${quote(rel)}`);
    });
  }
}

function validateModel(sink: Sink, path: string, value: unknown): void {
  const model = expectShape(sink, path, value, 'ModelSpec');
  if (!model) return;
  field(model, path, 'gltf', (p, v) => expectRelativePath(sink, p, v));
  field(model, path, 'metresPerUnit', (p, v) => expectNumber(sink, p, v, POSITIVE));
  field(model, path, 'atlas', (p, v) => {
    const atlas = expectShape(sink, p, v, 'AtlasSpec');
    if (!atlas) return;
    field(atlas, p, 'path', (pp, vv) => expectRelativePath(sink, pp, vv));
    field(atlas, p, 'widthPx', (pp, vv) => expectInteger(sink, pp, vv, { min: 1 }));
    field(atlas, p, 'heightPx', (pp, vv) => expectInteger(sink, pp, vv, { min: 1 }));
    field(atlas, p, 'gpu', (pp, vv) => validateGpuCopies(sink, pp, vv));
  });
  field(model, path, 'captureIlluminant', (p, v) => validateIlluminant(sink, p, v));
  field(model, path, 'sheen', (p, v) => validateSheen(sink, p, v));
}

function validateSegmentation(sink: Sink, path: string, value: unknown, regions: unknown): void {
  const segmentation = expectShape(sink, path, value, 'SegmentationSpec');
  if (!segmentation) return;
  field(segmentation, path, 'path', (p, v) => expectRelativePath(sink, p, v));
  field(segmentation, path, 'encoding', (p, v) => {
    if (expectEnum(sink, p, v, SEGMENTATION_ENCODINGS) === 'label-ids' && Array.isArray(regions) && regions.length > LIMITS.maxRegionsLabelIds) {
      sink.error(p, `"label-ids" is an 8-bit image and holds at most ${LIMITS.maxRegionsLabelIds} regions, the object has ${regions.length}`);
    }
  });
}

/** [min, max] within `range`; min <= max unless `wraps` (hue, whose box may run through 0/360). */
function validateInterval(sink: Sink, path: string, value: unknown, range: Range, wraps: boolean): void {
  const pair = expectNumberTuple(sink, path, value, 2, range);
  if (pair && !wraps && pair[0] > pair[1]) {
    sink.error(path, `min (${pair[0]}) must not be above max (${pair[1]})`);
  }
}

function validateRegion(sink: Sink, path: string, value: unknown, collected: Collected): string | undefined {
  const region = expectShape(sink, path, value, 'RegionSpec');
  if (!region) return undefined;
  let id: string | undefined;
  field(region, path, 'id', (p, v) => { id = expectId(sink, p, v); });
  validateText(sink, region, path, 'label');
  field(region, path, 'fugitive', (p, v) => expectBoolean(sink, p, v));
  field(region, path, 'priority', (p, v) => expectInteger(sink, p, v));
  field(region, path, 'sheen', (p, v) => validateSheen(sink, p, v));
  field(region, path, 'rule', (p, v) => {
    const rule = expectShape(sink, p, v, 'RegionRule');
    if (!rule) return;
    field(rule, p, 'boxes', (bp, bv) => {
      const boxes = expectArray(sink, bp, bv, 1);
      boxes?.forEach((boxValue, i) => {
        const boxPath = indexPath(bp, i);
        const box = expectShape(sink, boxPath, boxValue, 'HsvBox');
        if (!box) return;
        field(box, boxPath, 'h', (hp, hv) => validateInterval(sink, hp, hv, { min: 0, max: 360 }, true));
        field(box, boxPath, 's', (sp, sv) => validateInterval(sink, sp, sv, UNIT, false));
        field(box, boxPath, 'v', (vp, vv) => validateInterval(sink, vp, vv, UNIT, false));
      });
    });
  });
  field(region, path, 'mockups', (p, v) => {
    const names = expectArray(sink, p, v);
    const seen = new Set<string>();
    names?.forEach((name, i) => {
      const mockupId = expectId(sink, indexPath(p, i), name);
      if (mockupId === undefined) return;
      if (seen.has(mockupId)) sink.error(indexPath(p, i), `lists mockup ${quote(mockupId)} twice`);
      seen.add(mockupId);
      collected.references.push({ path: indexPath(p, i), id: mockupId, target: 'mockups' });
    });
  });
  for (const key of ['spectra', 'hyperspectral'] as const) {
    field(region, path, key, (p, v) => {
      const refId = expectId(sink, p, v);
      if (refId !== undefined) collected.references.push({ path: p, id: refId, target: key });
    });
  }
  return id;
}

function validateMap(sink: Sink, path: string, value: unknown, kind: keyof typeof MAP_CHANNELS): void {
  const shapeName = { diffuse: 'DiffuseMap', normal: 'NormalMap', specular: 'SpecularMap', roughness: 'RoughnessMap' }[kind];
  const map = expectShape(sink, path, value, shapeName);
  if (!map) return;
  field(map, path, 'path', (p, v) => expectRelativePath(sink, p, v));
  field(map, path, 'colourSpace', (p, v) => expectEnum(sink, p, v, COLOUR_SPACES));
  field(map, path, 'gpu', (p, v) => validateGpuCopies(sink, p, v));
  let doubledAngle = false;
  field(map, path, 'channels', (p, v) => {
    const layouts: (readonly string[])[] = kind === 'roughness' ? [MAP_CHANNELS.roughness, ROUGHNESS_DOUBLED_ANGLE_CHANNELS] : [MAP_CHANNELS[kind]];
    const channels = expectArray(sink, p, v);
    if (!channels) return;
    const match = layouts.find((expected) => channels.length === expected.length && channels.every((c, i) => c === expected[i]));
    if (match === ROUGHNESS_DOUBLED_ANGLE_CHANNELS) doubledAngle = true;
    if (!match) {
      const got = `[${channels.map((c) => (typeof c === 'string' ? quote(c) : describeType(c))).join(', ')}]`;
      const expected = layouts.map((l) => JSON.stringify(l)).join(' or ');
      sink.error(p, `the ${kind} map's channels are fixed: expected ${expected}, got ${got.length > 80 ? `${got.slice(0, 77)}...` : got}`);
    }
  });
  if (kind === 'normal') field(map, path, 'encoding', (p, v) => expectEnum(sink, p, v, NORMAL_ENCODINGS));
  if (kind === 'roughness' && doubledAngle && typeof map.path === 'string' && /\.(hdr|pic|jpe?g)$/i.test(map.path)) {
    // sin 2θ lives in alpha: Radiance HDR and JPEG have none, the axis would read as 45° off.
    sink.error(`${path}.path`, `a doubled-angle roughness map keeps sin 2θ in alpha, which ${/\.(hdr|pic)$/i.test(map.path) ? 'Radiance HDR' : 'JPEG'} cannot hold; use PNG, WebP or OpenEXR (or the [\"ax\", \"ay\", \"rotation\"] layout)`);
  }
  if (kind === 'roughness') {
    field(map, path, 'rotationRange', (p, v) => {
      if (doubledAngle) {
        sink.error(p, `applies only to the 'rotation' channel; with ${JSON.stringify(ROUGHNESS_DOUBLED_ANGLE_CHANNELS)} the axis angle is stored directly (0-180°)`);
        return;
      }
      const pair = expectNumberTuple(sink, p, v, 2, { min: -360, max: 360 });
      if (pair && pair[0] >= pair[1]) sink.error(p, `min (${pair[0]}) must be below max (${pair[1]})`);
    });
  }
}

function validateMockup(sink: Sink, path: string, value: unknown): string | undefined {
  const mockup = expectShape(sink, path, value, 'MockupSpec');
  if (!mockup) return undefined;
  let id: string | undefined;
  field(mockup, path, 'id', (p, v) => { id = expectId(sink, p, v); });
  for (const key of ['label', 'fibre', 'dye']) validateText(sink, mockup, path, key);
  field(mockup, path, 'ageingHours', (p, v) => expectNumber(sink, p, v, NON_NEGATIVE));
  field(mockup, path, 'sizeMm', (p, v) => expectNumberTuple(sink, p, v, 2, POSITIVE));
  field(mockup, path, 'sheen', (p, v) => validateSheen(sink, p, v));
  field(mockup, path, 'maps', (p, v) => {
    const maps = expectShape(sink, p, v, 'SvbrdfMaps');
    if (!maps) return;
    for (const kind of ['diffuse', 'normal', 'specular', 'roughness'] as const) {
      field(maps, p, kind, (mp, mv) => validateMap(sink, mp, mv, kind));
    }
  });
  // Issue 14: every capture states its light; without one the maps are read as D65 (a 5000 K capture
  // read so is 5-13 CIEDE2000 off), so the omission is named, though the object still opens.
  if (hasOwn(mockup, 'captureIlluminant')) field(mockup, path, 'captureIlluminant', (p, v) => validateIlluminant(sink, p, v));
  else sink.warn(keyPath(path, 'captureIlluminant'), 'not stated: the maps are read as white-balanced to D65; give the light they were captured under, e.g. { "kelvin": 5000, "locus": "daylight" }');
  return id;
}

function validateHyperspectral(sink: Sink, path: string, value: unknown, collected: Collected): string | undefined {
  if (typeof value === 'object' && value !== null && !Array.isArray(value)) {
    const record = value as Rec;
    if (hasOwn(record, 'tiff') && (hasOwn(record, 'header') || hasOwn(record, 'data'))) {
      sink.error(path, 'give either "header" with "data" (ENVI) or "tiff", not both');
    }
  }
  const kind = typeof value === 'object' && value !== null && !Array.isArray(value) ? shapeFor('HyperspectralSpec', value as Rec) : 'EnviHyperspectral';
  const cube = expectShape(sink, path, value, kind);
  if (!cube) return undefined;
  let id: string | undefined;
  field(cube, path, 'id', (p, v) => { id = expectId(sink, p, v); });
  for (const key of ['header', 'data', 'tiff', 'maps']) field(cube, path, key, (p, v) => expectRelativePath(sink, p, v));
  field(cube, path, 'sizeMm', (p, v) => expectNumberTuple(sink, p, v, 2, POSITIVE));
  field(cube, path, 'region', (p, v) => {
    const regionId = expectId(sink, p, v);
    if (regionId !== undefined) collected.references.push({ path: p, id: regionId, target: 'regions' });
  });
  field(cube, path, 'atlasRect', (p, v) => {
    const rect = expectNumberTuple(sink, p, v, 4, UNIT);
    if (!rect) return;
    const [u0, v0, du, dv] = rect;
    if (du <= 0) sink.error(indexPath(p, 2), `du must be greater than 0, got ${du}`);
    if (dv <= 0) sink.error(indexPath(p, 3), `dv must be greater than 0, got ${dv}`);
    if (u0 + du > 1) sink.error(p, `u0 + du must be at most 1 (the rect leaves the atlas), got ${u0 + du}`);
    if (v0 + dv > 1) sink.error(p, `v0 + dv must be at most 1 (the rect leaves the atlas), got ${v0 + dv}`);
  });
  field(cube, path, 'protected', (p, v) => expectBoolean(sink, p, v));
  return id;
}

function validatePolygon(sink: Sink, path: string, value: unknown): void {
  const points = expectArray(sink, path, value);
  if (!points) return;
  if (points.length < 3) {
    sink.error(path, `a polygon needs at least 3 points, got ${points.length}`);
    return;
  }
  // Polygon filling is linear in points x rows: a 300k-point polygon blocked the page 12.6 s.
  if (points.length > DEFAULT_BUDGET.maxPolygonVertices) {
    sink.error(path, `a polygon may have at most ${DEFAULT_BUDGET.maxPolygonVertices} points (the budget's maxPolygonVertices), got ${points.length}`);
    return;
  }
  points.forEach((point, i) => expectNumberTuple(sink, indexPath(path, i), point, 2, NON_NEGATIVE));
}

function validatePhoto(sink: Sink, path: string, value: unknown, collected: Collected): string | undefined {
  const photo = expectShape(sink, path, value, 'PhotoSpec');
  if (!photo) return undefined;
  let id: string | undefined;
  field(photo, path, 'id', (p, v) => { id = expectId(sink, p, v); });
  validateText(sink, photo, path, 'date');
  field(photo, path, 'side', (p, v) => expectEnum(sink, p, v, SIDES));
  field(photo, path, 'path', (p, v) => expectRelativePath(sink, p, v));
  field(photo, path, 'region', (p, v) => validatePolygon(sink, p, v));
  field(photo, path, 'greyPatch', (p, v) => validatePolygon(sink, p, v));
  field(photo, path, 'greyCardReflectance', (p, v) => {
    const r = expectNumber(sink, p, v, { min: 0, minExclusive: true, max: 1 });
    if (r !== undefined && !hasOwn(photo, 'greyPatch')) sink.error(p, 'a grey card reflectance needs the card: give greyPatch too');
  });
  field(photo, path, 'captureIlluminant', (p, v) => validateIlluminant(sink, p, v));
  // Issue 14: a photo is balanced by its grey card, or else from its stated light.
  if (!hasOwn(photo, 'greyPatch') && !hasOwn(photo, 'captureIlluminant')) {
    sink.warn(keyPath(path, 'captureIlluminant'), 'neither a grey card (greyPatch) nor a capture light is stated: the photo is read as white-balanced to D65');
  }
  field(photo, path, 'regionId', (p, v) => {
    const regionId = expectId(sink, p, v);
    if (regionId !== undefined) collected.references.push({ path: p, id: regionId, target: 'regions' });
  });
  field(photo, path, 'protected', (p, v) => expectBoolean(sink, p, v));
  return id;
}

function validateCamera(sink: Sink, path: string, value: unknown): void {
  const camera = expectShape(sink, path, value, 'CameraSpec');
  if (!camera) return;
  let position: number[] | undefined;
  let target: number[] | undefined;
  field(camera, path, 'position', (p, v) => { position = expectNumberTuple(sink, p, v, 3); });
  field(camera, path, 'target', (p, v) => { target = expectNumberTuple(sink, p, v, 3); });
  field(camera, path, 'fovDeg', (p, v) => expectNumber(sink, p, v, { min: 0, max: 180, minExclusive: true, maxExclusive: true }));
  if (position && target && position.every((x, i) => x === target![i])) {
    sink.error(keyPath(path, 'target'), 'must differ from position (the view direction would be undefined)');
  }
}

function validateLight(sink: Sink, path: string, value: unknown): void {
  const light = expectShape(sink, path, value, 'LightSpec');
  if (!light) return;
  let type: string | undefined;
  field(light, path, 'type', (p, v) => { type = expectEnum(sink, p, v, LIGHT_TYPES); });
  validateKelvinWithLocus(sink, path, light);
  field(light, path, 'intensity', (p, v) => expectNumber(sink, p, v, NON_NEGATIVE));
  field(light, path, 'position', (p, v) => expectNumberTuple(sink, p, v, 3));
  field(light, path, 'target', (p, v) => expectNumberTuple(sink, p, v, 3));
  field(light, path, 'angleDeg', (p, v) => expectNumber(sink, p, v, { min: 0, max: 90, minExclusive: true }));
  field(light, path, 'penumbra', (p, v) => expectNumber(sink, p, v, UNIT));
  if ((type === 'spot' || type === 'point' || type === 'directional') && !hasOwn(light, 'position')) {
    sink.error(keyPath(path, 'position'), `missing: a ${type} light needs a position`);
  }
}
