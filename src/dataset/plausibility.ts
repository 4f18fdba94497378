// Plausibility warnings (issue 15, item 6): findings that do not make an object invalid but most
// likely mean a mistake — a model in the wrong unit, texture coordinates outside the atlas, a
// hyperspectral detail of some other object, a GPU copy that visibly changes the colours. Pure:
// callers measure (the CLI from the files, the curator from what the browser loaded) and pass the
// figures in; each check returns a warning with its object.json field, or null.
import { deltaE2000, spectrumToXyz, xyzToLab, type Vec3, type Vec3Like } from '../colour';
import type { HyperCube } from '../spectral';
import type { Problem } from './types';

/** A garment (or any textile the app shows) is 0.2..3 m across: its bounding box's largest side. */
export const GARMENT_MIN_M = 0.2;
export const GARMENT_MAX_M = 3;

/**
 * Texture coordinates may sit this far outside 0..1 without counting: exporters write 1.0000001,
 * and Draco's quantisation moves 1 by up to half a step (12 bits: 1.000122, as a 0..1 quad came
 * back from a Draco GLB; 10 bits: 1.00049). A UV set for one atlas lies in 0..1: outside, the texel
 * is the atlas's edge (clamped) or another chart's (repeated), not the surface's own; a tiled set
 * goes out by whole tiles.
 */
export const UV_RANGE_EPSILON = 1e-3;

/**
 * CIEDE2000 between the hyperspectral detail's colour today (its mean reflectance under D65) and its
 * region's mean colour in the atlas (white-balanced to D65) above which the detail is flagged. A
 * detail of the object's own region differs by the capture (lighting, camera, where the patch lies:
 * the demo objects' details differ from their regions by 6.0, dress, and 5.9, kimono); a cube of
 * another object's fabric differs by tens (the kimono's cube in the dress: 20.5; an orange region
 * against an olive detail: 32).
 */
export const DETAIL_COLOUR_MAX_DE00 = 10;

/**
 * Mean CIEDE2000 between an atlas or map and its GPU copy above which the copy is flagged: about
 * the just-noticeable difference. UASTC costs the demo atlases 0.10-0.12 on average; a copy costing
 * 1.32 (p99 4.89) shows on screen.
 */
export const GPU_COPY_MAX_MEAN_DE00 = 1;

const sig = (x: number, digits = 3): string => (x === 0 ? '0' : +x.toPrecision(digits) + '');

/** Units a model is often exported in, metres per unit: the suggestion is one of these when one fits. */
const COMMON_UNITS: [number, string][] = [[0.001, 'mm'], [0.01, 'cm'], [0.0254, 'inches'], [0.1, 'dm'], [0.3048, 'feet'], [1, 'm']];

/**
 * `model.metresPerUnit` against the model's size: `extentUnits` is its bounding box's sides in file
 * units (node transforms applied). Warns when the largest side, in metres, is outside 0.2..3 m,
 * with the size found and the metresPerUnit that would make it plausible.
 */
export function modelSizeWarning(extentUnits: Vec3Like, metresPerUnit: number): Problem | null {
  const across = Math.max(extentUnits[0], extentUnits[1], extentUnits[2]);
  if (!(across > 0) || !Number.isFinite(across)) {
    return { path: 'model.gltf', message: `the model has no extent (its bounding box's largest side is ${across} file units): nothing to show` };
  }
  const metres = across * metresPerUnit;
  if (metres >= GARMENT_MIN_M && metres <= GARMENT_MAX_M) return null;
  const lo = GARMENT_MIN_M / across;
  const hi = GARMENT_MAX_M / across;
  const mid = Math.sqrt(lo * hi);
  const unit = COMMON_UNITS.filter(([m]) => m >= lo && m <= hi).sort((a, b) => Math.abs(Math.log(a[0] / mid)) - Math.abs(Math.log(b[0] / mid)))[0];
  const suggestion = unit ? `${unit[0]} (${unit[1]}: ${sig(across * unit[0])} m)` : `${sig(mid, 2)} (${sig(across * +mid.toPrecision(2))} m)`;
  return {
    path: 'model.metresPerUnit',
    message: `the model is ${sig(metres)} m across (${sig(across)} file units x metresPerUnit ${metresPerUnit}); ` +
      `a garment is ${GARMENT_MIN_M}-${GARMENT_MAX_M} m: metresPerUnit ${sig(lo)}..${sig(hi)} would make it so, e.g. ${suggestion}`,
  };
}

