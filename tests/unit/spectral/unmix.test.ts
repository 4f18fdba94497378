import { Matrix, QrDecomposition } from 'ml-matrix';
import { describe, expect, it } from 'vitest';
import { remix, seededRandom, unmix, unmixInto, type HyperCube } from '../../../src/spectral';
import { mixedCube, simplexPoint, smoothEndmembers } from './testCubes';

/** ||E a - x||^2 over the full bands x k system. */
function objective(E: Float64Array[], a: ArrayLike<number>, x: ArrayLike<number>): number {
  let s = 0;
  for (let b = 0; b < x.length; b++) {
    let v = -x[b];
    for (let j = 0; j < E.length; j++) v += a[j] * E[j][b];
    s += v * v;
  }
  return s;
}

/**
 * Independent reference: enumerate every support set S, solve the least-squares problem on the
 * full bands x |S| system with ml-matrix's QR (with sum(a) = 1 eliminated by substituting the
 * last member for FCLS), keep the best feasible solution. The constrained optimum is the LS
 * solution on its own support, and every other feasible candidate is a feasible point, so the
 * minimum over candidates is the optimum.
 */
function referenceSolve(E: Float64Array[], x: ArrayLike<number>, sumToOne: boolean): Float64Array {
  const k = E.length;
  const bands = x.length;
  let best = new Float64Array(k);
  let bestValue = Infinity;
  for (let mask = 1; mask < 1 << k; mask++) {
    const members = [...Array(k).keys()].filter((j) => mask & (1 << j));
    const a = new Float64Array(k);
    if (sumToOne) {
      const last = members[members.length - 1];
      const rest = members.slice(0, -1);
      if (rest.length === 0) a[last] = 1;
      else {
        const A = new Matrix(bands, rest.length);
        const y = new Matrix(bands, 1);
        for (let b = 0; b < bands; b++) {
          rest.forEach((j, c) => A.set(b, c, E[j][b] - E[last][b]));
          y.set(b, 0, x[b] - E[last][b]);
        }
        const sol = new QrDecomposition(A).solve(y);
        let sum = 0;
        rest.forEach((j, c) => {
          a[j] = sol.get(c, 0);
          sum += a[j];
        });
        a[last] = 1 - sum;
      }
    } else {
      const A = new Matrix(bands, members.length);
      const y = new Matrix(bands, 1);
      for (let b = 0; b < bands; b++) {
        members.forEach((j, c) => A.set(b, c, E[j][b]));
        y.set(b, 0, x[b]);
      }
      const sol = new QrDecomposition(A).solve(y);
      members.forEach((j, c) => (a[j] = sol.get(c, 0)));
    }
    if (members.some((j) => a[j] < -1e-12)) continue;
    const value = objective(E, a, x);
    if (value < bestValue) {
      bestValue = value;
      best = a;
    }
  }
  return best;
}

function pixel(cube: HyperCube, p: number): Float64Array {
  return Float64Array.from(cube.data.subarray(p * cube.bands, (p + 1) * cube.bands));
}

describe('unmix, noise-free synthetic cubes', () => {
  const bands = 64;

  it('UCLS recovers signed abundances', () => {
    const E = smoothEndmembers(4, bands, 5);
    const random = seededRandom(2);
    const truth = Float64Array.from({ length: 30 * 4 }, () => 2 * random() - 0.5);
    const cube = mixedCube(E, truth, 6, 5);
    const { abundances, rmse } = unmix(cube, E, { method: 'ucls' });
    abundances.forEach((v, i) => expect(Math.abs(v - truth[i])).toBeLessThan(1e-5));
    rmse.forEach((r) => expect(r).toBeLessThan(1e-5));
  });

  it('NNLS recovers non-negative abundances, zeros included', () => {
    const E = smoothEndmembers(5, bands, 8);
    const random = seededRandom(4);
    const truth = Float64Array.from({ length: 40 * 5 }, () => (random() < 0.4 ? 0 : random()));
    const cube = mixedCube(E, truth, 8, 5);
    const { abundances } = unmix(cube, E, { method: 'nnls' });
    abundances.forEach((v, i) => expect(Math.abs(v - truth[i])).toBeLessThan(1e-5));
  });

  it('FCLS recovers simplex abundances, faces and vertices included', () => {
    const E = smoothEndmembers(3, bands, 13);
    const random = seededRandom(6);
    const truth = new Float64Array(50 * 3);
    for (let p = 0; p < 50; p++) {
      const a = simplexPoint(3, random, truth.subarray(p * 3, p * 3 + 3));
      if (p % 5 === 0) {
        a[p % 3] = 0; // on a face
        const s = a[0] + a[1] + a[2];
        for (let j = 0; j < 3; j++) a[j] /= s;
      }
      if (p % 7 === 0) a.set(p % 2 === 0 ? [1, 0, 0] : [0, 0, 1]); // a vertex
    }
    const cube = mixedCube(E, truth, 10, 5);
    const { abundances, rmse } = unmix(cube, E, { method: 'fcls' });
    abundances.forEach((v, i) => expect(Math.abs(v - truth[i])).toBeLessThan(1e-5));
    rmse.forEach((r) => expect(r).toBeLessThan(1e-5));
  });
});

