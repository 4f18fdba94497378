// The mean spectrum over chosen pixels, e.g. an endmember taken from a region a curator drew.
import type { HyperCube } from './hyperCube';

export function meanSpectrum(cube: HyperCube, pixelIndices: ArrayLike<number>): Float64Array {
  const { bands, data } = cube;
  const pixels = cube.width * cube.height;
  if (pixelIndices.length === 0) throw new Error('meanSpectrum needs at least one pixel');
  const sum = new Float64Array(bands);
  for (let n = 0; n < pixelIndices.length; n++) {
    const p = pixelIndices[n];
    if (!Number.isInteger(p) || p < 0 || p >= pixels) {
      throw new RangeError(`pixel index ${p} is outside the ${cube.width} x ${cube.height} cube`);
    }
    const offset = p * bands;
    for (let b = 0; b < bands; b++) sum[b] += data[offset + b];
  }
  for (let b = 0; b < bands; b++) sum[b] /= pixelIndices.length;
  return sum;
}
