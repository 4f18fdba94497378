// Worker entry point: linear unmixing of one slice of a hyperspectral cube (src/spectral, the same
// code the bake CLI runs). The page splits the cube's pixels over several of these.
import { unmix, type HyperCube, type UnmixMethod } from '../spectral';
import { serveJobs } from './protocol';

export interface UnmixJob {
  width: number;
  height: number;
  bands: number;
  wavelengths: Float64Array;
  /** The whole cube, BIP (the worker reads only its slice). */
  data: Float32Array;
  endmembers: Float64Array[];
  method: UnmixMethod;
  pixelStart: number;
  pixelEnd: number;
}

export interface UnmixJobResult {
  pixelStart: number;
  pixelEnd: number;
  /** [(p - pixelStart) * k + j]. */
  abundances: Float32Array;
  rmse: Float32Array;
}

serveJobs<UnmixJob, UnmixJobResult>(self as unknown as Parameters<typeof serveJobs>[0], (job, progress) => {
  const cube: HyperCube = { width: job.width, height: job.height, bands: job.bands, wavelengths: job.wavelengths, data: job.data };
  const { abundances, rmse } = unmix(cube, job.endmembers, {
    method: job.method,
    pixelStart: job.pixelStart,
    pixelEnd: job.pixelEnd,
    onProgress: (f) => progress(f, 'unmix'),
  });
  return {
    result: { pixelStart: job.pixelStart, pixelEnd: job.pixelEnd, abundances, rmse },
    transfer: [abundances.buffer, rmse.buffer],
  };
});
