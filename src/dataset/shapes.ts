// The field table of object.json and index.json: every object kind's known keys in the documented
// order and its required keys. The validator, the serializer and the schema-agreement test all read
// this one table, so a field added here is known to all three at once.

import { ILLUMINANT_NAMES as CIE_ILLUMINANT_NAMES, type IlluminantName } from '../colour';

export interface ShapeDef {
  /** Every known key, in the order docs/object-format.md shows (the serializer writes this order). */
  readonly keys: readonly string[];
  readonly required: readonly string[];
  /** Keys whose value (or each element of whose array value) is an object of another shape. */
  readonly nested?: Readonly<Record<string, string>>;
}

export const OBJECT_FORMAT = 'fadeatlas/1';
export const SUPPORTED_OBJECT_FORMATS: readonly string[] = [OBJECT_FORMAT];
export const INDEX_FORMAT = 'fadeatlas-index/1';
export const SUPPORTED_INDEX_FORMATS: readonly string[] = [INDEX_FORMAT];

export const SIDES = ['front', 'reverse'] as const;
export const LIGHT_TYPES = ['spot', 'directional', 'point', 'ambient', 'hemisphere'] as const;
export const COLOUR_SPACES = ['srgb', 'linear'] as const;
export const LOCI = ['planckian', 'daylight'] as const;
/**
 * Issue 14: a capture light may be any CIE illuminant the lights accept (D65, A, E, the D series, the FL
 * and LED series: src/colour/namedIlluminantSpd.ts), in its CIE spelling; white balance from its SPD.
 */
export const ILLUMINANT_NAMES: readonly IlluminantName[] = CIE_ILLUMINANT_NAMES;
export const SEGMENTATION_ENCODINGS = ['label-ids'] as const;
export const NORMAL_ENCODINGS = ['unorm-tangent'] as const;
export const SPECTRA_QUANTITIES = ['reflectance'] as const;
/** How the timeline mixes the spectra entry's dyes (docs/science.md section 5): 'auto' picks by the ageing series. */
export const SPECTRA_MIXINGS = ['auto', 'kubelka-munk', 'areal'] as const;

/** Fixed channel layouts of the four SVBRDF images: the shader reads exactly these. */
export const MAP_CHANNELS = {
  diffuse: ['r', 'g', 'b'],
  normal: ['x', 'y', 'z'],
  specular: ['r', 'g', 'b', 'f0'],
  roughness: ['ax', 'ay', 'rotation'],
} as const;

/**
 * The roughness map's other layout (RGBA): the anisotropy axis as a doubled-angle vector,
 * B = 0.5 + 0.5 cos 2θ and A = 0.5 + 0.5 sin 2θ, so mipmaps and bilinear filtering average axes
 * (0° and 180° are one axis) instead of angles. rotationRange does not apply to it.
 */
export const ROUGHNESS_DOUBLED_ANGLE_CHANNELS = ['ax', 'ay', 'cos2rotation', 'sin2rotation'] as const;