/** Counts the (u, v) pairs of `uvs` with u or v outside 0..1 (beyond UV_RANGE_EPSILON). */
export function uvsOutsideUnitSquare(uvs: ArrayLike<number>): { outside: number; total: number } {
  let outside = 0;
  const total = Math.floor(uvs.length / 2);
  for (let i = 0; i < total; i++) {
    const u = uvs[2 * i];
    const v = uvs[2 * i + 1];
    if (!(u >= -UV_RANGE_EPSILON && u <= 1 + UV_RANGE_EPSILON && v >= -UV_RANGE_EPSILON && v <= 1 + UV_RANGE_EPSILON)) outside++;
  }
  return { outside, total };
}

/** The atlas's UV set (TEXCOORD_0 of every textured primitive, merged) outside 0..1: count and share. */
export function uvRangeWarning(uvs: ArrayLike<number>): Problem | null {
  const { outside, total } = uvsOutsideUnitSquare(uvs);
  if (outside === 0) return null;
  const pct = (100 * outside) / total;
  return {
    path: 'model.gltf',
    message: `${outside} of ${total} texture coordinates (TEXCOORD_0, ${pct < 0.1 ? pct.toFixed(2) : pct.toFixed(1)} %) lie outside 0..1: ` +
      'the atlas holds one texel per point of the surface only inside it (a tiled UV set? `fadeatlas init` bakes an atlas on one that fits)',
  };
}

export interface DetailColourInput {
  /** `hyperspectral[i]` */
  index: number;
  detailId: string;
  regionId: string;
  /** The detail's colour today: CIELAB (D65) of its mean reflectance under D65. */
  detailLab: Vec3Like;
  /** The region's mean colour in the atlas, white-balanced to D65, CIELAB (D65). */
  regionLab: Vec3Like;
}

/**
 * The detail's colour today, as both the CLI and the curator compare it: CIELAB (D65) of the cube's
 * mean reflectance (every pixel, every band) under D65, CIE 1931 2°.
 */
export function cubeMeanLab(cube: HyperCube): Vec3 {
  const mean = new Float64Array(cube.bands);
  const n = cube.width * cube.height;
  for (let p = 0; p < n; p++) for (let b = 0; b < cube.bands; b++) mean[b] += cube.data[p * cube.bands + b];
  for (let b = 0; b < cube.bands; b++) mean[b] /= n;
  return xyzToLab(spectrumToXyz(cube.wavelengths, mean)); // both on Y = 100 (WHITE_D65_XYZ)
}

/** The hyperspectral detail's colour today against its region's colour in the atlas (CIEDE2000 of the means). */
export function detailColourWarning(d: DetailColourInput): Problem | null {
  const dE = deltaE2000(d.detailLab, d.regionLab);
  if (!(dE > DETAIL_COLOUR_MAX_DE00)) return null;
  const lab = (x: Vec3Like): string => `L* ${x[0].toFixed(0)}, a* ${x[1].toFixed(0)}, b* ${x[2].toFixed(0)}`;
  return {
    path: `hyperspectral[${d.index}]`,
    message: `the detail "${d.detailId}" today (${lab(d.detailLab)}) differs from its region "${d.regionId}" in the atlas (${lab(d.regionLab)}) ` +
      `by CIEDE2000 ${dE.toFixed(1)}, more than ${DETAIL_COLOUR_MAX_DE00}: is it a scan of this object's region?`,
  };
}

/** A GPU copy's cost (the bake's CIEDE2000 between the image and its transcoded copy) above GPU_COPY_MAX_MEAN_DE00. */
export function gpuCopyWarning(field: string, cost: { mean: number; p99: number }): Problem | null {
  if (!(cost.mean > GPU_COPY_MAX_MEAN_DE00)) return null;
  return {
    path: `${field}.gpu`,
    message: `the GPU copies cost CIEDE2000 mean ${cost.mean.toFixed(2)} (p99 ${cost.p99.toFixed(2)}) against the image, more than ${GPU_COPY_MAX_MEAN_DE00}: ` +
      'the app would show visibly different colours; bake at a higher --ktx2-level, or with --no-ktx2 to keep the image only',
  };
}

/** The checks' findings, nulls dropped. */
export function plausibilityWarnings(...found: (Problem | null)[]): Problem[] {
  return found.filter((w): w is Problem => w !== null);
}
