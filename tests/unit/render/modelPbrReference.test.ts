// Issue 15 item 5: the CPU twin of the model's own glTF metallic-roughness path (shaders/modelPbr.glsl,
// brdfReference.modelPbrParams), against hand computations that do not go through evalBrdf's code.
import { describe, expect, it } from 'vitest';
import { ambientRadiance, evalBrdf, shadePixel, type Vec3 } from '../../../src/render/brdfReference';
import { modelPbrParams } from '../../../src/render/modelPbrReference';
import type { LightParams } from '../../../src/render/material/lightParams';

const N: Vec3 = [0, 0, 1], T: Vec3 = [1, 0, 0], B: Vec3 = [0, 1, 0];
const base: Vec3 = [0.8, 0.5, 0.2];

/** Isotropic GGX at h = n: D = 1 / (pi alpha^2). */
const dAtNormal = (alpha: number) => 1 / (Math.PI * alpha * alpha);
/** Smith G1 for isotropic GGX at polar angle theta: 1 / (1 + (-1 + sqrt(1 + alpha^2 tan^2)) / 2). */
const g1 = (alpha: number, theta: number) => 1 / (1 + (-1 + Math.sqrt(1 + alpha * alpha * Math.tan(theta) ** 2)) / 2);

describe('glTF metallic-roughness on the CPU reference', () => {
  it('metallic = 1: no diffuse, and at normal incidence the specular colour is the base colour', () => {
    const roughness = 0.5, alpha = roughness * roughness;
    const f = evalBrdf(modelPbrParams({ baseLinear: base, metallic: 1, roughness }), N, N, N, T, B);
    // F = F0 = base, G = 1, D = 1 / (pi alpha^2), / (4 cos cos) = 4: f = base / (4 pi alpha^2).
    for (let c = 0; c < 3; c++) expect(f[c]).toBeCloseTo(base[c] * dAtNormal(alpha) / 4, 9);
    // so the colour of the reflection is the base colour's: equal ratios
    expect(f[0] / f[2]).toBeCloseTo(base[0] / base[2], 9);
  });

  it('metallic = 0: diffuse = base / pi and a grey 0.04 specular', () => {
    const roughness = 0.8, alpha = roughness * roughness;
    const f = evalBrdf(modelPbrParams({ baseLinear: base, metallic: 0, roughness }), N, N, N, T, B);
    for (let c = 0; c < 3; c++) expect(f[c]).toBeCloseTo(base[c] / Math.PI + 0.04 * dAtNormal(alpha) / 4, 9);
  });

  it('Fresnel is per channel: at 60 degrees each channel goes from its own F0 towards 1', () => {
    const roughness = 0.4, alpha = roughness * roughness, th = Math.PI / 3;
    const wi: Vec3 = [Math.sin(th), 0, Math.cos(th)], wo: Vec3 = [-Math.sin(th), 0, Math.cos(th)];
    const f = evalBrdf(modelPbrParams({ baseLinear: base, metallic: 1, roughness }), wi, wo, N, T, B);
    const m5 = (1 - Math.cos(th)) ** 5; // h = n, i.h = cos 60 = 0.5
    const rest = (g1(alpha, th) ** 2 * dAtNormal(alpha)) / (4 * Math.cos(th) ** 2);
    for (let c = 0; c < 3; c++) expect(f[c]).toBeCloseTo((base[c] + (1 - base[c]) * m5) * rest, 9);
    // not the scalar-F0 form rho_s F(f0): the red/blue ratio is no longer the base's
    expect(f[0] / f[2]).toBeLessThan(base[0] / base[2] - 0.1);
  });

  it('half metallic mixes the diffuse down and F0 up, as glTF appendix B says', () => {
    const p = modelPbrParams({ baseLinear: base, metallic: 0.5, roughness: 1 });
    for (let c = 0; c < 3; c++) {
      expect(p.diffuseLinear[c]).toBeCloseTo(base[c] * 0.5, 12);
      expect(p.f0Rgb![c]).toBeCloseTo(0.04 * 0.5 + base[c] * 0.5, 12);
    }
    expect(p.alphaX).toBe(1);
  });

  it('an ambient light gives base x L for metallic 0 (rho_d L), and occlusion scales only the ambient', () => {
    const lights: LightParams[] = [{ type: 'ambient', kelvin: 5000, intensity: 0.4 } as LightParams];
    const L = ambientRadiance(lights).sky;
    const input = {
      positionWorld: [0, 0, 0], tangent: T, bitangent: B, normal: N, cameraPositionWorld: [0, 0, 5],
      params: modelPbrParams({ baseLinear: base, metallic: 0, roughness: 0.7 }),
      normalTangent: [0, 0, 1], rotationRad: 0,
    };
    const open = shadePixel(input, lights);
    const occluded = shadePixel({ ...input, occlusion: 0.25 }, lights);
    for (let c = 0; c < 3; c++) {
      expect(open[c]).toBeCloseTo(base[c] * L[c], 9);
      expect(occluded[c]).toBeCloseTo(0.25 * base[c] * L[c], 9);
    }
    // a metal reflects no hemisphere ambient in the twin (its specular ambient is the environment's)
    const metal = shadePixel({ ...input, params: modelPbrParams({ baseLinear: base, metallic: 1, roughness: 0.7 }) }, lights);
    expect(Math.max(...metal)).toBe(0);
  });
});
