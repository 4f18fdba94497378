// Reflectance → XYZ: white points of the CIE illuminants from their spectra (CIE 015 figures), the
// perfect reflector, and a plain independent re-summation of the method for random spectra.
import { mulberry32 as rng } from '../../support/prng';
import { describe, expect, it } from 'vitest';
import {
  CMF_1931_2,
  CMF_1964_10,
  ILLUMINANT_A,
  ILLUMINANT_D65,
  illuminantWhiteXyz,
  namedIlluminantSpd,
  planckSpd,
  spectralWeights,
  spectrumToXyz,
  xyzToXy,
  type IlluminantOption,
} from '../../../src/colour/index';


// Plain restatement of the documented method, sharing no code with the module.
function lerpHeld(xs: ArrayLike<number>, ys: ArrayLike<number>, x: number): number {
  if (x <= xs[0]) return ys[0];
  if (x >= xs[xs.length - 1]) return ys[ys.length - 1];
  for (let i = 0; i < xs.length - 1; i++) {
    if (x >= xs[i] && x <= xs[i + 1]) return ys[i] + ((ys[i + 1] - ys[i]) * (x - xs[i])) / (xs[i + 1] - xs[i]);
  }
  throw new Error('unreachable');
}
function directXyz(
  wl: ArrayLike<number>,
  refl: ArrayLike<number>,
  spd: (nm: number) => number,
  cmf: { wavelengthsNm: readonly number[]; xbar: readonly number[]; ybar: readonly number[]; zbar: readonly number[] },
): number[] {
  let X = 0, Y = 0, Z = 0, norm = 0;
  for (let nm = 360; nm <= 780; nm++) {
    const i = cmf.wavelengthsNm.indexOf(nm);
    const s = spd(nm);
    const r = lerpHeld(wl, refl, nm);
    X += r * s * cmf.xbar[i];
    Y += r * s * cmf.ybar[i];
    Z += r * s * cmf.zbar[i];
    norm += s * cmf.ybar[i];
  }
  const k = 100 / norm;
  return [k * X, k * Y, k * Z];
}

function expectClose(got: ArrayLike<number>, want: ArrayLike<number>, tol: number): void {
  for (let i = 0; i < want.length; i++) expect(Math.abs(got[i] - want[i]), `component ${i}: ${got[i]} vs ${want[i]}`).toBeLessThanOrEqual(tol);
}

const ONE = { wl: [360, 780], r: [1, 1] };

describe('spectrumToXyz: white points', () => {
  it('gives CIE D65 xy (0.31271, 0.32902) from the 5 nm table', () => {
    const xyz = spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'D65' });
    expectClose(xyzToXy(xyz), [0.31271, 0.32902], 1e-4);
    expectClose(xyz, [95.047, 100, 108.883], 0.01); // the usual tabulated D65 white
  });

  it('accepts illuminant names in any case', () => {
    expect(spectrumToXyz([400, 700], [0.2, 0.6], { illuminant: 'fl2' as never })).toEqual(spectrumToXyz([400, 700], [0.2, 0.6], { illuminant: 'FL2' }));
  });

  it('defaults to D65 and the 1931 2° observer', () => {
    expect(spectrumToXyz(ONE.wl, ONE.r)).toEqual(spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'D65', observer: '1931_2' }));
  });

  it('gives CIE A xy (0.44757, 0.40745)', () => {
    expectClose(xyzToXy(spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'A' })), [0.44757, 0.40745], 1e-4);
  });

  it('gives the CIE 10° white points of D65 (0.31382, 0.33100) and A (0.45117, 0.40594)', () => {
    expectClose(xyzToXy(spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'D65', observer: '1964_10' })), [0.31382, 0.331], 2e-4);
    expectClose(xyzToXy(spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'A', observer: '1964_10' })), [0.45117, 0.40594], 2e-4);
  });

  it('gives the CIE-tabulated xy of fluorescent and LED illuminants (CIE 015:2018 Tables)', () => {
    // FL2 (0.3721, 0.3751), FL11 (0.3805, 0.3769), LED-B3 (0.3756, 0.3723): tabulated to 4 decimals.
    for (const [name, xy] of [['FL2', [0.3721, 0.3751]], ['FL11', [0.3805, 0.3769]], ['LED-B3', [0.3756, 0.3723]]] as const) {
      expectClose(xyzToXy(spectrumToXyz(ONE.wl, ONE.r, { illuminant: name })), xy, 3e-4);
    }
  });

  const options: IlluminantOption[] = [
    'D65', 'A', 'E', 'D50', 'FL2', 'FL3.15', 'LED-B1', 'LED-V2', { name: 'A' },
    { kelvin: 2856 }, { kelvin: 3500, locus: 'planckian' }, { kelvin: 6600, locus: 'daylight' },
    { wavelengthsNm: [400, 550, 700], values: [3, 50, 20] },
  ];
  it.each(options.map((o) => [JSON.stringify(o), o] as const))('a perfect reflector has Y = 100 and XYZ = the white point under %s', (_label, illuminant) => {
    for (const observer of ['1931_2', '1964_10'] as const) {
      const xyz = spectrumToXyz([380, 700], [1, 1], { illuminant, observer });
      expect(xyz[1]).toBeCloseTo(100, 10);
      expectClose(xyz, illuminantWhiteXyz({ illuminant, observer }), 1e-10);
      const w = spectralWeights({ illuminant, observer });
      const sum = (a: Float64Array) => a.reduce((s, v) => s + v, 0);
      expectClose(xyz, [sum(w.wx), sum(w.wy), sum(w.wz)], 1e-10);
    }
  });

  it('equal-energy E is close to X = Y = Z (the CMFs have equal areas over 360–830 nm)', () => {
    const xyz = spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'E' });
    expectClose(xyz, [100, 100, 100], 0.05);
  });
});

