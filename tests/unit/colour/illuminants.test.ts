// Lights: Planck's law, CIE daylight, CCT → xy on both loci, the named CIE tables and the colour of
// a light as a linear-sRGB multiplier, checked against CIE-published chromaticities and tables.
import { describe, expect, it } from 'vitest';
import {
  cctToXy,
  daylightCoefficients,
  daylightLocusXy,
  daylightSpd,
  ILLUMINANT_A,
  ILLUMINANT_D65,
  ILLUMINANT_NAMES,
  ILLUMINANTS_D,
  lightColourLinearSrgb,
  namedIlluminantSpd,
  planckSpd,
  WHITE_D65_XYZ,
} from '../../../src/colour/index';

function expectClose(got: ArrayLike<number>, want: ArrayLike<number>, tol: number): void {
  for (let i = 0; i < want.length; i++) expect(Math.abs(got[i] - want[i]), `component ${i}: ${got[i]} vs ${want[i]}`).toBeLessThanOrEqual(tol);
}

describe('planckSpd', () => {
  it('is 100 at 560 nm and accepts a single wavelength', () => {
    expect(planckSpd(3000, 560)).toBeCloseTo(100, 12);
    expect(planckSpd(3000, [560])[0]).toBeCloseTo(100, 12);
  });

  it('reproduces CIE illuminant A, which is Planck at 2848 K with the old c2 = 1.435e-2 m·K', () => {
    // Same c2/T ratio → same curve: 2848 K × 1.4388/1.435 with c2 = 1.4388e-2.
    const kelvin = (2848 * 1.4388) / 1.435;
    const wl = ILLUMINANT_A.wavelengthsNm;
    const spd = planckSpd(kelvin, wl);
    wl.forEach((nm, i) => {
      const formula = 100 * (560 / nm) ** 5 * (Math.exp(1.435e7 / (2848 * 560)) - 1) / (Math.exp(1.435e7 / (2848 * nm)) - 1);
      expect(Math.abs(spd[i] / formula - 1)).toBeLessThan(1e-12);
      expect(Math.abs(spd[i] / ILLUMINANT_A.values[i] - 1)).toBeLessThan(2e-5); // table has 6 significant digits
    });
  });

  it('peaks where Wien’s displacement law says (λmax = c2 / (4.965114 T))', () => {
    const kelvin = 5000;
    const wl = Array.from({ length: 2001 }, (_, i) => 500 + i * 0.05);
    const spd = planckSpd(kelvin, wl);
    const peakNm = wl[spd.indexOf(Math.max(...spd))];
    expect(peakNm).toBeCloseTo(1.4388e-2 / 4.965114 / kelvin * 1e9, 1);
  });

  it('stays finite at temperatures where a naive exp would overflow, and rejects T ≤ 0', () => {
    for (const v of planckSpd(150, [360, 560, 830])) expect(Number.isFinite(v)).toBe(true);
    expect(planckSpd(1e6, [360])[0]).toBeGreaterThan(100);
    expect(() => planckSpd(0, [500])).toThrow(RangeError);
    expect(() => planckSpd(Number.NaN, [500])).toThrow(RangeError);
  });
});

describe('CIE daylight', () => {
  it('daylight-locus xy matches the CIE D50, D65 and D75 chromaticities at their nominal CCTs', () => {
    // CIE tabulates D65/D75 xy from the rounded SPDs, not from the locus formula, hence 2e-4 there.
    expectClose(daylightLocusXy(5003), [0.3457, 0.3585], 1e-4);
    expectClose(daylightLocusXy(6504), [0.31271, 0.32902], 2e-4);
    expectClose(cctToXy(6504, 'daylight'), [0.31271, 0.32902], 2e-4);
    expectClose(daylightLocusXy(7504), [0.29902, 0.31485], 2e-4);
  });

  it('rounds M1 and M2 to 3 decimals', () => {
    for (const k of [4000, 5003, 6504, 9000, 25000]) {
      for (const m of daylightCoefficients(k)) expect(Math.abs(m * 1000 - Math.round(m * 1000))).toBeLessThan(1e-9);
    }
  });

  it('daylightSpd(6504) reconstructs the D65 table (within 0.5 on its 100-at-560 scale)', () => {
    const spd = daylightSpd(6504, ILLUMINANT_D65.wavelengthsNm);
    expect(spd[ILLUMINANT_D65.wavelengthsNm.indexOf(560)]).toBeCloseTo(100, 10);
    let worst = 0;
    ILLUMINANT_D65.values.forEach((v, i) => (worst = Math.max(worst, Math.abs(spd[i] - v))));
    expect(worst).toBeLessThan(0.5);
  });

  it('daylightSpd(5003) and daylightSpd(7504) reproduce the D50 and D75 tables', () => {
    const wl = ILLUMINANTS_D.wavelengthsNm;
    const d50 = daylightSpd(5003, wl);
    const d75 = daylightSpd(7504, wl);
    ILLUMINANTS_D.values.D50.forEach((v, i) => expect(Math.abs(d50[i] - v)).toBeLessThan(0.02));
    ILLUMINANTS_D.values.D75.forEach((v, i) => expect(Math.abs(d75[i] - v)).toBeLessThan(0.002));
  });

  it('throws a RangeError outside 4000–25000 K', () => {
    expect(() => daylightSpd(3999, [500])).toThrow(/4000–25000 K/);
    expect(() => cctToXy(26000, 'daylight')).toThrow(RangeError);
    expect(() => daylightLocusXy(Number.NaN)).toThrow(RangeError);
  });
});

