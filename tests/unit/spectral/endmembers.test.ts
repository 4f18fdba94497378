import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import {
  meanSpectrum,
  nfindr,
  polygonPixels,
  readEnvi,
  readSpectraCsv,
  resampleSpectrum,
  seededRandom,
  unmix,
  vca,
  type HyperCube,
} from '../../../src/spectral';
import { mixedCube, simplexPoint, smoothEndmembers } from './testCubes';

describe('resampleSpectrum', () => {
  it('interpolates linearly and is exact at the source wavelengths', () => {
    const wl = [400, 410, 430];
    const v = [1, 2, 6];
    const out = resampleSpectrum(wl, v, [400, 405, 410, 420, 425, 430]);
    expect(Array.from(out)).toEqual([1, 1.5, 2, 4, 5, 6]);
    // a linear function is reproduced exactly on any grid inside the range
    const src = Array.from({ length: 41 }, (_, i) => 380 + 10 * i);
    const lin = src.map((w) => 0.002 * w - 0.3);
    const target = Array.from({ length: 61 }, (_, i) => 400 + 6.25 * i);
    resampleSpectrum(src, lin, target).forEach((y, i) => expect(y).toBeCloseTo(0.002 * target[i] - 0.3, 12));
  });

  it('refuses targets outside the source range with both ranges in the message', () => {
    expect(() => resampleSpectrum([380, 580, 780], [0, 0, 0], [400, 700, 1000])).toThrow(
      'endmember spans 380-780 nm but the cube needs 400-1000 nm',
    );
    expect(() => resampleSpectrum([400, 390], [0, 0], [395])).toThrow(/unsorted/);
    expect(() => resampleSpectrum([400, 410], [0], [405])).toThrow(/2 wavelengths but 1 values/);
  });
});

describe('meanSpectrum and polygonPixels', () => {
  const cube: HyperCube = {
    width: 3,
    height: 2,
    bands: 2,
    wavelengths: Float64Array.of(500, 600),
    data: Float32Array.of(1, 10, 2, 20, 3, 30, 4, 40, 5, 50, 6, 60),
  };

  it('averages the chosen pixels', () => {
    expect(Array.from(meanSpectrum(cube, [0, 4, 5]))).toEqual([4, 40]);
    expect(() => meanSpectrum(cube, [6])).toThrow(/outside/);
    expect(() => meanSpectrum(cube, [])).toThrow(/at least one pixel/);
  });

  /** PNPOLY (W. R. Franklin): the even-odd rule, point by point. */
  function insideReference(polygon: [number, number][], px: number, py: number): boolean {
    let inside = false;
    for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
      const [xi, yi] = polygon[i];
      const [xj, yj] = polygon[j];
      if (yi > py !== yj > py && px < ((xj - xi) * (py - yi)) / (yj - yi) + xi) inside = !inside;
    }
    return inside;
  }

  it('selects pixel centres inside by the even-odd rule, as a point-by-point reference does', () => {
    const polygons: [number, number][][] = [
      [[2, 2], [10, 2], [10, 7], [2, 7]], // rectangle on pixel edges: 8 x 5 pixels
      [[0.5, 0.5], [17.3, 3.1], [6.2, 14.8]], // triangle
      [[3, 1], [15, 12], [3, 12], [15, 1]], // self-intersecting bow tie
      [[-5, -5], [30, -5], [30, 30], [-5, 30]], // larger than the image
      [[4, 4], [12, 4], [12, 12], [4, 12], [4, 4], [6, 6], [6, 10], [10, 10], [10, 6], [6, 6]], // square with a hole
    ];
    const width = 16;
    const height = 13;
    for (const polygon of polygons) {
      const expected: number[] = [];
      for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) if (insideReference(polygon, x + 0.5, y + 0.5)) expected.push(y * width + x);
      expect(Array.from(polygonPixels(width, height, polygon))).toEqual(expected);
    }
    expect(polygonPixels(width, height, polygons[0]).length).toBe(40);
    expect(polygonPixels(width, height, polygons[3]).length).toBe(width * height);
  });
});

