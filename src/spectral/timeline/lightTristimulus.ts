// Per-light colour tables of a model: the XYZ of every endmember under the light (reflectance is
// linear in abundance, so a pixel's XYZ is sum_j a_j XYZ_j), adapted to D65, kept with the light's
// cast, or as the shader's albedo (the product divided per channel by the light's RGB, issue 14).
// Built once per light and cached on the model; changing the light later costs a table look-up.
import {
  bradfordMatrix,
  illuminantWhiteXyz,
  mat3MulVec3,
  renderRgbToXyz,
  spectrumToXyz,
  xyzToRenderRgb,
  WHITE_D65_XYZ,
  type IlluminantOption,
  type Observer,
} from '../../colour';
import type { BandTristimulus } from './ksDetail';
import type { SpectralModel } from './spectralModel';

export type { BandTristimulus } from './ksDetail';

/**
 * 'bradford' (default): colours as seen adapted to the light (Bradford to D65), what a visitor's
 * eye does and what the D65 CIELAB colour transfer expects. 'none': the light's cast is kept
 * (XYZ under the light taken as if under D65). 'albedo': what the renderer's shader takes so that its
 * output is the exact spectral product: the unadapted product under the light in linear sRGB, divided
 * per channel by the light's own RGB (the colour the shader multiplies by), expressed as XYZ against
 * D65. A perfect white gives D65's white under every light; under D65 it equals 'none'. Linear in the
 * reflectance, so the per-pixel sums hold. The viewing adaptation ('eye'/'camera') is applied after
 * shading, never here: adapting here and re-tinting in the shader took the cast out once and put it
 * back another way (2.4-6.0 CIEDE2000 at 3500 K).
 */
export type Adaptation = 'bradford' | 'none' | 'albedo';

export interface LightOptions {
  adaptation?: Adaptation;
  observer?: Observer;
}

export interface LightTristimulus {
  /** xyz[j * 3 + c]: endmember j's XYZ (Y = 100 for a perfect reflector), adapted. */
  xyz: Float64Array;
  /** The Lab white the adapted XYZ refer to (D65). */
  whiteXyz: readonly [number, number, number];
  /** Statistics of today's detail under this light, filled by detailColourStats on first use. */
  today?: unknown;
  /** Reflectance's XYZ -> the table's (adapted) XYZ: linear, as the per-band weights need. */
  convert: (xyz: [number, number, number]) => [number, number, number];
  /** Per-band weights (lightBandTristimulus, on first use). */
  bands?: BandTristimulus;
  colorimetry: { illuminant: IlluminantOption; observer: Observer };
}

function lightKey(light: IlluminantOption, adaptation: Adaptation, observer: Observer): string | null {
  const tail = `|${adaptation}|${observer}`;
  if (typeof light === 'string') return `name:${light.toUpperCase()}${tail}`;
  if ('name' in light) return `name:${String(light.name).toUpperCase()}${tail}`;
  if ('kelvin' in light) return `cct:${light.locus ?? 'planckian'}:${light.kelvin}${tail}`;
  return null;
}

export function lightTristimulus(model: SpectralModel, light: IlluminantOption = 'D65', options: LightOptions = {}): LightTristimulus {
  const adaptation = options.adaptation ?? 'bradford';
  const observer = options.observer ?? '1931_2';
  if (adaptation !== 'bradford' && adaptation !== 'none' && adaptation !== 'albedo') throw new Error(`adaptation must be 'bradford', 'none' or 'albedo', got ${JSON.stringify(adaptation)}`);
  const key = lightKey(light, adaptation, observer);
  let bySpd: Map<string, LightTristimulus> | undefined;
  if (key === null) {
    bySpd = model.lightCacheBySpd.get(light as object) as Map<string, LightTristimulus> | undefined;
    if (!bySpd) {
      bySpd = new Map();
      model.lightCacheBySpd.set(light as object, bySpd);
    }
    const hit = bySpd.get(`${adaptation}|${observer}`);
    if (hit) return hit;
  } else {
    const hit = model.lightCache.get(key) as LightTristimulus | undefined;
    if (hit) return hit;
  }

  const colorimetry = { illuminant: light, observer };
  const white = illuminantWhiteXyz(colorimetry);
  const adapt = adaptation === 'bradford' ? bradfordMatrix(white, WHITE_D65_XYZ) : null;
  // The light's RGB at Y = 1 (lightLinearSrgb's constant-luminance colour): the shader's multiplier.
  const lightRgb = adaptation === 'albedo' ? xyzToRenderRgb(white) : null;
  // A light outside the sRGB gamut (below about 1900 K blue goes negative) reaches the shader with
  // that channel clamped to 0 (lightLinearSrgb), so whatever the albedo holds there is multiplied by
  // 0: a channel under 1e-3 of the largest gets albedo 0 instead of a division that blows up.
  const dark = lightRgb ? 1e-3 * Math.max(lightRgb[0], lightRgb[1], lightRgb[2]) : 0;
  if (lightRgb && !(dark > 0)) throw new RangeError('lightTristimulus: the light has no red, green or blue at all (outside the sRGB gamut)');
  const per = (value: number, c: number): number => (lightRgb![c] > dark ? value / lightRgb![c] : 0);
  const convert = (raw: [number, number, number]): [number, number, number] => {
    let v = raw;
    if (adapt) v = mat3MulVec3(adapt, v);
    if (lightRgb) {
      const rgb = xyzToRenderRgb(v);
      v = renderRgbToXyz([per(rgb[0], 0), per(rgb[1], 1), per(rgb[2], 2)]);
    }
    return v;
  };
  const xyz = new Float64Array(model.k * 3);
  model.endmembers.forEach((e, j) => xyz.set(convert(spectrumToXyz(model.wavelengthsNm, e.values, colorimetry)), j * 3));
  const table: LightTristimulus = { xyz, whiteXyz: [WHITE_D65_XYZ[0], WHITE_D65_XYZ[1], WHITE_D65_XYZ[2]], convert, colorimetry };
  if (key === null) bySpd!.set(`${adaptation}|${observer}`, table);
  else {
    if (model.lightCache.size >= 64) model.lightCache.clear();
    model.lightCache.set(key, table);
  }
  return table;
}

/**
 * Each band's weight in the light's table XYZ: a spectrum r on the model's bands has XYZ
 * sum_b r[b] bandXyz[b * 3 + c], the same as lightTristimulus' endmember colours (the integration
 * interpolates linearly between bands and holds the end values, both linear in r). What the
 * Kubelka-Munk path needs, whose colours are not linear in the concentrations.
 */
export function lightBandTristimulus(model: SpectralModel, light: IlluminantOption = 'D65', options: LightOptions = {}): BandTristimulus {
  const table = lightTristimulus(model, light, options);
  if (table.bands) return table.bands;
  const bands = model.wavelengthsNm.length;
  const out = new Float64Array(bands * 3);
  const impulse = new Float64Array(bands);
  for (let b = 0; b < bands; b++) {
    impulse.fill(0);
    impulse[b] = 1;
    out.set(table.convert(spectrumToXyz(model.wavelengthsNm, impulse, table.colorimetry)), b * 3);
  }
  // Bands the light's weights do not see (the near infrared of a 400-1000 nm camera) are skipped.
  const seen = (b: number): boolean => out[b * 3] !== 0 || out[b * 3 + 1] !== 0 || out[b * 3 + 2] !== 0;
  let first = 0;
  while (first < bands && !seen(first)) first++;
  let end = bands;
  while (end > first && !seen(end - 1)) end--;
  table.bands = { xyz: out, first, end };
  return table.bands;
}
