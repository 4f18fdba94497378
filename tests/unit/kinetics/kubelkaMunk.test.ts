// Kubelka-Munk in the pure modules: the single-constant transforms against hand values, the
// Saunderson correction, unit K/S spectra from mockups, and concentration unmixing with a shade
// term, checked in a two-constant, finite-thickness, Saunderson-surfaced world (kmWorld.ts) that
// is richer than the single-constant model the unmixer assumes.
import { describe, expect, it } from 'vitest';
import {
  KsUnmixer,
  SAUNDERSON_TEXTILE,
  fibreReflectance,
  internalReflectance,
  ksFromReflectance,
  ksSpectrum,
  measuredReflectance,
  reflectanceFromKs,
  unitKsFromMockups,
  unmixKs,
} from '../../../src/spectral';
import { mulberry32 } from '../../support/prng';
import { DYE_K, RICH_WORLD, SIMPLE_WORLD, WAVELENGTHS_NM, worldReflectance, type WorldOptions } from './kmWorld';

describe('single-constant Kubelka-Munk', () => {
  it('K/S = (1 - R)^2 / 2R at hand-computed points, and back', () => {
    expect(ksFromReflectance(0.5)).toBeCloseTo(0.25, 12);
    expect(ksFromReflectance(0.2)).toBeCloseTo(1.6, 12);
    expect(ksFromReflectance(1)).toBe(0);
    // R = 1 + K/S - sqrt(K/S^2 + 2 K/S): K/S = 4 gives 5 - sqrt(24).
    expect(reflectanceFromKs(4)).toBeCloseTo(5 - Math.sqrt(24), 12);
    for (const r of [1e-3, 0.01, 0.05, 0.3, 0.77, 0.999]) expect(reflectanceFromKs(ksFromReflectance(r))).toBeCloseTo(r, 12);
    expect(reflectanceFromKs(-1)).toBe(1);
  });

  it('Saunderson: the identity with k1 = k2 = 0, a hand value, and a round trip', () => {
    const none = { k1: 0, k2: 0, specularExcluded: false };
    expect(measuredReflectance(0.4, none)).toBeCloseTo(0.4, 14);
    // k1 = 0.04, k2 = 0.6, specular included: 0.04 + 0.96 * 0.4 * 0.5 / (1 - 0.3) = 0.3142857...
    expect(measuredReflectance(0.5, { k1: 0.04, k2: 0.6, specularExcluded: false })).toBeCloseTo(0.04 + 0.192 / 0.7, 12);
    expect(measuredReflectance(0.5, SAUNDERSON_TEXTILE)).toBeCloseTo(0.192 / 0.7, 12);
    for (const r of [0.02, 0.3, 0.9]) expect(internalReflectance(measuredReflectance(r, SAUNDERSON_TEXTILE), SAUNDERSON_TEXTILE)).toBeCloseTo(r, 12);
  });
});

/** Unit K/S spectra from the world's mockups: each dye alone at 1 and at 0.4, the substrate. */
function mockupUnitKs(world: WorldOptions, saunderson = world.surface ? SAUNDERSON_TEXTILE : undefined): { unitKs: Float64Array[]; substrate: Float64Array } {
  const substrate = worldReflectance([0, 0, 0], world);
  const mockups = [];
  for (let i = 0; i < 3; i++) {
    for (const amount of [1, 0.4]) {
      const c = [0, 0, 0];
      c[i] = amount;
      mockups.push({ reflectance: worldReflectance(c, world), concentrations: c });
    }
  }
  return { unitKs: unitKsFromMockups({ substrate, mockups, saunderson }), substrate };
}

function randomConcentrations(random: () => number): number[] {
  return [0, 1, 2].map(() => (random() < 0.2 ? 0 : 0.05 + 1.15 * random()));
}