describe('unmix on noisy problems matches an independent brute-force solver', () => {
  for (const [k, seed] of [[2, 1], [3, 2], [4, 3], [6, 4]] as const) {
    it(`k = ${k}: NNLS and FCLS objectives equal the reference within 1e-6 relative`, () => {
      const bands = 40;
      const E = smoothEndmembers(k, bands, 20 + seed);
      const random = seededRandom(seed);
      const pixels = 120;
      // Abundances from an enlarged, shifted region, so many pixels sit outside the constraints.
      const truth = Float64Array.from({ length: pixels * k }, () => 1.4 * random() - 0.3);
      const cube = mixedCube(E, truth, 12, 10, 0.02, seed);
      for (const method of ['nnls', 'fcls'] as const) {
        // Full precision through unmixInto: Float32 output alone perturbs the objective by ~1e-7
        // relative at a constrained optimum, where the gradient does not vanish.
        const abundances = new Float64Array(pixels * k);
        const rmse = new Float64Array(pixels);
        unmixInto(cube, E, { method }, { abundances, rmse });
        const single = unmix(cube, E, { method });
        single.abundances.forEach((v, i) => expect(v).toBe(Math.fround(abundances[i])));
        let active = 0;
        for (let p = 0; p < pixels; p++) {
          const x = pixel(cube, p);
          const a = abundances.subarray(p * k, p * k + k);
          const ref = referenceSolve(E, x, method === 'fcls');
          const f = objective(E, a, x);
          const fRef = objective(E, ref, x);
          expect(Math.abs(f - fRef) / fRef).toBeLessThan(1e-6);
          for (const v of a) expect(v).toBeGreaterThanOrEqual(0);
          if (method === 'fcls') expect(Math.abs(a.reduce((s, v) => s + v, 0) - 1)).toBeLessThan(1e-6);
          if (ref.some((v) => v === 0)) active++;
          // rmse from the Gram identity matches the direct residual
          expect(rmse[p]).toBeCloseTo(Math.sqrt(f / bands), 7);
        }
        // the problem set does exercise the constraints
        expect(active).toBeGreaterThan(pixels / 8);
      }
    });
  }

  it('UCLS equals the least-squares solution of the full system', () => {
    const E = smoothEndmembers(3, 30, 9);
    const random = seededRandom(9);
    const truth = Float64Array.from({ length: 20 * 3 }, () => random());
    const cube = mixedCube(E, truth, 5, 4, 0.05, 9);
    const { abundances } = unmix(cube, E, { method: 'ucls' });
    const A = new Matrix(30, 3);
    for (let b = 0; b < 30; b++) for (let j = 0; j < 3; j++) A.set(b, j, E[j][b]);
    const qr = new QrDecomposition(A);
    for (let p = 0; p < 20; p++) {
      const sol = qr.solve(Matrix.columnVector(Array.from(pixel(cube, p))));
      for (let j = 0; j < 3; j++) expect(abundances[p * 3 + j]).toBeCloseTo(sol.get(j, 0), 5);
    }
  });
});

