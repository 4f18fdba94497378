// The fibre defaults outside the regions come from the object's unaged mockup of its commonest fibre.
import { describe, expect, it } from 'vitest';
import { fibreDefaultsFrom } from '../../../src/render/fibreDefaults';
import { srgbToLinear } from '../../../src/colour';
import type { MockupSpec } from '../../../src/dataset';

const flat = (rgba: number[], w = 4, h = 4) => ({ width: w, height: h, channels: 4, data: Uint8Array.from({ length: w * h * 4 }, (_, i) => rgba[i % 4]) });

function spec(id: string, fibre: string, ageingHours: number, specularSpace: 'srgb' | 'linear' = 'srgb'): MockupSpec {
  const map = (path: string, colourSpace: 'srgb' | 'linear') => ({ path, colourSpace });
  return {
    id, fibre, ageingHours, sizeMm: [50, 50],
    maps: { diffuse: map('d.png', 'srgb'), normal: map('n.png', 'linear'), specular: map('s.png', specularSpace), roughness: map('r.png', 'linear') },
  } as MockupSpec;
}

describe('fibreDefaultsFrom', () => {
  it('takes the unaged mockup of the commonest fibre, decoding sRGB specular and F0 from alpha', () => {
    const specs = [spec('silk-aged', 'silk', 259), spec('cotton', 'cotton', 0), spec('silk-new', 'silk', 0)];
    const images = [
      { diffuse: flat([0, 0, 0, 255]), normal: flat([128, 128, 255, 255]), specular: flat([10, 10, 10, 200]), roughness: flat([255, 255, 0, 255]) },
      { diffuse: flat([0, 0, 0, 255]), normal: flat([128, 128, 255, 255]), specular: flat([20, 20, 20, 100]), roughness: flat([200, 200, 0, 255]) },
      { diffuse: flat([0, 0, 0, 255]), normal: flat([128, 128, 255, 255]), specular: flat([128, 64, 32, 12]), roughness: flat([51, 102, 128, 255]) },
    ];
    const d = fibreDefaultsFrom(specs, images)!;
    expect(d.specularLinear[0]).toBeCloseTo(srgbToLinear(128 / 255), 9);
    expect(d.specularLinear[1]).toBeCloseTo(srgbToLinear(64 / 255), 9);
    expect(d.f0).toBeCloseTo(12 / 255, 9);
    // Warp and weft anisotropy average to an isotropic lobe of the mean alpha.
    expect(d.alphaX).toBeCloseTo((51 / 255 + 102 / 255) / 2, 9);
    expect(d.alphaY).toBe(d.alphaX);
    expect(d.rotationRad).toBe(0);
  });

  it('reads a linear specular as it is, and gives null without mockups', () => {
    const d = fibreDefaultsFrom([spec('a', 'silk', 0, 'linear')], [{ diffuse: flat([0, 0, 0, 255]), normal: flat([0, 0, 0, 255]), specular: flat([51, 51, 51, 10]), roughness: flat([0, 0, 0, 255]) }])!;
    expect(d.specularLinear[2]).toBeCloseTo(51 / 255, 9);
    expect(fibreDefaultsFrom([], [])).toBeNull();
  });
});
