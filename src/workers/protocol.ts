// The message protocol between the page and the worker entry points: a job goes in, progress
// comes out, then a result or an error. Cancelling terminates the worker (a busy loop cannot read
// messages), so jobs are idempotent and the client makes a fresh worker for the next one.
export interface JobRequest<A> {
  job: number;
  args: A;
}

export type JobMessage<R> =
  | { job: number; kind: 'progress'; fraction: number; stage?: string }
  | { job: number; kind: 'result'; result: R }
  | { job: number; kind: 'error'; message: string };

/** Inside a worker: answer every request with `run`, reporting progress. */
export function serveJobs<A, R>(
  scope: { onmessage: ((e: MessageEvent) => void) | null; postMessage(m: unknown, t?: Transferable[]): void },
  run: (args: A, progress: (fraction: number, stage?: string) => void) => Promise<{ result: R; transfer?: Transferable[] }> | { result: R; transfer?: Transferable[] },
): void {
  scope.onmessage = async (e: MessageEvent) => {
    const { job, args } = e.data as JobRequest<A>;
    let last = -1;
    const progress = (fraction: number, stage?: string): void => {
      // Throttle: a message per percent is plenty and keeps the page's queue short.
      const pct = Math.floor(fraction * 100);
      if (pct === last) return;
      last = pct;
      scope.postMessage({ job, kind: 'progress', fraction, stage } satisfies JobMessage<R>);
    };
    try {
      const { result, transfer } = await run(args, progress);
      scope.postMessage({ job, kind: 'result', result } satisfies JobMessage<R>, transfer ?? []);
    } catch (err) {
      scope.postMessage({ job, kind: 'error', message: String((err as Error)?.message ?? err) } satisfies JobMessage<R>);
    }
  };
}

/** Starts an error message that is a sentence for the user (an InitError), not an internal failure. */
export const USER_ERROR_PREFIX = 'user: ';
