// Unmixing a hyperspectral detail in several Web Workers: the cube's pixels are split into
// contiguous slices (one per worker, at most 4), progress is the mean of the slices', and cancel
// terminates them all. Results are stitched back into whole-cube abundance and RMSE maps.
import type { HyperCube, UnmixMethod } from '../../spectral';
import { runJob, type RunningJob } from '../../workers/client';
import type { UnmixJob, UnmixJobResult } from '../../workers/unmix.worker';

export interface UnmixMaps {
  width: number;
  height: number;
  k: number;
  /** [p * k + j]. */
  abundances: Float32Array;
  rmse: Float32Array;
  workers: number;
  seconds: number;
}

/** [start, end) pixel ranges splitting `pixels` into `parts` nearly equal slices. */
export function pixelSlices(pixels: number, parts: number): [number, number][] {
  const n = Math.max(1, Math.min(parts, pixels));
  const out: [number, number][] = [];
  for (let i = 0; i < n; i++) out.push([Math.floor((pixels * i) / n), Math.floor((pixels * (i + 1)) / n)]);
  return out;
}

export function unmixInWorkers(
  cube: HyperCube,
  endmembers: Float64Array[],
  method: UnmixMethod,
  workerCount: number,
  onProgress?: (fraction: number) => void,
): { promise: Promise<UnmixMaps>; cancel(): void } {
  const pixels = cube.width * cube.height;
  const k = endmembers.length;
  const slices = pixelSlices(pixels, workerCount);
  const fractions = new Float64Array(slices.length);
  const t0 = performance.now();
  const jobs: RunningJob<UnmixJobResult>[] = slices.map(([pixelStart, pixelEnd], i) =>
    runJob<UnmixJob, UnmixJobResult>(
      () => new Worker(new URL('../../workers/unmix.worker.ts', import.meta.url), { type: 'module' }),
      { width: cube.width, height: cube.height, bands: cube.bands, wavelengths: cube.wavelengths, data: cube.data, endmembers, method, pixelStart, pixelEnd },
      [],
      (f) => {
        fractions[i] = f;
        let sum = 0;
        for (let j = 0; j < fractions.length; j++) sum += fractions[j] * (slices[j][1] - slices[j][0]);
        onProgress?.(sum / pixels);
      },
    ),
  );
  const promise = Promise.all(jobs.map((j) => j.promise)).then((parts) => {
    const abundances = new Float32Array(pixels * k);
    const rmse = new Float32Array(pixels);
    for (const p of parts) {
      abundances.set(p.abundances, p.pixelStart * k);
      rmse.set(p.rmse, p.pixelStart);
    }
    return { width: cube.width, height: cube.height, k, abundances, rmse, workers: slices.length, seconds: (performance.now() - t0) / 1000 };
  });
  promise.catch(() => jobs.forEach((j) => j.cancel()));
  return { promise, cancel: () => jobs.forEach((j) => j.cancel()) };
}
