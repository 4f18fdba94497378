// CIELAB, sRGB (matrix and transfer curve) and Bradford adaptation against values worked by hand
// from the standards' definitions and against published figures (IEC 61966-2-1, Lindbloom).
import { mulberry32 as rng } from '../../support/prng';
import { describe, expect, it } from 'vitest';
import {
  adaptBradford,
  bradfordMatrix,
  labToSrgb8,
  labToXyz,
  linearSrgbToXyz,
  linearToSrgb,
  srgb8ToLab,
  srgbToLinear,
  WHITE_A_XYZ,
  WHITE_D50_XYZ,
  WHITE_D65_XYZ,
  XYZ_TO_SRGB_MATRIX,
  xyToXyz,
  xyzToLab,
  xyzToLinearSrgb,
  xyzToXy,
} from '../../../src/colour/index';


function expectClose(got: ArrayLike<number>, want: ArrayLike<number>, tol: number): void {
  expect(got.length).toBe(want.length);
  for (let i = 0; i < want.length; i++) expect(Math.abs(got[i] - want[i]), `component ${i}: ${got[i]} vs ${want[i]}`).toBeLessThanOrEqual(tol);
}

describe('white points', () => {
  it('D65 is xy (0.3127, 0.3290) at Y = 100', () => {
    expectClose(WHITE_D65_XYZ, [(0.3127 / 0.329) * 100, 100, (0.3583 / 0.329) * 100], 1e-12);
    expectClose(xyzToXy(WHITE_D65_XYZ), [0.3127, 0.329], 1e-15);
    expectClose(xyToXyz([0.3457, 0.3585], 100), WHITE_D50_XYZ, 1e-12);
  });
});

describe('CIELAB', () => {
  const white = [95.047, 100, 108.883];

  it('matches closed-form values worked from the CIE 1976 definition', () => {
    // X = Xn/8, Y = Yn, Z = 8 Zn: f = 1/2, 1, 2 → L* = 100, a* = 500(1/2 − 1), b* = 200(1 − 2).
    expectClose(xyzToLab([white[0] / 8, 100, white[2] * 8], white), [100, -250, -200], 1e-12);
    // Y/Yn = 0.184187... is the L* = 50 grey: ((50 + 16)/116)^3.
    const y50 = ((66 / 116) ** 3) * 100;
    expectClose(xyzToLab([white[0] * y50 / 100, y50, white[2] * y50 / 100], white), [50, 0, 0], 1e-12);
    expect(y50).toBeCloseTo(18.4187, 4);
    // Below epsilon = 216/24389 the linear branch: L* = (24389/27)·Y/Yn.
    expect(xyzToLab([0.5 * 0.95047, 0.5, 0.5 * 1.08883], white)[0]).toBeCloseTo((24389 / 27) * 0.005, 12);
  });

  it('defaults to the D65 white', () => {
    expect(xyzToLab([20, 30, 40])).toEqual(xyzToLab([20, 30, 40], WHITE_D65_XYZ));
    expect(xyzToLab(WHITE_D65_XYZ)).toEqual([100, 0, 0]);
    expect(labToXyz([60, 10, -5])).toEqual(labToXyz([60, 10, -5], WHITE_D65_XYZ));
  });

  it('is continuous at epsilon (exact rational constants)', () => {
    const eps = 216 / 24389;
    const below = xyzToLab([white[0], eps * 100 * (1 - 1e-12), white[2]], white)[0];
    const above = xyzToLab([white[0], eps * 100 * (1 + 1e-12), white[2]], white)[0];
    expect(Math.abs(above - below)).toBeLessThan(1e-8);
  });

  it('round-trips XYZ → Lab → XYZ to 1e-9, through both branches', () => {
    const next = rng(1);
    for (let i = 0; i < 2000; i++) {
      const scale = i % 2 ? 100 : 1; // half the samples in the dark, linear branch
      const xyz = [next() * 0.95 * scale, next() * scale, next() * 1.08 * scale];
      expectClose(labToXyz(xyzToLab(xyz, WHITE_D65_XYZ), WHITE_D65_XYZ), xyz, 1e-9);
    }
  });

  it('sRGB red has the well-known Lab (53.24, 80.09, 67.20) within the white-point rounding', () => {
    // Lindbloom's figure uses white (95.047, 100, 108.883); ours is the xy (0.3127, 0.3290) white.
    expectClose(srgb8ToLab([255, 0, 0]), [53.2408, 80.0925, 67.2032], 0.05);
    expectClose(srgb8ToLab([255, 255, 255]), [100, 0, 0], 0.01);
  });

  it('srgb8 ↔ Lab round-trips every grey level and random 8-bit colours exactly', () => {
    for (let v = 0; v < 256; v++) expect(labToSrgb8(srgb8ToLab([v, v, v]))).toEqual([v, v, v]);
    const next = rng(5);
    for (let i = 0; i < 1000; i++) {
      const rgb = [Math.floor(next() * 256), Math.floor(next() * 256), Math.floor(next() * 256)];
      expect(labToSrgb8(srgb8ToLab(rgb))).toEqual(rgb);
    }
    expect(labToSrgb8([50, 200, 0])[2]).toBeGreaterThanOrEqual(0); // out of gamut is clipped, not wrapped
  });
});

