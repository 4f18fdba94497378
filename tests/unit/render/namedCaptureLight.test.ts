// Issue 14: a capture light named by the CIE (the LED and FL series the lights accept) white-balances
// from its own SPD. Its white against the CIE's published chromaticities (CIE 015:2018 tables 10 and the LED table), a white
// captured under it balanced to neutral, and a swatch captured under it brought back to its D65 colour:
// through the region's spectra within 1 CIEDE2000, by Bradford alone as far as metamerism lets it.
import { describe, expect, it } from 'vitest';
import { deltaE2000, relightMatrix, renderRgbToXyz, spectralProductLinearSrgb, xyzToLab, xyzToXy, WHITE_D65_XYZ, type Vec3 } from '../../../src/colour';
import { captureWhiteXyz, whiteBalanceLinearSrgb } from '../../../src/render/material';
import { cottonReflectance, dyedReflectance, FIBRE_WAVELENGTHS_NM as wl } from '../../../tools/demo/fibreSpectra';

const apply = (m: number[], v: ArrayLike<number>): Vec3 => [0, 1, 2].map((r) => m[r * 3] * v[0] + m[r * 3 + 1] * v[1] + m[r * 3 + 2] * v[2]) as Vec3;

describe('capture lights by CIE name', () => {
  it.each([
    ['LED-B2', [0.4357, 0.4012]],
    ['LED-B4', [0.3422, 0.3502]],
    ['FL2', [0.3721, 0.3751]],
    ['FL11', [0.3805, 0.3769]],
  ] as const)('%s: the white is the CIE published xy within 5e-4', (name, xy) => {
    const w = xyzToXy(captureWhiteXyz({ name }));
    expect(Math.abs(w[0] - xy[0])).toBeLessThan(5e-4);
    expect(Math.abs(w[1] - xy[1])).toBeLessThan(5e-4);
    expect(captureWhiteXyz({ name })[1]).toBeCloseTo(100, 6);
  });

  it('a white captured under LED-B2 is balanced to neutral at the same luminance', () => {
    const white = spectralProductLinearSrgb(wl, new Float64Array(wl.length).fill(1), { name: 'LED-B2' });
    const balanced = apply(whiteBalanceLinearSrgb(captureWhiteXyz({ name: 'LED-B2' })), white);
    expect(Math.abs(white[0] - white[2])).toBeGreaterThan(0.2); // the cast is there to take out
    for (let c = 0; c < 3; c++) expect(balanced[c]).toBeCloseTo(1, 3);
  });

  it('a turquoise swatch captured under FL2 and LED-B2: back to its D65 colour through its spectra within 1 CIEDE2000', () => {
    const steps = [1, 0.6, 0.3, 0].map((f) => dyedReflectance(cottonReflectance, [{ id: 'turquoise', concentration: 5 * f }]));
    const rows: string[] = [];
    for (const name of ['FL2', 'LED-B2'] as const) {
      const N = relightMatrix(wl, steps, { spd: 'D65' }, { mapLight: { name } });
      const bradford = whiteBalanceLinearSrgb(captureWhiteXyz({ name }));
      for (const f of [1, 0.45, 0.15]) {
        const r = dyedReflectance(cottonReflectance, [{ id: 'turquoise', concentration: 5 * f }]);
        const captured = spectralProductLinearSrgb(wl, r, { name });
        const truth = xyzToLab(renderRgbToXyz(spectralProductLinearSrgb(wl, r, { spd: 'D65' })), WHITE_D65_XYZ);
        const viaSpectra = deltaE2000(xyzToLab(renderRgbToXyz(apply(Array.from(N), captured)), WHITE_D65_XYZ), truth);
        const viaBradford = deltaE2000(xyzToLab(renderRgbToXyz(apply(bradford, captured)), WHITE_D65_XYZ), truth);
        const asD65 = deltaE2000(xyzToLab(renderRgbToXyz(captured), WHITE_D65_XYZ), truth);
        rows.push(`${name} f=${f}: read as D65 ${asD65.toFixed(2)}, Bradford ${viaBradford.toFixed(2)}, spectra ${viaSpectra.toFixed(2)}`);
        expect(viaSpectra, rows.at(-1)).toBeLessThan(1);
        expect(asD65, rows.at(-1)).toBeGreaterThan(5);
      }
    }
    console.log(['turquoise swatch captured under a named light, CIEDE2000 from its D65 colour:', ...rows].join('\n'));
  });
});
