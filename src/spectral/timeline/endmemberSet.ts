// The endmembers of a spectral model on the cube's own bands: the substrate, the dyed fibre states
// (each holding one or several fugitive dyes) and any other material, plus optional endmembers
// found in the cube itself (VCA) for materials no mockup covers, e.g. printed emblems.
import type { HyperCube } from '../hyperCube';
import { resampleSpectrum } from '../resampleSpectrum';
import { vca } from '../vca';

export interface EndmemberInput {
  id: string;
  wavelengthsNm: ArrayLike<number>;
  values: ArrayLike<number>;
  /**
   * Fugitive dyes this fibre state holds. Default: [id] when id is one of the model's dyes, else []
   * (the substrate, or a material that does not fade such as a printed emblem).
   */
  dyes?: readonly string[];
}

export interface Endmember {
  id: string;
  /** Reflectance on the cube's bands. */
  values: Float64Array;
  dyes: readonly string[];
  /** Bit i set = holds dyeIds[i]. */
  dyeMask: number;
  source: 'given' | 'vca';
}

/** Angle (rad) between two spectra seen as vectors: 0 = same shape whatever the brightness. */
export function spectralAngle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let i = 0; i < a.length; i++) {
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  const c = ab / Math.sqrt(aa * bb);
  return Math.acos(Math.min(1, Math.max(-1, c)));
}

export function prepareEndmembers(
  cube: HyperCube,
  inputs: readonly EndmemberInput[],
  dyeIds: readonly string[],
  substrateId: string,
): Endmember[] {
  if (inputs.length === 0) throw new Error('the spectral model needs endmembers (at least the substrate and one dyed fibre)');
  const seen = new Set<string>();
  const out = inputs.map((input): Endmember => {
    if (seen.has(input.id)) throw new Error(`two endmembers are called ${JSON.stringify(input.id)}`);
    seen.add(input.id);
    let values: Float64Array;
    try {
      values = resampleSpectrum(input.wavelengthsNm, input.values, cube.wavelengths);
    } catch (error) {
      const Kind = error instanceof RangeError ? RangeError : Error;
      throw new Kind(`endmember ${JSON.stringify(input.id)}: ${(error as Error).message}`, { cause: error });
    }
    const dyes = input.dyes ?? (dyeIds.includes(input.id) ? [input.id] : []);
    let dyeMask = 0;
    for (const dye of dyes) {
      const i = dyeIds.indexOf(dye);
      if (i < 0) throw new Error(`endmember ${JSON.stringify(input.id)} holds dye ${JSON.stringify(dye)}, which is not among the model's dyes (${dyeIds.join(', ')})`);
      dyeMask |= 1 << i;
    }
    if (input.id === substrateId && dyeMask !== 0) throw new Error(`the substrate ${JSON.stringify(substrateId)} cannot hold a fugitive dye`);
    return { id: input.id, values, dyes: [...dyes], dyeMask, source: 'given' };
  });
  if (!seen.has(substrateId)) throw new Error(`no endmember is the substrate ${JSON.stringify(substrateId)}`);
  dyeIds.forEach((dye, i) => {
    if (!out.some((e) => e.dyeMask & (1 << i))) throw new Error(`no endmember holds the dye ${JSON.stringify(dye)}`);
  });
  return out;
}

/**
 * `count` endmembers of the cube not explained by the given ones: VCA finds given + count vertices
 * of the data simplex, and the ones spectrally farthest (largest angle) from every endmember already
 * chosen are kept, greedily.
 */
export function findExtraEndmembers(cube: HyperCube, known: readonly Endmember[], count: number, seed = 1): Endmember[] {
  if (!Number.isInteger(count) || count < 0) throw new Error(`extraEndmembers must be a whole number >= 0, got ${count}`);
  if (count === 0) return [];
  const { endmembers: found } = vca(cube, known.length + count, { seed });
  const chosen: Float64Array[] = known.map((e) => e.values);
  const extra: Endmember[] = [];
  const candidates = found.slice();
  for (let n = 0; n < count && candidates.length > 0; n++) {
    let best = 0;
    let bestAngle = -1;
    candidates.forEach((c, i) => {
      const angle = Math.min(...chosen.map((e) => spectralAngle(c, e)));
      if (angle > bestAngle) {
        bestAngle = angle;
        best = i;
      }
    });
    const [values] = candidates.splice(best, 1);
    chosen.push(values);
    extra.push({ id: `vca-${n + 1}`, values, dyes: [], dyeMask: 0, source: 'vca' });
  }
  return extra;
}