describe('sRGB matrix', () => {
  it('uses the IEC 61966-2-1 primaries: RGB → XYZ columns are the 4-decimal matrix ×100', () => {
    expectClose(linearSrgbToXyz([1, 0, 0]), [41.24, 21.26, 1.93], 1e-12);
    expectClose(linearSrgbToXyz([0, 1, 0]), [35.76, 71.52, 11.92], 1e-12);
    expectClose(linearSrgbToXyz([0, 0, 1]), [18.05, 7.22, 95.05], 1e-12);
  });

  it('its computed inverse agrees with the standard’s published XYZ → RGB matrix to its 4 decimals', () => {
    const published = [3.2406, -1.5372, -0.4986, -0.9689, 1.8758, 0.0415, 0.0557, -0.204, 1.057];
    expectClose(XYZ_TO_SRGB_MATRIX, published, 1e-4);
  });

  it('maps the D65 white to (1, 1, 1) within the matrix rounding', () => {
    expectClose(xyzToLinearSrgb(WHITE_D65_XYZ), [1, 1, 1], 2e-4);
  });

  it('round-trips XYZ ↔ linear sRGB to 1e-9, out of gamut included', () => {
    const next = rng(2);
    for (let i = 0; i < 2000; i++) {
      const rgb = [next() * 1.4 - 0.2, next() * 1.4 - 0.2, next() * 1.4 - 0.2];
      expectClose(xyzToLinearSrgb(linearSrgbToXyz(rgb)), rgb, 1e-12);
      const xyz = [next() * 100, next() * 100, next() * 100];
      expectClose(linearSrgbToXyz(xyzToLinearSrgb(xyz)), xyz, 1e-9);
    }
  });

  it('round-trips Lab → XYZ → linear sRGB → XYZ → Lab to 1e-9', () => {
    const next = rng(3);
    for (let i = 0; i < 1000; i++) {
      const lab = [next() * 100, next() * 160 - 80, next() * 160 - 80];
      const back = xyzToLab(linearSrgbToXyz(xyzToLinearSrgb(labToXyz(lab, WHITE_D65_XYZ))), WHITE_D65_XYZ);
      expectClose(back, lab, 1e-9);
    }
  });
});

describe('sRGB transfer curve', () => {
  it('matches the IEC 61966-2-1 piecewise definition at hand-computed points', () => {
    expect(srgbToLinear(0)).toBe(0);
    expect(srgbToLinear(1)).toBeCloseTo(1, 15);
    expect(srgbToLinear(0.5)).toBeCloseTo(((0.5 + 0.055) / 1.055) ** 2.4, 15);
    expect(srgbToLinear(0.5)).toBeCloseTo(0.214041, 6);
    expect(srgbToLinear(0.04)).toBeCloseTo(0.04 / 12.92, 15);
    expect(linearToSrgb(0.002)).toBeCloseTo(0.002 * 12.92, 15);
    expect(linearToSrgb(0.18)).toBeCloseTo(1.055 * 0.18 ** (1 / 2.4) - 0.055, 15);
  });

  it('is unclipped and sign-symmetric', () => {
    expect(srgbToLinear(-0.5)).toBe(-srgbToLinear(0.5));
    expect(linearToSrgb(-0.2)).toBe(-linearToSrgb(0.2));
    expect(srgbToLinear(1.2)).toBeGreaterThan(1);
  });

  it('round-trips to 1e-12 across the range, through both branches', () => {
    for (let i = -200; i <= 1200; i++) {
      const v = i / 1000;
      expect(Math.abs(srgbToLinear(linearToSrgb(v)) - v)).toBeLessThan(1e-12);
      expect(Math.abs(linearToSrgb(srgbToLinear(v)) - v)).toBeLessThan(1e-12);
    }
  });
});

describe('Bradford adaptation', () => {
  it('maps the source white onto the destination white exactly', () => {
    expectClose(adaptBradford(WHITE_D65_XYZ, WHITE_D65_XYZ, WHITE_A_XYZ), WHITE_A_XYZ, 1e-10);
    expectClose(adaptBradford(WHITE_A_XYZ, WHITE_A_XYZ, WHITE_D50_XYZ), WHITE_D50_XYZ, 1e-10);
  });

  it('reproduces Lindbloom’s published D65 → D50 Bradford matrix', () => {
    const lindbloom = [
      1.0478112, 0.0228866, -0.050127,
      0.0295424, 0.9904844, -0.0170491,
      -0.0092345, 0.0150436, 0.7521316,
    ];
    const d65 = [95.047, 100, 108.883];
    const d50 = [96.422, 100, 82.521];
    expectClose(bradfordMatrix(d65, d50), lindbloom, 1e-7);
    // And adaptBradford applies the same matrix: sRGB red's XYZ, adapted.
    const xyz = [41.24, 21.26, 1.93];
    const want = [0, 1, 2].map((r) => lindbloom[r * 3] * xyz[0] + lindbloom[r * 3 + 1] * xyz[1] + lindbloom[r * 3 + 2] * xyz[2]);
    expectClose(adaptBradford(xyz, d65, d50), want, 1e-5);
  });

  it('is undone by adapting back', () => {
    const xyz = [30, 40, 50];
    expectClose(adaptBradford(adaptBradford(xyz, WHITE_D65_XYZ, WHITE_A_XYZ), WHITE_A_XYZ, WHITE_D65_XYZ), xyz, 1e-10);
  });
});
