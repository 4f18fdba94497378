// Colour of a linear spectral mix as the capture records it: each endmember's reflectance is
// integrated ONCE under the capture light with the CIE 1931 2° observer and taken to linear sRGB,
// either Bradford-adapted from that light's white to D65 (a camera white-balanced to D65: the
// reference photos) or as recorded, with the light's cast (the photogrammetry atlas, whose capture
// illuminant object.json states so the app can balance it out); a texel's colour is then linear in
// its abundances, exactly as the unmixing and remixing assume.
import { adaptBradford, illuminantWhiteXyz, linearToSrgb, spectrumToXyz, xyzToLinearSrgb } from '../../src/colour';
import type { IlluminantOption } from '../../src/colour';

export class CaptureColour {
  /** Linear sRGB of each endmember, [r0, g0, b0, r1, ...]. */
  readonly endmemberLinear: Float64Array;

  constructor(
    wavelengthsNm: readonly number[],
    spectra: readonly Float64Array[],
    readonly illuminant: IlluminantOption,
    /** Camera white-balance error, linear gains applied after adaptation (1, 1, 1 = balanced). */
    readonly gain: readonly [number, number, number] = [1, 1, 1],
    /** false: no white balance, the capture light's cast stays in the pixels. */
    readonly balanceToD65 = true,
  ) {
    const white = illuminantWhiteXyz({ illuminant });
    const d65 = illuminantWhiteXyz({ illuminant: 'D65' });
    this.endmemberLinear = new Float64Array(spectra.length * 3);
    spectra.forEach((r, j) => {
      const xyz = spectrumToXyz(wavelengthsNm, r, { illuminant });
      const rgb = xyzToLinearSrgb(balanceToD65 ? adaptBradford(xyz, white, d65) : xyz);
      for (let c = 0; c < 3; c++) this.endmemberLinear[j * 3 + c] = rgb[c] * gain[c];
    });
  }

  /** Linear sRGB of the mix times a shading factor, into out[0..2]. */
  mixLinear(abundance: Float64Array, shading: number, out: Float64Array): void {
    let r = 0;
    let g = 0;
    let b = 0;
    const e = this.endmemberLinear;
    for (let j = 0; j < abundance.length; j++) {
      const a = abundance[j];
      r += a * e[j * 3];
      g += a * e[j * 3 + 1];
      b += a * e[j * 3 + 2];
    }
    out[0] = r * shading;
    out[1] = g * shading;
    out[2] = b * shading;
  }
}

/** Linear value -> 8-bit sRGB code, clipped. */
export function linearToSrgb8(v: number): number {
  if (!(v > 0)) return 0;
  if (v >= 1) return 255;
  return Math.round(255 * linearToSrgb(v));
}
