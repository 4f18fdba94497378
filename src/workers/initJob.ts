// The page side of the init worker: dropped model files in, an in-memory object folder out.
import { runJob, type RunningJob } from './client';
import type { InitJob, InitJobResult } from './init.worker';

export type { InitJob, InitJobResult } from './init.worker';

export function initInWorker(job: InitJob, onProgress?: (fraction: number, stage?: string) => void): RunningJob<InitJobResult> {
  return runJob<InitJob, InitJobResult>(
    () => new Worker(new URL('./init.worker.ts', import.meta.url), { type: 'module' }),
    job,
    job.files.map((f) => f.bytes.buffer as ArrayBuffer),
    onProgress,
  );
}
