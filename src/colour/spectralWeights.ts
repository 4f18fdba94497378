// Colorimetric weight tables: for an illuminant S and observer (x̄, ȳ, z̄) on the 1 nm 360–780 nm
// grid, wx = k·S·x̄ (and wy, wz) with k = 100 / Σ S·ȳ, so X = Σ R·wx and a perfect reflector has
// Y = 100. Tables are cached per illuminant × observer; spectrumToXyz then only resamples R.
import { CMF_1931_2 } from './data/cmf1931';
import { CMF_1964_10 } from './data/cmf1964';
import type { CmfTable } from './data/spectralTables';
import { daylightSpd } from './daylightSpd';
import { canonicalIlluminantName, namedIlluminantSpd, type IlluminantName } from './namedIlluminantSpd';
import { planckSpd } from './planckSpd';
import { assertSampledSpectrum, resampleLinearHeld, SPECTRAL_GRID_LENGTH, SPECTRAL_GRID_NM } from './spectralGrid';
import type { CctLocus } from './cctToXy';
import type { Vec3 } from './vec3';

export type Observer = '1931_2' | '1964_10';

export interface SampledSpdLike {
  readonly wavelengthsNm: ArrayLike<number>;
  readonly values: ArrayLike<number>;
}

/**
 * A light: a CIE name ('D65', 'A', 'E', 'D50', 'FL2', 'LED-B3', …, also as { name }), a colour
 * temperature ({ kelvin, locus }, locus 'planckian' by default), or a sampled SPD in nm.
 */
export type IlluminantOption =
  | IlluminantName
  | { readonly name: IlluminantName }
  | { readonly kelvin: number; readonly locus?: CctLocus }
  | SampledSpdLike;

export interface ColorimetryOptions {
  /** Default 'D65'. */
  readonly illuminant?: IlluminantOption;
  /** Default '1931_2'. */
  readonly observer?: Observer;
}

export interface SpectralWeights {
  /** 360, 361, …, 780 nm. */
  readonly wavelengthsNm: Float64Array;
  readonly wx: Float64Array;
  readonly wy: Float64Array;
  readonly wz: Float64Array;
}

/** Internal cached form; `whiteXyz` is Σw, the XYZ of a perfect reflector under the light. */
export interface WeightTable extends SpectralWeights {
  readonly whiteXyz: Readonly<Vec3>;
}

const observerCmfOnGrid = new Map<Observer, { xbar: Float64Array; ybar: Float64Array; zbar: Float64Array }>();

function cmfOnGrid(observer: Observer) {
  let cached = observerCmfOnGrid.get(observer);
  if (!cached) {
    let table: CmfTable;
    if (observer === '1931_2') table = CMF_1931_2;
    else if (observer === '1964_10') table = CMF_1964_10;
    else throw new RangeError(`observer must be '1931_2' or '1964_10', got '${String(observer)}'`);
    const grid = SPECTRAL_GRID_NM;
    cached = {
      xbar: resampleLinearHeld(table.wavelengthsNm, table.xbar, grid, new Float64Array(SPECTRAL_GRID_LENGTH)),
      ybar: resampleLinearHeld(table.wavelengthsNm, table.ybar, grid, new Float64Array(SPECTRAL_GRID_LENGTH)),
      zbar: resampleLinearHeld(table.wavelengthsNm, table.zbar, grid, new Float64Array(SPECTRAL_GRID_LENGTH)),
    };
    observerCmfOnGrid.set(observer, cached);
  }
  return cached;
}

function buildTable(spdOnGrid: Float64Array, observer: Observer, what: string): WeightTable {
  const { xbar, ybar, zbar } = cmfOnGrid(observer);
  let sumY = 0;
  for (let i = 0; i < SPECTRAL_GRID_LENGTH; i++) sumY += spdOnGrid[i] * ybar[i];
  if (!(sumY > 0) || !Number.isFinite(sumY)) {
    throw new RangeError(`${what}: the illuminant has no positive luminance in 360–780 nm (Σ S·ȳ = ${sumY})`);
  }
  const k = 100 / sumY;
  const wx = new Float64Array(SPECTRAL_GRID_LENGTH);
  const wy = new Float64Array(SPECTRAL_GRID_LENGTH);
  const wz = new Float64Array(SPECTRAL_GRID_LENGTH);
  let X = 0, Y = 0, Z = 0;
  for (let i = 0; i < SPECTRAL_GRID_LENGTH; i++) {
    const s = spdOnGrid[i] * k;
    wx[i] = s * xbar[i];
    wy[i] = s * ybar[i];
    wz[i] = s * zbar[i];
    X += wx[i];
    Y += wy[i];
    Z += wz[i];
  }
  return { wavelengthsNm: SPECTRAL_GRID_NM, wx, wy, wz, whiteXyz: Object.freeze([X, Y, Z]) as Readonly<Vec3> };
}

// Tables for names and temperatures, keyed by string. Temperatures are unbounded in number, so the
// map is simply emptied when it grows past a few hundred entries (each table is ~10 KB).
const keyedTables = new Map<string, WeightTable>();
const MAX_KEYED_TABLES = 256;