describe('cctToXy on the Planckian locus', () => {
  it('at 2856 K equals illuminant A’s xy within 1e-4', () => {
    expectClose(cctToXy(2856), [0.44757, 0.40745], 1e-4);
  });

  it('matches tabulated Planckian-locus chromaticities (Wyszecki & Stiles, c2 = 1.4388e-2)', () => {
    expectClose(cctToXy(2000, 'planckian'), [0.5267, 0.4133], 1e-4);
    expectClose(cctToXy(3000), [0.4369, 0.4041], 1e-4);
    expectClose(cctToXy(5000), [0.3451, 0.3516], 1e-4);
    expectClose(cctToXy(10000), [0.2807, 0.2883], 1e-4);
  });

  it('rejects an unknown locus', () => {
    expect(() => cctToXy(5000, 'tungsten' as never)).toThrow(/locus/);
  });
});

describe('namedIlluminantSpd', () => {
  it('returns the CIE tables by name', () => {
    expect(namedIlluminantSpd('D65')).toBe(ILLUMINANT_D65);
    expect(namedIlluminantSpd('A').values[ILLUMINANT_A.wavelengthsNm.indexOf(560)]).toBe(100);
    const e = namedIlluminantSpd('E');
    expect(e.values.every((v) => v === 100)).toBe(true);
    const led = namedIlluminantSpd('LED-B1');
    expect(led.wavelengthsNm[0]).toBe(380);
    expect(led.wavelengthsNm.length).toBe(led.values.length);
    expect(namedIlluminantSpd('FL2').values.length).toBe(81);
  });

  it('knows the full LED and FL series', () => {
    for (const n of ['LED-B1', 'LED-B5', 'LED-BH1', 'LED-RGB1', 'LED-V1', 'LED-V2', 'FL1', 'FL12', 'FL3.1', 'FL3.15', 'D50', 'D75']) {
      expect(ILLUMINANT_NAMES).toContain(n);
    }
    expect(ILLUMINANT_NAMES.filter((n) => n.startsWith('FL'))).toHaveLength(27);
    expect(ILLUMINANT_NAMES.filter((n) => n.startsWith('LED'))).toHaveLength(9);
  });

  it('matches names case-insensitively', () => {
    expect(namedIlluminantSpd('d65')).toBe(ILLUMINANT_D65);
    expect(namedIlluminantSpd('led-b1')).toBe(namedIlluminantSpd('LED-B1'));
    expect(namedIlluminantSpd('fl3.15').values[0]).toBe(300); // CIE FL3.15 at 380 nm
  });

  it('throws for an unknown name, listing the known ones', () => {
    expect(() => namedIlluminantSpd('F2')).toThrow(/unknown illuminant 'F2'.*FL2/);
  });
});

describe('lightColourLinearSrgb', () => {
  it('is neutral for D65 daylight (6504 K on the daylight locus)', () => {
    expectClose(lightColourLinearSrgb(6504, 'daylight'), [1, 1, 1], 0.01);
  });

  it('is reddish for a 2856 K Planckian light and bluish for 10000 K', () => {
    const [r, g, b] = lightColourLinearSrgb(2856);
    expect(r).toBe(1);
    expect(g).toBeLessThan(r);
    expect(b).toBeLessThan(g);
    const cool = lightColourLinearSrgb(10000);
    expect(cool[2]).toBe(1);
    expect(cool[0]).toBeLessThan(cool[1]);
  });

  it('has max channel 1, no negative channel, and warms monotonically as T falls', () => {
    let lastBlueOverRed = Infinity;
    for (let k = 25000; k >= 1000; k -= 250) {
      const rgb = lightColourLinearSrgb(k);
      expect(Math.max(...rgb)).toBe(1);
      for (const v of rgb) expect(v).toBeGreaterThanOrEqual(0);
      const ratio = rgb[2] / rgb[0];
      expect(ratio).toBeLessThanOrEqual(lastBlueOverRed);
      lastBlueOverRed = ratio;
    }
    expect(lightColourLinearSrgb(1500)[2]).toBe(0); // outside the sRGB gamut: blue clamped
  });

  it('agrees with an independent computation using the standard’s published XYZ → sRGB matrix', () => {
    const published = [[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.204, 1.057]];
    const toRgb = (xyz: number[]) => published.map((row) => row[0] * xyz[0] + row[1] * xyz[1] + row[2] * xyz[2]);
    for (const [kelvin, locus] of [[3500, 'planckian'], [6600, 'planckian'], [5000, 'daylight']] as const) {
      const [x, y] = cctToXy(kelvin, locus);
      const light = toRgb([x / y, 1, (1 - x - y) / y]);
      const d65 = toRgb([WHITE_D65_XYZ[0] / 100, 1, WHITE_D65_XYZ[2] / 100]);
      const rel = light.map((v, c) => v / d65[c]);
      const max = Math.max(...rel);
      expectClose(lightColourLinearSrgb(kelvin, locus), rel.map((v) => v / max), 1e-3);
    }
  });

  it('throws outside 1000–25000 K and below the daylight locus', () => {
    expect(() => lightColourLinearSrgb(999)).toThrow(/1000–25000 K/);
    expect(() => lightColourLinearSrgb(25001)).toThrow(RangeError);
    expect(() => lightColourLinearSrgb(3000, 'daylight')).toThrow(/4000–25000 K/);
  });
});
