// The in-memory hyperspectral cube every reader produces and every unmixing step consumes.
// Pixel-interleaved (BIP) whatever the file's layout, so one pixel's spectrum is contiguous
// and per-pixel loops walk memory in order.

export interface HyperCube {
  width: number;
  height: number;
  bands: number;
  /** Band centres in nanometres, strictly increasing, length `bands`. */
  wavelengths: Float64Array;
  /** `data[(y * width + x) * bands + b]`, length `width * height * bands`. */
  data: Float32Array;
}

export function pixelCount(cube: HyperCube): number {
  return cube.width * cube.height;
}

/** A copy of one pixel's spectrum, for inspection and tests (not for hot loops). */
export function pixelSpectrum(cube: HyperCube, x: number, y: number): Float64Array {
  const start = (y * cube.width + x) * cube.bands;
  return Float64Array.from(cube.data.subarray(start, start + cube.bands));
}