// Tables for caller SPD objects, keyed by the object; a snapshot of its samples guards against the
// caller changing the arrays in place between calls.
interface SpdEntry {
  readonly wavelengthsNm: Float64Array;
  readonly values: Float64Array;
  readonly tables: Map<Observer, WeightTable>;
}
const spdTables = new WeakMap<object, SpdEntry>();

function sameSamples(entry: SpdEntry, spd: SampledSpdLike): boolean {
  const { wavelengthsNm, values } = spd;
  if (wavelengthsNm.length !== entry.wavelengthsNm.length || values.length !== entry.values.length) return false;
  for (let i = 0; i < values.length; i++) {
    if (wavelengthsNm[i] !== entry.wavelengthsNm[i] || values[i] !== entry.values[i]) return false;
  }
  return true;
}

function keyedTable(key: string, build: () => Float64Array, observer: Observer, what: string): WeightTable {
  const fullKey = `${observer}|${key}`;
  let table = keyedTables.get(fullKey);
  if (!table) {
    table = buildTable(build(), observer, what);
    if (keyedTables.size >= MAX_KEYED_TABLES) keyedTables.clear();
    keyedTables.set(fullKey, table);
  }
  return table;
}

/** The cached weight table for these options. Internal: its arrays are shared, do not modify them. */
export function weightTable(options: ColorimetryOptions = {}, what = 'spectralWeights'): WeightTable {
  const observer: Observer = options.observer ?? '1931_2';
  cmfOnGrid(observer); // validates the observer name before anything is cached under it
  const illuminant: IlluminantOption = options.illuminant ?? 'D65';

  if (typeof illuminant === 'string' || (typeof illuminant === 'object' && illuminant !== null && 'name' in illuminant)) {
    const given = typeof illuminant === 'string' ? illuminant : illuminant.name;
    const name = canonicalIlluminantName(given);
    if (!name) {
      namedIlluminantSpd(given); // throws with the list of names
      throw new RangeError(`${what}: unknown illuminant '${given}'`);
    }
    return keyedTable(`name:${name}`, () => {
      const spd = namedIlluminantSpd(name);
      return resampleLinearHeld(spd.wavelengthsNm, spd.values, SPECTRAL_GRID_NM, new Float64Array(SPECTRAL_GRID_LENGTH));
    }, observer, what);
  }
  if (typeof illuminant === 'object' && illuminant !== null && 'kelvin' in illuminant) {
    const { kelvin } = illuminant;
    const locus: CctLocus = illuminant.locus ?? 'planckian';
    if (locus !== 'planckian' && locus !== 'daylight') {
      throw new RangeError(`${what}: illuminant locus must be 'planckian' or 'daylight', got '${String(locus)}'`);
    }
    return keyedTable(`${locus}:${kelvin}`, () =>
      locus === 'daylight' ? daylightSpd(kelvin, SPECTRAL_GRID_NM) : planckSpd(kelvin, SPECTRAL_GRID_NM), observer, what);
  }
  if (typeof illuminant === 'object' && illuminant !== null && 'wavelengthsNm' in illuminant && 'values' in illuminant) {
    let entry = spdTables.get(illuminant);
    if (!entry || !sameSamples(entry, illuminant)) {
      assertSampledSpectrum(`${what} (illuminant SPD)`, illuminant.wavelengthsNm, illuminant.values);
      entry = {
        wavelengthsNm: Float64Array.from(illuminant.wavelengthsNm),
        values: Float64Array.from(illuminant.values),
        tables: new Map(),
      };
      spdTables.set(illuminant, entry);
    }
    let table = entry.tables.get(observer);
    if (!table) {
      const spd = resampleLinearHeld(entry.wavelengthsNm, entry.values, SPECTRAL_GRID_NM, new Float64Array(SPECTRAL_GRID_LENGTH));
      table = buildTable(spd, observer, what);
      entry.tables.set(observer, table);
    }
    return table;
  }
  throw new RangeError(`${what}: illuminant must be a CIE name, { name }, { kelvin, locus? } or { wavelengthsNm, values }`);
}

/**
 * Weight tables for (illuminant, observer) on the 1 nm 360–780 nm grid: XYZ of a reflectance R
 * sampled on that grid is [Σ R·wx, Σ R·wy, Σ R·wz]. Returns fresh copies the caller may keep.
 */
export function spectralWeights(options: ColorimetryOptions = {}): SpectralWeights {
  const t = weightTable(options, 'spectralWeights');
  return {
    wavelengthsNm: Float64Array.from(t.wavelengthsNm),
    wx: Float64Array.from(t.wx),
    wy: Float64Array.from(t.wy),
    wz: Float64Array.from(t.wz),
  };
}

/** XYZ (Y = 100) of the perfect reflecting diffuser under this light and observer: its white point. */
export function illuminantWhiteXyz(options: ColorimetryOptions = {}): Vec3 {
  const w = weightTable(options, 'illuminantWhiteXyz').whiteXyz;
  return [w[0], w[1], w[2]];
}
