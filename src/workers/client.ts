// The page side of a worker job: start it, follow its progress, cancel it (terminating the worker).
import type { JobMessage } from './protocol';

export class JobCancelledError extends Error {
  constructor() {
    super('cancelled');
    this.name = 'JobCancelledError';
  }
}

export interface RunningJob<R> {
  promise: Promise<R>;
  cancel(): void;
}

let nextJob = 1;

export function runJob<A, R>(
  createWorker: () => Worker,
  args: A,
  transfer: Transferable[] = [],
  onProgress?: (fraction: number, stage?: string) => void,
): RunningJob<R> {
  const worker = createWorker();
  const job = nextJob++;
  let settle: { ok: (r: R) => void; fail: (e: unknown) => void } | null = null;
  const promise = new Promise<R>((ok, fail) => {
    settle = { ok, fail };
  });
  const finish = (): void => {
    worker.terminate();
    settle = null;
  };
  worker.onmessage = (e: MessageEvent<JobMessage<R>>) => {
    const m = e.data;
    if (m.job !== job || !settle) return;
    if (m.kind === 'progress') onProgress?.(m.fraction, m.stage);
    else if (m.kind === 'result') {
      const s = settle;
      finish();
      s.ok(m.result);
    } else {
      const s = settle;
      finish();
      s.fail(new Error(m.message));
    }
  };
  worker.onerror = (e) => {
    const s = settle;
    finish();
    s?.fail(new Error(e.message || 'the worker failed to start'));
  };
  worker.postMessage({ job, args }, transfer);
  return {
    promise,
    cancel: () => {
      const s = settle;
      finish();
      s?.fail(new JobCancelledError());
    },
  };
}