describe('spectrumToXyz: agrees with a plain re-summation', () => {
  it.each([
    ['D65, 1931', 'D65' as const, CMF_1931_2],
    ['A, 1964', 'A' as const, CMF_1964_10],
  ])('random reflectance under %s', (_label, name, cmf) => {
    const next = rng(name.length * 17);
    for (let trial = 0; trial < 5; trial++) {
      // Irregular, partial wavelength coverage so interpolation and end-holding both matter.
      const wl: number[] = [];
      for (let nm = 385 + trial * 3; nm < 740; nm += 3 + Math.floor(next() * 15)) wl.push(nm + next());
      const refl = wl.map(() => next());
      const table = name === 'D65' ? ILLUMINANT_D65 : ILLUMINANT_A;
      const want = directXyz(wl, refl, (nm) => lerpHeld(table.wavelengthsNm, table.values, nm), cmf);
      const observer = cmf === CMF_1931_2 ? '1931_2' : '1964_10';
      expectClose(spectrumToXyz(wl, refl, { illuminant: name, observer }), want, 1e-9);
    }
  });

  it('random reflectance under a Planckian 3000 K light and under a sampled LED SPD', () => {
    const next = rng(99);
    const wl = Array.from({ length: 31 }, (_, i) => 400 + 10 * i);
    const refl = wl.map(() => next());
    // Planck written out independently: λ^-5 / (exp(c2/λT) − 1), any constant factor cancels in k.
    const planck = (nm: number) => (nm * 1e-9) ** -5 / Math.expm1(1.4388e-2 / (nm * 1e-9 * 3000));
    expectClose(spectrumToXyz(wl, refl, { illuminant: { kelvin: 3000 } }), directXyz(wl, refl, planck, CMF_1931_2), 1e-9);
    const led = namedIlluminantSpd('LED-B4');
    const spd = { wavelengthsNm: [...led.wavelengthsNm], values: [...led.values] };
    const want = directXyz(wl, refl, (nm) => lerpHeld(spd.wavelengthsNm, spd.values, nm), CMF_1931_2);
    expectClose(spectrumToXyz(wl, refl, { illuminant: spd }), want, 1e-9);
    expectClose(spectrumToXyz(wl, refl, { illuminant: 'LED-B4' }), want, 1e-9);
  });
});

