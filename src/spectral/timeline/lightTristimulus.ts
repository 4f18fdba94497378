// Per-light colour tables of a model: the XYZ of every endmember under the light (reflectance is
// linear in abundance, so a pixel's XYZ is sum_j a_j XYZ_j), adapted to D65 for CIELAB and sRGB.
// Built once per light and cached on the model; changing the light later costs a table look-up.
import {
  bradfordMatrix,
  illuminantWhiteXyz,
  mat3MulVec3,
  spectrumToXyz,
  WHITE_D65_XYZ,
  type IlluminantOption,
  type Observer,
} from '../../colour';
import type { SpectralModel } from './spectralModel';

/**
 * 'bradford' (default): colours as seen adapted to the light (Bradford to D65), what a visitor's
 * eye does and what the D65 CIELAB colour transfer expects. 'none': the light's cast is kept
 * (XYZ under the light taken as if under D65).
 */
export type Adaptation = 'bradford' | 'none';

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
  if (adaptation !== 'bradford' && adaptation !== 'none') throw new Error(`adaptation must be 'bradford' or 'none', got ${JSON.stringify(adaptation)}`);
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
  const adapt = adaptation === 'bradford' ? bradfordMatrix(illuminantWhiteXyz(colorimetry), WHITE_D65_XYZ) : null;
  const xyz = new Float64Array(model.k * 3);
  model.endmembers.forEach((e, j) => {
    let v = spectrumToXyz(model.wavelengthsNm, e.values, colorimetry);
    if (adapt) v = mat3MulVec3(adapt, v);
    xyz.set(v, j * 3);
  });
  const table: LightTristimulus = { xyz, whiteXyz: [WHITE_D65_XYZ[0], WHITE_D65_XYZ[1], WHITE_D65_XYZ[2]] };
  if (key === null) bySpd!.set(`${adaptation}|${observer}`, table);
  else {
    if (model.lightCache.size >= 64) model.lightCache.clear();
    model.lightCache.set(key, table);
  }
  return table;
}
