// TypeScript shape of object.json (format `fadeatlas/1`) and index.json (`fadeatlas-index/1`), as
// documented in docs/object-format.md. Values of these types come out of `validateObject` /
// `validateIndex`, so code that holds one may rely on every rule those functions check.
//
// SECURITY NOTE: every text field (title, description, credits, label, date, ...) is untrusted plain
// text. UIs must put it on the page with `textContent` (or a text node) only, never `innerHTML`.
import type { IlluminantName } from '../colour';

/** Units are in the names: Mm millimetres, Nm nanometres, Lux, Hours, Deg, Kelvin, Px pixels. */
export type Vec2 = [number, number];
export type Vec3 = [number, number, number];
/** Closed polygon in photo pixels (x right, y down), at least 3 points. */
export type Polygon = Vec2[];
/** A path relative to the object's folder: no `..`, no leading `/`, no `\`, no URL scheme. */
export type RelativePath = string;

export interface ObjectManifest {
  format: 'fadeatlas/1';
  id: string;
  /** Plain text: set with textContent only. */
  title: string;
  date?: string;
  /** Plain text (may contain newlines): set with textContent only. */
  description?: string;
  credits?: string;
  licence?: string;
  accession?: string;
  model: ModelSpec;
  /** Absent until the bake has segmented the atlas. */
  segmentation?: SegmentationSpec;
  regions?: RegionSpec[];
  mockups?: MockupSpec[];
  spectra?: SpectraSpec[];
  ageing?: AgeingSpec;
  hyperspectral?: HyperspectralSpec[];
  photos?: PhotoSpec[];
  camera?: CameraSpec;
  lights?: LightSpec[];
}

export interface ModelSpec {
  /** glTF binary (or .gltf) holding the mesh with its UV atlas; it carries no image. */
  gltf: RelativePath;
  /** Scale of the model's units; > 0. */
  metresPerUnit: number;
  atlas: AtlasSpec;
  /** Illuminant under which the atlas was captured; treat as D65 when absent. */
  captureIlluminant?: IlluminantSpec;
  /** Issue 18: the model's own cloth sheen (from KHR_materials_sheen), outside the regions; absent: none. */
  sheen?: SheenSpec;
}

/** Issue 18: a cloth sheen layer over the BRDF (Charlie sheen, KHR_materials_sheen's parameters). */
export interface SheenSpec {
  /** Linear RGB, each 0..1; [0, 0, 0] is no sheen. */
  colour: Vec3;
  /** Perceptual sheen roughness 0..1 (alpha = roughness²). */
  roughness: number;
}

/** The model's base-colour texture, stored as its own image; the sizes are checked against the decoded image. */
export interface AtlasSpec {
  path: RelativePath;
  widthPx: number;
  heightPx: number;
  /**
   * Optional GPU copies of the same image (written by `fadeatlas bake`): the renderer samples the one
   * this GPU supports (a quarter of the memory of RGBA8); colour statistics and segmentation still
   * read `path`.
   */
  gpu?: GpuCopies;
}

/**
 * Block-compressed copies of one 8-bit image, each a KTX2 file with its full mip chain at the image's
 * size, levels zlib-supercompressed: ASTC 4x4 (phones, tablets, Apple, SwiftShader) and BC7 (desktop
 * GPUs). No transcoder runs in the browser; a GPU with neither format samples the image itself.
 */
export interface GpuCopies {
  astc4x4?: RelativePath;
  bc7?: RelativePath;
}

/** A correlated colour temperature on a locus (daylight needs 4000..25000 K), or a named CIE illuminant. */
export type IlluminantSpec = CctIlluminant | NamedIlluminant;
export interface CctIlluminant {
  kelvin: number;
  locus: 'planckian' | 'daylight';
}
export interface NamedIlluminant {
  /** A CIE illuminant in its CIE spelling: D65, A, E, D50 …, FL1 … FL12 …, LED-B1 … LED-V2 (issue 14). */
  name: IlluminantName;
}

/** `label-ids`: 8-bit greyscale PNG in atlas UV space; 0 = not fugitive, i (1-based) = regions[i-1]. */
export interface SegmentationSpec {
  path: RelativePath;
  encoding: 'label-ids';
}

export interface RegionSpec {
  id: string;
  /** Plain text: set with textContent only. Falls back to `id` when absent. */
  label?: string;
  /** false marks a region segmented only to protect it (an emblem). Default true. */
  fugitive?: boolean;
  /** Integer; higher wins where boxes of two regions overlap. Default 0. */
  priority?: number;
  rule: RegionRule;
  /** Ids into `mockups`. */
  mockups?: string[];
  /** Id into `spectra`. */
  spectra?: string;
  /** Id into `hyperspectral`. */
  hyperspectral?: string;
  /** Issue 18: the region's sheen (when its mockup states none); absent: the model's. */
  sheen?: SheenSpec;
}

