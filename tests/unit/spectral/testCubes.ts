// Test helpers for the spectral suite: deterministic synthetic cubes and spectra.
import type { HyperCube } from '../../../src/spectral/hyperCube';
import { seededRandom } from '../../../src/spectral/seededRandom';

/** A width x height x bands cube whose values are n / 1000 for integers n in 0..250, so they
 * survive a round trip through every ENVI data type (uint8 included) with scale factor 1000. */
export function quantizedCube(width: number, height: number, bands: number, seed = 1): HyperCube {
  const random = seededRandom(seed);
  const data = new Float32Array(width * height * bands);
  for (let i = 0; i < data.length; i++) data[i] = Math.floor(random() * 251) / 1000;
  const wavelengths = Float64Array.from({ length: bands }, (_, b) => 400 + 5.5 * b);
  return { width, height, bands, wavelengths, data };
}

/** Smooth, positive, distinct reflectance-like spectra. */
export function smoothEndmembers(k: number, bands: number, seed = 3): Float64Array[] {
  const random = seededRandom(seed);
  return Array.from({ length: k }, () => {
    const centre = random();
    const width = 0.1 + 0.3 * random();
    const base = 0.05 + 0.3 * random();
    const height = 0.3 + 0.5 * random();
    const ripple = 0.05 * random();
    const phase = 6 * random();
    return Float64Array.from({ length: bands }, (_, b) => {
      const t = b / Math.max(1, bands - 1);
      return base + height * Math.exp(-(((t - centre) / width) ** 2)) + ripple * Math.sin(12 * t + phase);
    });
  });
}

/** Abundances uniform on the simplex (Dirichlet(1,...,1)). */
export function simplexPoint(k: number, random: () => number, out = new Float64Array(k)): Float64Array {
  let sum = 0;
  for (let j = 0; j < k; j++) {
    out[j] = -Math.log(1 - random());
    sum += out[j];
  }
  for (let j = 0; j < k; j++) out[j] /= sum;
  return out;
}

/** A cube x_p = E a_p (+ optional Gaussian-ish noise) from given abundances (pixels x k). */
export function mixedCube(
  endmembers: Float64Array[],
  abundances: Float64Array,
  width: number,
  height: number,
  noise = 0,
  seed = 11,
): HyperCube {
  const k = endmembers.length;
  const bands = endmembers[0].length;
  const random = seededRandom(seed);
  const data = new Float32Array(width * height * bands);
  for (let p = 0; p < width * height; p++) {
    for (let b = 0; b < bands; b++) {
      let v = 0;
      for (let j = 0; j < k; j++) v += abundances[p * k + j] * endmembers[j][b];
      if (noise > 0) v += noise * (random() + random() + random() - 1.5);
      data[p * bands + b] = v;
    }
  }
  const wavelengths = Float64Array.from({ length: bands }, (_, b) => 400 + (600 * b) / Math.max(1, bands - 1));
  return { width, height, bands, wavelengths, data };
}