export const SHAPES: Readonly<Record<string, ShapeDef>> = {
  ObjectManifest: {
    keys: ['format', 'id', 'title', 'date', 'description', 'credits', 'licence', 'accession', 'model',
      'segmentation', 'regions', 'mockups', 'spectra', 'ageing', 'hyperspectral', 'photos', 'camera', 'lights'],
    required: ['format', 'id', 'title', 'model'],
    nested: {
      model: 'ModelSpec', segmentation: 'SegmentationSpec', regions: 'RegionSpec', mockups: 'MockupSpec',
      spectra: 'SpectraSpec', ageing: 'AgeingSpec', hyperspectral: 'HyperspectralSpec', photos: 'PhotoSpec',
      camera: 'CameraSpec', lights: 'LightSpec',
    },
  },
  ModelSpec: {
    keys: ['gltf', 'metresPerUnit', 'atlas', 'captureIlluminant', 'sheen'],
    required: ['gltf', 'metresPerUnit', 'atlas'],
    nested: { atlas: 'AtlasSpec', captureIlluminant: 'IlluminantSpec', sheen: 'SheenSpec' },
  },
  SheenSpec: { keys: ['colour', 'roughness'], required: ['colour', 'roughness'] },
  AtlasSpec: { keys: ['path', 'widthPx', 'heightPx', 'gpu'], required: ['path', 'widthPx', 'heightPx'], nested: { gpu: 'GpuCopies' } },
  GpuCopies: { keys: ['astc4x4', 'bc7'], required: [] },
  CctIlluminant: { keys: ['kelvin', 'locus'], required: ['kelvin', 'locus'] },
  NamedIlluminant: { keys: ['name'], required: ['name'] },
  SegmentationSpec: { keys: ['path', 'encoding'], required: ['path', 'encoding'] },
  RegionSpec: {
    keys: ['id', 'label', 'fugitive', 'priority', 'rule', 'mockups', 'spectra', 'hyperspectral', 'sheen'],
    required: ['id', 'rule'],
    nested: { rule: 'RegionRule', sheen: 'SheenSpec' },
  },
  RegionRule: { keys: ['boxes'], required: ['boxes'], nested: { boxes: 'HsvBox' } },
  HsvBox: { keys: ['h', 's', 'v'], required: ['h', 's', 'v'] },
  MockupSpec: {
    keys: ['id', 'label', 'fibre', 'dye', 'ageingHours', 'sizeMm', 'maps', 'captureIlluminant', 'sheen'],
    required: ['id', 'ageingHours', 'sizeMm', 'maps'],
    nested: { maps: 'SvbrdfMaps', captureIlluminant: 'IlluminantSpec', sheen: 'SheenSpec' },
  },
  SvbrdfMaps: {
    keys: ['diffuse', 'normal', 'specular', 'roughness'],
    required: ['diffuse', 'normal', 'specular', 'roughness'],
    nested: { diffuse: 'DiffuseMap', normal: 'NormalMap', specular: 'SpecularMap', roughness: 'RoughnessMap' },
  },
  DiffuseMap: { keys: ['path', 'colourSpace', 'channels', 'gpu'], required: ['path', 'colourSpace'], nested: { gpu: 'GpuCopies' } },
  NormalMap: { keys: ['path', 'colourSpace', 'channels', 'encoding', 'gpu'], required: ['path', 'colourSpace'], nested: { gpu: 'GpuCopies' } },
  SpecularMap: { keys: ['path', 'colourSpace', 'channels', 'gpu'], required: ['path', 'colourSpace'], nested: { gpu: 'GpuCopies' } },
  RoughnessMap: { keys: ['path', 'colourSpace', 'channels', 'rotationRange', 'gpu'], required: ['path', 'colourSpace'], nested: { gpu: 'GpuCopies' } },
  SpectraSpec: {
    keys: ['id', 'path', 'quantity', 'series', 'dyes', 'mixing'],
    required: ['id', 'path', 'quantity', 'series'],
    nested: { series: 'SpectraSeriesSpec', dyes: 'DyeSpectrumSpec' },
  },
  SpectraSeriesSpec: { keys: ['column', 'ageingHours'], required: ['column', 'ageingHours'] },
  DyeSpectrumSpec: { keys: ['id', 'path'], required: ['id', 'path'] },
  AgeingSpec: {
    keys: ['illuminanceLux', 'hours', 'equivalence', 'display', 'spectralWeighting', 'substrateYellowing'],
    required: [],
    nested: { equivalence: 'AgeingEquivalence', display: 'DisplayConditions', spectralWeighting: 'SpectralWeightingSpec', substrateYellowing: 'SubstrateYellowingSpec' },
  },
  SubstrateYellowingSpec: {
    keys: ['ageYears', 'ksAt400NmPerYear', 'decayNm', 'source'],
    required: ['ageYears', 'ksAt400NmPerYear', 'decayNm'],
  },
  SpectralWeightingSpec: {
    keys: ['lamp', 'display', 'bPerNm', 'source'],
    required: ['lamp', 'display', 'bPerNm'],
    nested: { lamp: 'DoseLightSpec', display: 'DoseLightSpec' },
  },
  CieDoseLight: { keys: ['cie'], required: ['cie'] },
  AgeingEquivalence: { keys: ['hours', 'displayYears'], required: ['hours', 'displayYears'] },
  DisplayConditions: {
    keys: ['illuminanceLux', 'hoursPerDay', 'daysPerYear'],
    required: ['illuminanceLux', 'hoursPerDay', 'daysPerYear'],
  },
  EnviHyperspectral: {
    keys: ['id', 'header', 'data', 'sizeMm', 'region', 'atlasRect', 'protected', 'maps'],
    required: ['id', 'header', 'data', 'sizeMm'],
  },
  TiffHyperspectral: {
    keys: ['id', 'tiff', 'sizeMm', 'region', 'atlasRect', 'protected', 'maps'],
    required: ['id', 'tiff', 'sizeMm'],
  },
  PhotoSpec: {
    keys: ['id', 'date', 'side', 'path', 'region', 'greyPatch', 'greyCardReflectance', 'captureIlluminant', 'regionId', 'protected'],
    required: ['id', 'path', 'region'],
    nested: { captureIlluminant: 'IlluminantSpec' },
  },
  CameraSpec: { keys: ['position', 'target', 'fovDeg'], required: ['position', 'target', 'fovDeg'] },
  LightSpec: {
    keys: ['type', 'kelvin', 'locus', 'intensity', 'position', 'target', 'angleDeg', 'penumbra'],
    required: ['type', 'kelvin', 'intensity'],
  },
  ObjectIndex: { keys: ['format', 'objects', 'budget'], required: ['format', 'objects'], nested: { objects: 'ObjectIndexEntry' } },
  ObjectIndexEntry: { keys: ['id', 'path', 'title'], required: ['id', 'path', 'title'] },
};

