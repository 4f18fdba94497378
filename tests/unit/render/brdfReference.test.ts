// Properties the paper's BRDF (eqs. 2-7) must have, checked on the CPU reference the shader is
// compared against: reciprocity, a normalised GGX distribution, Smith masking in [0, 1], Fresnel limits.
import { mulberry32 as rng } from '../../support/prng';
import { describe, expect, it } from 'vitest';
import {
  dGgxAnisotropic,
  evalBrdf,
  fSchlick,
  g1SmithAnisotropic,
  lambdaGgxAnisotropic,
  shadingFrame,
  toneMapPbrNeutral,
  type Vec3,
} from '../../../src/render/brdfReference';


function randomUpperHemisphere(r: () => number): Vec3 {
  const z = 0.02 + 0.98 * r();
  const phi = 2 * Math.PI * r();
  const s = Math.sqrt(1 - z * z);
  return [s * Math.cos(phi), s * Math.sin(phi), z];
}

const N: Vec3 = [0, 0, 1], T: Vec3 = [1, 0, 0], B: Vec3 = [0, 1, 0];

describe('Cook-Torrance + Lambert reference BRDF', () => {
  it('is reciprocal: f(i, o) = f(o, i) on random directions and parameters', () => {
    const r = rng(7);
    for (let k = 0; k < 2000; k++) {
      const params = {
        diffuseLinear: [r(), r(), r()] as Vec3,
        specularLinear: [r(), r(), r()] as Vec3,
        f0: r(),
        alphaX: 0.02 + r(),
        alphaY: 0.02 + r(),
      };
      const i = randomUpperHemisphere(r), o = randomUpperHemisphere(r);
      const a = evalBrdf(params, i, o, N, T, B);
      const b = evalBrdf(params, o, i, N, T, B);
      for (let c = 0; c < 3; c++) expect(Math.abs(a[c] - b[c])).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(a[c])));
    }
  });

  it('is Lambert rho_d / pi alone when the specular map is black', () => {
    const f = evalBrdf(
      { diffuseLinear: [0.5, 0.25, 1], specularLinear: [0, 0, 0], f0: 0.5, alphaX: 0.3, alphaY: 0.3 },
      [0.3, 0.1, 0.9487], [0, 0, 1], N, T, B,
    );
    expect(f[0]).toBeCloseTo(0.5 / Math.PI, 12);
    expect(f[1]).toBeCloseTo(0.25 / Math.PI, 12);
    expect(f[2]).toBeCloseTo(1 / Math.PI, 12);
  });

  // ∫ D(h) (n.h) dω_h over the hemisphere, midpoint rule in θ (dense) and φ.
  function projectedIntegral(ax: number, ay: number): number {
    const nTheta = 4000, nPhi = 720;
    const dTheta = Math.PI / 2 / nTheta, dPhi = (2 * Math.PI) / nPhi;
    const cosPhi = new Float64Array(nPhi), sinPhi = new Float64Array(nPhi);
    for (let j = 0; j < nPhi; j++) {
      cosPhi[j] = Math.cos((j + 0.5) * dPhi);
      sinPhi[j] = Math.sin((j + 0.5) * dPhi);
    }
    let sum = 0;
    for (let i = 0; i < nTheta; i++) {
      const theta = (i + 0.5) * dTheta;
      const st = Math.sin(theta), ct = Math.cos(theta);
      let ring = 0;
      for (let j = 0; j < nPhi; j++) ring += dGgxAnisotropic(st * cosPhi[j], st * sinPhi[j], ct, ax, ay);
      sum += ring * ct * st;
    }
    return sum * dTheta * dPhi;
  }

  for (const [ax, ay] of [[0.1, 0.1], [0.3, 0.3], [0.8, 0.8], [0.1, 0.5], [0.6, 0.2], [0.05, 0.9]] as const) {
    it(`GGX D(ax=${ax}, ay=${ay}) has projected area 1 (∫ D (n.h) dω = 1 within 1 %)`, () => {
      expect(Math.abs(projectedIntegral(ax, ay) - 1)).toBeLessThan(0.01);
    });
  }

  it('isotropic D and Lambda equal the textbook isotropic GGX forms (Walter et al. 2007)', () => {
    const r = rng(3);
    for (let k = 0; k < 200; k++) {
      const a = 0.05 + r() * 0.9;
      const h = randomUpperHemisphere(r);
      const c = h[2];
      const dIso = (a * a) / (Math.PI * Math.pow(c * c * (a * a - 1) + 1, 2));
      expect(dGgxAnisotropic(h[0], h[1], h[2], a, a) / dIso).toBeCloseTo(1, 10);
      const tan2 = (1 - c * c) / (c * c);
      const lambdaIso = (-1 + Math.sqrt(1 + a * a * tan2)) / 2;
      expect(lambdaGgxAnisotropic(h[0], h[1], h[2], a, a)).toBeCloseTo(lambdaIso, 10);
    }
  });

  it('anisotropic D stretches along t: a slope along t is more likely when ax > ay', () => {
    const s = Math.sin(0.3), c = Math.cos(0.3);
    expect(dGgxAnisotropic(s, 0, c, 0.5, 0.1)).toBeGreaterThan(dGgxAnisotropic(0, s, c, 0.5, 0.1) * 10);
  });

  it('Smith G1 stays within [0, 1], is 1 at normal incidence and falls towards grazing', () => {
    const r = rng(11);
    for (let k = 0; k < 5000; k++) {
      const w = randomUpperHemisphere(r);
      const g = g1SmithAnisotropic(w[0], w[1], w[2], 0.01 + r(), 0.01 + r());
      expect(g).toBeGreaterThanOrEqual(0);
      expect(g).toBeLessThanOrEqual(1);
    }
    expect(g1SmithAnisotropic(0, 0, 1, 0.7, 0.2)).toBe(1);
    expect(g1SmithAnisotropic(0.999, 0, Math.sqrt(1 - 0.999 ** 2), 0.5, 0.5)).toBeLessThan(0.3);
  });

  it('Schlick Fresnel: F0 at normal incidence, 1 at grazing, monotone between', () => {
    for (const f0 of [0.02, 0.04, 0.5, 0.9]) {
      expect(fSchlick(f0, 1)).toBeCloseTo(f0, 14);
      expect(fSchlick(f0, 0)).toBeCloseTo(1, 14);
      let prev = fSchlick(f0, 1);
      for (let c = 0.99; c >= 0; c -= 0.01) {
        const f = fSchlick(f0, c);
        expect(f).toBeGreaterThanOrEqual(prev - 1e-15);
        prev = f;
      }
    }
    // (1 - cos)^5 at cos = 0.5 is 1/32.
    expect(fSchlick(0.04, 0.5)).toBeCloseTo(0.04 + 0.96 / 32, 14);
  });

  it('stays finite at grazing view and light', () => {
    const params = { diffuseLinear: [0.5, 0.5, 0.5] as Vec3, specularLinear: [1, 1, 1] as Vec3, f0: 0.9, alphaX: 0.1, alphaY: 0.4 };
    const grazing: Vec3 = [Math.cos(1e-6), 0, Math.sin(1e-6)];
    for (const [i, o] of [[grazing, grazing], [grazing, [0, 0, 1] as Vec3], [[0, 1, 0] as Vec3, [1, 0, 0] as Vec3]]) {
      const f = evalBrdf(params, i, o, N, T, B);
      for (const v of f) expect(Number.isFinite(v)).toBe(true);
    }
  });

  it('shading frame: identity without perturbation, t turned by the rotation within the tangent plane', () => {
    const id = shadingFrame([2, 0, 0], [0, 3, 0], [0, 0, 1], [0, 0, 1], 0);
    expect(id.t[0]).toBeCloseTo(1, 12);
    expect(id.b[1]).toBeCloseTo(1, 12);
    expect(id.n[2]).toBeCloseTo(1, 12);
    const rot = shadingFrame([1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 1], Math.PI / 6);
    expect(rot.t[0]).toBeCloseTo(Math.cos(Math.PI / 6), 12);
    expect(rot.t[1]).toBeCloseTo(Math.sin(Math.PI / 6), 12);
    // A mirrored UV chart (B = -cross(N, T)) keeps its handedness.
    const mirrored = shadingFrame([1, 0, 0], [0, -1, 0], [0, 0, 1], [0.3, 0.2, 0.9], 0);
    const cross = [
      mirrored.n[1] * mirrored.t[2] - mirrored.n[2] * mirrored.t[1],
      mirrored.n[2] * mirrored.t[0] - mirrored.n[0] * mirrored.t[2],
      mirrored.n[0] * mirrored.t[1] - mirrored.n[1] * mirrored.t[0],
    ];
    expect(cross[0] * mirrored.b[0] + cross[1] * mirrored.b[1] + cross[2] * mirrored.b[2]).toBeCloseTo(-1, 10);
  });

  it('PBR Neutral leaves dark colours almost unchanged and maps bright ones below 1', () => {
    // Below the toe and knee the operator only subtracts the offset x - 6.25 x^2 of the darkest channel.
    const dark = toneMapPbrNeutral([0.2, 0.3, 0.05]);
    const off = 0.05 - 6.25 * 0.05 * 0.05;
    expect(toneMapPbrNeutral([0.2, 0.3, 0.1])[0]).toBeCloseTo(0.2 - 0.04, 12);
    expect(dark[0]).toBeCloseTo(0.2 - off, 12);
    const bright = toneMapPbrNeutral([10, 8, 6]);
    for (const v of bright) expect(v).toBeLessThan(1);
    expect(bright[0]).toBeGreaterThan(bright[2]);
  });
});