describe('spectrumToXyz: method details', () => {
  it('holds the reflectance at its end values outside its samples', () => {
    const short = spectrumToXyz([450, 650], [0.2, 0.8]);
    const extended = spectrumToXyz([360, 450, 650, 780], [0.2, 0.2, 0.8, 0.8]);
    expectClose(short, extended, 1e-12);
  });

  it('treats a single sample as a flat spectrum', () => {
    expectClose(spectrumToXyz([550], [0.5]), spectrumToXyz(ONE.wl, [0.5, 0.5]), 1e-12);
  });

  it('is linear in the reflectance (what remixing abundances relies on)', () => {
    const wl = [400, 500, 600, 700];
    const a = [0.1, 0.5, 0.2, 0.9], b = [0.7, 0.1, 0.6, 0.3];
    const mix = a.map((v, i) => 0.3 * v + 0.7 * b[i]);
    const xa = spectrumToXyz(wl, a, { illuminant: 'FL11' }), xb = spectrumToXyz(wl, b, { illuminant: 'FL11' });
    expectClose(spectrumToXyz(wl, mix, { illuminant: 'FL11' }), xa.map((v, i) => 0.3 * v + 0.7 * xb[i]), 1e-10);
  });

  it('spectralWeights lets callers integrate grid-sampled spectra themselves, and returns copies', () => {
    const w = spectralWeights({ illuminant: 'A' });
    expect(w.wavelengthsNm.length).toBe(421);
    expect(w.wavelengthsNm[0]).toBe(360);
    expect(w.wavelengthsNm[420]).toBe(780);
    const refl = Array.from(w.wavelengthsNm, (nm) => 0.5 + 0.4 * Math.sin(nm / 40));
    let X = 0, Y = 0, Z = 0;
    for (let i = 0; i < 421; i++) { X += refl[i] * w.wx[i]; Y += refl[i] * w.wy[i]; Z += refl[i] * w.wz[i]; }
    expectClose([X, Y, Z], spectrumToXyz(w.wavelengthsNm, refl, { illuminant: 'A' }), 1e-10);
    w.wx.fill(0);
    expect(spectralWeights({ illuminant: 'A' }).wx[200]).toBeGreaterThan(0);
  });

  it('notices a caller SPD changed in place (the weight cache is checked against the samples)', () => {
    const spd = { wavelengthsNm: [380, 780], values: [100, 100] };
    const before = spectrumToXyz(ONE.wl, ONE.r, { illuminant: spd });
    spd.values[1] = 300; // now red-rich
    const after = spectrumToXyz(ONE.wl, ONE.r, { illuminant: spd });
    expect(xyzToXy(after)[0]).toBeGreaterThan(xyzToXy(before)[0] + 0.01);
  });

  it('uses planckSpd and the daylight formula for { kelvin } lights', () => {
    const viaSpd = spectrumToXyz(ONE.wl, ONE.r, {
      illuminant: { wavelengthsNm: Array.from({ length: 421 }, (_, i) => 360 + i), values: Array.from(planckSpd(4200, Array.from({ length: 421 }, (_, i) => 360 + i))) },
    });
    expectClose(spectrumToXyz(ONE.wl, ONE.r, { illuminant: { kelvin: 4200, locus: 'planckian' } }), viaSpd, 1e-10);
    // Daylight at 6504 K is D65 reconstructed: white within 2e-4 in xy of the tabulated D65.
    const d = xyzToXy(spectrumToXyz(ONE.wl, ONE.r, { illuminant: { kelvin: 6504, locus: 'daylight' } }));
    expectClose(d, xyzToXy(spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'D65' })), 2e-4);
  });

  it('rejects malformed input with RangeErrors that say why', () => {
    expect(() => spectrumToXyz([400, 500], [1])).toThrow(/2 wavelengths but 1 values/);
    expect(() => spectrumToXyz([500, 400], [1, 1])).toThrow(/ascending/);
    expect(() => spectrumToXyz([], [])).toThrow(RangeError);
    expect(() => spectrumToXyz([400, 500], [1, NaN])).toThrow(/finite/);
    expect(() => spectrumToXyz(ONE.wl, ONE.r, { illuminant: 'D66' as never })).toThrow(/unknown illuminant 'D66'/);
    expect(() => spectrumToXyz(ONE.wl, ONE.r, { observer: '1931_10' as never })).toThrow(/observer/);
    expect(() => spectrumToXyz(ONE.wl, ONE.r, { illuminant: { kelvin: 3000, locus: 'daylight' } })).toThrow(/4000–25000 K/);
    expect(() => spectrumToXyz(ONE.wl, ONE.r, { illuminant: { wavelengthsNm: [400, 700], values: [0, 0] } })).toThrow(/no positive luminance/);
  });
});
