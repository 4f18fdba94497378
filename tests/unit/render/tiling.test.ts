import { describe, expect, it } from 'vitest';
import { uvRepeatForPhysicalSize } from '../../../src/render/material/tiling';

// A w x h plane in the XY plane (two triangles), UVs 0..1 over it.
function plane(w: number, h: number) {
  const positions = new Float32Array([0, 0, 0, w, 0, 0, w, h, 0, 0, h, 0]);
  const uvs = new Float32Array([0, 0, 1, 0, 1, 1, 0, 1]);
  const indices = new Uint16Array([0, 1, 2, 0, 2, 3]);
  return { positions, uvs, indices };
}

describe('uvRepeatForPhysicalSize', () => {
  it('tiles a 50 x 50 mm swatch 40 x 20 times over a 2 m x 1 m plane', () => {
    const p = plane(2, 1);
    const [ru, rv] = uvRepeatForPhysicalSize(p.positions, p.uvs, p.indices, 1, [50, 50]);
    expect(ru).toBeCloseTo(2000 / 50, 9);
    expect(rv).toBeCloseTo(1000 / 50, 9);
  });

  it('honours metresPerUnit (a model in millimetres) and a non-square swatch', () => {
    const p = plane(300, 600); // 0.3 m x 0.6 m in mm units
    const [ru, rv] = uvRepeatForPhysicalSize(p.positions, p.uvs, p.indices, 0.001, [30, 20]);
    expect(ru).toBeCloseTo(300 / 30, 6);
    expect(rv).toBeCloseTo(600 / 20, 6);
  });

  it('is independent of the plane orientation and of a UV chart occupying part of the atlas', () => {
    // 1 m x 1 m square tilted 30 deg about x, mapped to the UV quarter [0.5, 1] x [0, 0.5].
    const c = Math.cos(Math.PI / 6), s = Math.sin(Math.PI / 6);
    const positions = new Float64Array([0, 0, 0, 1, 0, 0, 1, c, s, 0, c, s]);
    const uvs = new Float64Array([0.5, 0, 1, 0, 1, 0.5, 0.5, 0.5]);
    // Non-indexed: the two triangles spelled out.
    const tri = [0, 1, 2, 0, 2, 3];
    const pos = new Float64Array(tri.flatMap((i) => [positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]]));
    const uv = new Float64Array(tri.flatMap((i) => [uvs[i * 2], uvs[i * 2 + 1]]));
    const [ru, rv] = uvRepeatForPhysicalSize(pos, uv, null, 1, [100, 100]);
    // 1 UV unit spans 2 m here, so a 0.1 m swatch repeats 20 times per UV unit.
    expect(ru).toBeCloseTo(20, 9);
    expect(rv).toBeCloseTo(20, 9);
  });

  it('rejects meshes without UV area', () => {
    const p = plane(1, 1);
    expect(() => uvRepeatForPhysicalSize(p.positions, new Float32Array(8), p.indices, 1, [50, 50])).toThrow(/no UV area/);
  });
});