/** A texel belongs to the region when its HSV lies in any of the boxes (a union). */
export interface RegionRule {
  boxes: HsvBox[];
}

/** Hue in degrees 0..360 (h[0] > h[1] wraps through 0/360); saturation and value 0..1 with min <= max. */
export interface HsvBox {
  h: Vec2;
  s: Vec2;
  v: Vec2;
}

export interface MockupSpec {
  id: string;
  label?: string;
  fibre?: string;
  dye?: string;
  /** Accelerated-ageing time of this swatch; >= 0. */
  ageingHours: number;
  /** Physical width and height of the swatch, so the maps tile at their real size; > 0. */
  sizeMm: Vec2;
  maps: SvbrdfMaps;
  /**
   * The light the diffuse map was captured under (issue 14): the app white-balances the map from it
   * to D65. Absent: read as D65, with a validation warning.
   */
  captureIlluminant?: IlluminantSpec;
  /** Issue 18: the swatch's sheen, used where a region shows this mockup; absent: the region's. */
  sheen?: SheenSpec;
}

/** The 13 SVBRDF channels in 4 images. */
export interface SvbrdfMaps {
  diffuse: DiffuseMap;
  normal: NormalMap;
  specular: SpecularMap;
  roughness: RoughnessMap;
}
export type ColourSpace = 'srgb' | 'linear';
export interface DiffuseMap {
  path: RelativePath;
  colourSpace: ColourSpace;
  /** Optional GPU copies, as for the atlas; used only when every mockup's map of this role has one. */
  gpu?: GpuCopies;
  /** Fixed layout; when present must be exactly ["r","g","b"]. */
  channels?: ['r', 'g', 'b'];
}
/** Tangent-space normal stored as 0.5 * n + 0.5. */
export interface NormalMap {
  path: RelativePath;
  colourSpace: ColourSpace;
  gpu?: GpuCopies;
  channels?: ['x', 'y', 'z'];
  encoding?: 'unorm-tangent';
}
/** Specular RGB with Fresnel F0 in alpha. */
export interface SpecularMap {
  path: RelativePath;
  colourSpace: ColourSpace;
  gpu?: GpuCopies;
  channels?: ['r', 'g', 'b', 'f0'];
}
/**
 * GGX alphas ax, ay (0..1) in R, G and the anisotropy axis: either the rotation (0..1 onto
 * rotationRange degrees) in B (the default layout), or (RGBA) the doubled-angle vector
 * B = 0.5 + 0.5 cos 2θ, A = 0.5 + 0.5 sin 2θ, θ in degrees from the UV tangent towards +v, which
 * filters correctly (mipmaps average axes, not angles).
 */
export interface RoughnessMap {
  path: RelativePath;
  colourSpace: ColourSpace;
  gpu?: GpuCopies;
  channels?: ['ax', 'ay', 'rotation'] | ['ax', 'ay', 'cos2rotation', 'sin2rotation'];
  /** Degrees; min < max. Default [0, 180]. Only with the 'rotation' channel. */
  rotationRange?: Vec2;
}

/** A CSV with a `wavelength_nm` column and one column per series. */
export interface SpectraSpec {
  id: string;
  path: RelativePath;
  quantity: 'reflectance';
  series: SpectraSeriesSpec[];
  /** Optional per-dye endmember CSVs. */
  dyes?: DyeSpectrumSpec[];
  /**
   * How the timeline mixes the dyes: 'kubelka-munk' (concentrations inside the fibre), 'areal'
   * (areas of fibre states side by side) or 'auto' (default: the one that reproduces the ageing
   * series better).
   */
  mixing?: 'auto' | 'kubelka-munk' | 'areal';
}
export interface SpectraSeriesSpec {
  column: string;
  ageingHours: number;
}
export interface DyeSpectrumSpec {
  id: string;
  path: RelativePath;
}

