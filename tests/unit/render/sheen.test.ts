// Issue 18: the sheen lobe's CPU twin against independent integrals: the Charlie distribution is
// normalised, the albedo table is its lobe's integral, and the albedo scaling keeps a white
// Lambertian base under a white sheen from reflecting more than it receives.
import { describe, expect, it } from 'vitest';
import {
  dCharlie, integrateSheenAlbedo, sheenAlbedo, sheenAlpha, sheenLobe, sheenScaling, vNeubelt,
  MIN_SHEEN_ROUGHNESS, SHEEN_ALBEDO_TABLE, SHEEN_E_MU, SHEEN_E_R,
} from '../../../src/render/sheenReference';
import { evalBrdf } from '../../../src/render/brdfReference';

/** Midpoint rule over the hemisphere in (cos theta, phi): integral of g(w) dw. */
function hemisphere(g: (x: number, y: number, z: number) => number, n = 200): number {
  let sum = 0;
  for (let i = 0; i < n; i++) {
    const z = (i + 0.5) / n, s = Math.sqrt(1 - z * z);
    for (let j = 0; j < 2 * n; j++) {
      const phi = ((j + 0.5) / (2 * n)) * 2 * Math.PI;
      sum += g(s * Math.cos(phi), s * Math.sin(phi), z);
    }
  }
  return sum * (1 / n) * (Math.PI / n);
}

describe('Charlie sheen (Estevez and Kulla 2017)', () => {
  it('D is a normalised distribution of microfacet normals: integral of D (n.h) over the hemisphere is 1', () => {
    for (const r of [0.3, 0.6, 1]) {
      const a = sheenAlpha(r);
      const total = hemisphere((_x, _y, z) => dCharlie(a, z) * z, 400);
      console.log(`sheen roughness ${r}: integral of D cos = ${total.toFixed(4)}`);
      // The 2^-7 floor on sin^2 adds a little mass around n at low alpha; 1 % at these roughnesses.
      expect(Math.abs(total - 1)).toBeLessThan(0.01);
    }
  });

  it('the albedo table is the lobe integral (re-run at another resolution) at every node', () => {
    let worst = 0;
    for (let i = 0; i < SHEEN_E_MU; i += 3) {
      for (let j = 0; j < SHEEN_E_R; j += 2) {
        const mu = i / (SHEEN_E_MU - 1), r = MIN_SHEEN_ROUGHNESS + ((1 - MIN_SHEEN_ROUGHNESS) * j) / (SHEEN_E_R - 1);
        const want = Math.min(1, integrateSheenAlbedo(mu, r, 160));
        const got = SHEEN_ALBEDO_TABLE[i * SHEEN_E_R + j];
        expect(sheenAlbedo(mu, r)).toBeCloseTo(got, 12);
        worst = Math.max(worst, Math.abs(got - want));
      }
    }
    console.log(`albedo table vs integral at n = 160: max |difference| ${worst.toExponential(2)}`);
    expect(worst).toBeLessThan(0.01);
  });

  it('the table E(mu) is the directional albedo of sheenLobe itself (an independent integral over light directions)', () => {
    for (const [mu, r] of [[0.5, 0.5], [0.8, 0.9], [0.3, 0.3]]) {
      const wo = [Math.sqrt(1 - mu * mu), 0, mu];
      const sheen = { colour: [1, 1, 1], roughness: r };
      const out = [0, 0, 0];
      const e = hemisphere((x, y, z) => sheenLobe(sheen, [x, y, z], wo, [0, 0, 1], out)[0] * z, 300);
      console.log(`mu ${mu}, roughness ${r}: integral ${e.toFixed(4)}, table ${sheenAlbedo(mu, r).toFixed(4)}`);
      expect(Math.abs(e - sheenAlbedo(mu, r))).toBeLessThan(0.02);
    }
  });

  it('energy: white Lambert under a white sheen reflects what it receives (within the table\'s interpolation), and without the scaling it would reflect more', () => {
    const params = (r: number) => ({ diffuseLinear: [1, 1, 1], specularLinear: [0, 0, 0], f0: 0, alphaX: 0.5, alphaY: 0.5, sheen: { colour: [1, 1, 1], roughness: r } });
    const n = [0, 0, 1], t = [1, 0, 0], b = [0, 1, 0];
    for (const r of [0.3, 0.6, 1]) {
      for (const mu of [0.2, 0.5, 0.9]) {
        const wo = [Math.sqrt(1 - mu * mu), 0, mu];
        const f = [0, 0, 0];
        const total = hemisphere((x, y, z) => evalBrdf(params(r), [x, y, z], wo, n, t, b, f as [number, number, number])[0] * z, 200);
        const unscaled = 1 + sheenAlbedo(mu, r);
        console.log(`roughness ${r}, mu ${mu}: albedo with scaling ${total.toFixed(3)}, without ${unscaled.toFixed(3)}`);
        // The base loses exactly the sheen's albedo towards the viewer, so the sum is 1 up to the
        // table's bilinear interpolation across roughness (1.1 % at roughness 0.3, between two nodes).
        expect(Math.abs(total - 1)).toBeLessThan(0.015);
        expect(unscaled).toBeGreaterThan(1);
      }
    }
  });

  it('the scaling is 1 without sheen and 1 - max3(c) E(NoV) with it (the viewer\'s direction only)', () => {
    expect(sheenScaling({ colour: [0, 0, 0], roughness: 0.5 }, 0.3)).toBe(1);
    const s = { colour: [0.2, 0.5, 0.1], roughness: 0.4 };
    expect(sheenScaling(s, 0.3)).toBeCloseTo(1 - 0.5 * sheenAlbedo(0.3, 0.4), 12);
  });

  it('the visibility is Neubelt and Pettineo 2013 (1 / 4(l + v - lv), at most 1): published forms at hand-computed points', () => {
    expect(vNeubelt(1, 1)).toBeCloseTo(0.25, 12);
    expect(vNeubelt(0.5, 0.5)).toBeCloseTo(1 / 3, 12);
    expect(vNeubelt(0.1, 0.05)).toBe(1); // 1 / (4 * 0.145) = 1.72, clamped as Filament and three.js clamp it
    expect(vNeubelt(0.3, 0.8)).toBeCloseTo(vNeubelt(0.8, 0.3), 12); // symmetric in the two directions
  });
});