describe('vca', () => {
  function cubeWithPurePixels(k: number, bands: number, noise: number, seed: number) {
    const E = smoothEndmembers(k, bands, seed);
    const width = 30;
    const height = 20;
    const random = seededRandom(seed);
    const abundances = new Float64Array(width * height * k);
    for (let p = 0; p < width * height; p++) {
      const a = simplexPoint(k, random, abundances.subarray(p * k, p * k + k));
      // keep mixtures away from the vertices so the pure pixels are the unique extremes
      for (let j = 0; j < k; j++) a[j] = 0.6 / k + 0.4 * a[j];
    }
    const pure = Array.from({ length: k }, (_, j) => 37 + 101 * j);
    pure.forEach((p, j) => {
      abundances.fill(0, p * k, p * k + k);
      abundances[p * k + j] = 1;
    });
    return { cube: mixedCube(E, abundances, width, height, noise, seed), pure, E };
  }

  it('finds the pure pixels of a noise-free mixture (high-SNR branch)', () => {
    const { cube, pure, E } = cubeWithPurePixels(4, 50, 0, 5);
    const found = vca(cube, 4, { seed: 3 });
    expect([...found.pixelIndices].sort((a, b) => a - b)).toEqual(pure);
    // each returned spectrum is the cube's pixel, i.e. the endmember to float32 precision
    found.pixelIndices.forEach((p, n) => {
      const j = pure.indexOf(p);
      found.endmembers[n].forEach((v, b) => expect(v).toBeCloseTo(E[j][b], 6));
    });
  });

  it('finds them under noise through the low-SNR projection, and is deterministic per seed', () => {
    const { cube, pure } = cubeWithPurePixels(3, 40, 0.002, 8);
    const a = vca(cube, 3, { seed: 1, snrDb: 5 });
    const b = vca(cube, 3, { seed: 1, snrDb: 5 });
    expect(a.pixelIndices).toEqual(b.pixelIndices);
    expect([...a.pixelIndices].sort((x, y) => x - y)).toEqual(pure);
    const c = vca(cube, 3, { seed: 99 });
    expect([...c.pixelIndices].sort((x, y) => x - y)).toEqual(pure);
  });

  it('N-FINDR finds the same pure pixels from any seed, noisy or not', () => {
    for (const [noise, seed] of [[0, 5], [0.002, 8]] as const) {
      const { cube, pure } = cubeWithPurePixels(4, 40, noise, seed);
      for (const s of [1, 2, 3]) {
        const found = nfindr(cube, 4, { seed: s });
        expect([...found.pixelIndices].sort((a, b) => a - b)).toEqual(pure);
        found.pixelIndices.forEach((p, n) => expect(Array.from(found.endmembers[n])).toEqual(Array.from(cube.data.subarray(p * 40, p * 40 + 40))));
      }
    }
  });

  it('refuses impossible requests', () => {
    const { cube } = cubeWithPurePixels(3, 10, 0, 1);
    expect(() => nfindr(cube, 1)).toThrow(/at least 2/);
    expect(() => vca(cube, 0)).toThrow(/positive/);
    expect(() => vca(cube, 11)).toThrow(/in 10 bands/);
  });
});

describe('vca on the Samson benchmark (../shared)', () => {
  const dir = new URL('../../../../shared/data/hsi-samson/', import.meta.url);
  const present = existsSync(fileURLToPath(new URL('samson_cube.hdr', dir)));
  if (!present) console.log(`skipping the Samson VCA test: ${fileURLToPath(dir)} is absent`);

  it.skipIf(!present)('VCA and N-FINDR each find one soil, one tree and one water endmember, and FCLS fits the scene', () => {
    const cube = readEnvi(readFileSync(new URL('samson_cube.hdr', dir), 'utf8'), readFileSync(new URL('samson_cube.raw', dir)));
    const library = readSpectraCsv(readFileSync(new URL('samson_candidate_endmember_library.csv', dir), 'utf8'));
    const angle = (a: ArrayLike<number>, b: ArrayLike<number>) => {
      let ab = 0;
      let aa = 0;
      let bb = 0;
      for (let i = 0; i < a.length; i++) {
        ab += a[i] * b[i];
        aa += a[i] * a[i];
        bb += b[i] * b[i];
      }
      return Math.acos(Math.min(1, ab / Math.sqrt(aa * bb)));
    };
    for (const { endmembers } of [vca(cube, 3, { seed: 1 }), nfindr(cube, 3, { seed: 1 })]) {
      const classes = endmembers.map((e) => {
        let best = library.series[0];
        for (const s of library.series) if (angle(e, s.values) < angle(e, best.values)) best = s;
        expect(angle(e, best.values)).toBeLessThan(0.05); // radians
        return best.name.split('_')[0];
      });
      expect(classes.sort()).toEqual(['soil', 'tree', 'water']);
      const { abundances, rmse } = unmix(cube, endmembers, { method: 'fcls' });
      const meanRmse = rmse.reduce((s, v) => s + v, 0) / rmse.length;
      expect(meanRmse).toBeLessThan(0.02); // reflectance units; the scene's mean reflectance is ~0.2
      for (let p = 0; p < 95 * 95; p++) {
        expect(abundances[p * 3] + abundances[p * 3 + 1] + abundances[p * 3 + 2]).toBeCloseTo(1, 5);
      }
    }
  });
});