/** Kinds that take one of two shapes, told apart by which keys are present. */
export const UNIONS: Readonly<Record<string, { readonly oneOf: readonly string[]; readonly pick: (value: Record<string, unknown>) => string }>> = {
  IlluminantSpec: {
    oneOf: ['CctIlluminant', 'NamedIlluminant'],
    pick: (value) => (Object.prototype.hasOwnProperty.call(value, 'name') ? 'NamedIlluminant' : 'CctIlluminant'),
  },
  DoseLightSpec: {
    oneOf: ['CctIlluminant', 'CieDoseLight'],
    pick: (value) => (Object.prototype.hasOwnProperty.call(value, 'cie') ? 'CieDoseLight' : 'CctIlluminant'),
  },
  HyperspectralSpec: {
    oneOf: ['EnviHyperspectral', 'TiffHyperspectral'],
    pick: (value) => (Object.prototype.hasOwnProperty.call(value, 'tiff') ? 'TiffHyperspectral' : 'EnviHyperspectral'),
  },
};

/** Resolves a kind name (possibly a union) to the concrete shape that applies to `value`. */
export function shapeFor(kind: string, value: Record<string, unknown>): string {
  const union = UNIONS[kind];
  return union ? union.pick(value) : kind;
}

/** Where each enumeration is used, so the schema test can compare the schema's enums with these. */
export const ENUM_FIELDS: readonly { readonly shape: string; readonly key: string; readonly values: readonly string[] }[] = [
  { shape: 'CctIlluminant', key: 'locus', values: LOCI },
  { shape: 'NamedIlluminant', key: 'name', values: ILLUMINANT_NAMES },
  { shape: 'SegmentationSpec', key: 'encoding', values: SEGMENTATION_ENCODINGS },
  { shape: 'DiffuseMap', key: 'colourSpace', values: COLOUR_SPACES },
  { shape: 'NormalMap', key: 'colourSpace', values: COLOUR_SPACES },
  { shape: 'NormalMap', key: 'encoding', values: NORMAL_ENCODINGS },
  { shape: 'SpecularMap', key: 'colourSpace', values: COLOUR_SPACES },
  { shape: 'RoughnessMap', key: 'colourSpace', values: COLOUR_SPACES },
  { shape: 'SpectraSpec', key: 'quantity', values: SPECTRA_QUANTITIES },
  { shape: 'SpectraSpec', key: 'mixing', values: SPECTRA_MIXINGS },
  { shape: 'PhotoSpec', key: 'side', values: SIDES },
  { shape: 'LightSpec', key: 'type', values: LIGHT_TYPES },
  { shape: 'LightSpec', key: 'locus', values: LOCI },
];

/** Limits shared by the validator and the schema. */
export const LIMITS = {
  idMaxLength: 128,
  pathMaxLength: 1024,
  shortTextMaxLength: 1000,
  longTextMaxLength: 100_000,
  kelvinMin: 1000,
  kelvinMax: 25000,
  /** CIE daylight is defined from 4000 K to 25000 K. */
  daylightKelvinMin: 4000,
  /** label-ids segmentation is an 8-bit image: value 0 is "not fugitive", so 255 regions at most. */
  maxRegionsLabelIds: 255,
} as const;

export const ID_PATTERN = /^[A-Za-z0-9][A-Za-z0-9._-]*$/;
