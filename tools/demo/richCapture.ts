// The rich world's cloth as a camera records it, fast enough for a 4096 x 4096 atlas: the world's
// reflectance is not linear in anything the app estimates, but it is linear in the fibre states'
// areas (they mix by area within a pixel) and, per state, a function of one number, the effective
// dose u = rate multiplier x dose (every dye and product term of richWorld.dyeLeft scales with
// it), at a given age. So each state's colour under the camera is tabulated once over u (on a
// square-root grid, where the stretched exponentials are smooth) and a texel is the area-weighted
// sum of its states' colours at its own u, times the shading the capture bakes in. The tests
// recompute sampled texels from RichWorld.clothReflectance directly (tests/unit/demo/physics.test.ts).
import { CaptureColour } from './captureColour';
import type { RichWorld } from './richWorld';
import type { IlluminantOption } from '../../src/colour';

const NODES = 512;

export interface RichCaptureOptions {
  readonly illuminant: IlluminantOption;
  /** Camera white-balance error, linear gains after adaptation. */
  readonly gain?: readonly [number, number, number];
  /** false: the capture light's cast stays in the pixels (the photogrammetry atlas). */
  readonly balanceToD65?: boolean;
  /** The cloth's age in calendar years (its substrate yellowing). */
  readonly ageYears: number;
  /** The largest effective dose (lx h) the render asks for; beyond it the colour is computed exactly. */
  readonly maxEffectiveDoseLuxHours: number;
}

export class RichCapture {
  /** Per fibre state: linear RGB at each node, [r0, g0, b0, r1, ...]. */
  private readonly tables: Float64Array[];
  private readonly sqrtMax: number;
  private readonly exact: CaptureColour[] = [];
  private readonly areas: Float64Array;

  constructor(readonly world: RichWorld, readonly options: RichCaptureOptions) {
    const nE = world.garment.endmembers.length;
    this.areas = new Float64Array(nE);
    this.sqrtMax = Math.sqrt(Math.max(1, options.maxEffectiveDoseLuxHours));
    this.tables = Array.from({ length: nE }, (_, j) => {
      const oneState = Float64Array.from({ length: nE }, (_, i) => (i === j ? 1 : 0));
      const spectra = Array.from({ length: NODES }, (_, n) => {
        const u = (this.sqrtMax * n / (NODES - 1)) ** 2;
        return world.clothReflectance(oneState, u, 1, options.ageYears);
      });
      return this.camera(spectra).endmemberLinear;
    });
  }

  private camera(spectra: Float64Array[]): CaptureColour {
    const o = this.options;
    return new CaptureColour(this.world.wavelengthsNm, spectra, o.illuminant, o.gain ?? [1, 1, 1], o.balanceToD65 ?? true);
  }

  /** Linear RGB of cloth with these as-made areas at a dose (lx h) and rate multiplier, times shading, into out[0..2]. */
  mixLinear(areas: ArrayLike<number>, doseLuxHours: number, rateMultiplier: number, shading: number, out: Float64Array): void {
    const u = Math.max(0, doseLuxHours * rateMultiplier);
    const x = (Math.sqrt(u) / this.sqrtMax) * (NODES - 1);
    if (x > NODES - 1) {
      // Past the table: the exact colour (rare; slow).
      for (let j = 0; j < areas.length; j++) this.areas[j] = areas[j];
      const rgb = this.camera([this.world.clothReflectance(this.areas, u, 1, this.options.ageYears)]).endmemberLinear;
      for (let c = 0; c < 3; c++) out[c] = rgb[c] * shading;
      return;
    }
    const i = Math.min(NODES - 2, Math.floor(x));
    const f = x - i;
    let r = 0;
    let g = 0;
    let b = 0;
    for (let j = 0; j < areas.length; j++) {
      const a = areas[j];
      if (a === 0) continue;
      const t = this.tables[j];
      const k = i * 3;
      r += a * (t[k] + f * (t[k + 3] - t[k]));
      g += a * (t[k + 1] + f * (t[k + 4] - t[k + 1]));
      b += a * (t[k + 2] + f * (t[k + 5] - t[k + 2]));
    }
    out[0] = r * shading;
    out[1] = g * shading;
    out[2] = b * shading;
  }
}

/** Linear RGB of one spectrum (on the world's wavelengths) under a camera. */
export function spectrumLinear(world: RichWorld, spectrum: Float64Array, illuminant: IlluminantOption, gain: readonly [number, number, number] = [1, 1, 1], balanceToD65 = true): [number, number, number] {
  const e = new CaptureColour(world.wavelengthsNm, [spectrum], illuminant, gain, balanceToD65).endmemberLinear;
  return [e[0], e[1], e[2]];
}