/** The accelerated-ageing dose (illuminanceLux x hours) and/or a stated equivalence. */
export interface AgeingSpec {
  illuminanceLux?: number;
  hours?: number;
  equivalence?: AgeingEquivalence;
  /** Default display conditions. */
  display?: DisplayConditions;
  /**
   * Optional CIE 157:2004 spectral weighting: the ageing doses are converted into the display
   * light's lux hours that do the same damage (src/spectral/effectiveDose.ts), instead of plain
   * reciprocity in lux hours.
   */
  spectralWeighting?: SpectralWeightingSpec;
  /**
   * Optional slow yellowing of the substrate with calendar time, light-independent (protected
   * fabric yellows too) and kept apart from the dyes' rates: K/S added per year,
   * ksAt400NmPerYear x exp(-(lambda - 400 nm) / decayNm). Kubelka-Munk mixing only.
   */
  substrateYellowing?: SubstrateYellowingSpec;
}
export interface SubstrateYellowingSpec {
  /** Years from "as made" to the hyperspectral scan (today); 0..10000. */
  ageYears: number;
  /** K/S added per calendar year at 400 nm; 0..0.1. */
  ksAt400NmPerYear: number;
  /** The e-folding width of its fall towards the red, nm; > 0, <= 1000. */
  decayNm: number;
  /** Where the rate comes from (plain text). */
  source?: string;
}
/** A light for the spectral weighting of doses: a CCT on its locus, or a CIE illuminant src/colour tabulates (D65, A, FL1-12, LED-B1...). */
export type DoseLightSpec = CctIlluminant | CieDoseLight;
export interface CieDoseLight {
  cie: string;
}
export interface SpectralWeightingSpec {
  /** The accelerated-ageing lamp. */
  lamp: DoseLightSpec;
  /** The display light the timeline's years are counted under. */
  display: DoseLightSpec;
  /** CIE 157:2004's b for the object's material class, per nm (an input: the project ships no table). */
  bPerNm: number;
  /** Where b comes from (plain text). */
  source?: string;
}
export interface AgeingEquivalence {
  hours: number;
  displayYears: number;
}
export interface DisplayConditions {
  illuminanceLux: number;
  hoursPerDay: number;
  daysPerYear: number;
}

/** An ENVI header with its data file, or a multi-band TIFF. */
export type HyperspectralSpec = EnviHyperspectral | TiffHyperspectral;
interface HyperspectralCommon {
  id: string;
  /** Physical width and height of the imaged patch; > 0. */
  sizeMm: Vec2;
  /** Id into `regions`: the region the patch samples. */
  region?: string;
  /** [u0, v0, du, dv] in atlas UV (0..1) where the patch lies. */
  atlasRect?: [number, number, number, number];
  /**
   * The detail includes light-protected fabric (under an overlap, an inner fold): its best-kept part
   * is taken as the object's "made" state. Without it, "made" is the unaged mockup, reached by
   * running the fitted kinetics back from today.
   */
  protected?: boolean;
  /** The bake's unmixing.json (tiled abundance and RMSE maps, statistics); written by `bake`. */
  maps?: RelativePath;
}
export interface EnviHyperspectral extends HyperspectralCommon {
  header: RelativePath;
  data: RelativePath;
  tiff?: never;
}
export interface TiffHyperspectral extends HyperspectralCommon {
  tiff: RelativePath;
  header?: never;
  data?: never;
}

export interface PhotoSpec {
  id: string;
  /** Plain text. */
  date?: string;
  /** Default 'front'. */
  side?: 'front' | 'reverse';
  path: RelativePath;
  /** The fugitive region in the photo, in photo pixels. */
  region: Polygon;
  /** A neutral patch for white balance, in photo pixels. */
  greyPatch?: Polygon;
  /** The grey card's known reflectance (0..1], default 0.18: the photo's exposure is normalised so the card reads it. */
  greyCardReflectance?: number;
  /** The light the photo was taken under, for a photo without a grey card (white-balanced from it by Bradford). */
  captureIlluminant?: IlluminantSpec;
  /** Added to the documented format: the id of the object region the photo region shows. */
  regionId?: string;
  /** The photo shows light-protected fabric (a reverse side, an inner fold): evidence of "made". */
  protected?: boolean;
}

export interface CameraSpec {
  position: Vec3;
  target: Vec3;
  /** Vertical field of view, 0 < fovDeg < 180. */
  fovDeg: number;
}

export type LightType = 'spot' | 'directional' | 'point' | 'ambient' | 'hemisphere';
export interface LightSpec {
  type: LightType;
  /** Colour temperature, 1000..25000 K. */
  kelvin: number;
  /** Added to the documented format: the locus of `kelvin`; default 'planckian'. */
  locus?: 'planckian' | 'daylight';
  intensity: number;
  /** Required for spot, point and directional lights. */
  position?: Vec3;
  target?: Vec3;
  /** Spot cone half-angle, 0 < angleDeg <= 90. */
  angleDeg?: number;
  /** 0..1 */
  penumbra?: number;
}

/** public/datasets/index.json */
export interface ObjectIndex {
  format: 'fadeatlas-index/1';
  objects: ObjectIndexEntry[];
  /** The site's resource budget over the defaults (src/dataset/budget.ts): a museum raises or lowers limits for its own site. */
  budget?: Record<string, number>;
}
export interface ObjectIndexEntry {
  id: string;
  /** Relative to the datasets folder, e.g. "kimono/object.json". */
  path: RelativePath;
  /** Plain text: set with textContent only. */
  title: string;
}

/** One finding of a validator: `path` names the field (`regions[2].rule.boxes[0].h[1]`). */
export interface Problem {
  path: string;
  message: string;
}

export type ObjectValidationResult =
  | { ok: true; manifest: ObjectManifest; warnings: Problem[] }
  | { ok: false; problems: Problem[] };

export type IndexValidationResult =
  | { ok: true; index: ObjectIndex; warnings: Problem[] }
  | { ok: false; problems: Problem[] };