describe('unit K/S spectra and concentration unmixing', () => {
  it('in the model\'s own world (opaque, single constant) concentrations come back exactly', () => {
    // In SIMPLE_WORLD dyes still add scattering, so use a variant with none: the model itself.
    const substrate = worldReflectance([0, 0, 0], SIMPLE_WORLD);
    const substrateKs = ksSpectrum(substrate);
    const unitKs = DYE_K.map((k) => Float64Array.from(k, (v, b) => v / (1 + 0.2 * (700 - WAVELENGTHS_NM[b]) / 300)));
    const unmixer = new KsUnmixer({ unitKs, substrate });
    const random = mulberry32(3);
    const out = new Float64Array(3);
    for (let trial = 0; trial < 50; trial++) {
      const c = randomConcentrations(random);
      const shade = 0.5 + 0.5 * random();
      const pixel = fibreReflectance(substrateKs, unitKs, c, { shade });
      const s = unmixer.solve(pixel, 0, out);
      expect(s).toBeCloseTo(shade, 6);
      c.forEach((v, i) => expect(out[i]).toBeCloseTo(v, 6));
    }
  });

  it('unit K/S from recipes: a two-dye mockup and the single-dye ones give the same spectra', () => {
    const substrate = Float64Array.from(WAVELENGTHS_NM, () => 0.8);
    const substrateKs = ksSpectrum(substrate);
    const truth = DYE_K.slice(0, 2);
    const mix = (c: number[]): Float64Array => fibreReflectance(substrateKs, truth, c);
    const unit = unitKsFromMockups({
      substrate,
      mockups: [
        { reflectance: mix([1, 0]), concentrations: [1, 0] },
        { reflectance: mix([0.5, 0.8]), concentrations: [0.5, 0.8] },
      ],
    });
    for (let b = 0; b < WAVELENGTHS_NM.length; b++) {
      expect(unit[0][b]).toBeCloseTo(truth[0][b], 9);
      expect(unit[1][b]).toBeCloseTo(truth[1][b], 9);
    }
    expect(() => unitKsFromMockups({ substrate, mockups: [{ reflectance: mix([1, 1]), concentrations: [1, 1] }, { reflectance: mix([2, 2]), concentrations: [2, 2] }] }))
      .toThrow(/linearly dependent/);
    expect(() => unitKsFromMockups({ substrate, mockups: [{ reflectance: mix([1, 0]), concentrations: [1, -1] }, { reflectance: mix([0, 1]), concentrations: [0, 1] }] }))
      .toThrow(/mockups\[0\]\.concentrations\[1\] \(-1\)/);
  });

  // The world's dyes add scattering (S grows 4-6 % per unit of dye) and its layer is not opaque,
  // neither of which a single constant can express: concentrations then come out low by up to
  // about 7 % at the highest amounts, hence a tolerance of 0.01 + 10 % of the amount.
  it('a two-constant, finite-thickness, Saunderson world: three dyes recovered within 0.01 + 10 %', () => {
    const { unitKs, substrate } = mockupUnitKs(RICH_WORLD);
    const unmixer = new KsUnmixer({ unitKs, substrate, saunderson: SAUNDERSON_TEXTILE });
    const random = mulberry32(11);
    const out = new Float64Array(3);
    let worst = 0;
    let sum = 0;
    let count = 0;
    for (let trial = 0; trial < 200; trial++) {
      const c = randomConcentrations(random);
      unmixer.solve(worldReflectance(c, RICH_WORLD), 0, out);
      for (let i = 0; i < 3; i++) {
        const e = Math.abs(out[i] - c[i]);
        worst = Math.max(worst, e / (0.01 + 0.1 * c[i]));
        sum += e;
        count++;
      }
    }
    console.log(`KM rich world: concentration error mean ${(sum / count).toFixed(4)}, worst ${worst.toFixed(2)} of the tolerance`);
    expect(worst).toBeLessThan(1);
    expect(sum / count).toBeLessThan(0.02);
  });

  it('shading invariance: 10 % (and 40 %) less light gives the same concentrations; without the shade term it does not', () => {
    const { unitKs, substrate } = mockupUnitKs(RICH_WORLD);
    const withShade = new KsUnmixer({ unitKs, substrate, saunderson: SAUNDERSON_TEXTILE });
    const noShade = new KsUnmixer({ unitKs, substrate, saunderson: SAUNDERSON_TEXTILE, shade: false });
    const random = mulberry32(5);
    const lit = new Float64Array(3);
    const dark = new Float64Array(3);
    const darkNoShade = new Float64Array(3);
    const litNoShade = new Float64Array(3);
    let worstShade = 0;
    let worstNoShade = 0;
    for (let trial = 0; trial < 100; trial++) {
      const c = randomConcentrations(random);
      const pixel = worldReflectance(c, RICH_WORLD);
      for (const factor of [0.9, 0.6]) {
        const shaded = pixel.map((v) => v * factor);
        withShade.solve(pixel, 0, lit);
        const s = withShade.solve(shaded, 0, dark);
        noShade.solve(pixel, 0, litNoShade);
        noShade.solve(shaded, 0, darkNoShade);
        for (let i = 0; i < 3; i++) {
          worstShade = Math.max(worstShade, Math.abs(dark[i] - lit[i]));
          if (factor === 0.9) worstNoShade = Math.max(worstNoShade, Math.abs(darkNoShade[i] - litNoShade[i]));
        }
        expect(s / withShade.solve(pixel, 0, lit)).toBeCloseTo(factor, 5);
      }
    }
    console.log(`KM shading: largest concentration change with the shade term ${worstShade.toExponential(2)}, without ${worstNoShade.toFixed(3)} (10 % less light)`);
    expect(worstShade).toBeLessThan(1e-5);
    expect(worstNoShade).toBeGreaterThan(0.05);
  });

  it('the one-pass shade search (closed form) finds what a pass per step finds, in one pass where no band clips', () => {
    // Without a Saunderson correction each step of the shade search comes from seven sums over the
    // bands taken once; checked against the step-by-step band passes on the richer world (two-constant,
    // finite, surfaced: the unmixer's model is an approximation of it), deep folds, band weights, warm
    // starts, bright pixels whose bands clip at some shades, and six dyes (two groups of four).
    const random = mulberry32(21);
    const { unitKs: three, substrate } = mockupUnitKs(RICH_WORLD, undefined);
    const gaussian = (l: number, c: number, w: number): number => Math.exp(-0.5 * ((l - c) / w) ** 2);
    const six = [...three, ...[450, 560, 640].map((c, i) => Float64Array.from(WAVELENGTHS_NM, (l) => (0.6 + 0.2 * i) * gaussian(l, c, 30)))];
    const weights = Float64Array.from(WAVELENGTHS_NM, (_, b) => 0.3 + 0.7 * random());
    for (const [name, unitKs] of [['3 dyes', three], ['6 dyes', six]] as const) {
      for (const warmStart of [false, true]) {
        const options = { unitKs, substrate, bandWeights: weights, warmStart, substrateBrightness: Infinity };
        const closed = new KsUnmixer(options);
        const passes = new KsUnmixer({ ...options, closedForm: false });
        const a = new Float64Array(unitKs.length);
        const b = new Float64Array(unitKs.length);
        let worstC = 0, worstShade = 0, clipped = 0;
        const n = 400;
        for (let p = 0; p < n; p++) {
          const c = unitKs.map(() => (random() < 0.3 ? 0 : 0.8 * random()));
          const pixel = worldReflectance(c.slice(0, 3), RICH_WORLD);
          // Extra dyes as K/S over the world's pixel; a fifth of the pixels brightened, the rest shaded
          // down to a deep fold: from a warm start (the last pixel's shade) a bright pixel after a dark
          // one starts where its bands pass 1, so those steps take band passes.
          const ks = Float64Array.from(pixel, (r, band) => ksFromReflectance(r) + c.slice(3).reduce((sum, ci, j) => sum + ci * unitKs[3 + j][band], 0));
          const factor = p % 5 === 0 ? 1.5 : 0.1 + 0.9 * random();
          const observed = Float64Array.from(ks, (v) => reflectanceFromKs(v) * factor + 0.002 * (random() - 0.5));
          const before = closed.passes;
          const sa = closed.solve(observed, 0, a);
          if (closed.passes - before > 1) clipped++;
          const sb = passes.solve(observed, 0, b);
          worstShade = Math.max(worstShade, Math.abs(sa - sb) / sb);
          for (let i = 0; i < a.length; i++) worstC = Math.max(worstC, Math.abs(a[i] - b[i]));
        }
        console.log(`KM closed form, ${name}, ${warmStart ? 'warm' : 'lit'} start: largest concentration difference ${worstC.toExponential(2)}, shade ${worstShade.toExponential(2)}; band passes per pixel ${(closed.passes / n).toFixed(2)} against ${(passes.passes / n).toFixed(2)} (${clipped} pixels took band passes where bands clipped)`);
        // Both stop where a step moves log t by under 1e-7: the same optimum to about that.
        expect(worstC).toBeLessThan(1e-5);
        expect(worstShade).toBeLessThan(1e-5);
        // One pass per pixel, plus the steps of the pixels whose bands clip on the way.
        expect(closed.passes / n).toBeLessThan(1.6);
        expect(passes.passes / n).toBeGreaterThan(2.5);
      }
    }
  });

  it('unmixKs over a cube agrees with per-pixel solves and runs at a useful speed', () => {
    const { unitKs, substrate } = mockupUnitKs(RICH_WORLD);
    const random = mulberry32(8);
    const pixels = 4000;
    const bands = WAVELENGTHS_NM.length;
    const cube = new Float32Array(pixels * bands);
    const truth: number[][] = [];
    for (let p = 0; p < pixels; p++) {
      const c = randomConcentrations(random);
      truth.push(c);
      const shade = 0.6 + 0.4 * random();
      cube.set(worldReflectance(c, RICH_WORLD).map((v) => v * shade), p * bands);
    }
    const options = { unitKs, substrate, saunderson: SAUNDERSON_TEXTILE };
    unmixKs(cube, { ...options, pixelEnd: 200 });
    const t0 = performance.now();
    const result = unmixKs(cube, options);
    const ms = performance.now() - t0;
    console.log(`unmixKs: ${pixels} px x ${bands} bands x 3 dyes with shade in ${ms.toFixed(1)} ms (${(pixels / ms / 1000).toFixed(2)} M px/s)`);
    const part = unmixKs(cube, { ...options, pixelStart: 100, pixelEnd: 110 });
    for (let i = 0; i < 30; i++) expect(part.concentrations[i]).toBe(result.concentrations[300 + i]);
    let worst = 0;
    for (let p = 0; p < pixels; p++) {
      for (let i = 0; i < 3; i++) worst = Math.max(worst, Math.abs(result.concentrations[p * 3 + i] - truth[p][i]) / (0.01 + 0.1 * truth[p][i]));
    }
    expect(worst).toBeLessThan(1);
  });
});