describe('unmix options and errors', () => {
  const E = smoothEndmembers(3, 16, 1);
  const random = seededRandom(1);
  const truth = new Float64Array(100 * 3);
  for (let p = 0; p < 100; p++) simplexPoint(3, random, truth.subarray(p * 3, p * 3 + 3));
  const cube = mixedCube(E, truth, 10, 10);

  it('a pixel range gives the same values as the whole run', () => {
    const whole = unmix(cube, E, { method: 'fcls' });
    const part = unmix(cube, E, { method: 'fcls', pixelStart: 37, pixelEnd: 64 });
    expect(part.abundances.length).toBe(27 * 3);
    expect(part.abundances).toEqual(whole.abundances.subarray(37 * 3, 64 * 3));
    expect(part.rmse).toEqual(whole.rmse.subarray(37, 64));
  });

  it('reports progress up to 1 and stops when aborted', () => {
    const fractions: number[] = [];
    unmix(cube, E, { method: 'nnls', onProgress: (f) => fractions.push(f) });
    expect(fractions[fractions.length - 1]).toBe(1);
    expect(() => unmix(cube, E, { method: 'nnls', signal: { aborted: true } })).toThrow(/aborted/);
  });

  it('refuses wrong lengths, dependent endmembers and bad ranges', () => {
    expect(() => unmix(cube, [E[0], E[1].subarray(1)], { method: 'ucls' })).toThrow(/endmember 1 has 15 values but the cube has 16 bands/);
    const dependent = E[0].map((v, b) => 0.5 * v + 0.5 * E[1][b]);
    expect(() => unmix(cube, [E[0], E[1], dependent], { method: 'fcls' })).toThrow(/linearly dependent/);
    expect(() => unmix(cube, E, { method: 'fcls', pixelStart: 5, pixelEnd: 101 })).toThrow(/pixel range/);
    expect(() => unmix(cube, E, { method: 'lsq' as never })).toThrow(/unknown unmixing method/);
  });

  it('uses the on-the-fly solver beyond the subset-table size and agrees with the reference', () => {
    const k = 13;
    const bands = 40;
    const Ek = smoothEndmembers(k, bands, 77);
    // random positive spectra are far from dependent, unlike many smooth bumps
    const rnd = seededRandom(78);
    const Er = Ek.map((e) => e.map((v) => v + 0.5 * rnd()));
    const abund = new Float64Array(4 * k);
    for (let p = 0; p < 4; p++) simplexPoint(k, rnd, abund.subarray(p * k, p * k + k));
    const c = mixedCube(Er, abund, 2, 2, 0.01, 5);
    for (const method of ['nnls', 'fcls'] as const) {
      const abundances = new Float64Array(4 * k);
      unmixInto(c, Er, { method }, { abundances, rmse: new Float64Array(4) });
      for (let p = 0; p < 4; p++) {
        const x = pixel(c, p);
        const a = abundances.subarray(p * k, p * k + k);
        // KKT of the full problem: gradient g = E^T (E a - x); on the support g_j = -mu
        // (mu = 0 for NNLS), off it g_j + mu >= 0.
        const g = new Float64Array(k);
        for (let j = 0; j < k; j++) {
          for (let b = 0; b < bands; b++) {
            let r = -x[b];
            for (let l = 0; l < k; l++) r += a[l] * Er[l][b];
            g[j] += Er[j][b] * r;
          }
        }
        const support = [...a.keys()].filter((j) => a[j] > 1e-9);
        const mu = method === 'nnls' ? 0 : -support.reduce((s, j) => s + g[j], 0) / support.length;
        for (let j = 0; j < k; j++) {
          expect(a[j]).toBeGreaterThanOrEqual(0);
          if (a[j] > 1e-9) expect(Math.abs(g[j] + mu)).toBeLessThan(1e-8);
          else expect(g[j] + mu).toBeGreaterThan(-1e-8);
        }
        if (method === 'fcls') expect(a.reduce((s, v) => s + v, 0)).toBeCloseTo(1, 9);
      }
    }
  });
});

describe('remix', () => {
  it('is the forward model unmixing inverts', () => {
    const E = smoothEndmembers(3, 20, 4);
    const random = seededRandom(3);
    const truth = new Float64Array(12 * 3);
    for (let p = 0; p < 12; p++) simplexPoint(3, random, truth.subarray(p * 3, p * 3 + 3));
    const data = remix(truth, 3, E, 20);
    for (let p = 0; p < 12; p++) {
      for (let b = 0; b < 20; b++) {
        const expected = truth[p * 3] * E[0][b] + truth[p * 3 + 1] * E[1][b] + truth[p * 3 + 2] * E[2][b];
        expect(data[p * 20 + b]).toBeCloseTo(expected, 6);
      }
    }
    const cube: HyperCube = { width: 4, height: 3, bands: 20, wavelengths: new Float64Array(20).map((_, i) => 400 + i), data };
    const { abundances } = unmix(cube, E, { method: 'fcls' });
    abundances.forEach((v, i) => expect(v).toBeCloseTo(truth[i], 5));
    expect(() => remix(truth, 3, E.slice(0, 2), 20)).toThrow(/2 endmembers for k = 3/);
  });
});
