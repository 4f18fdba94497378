// Runs a pure generator (timelineSteps) on the main thread in slices of a few milliseconds,
// yielding to the page between them so frames and input go on while it works: the spectral
// timeline of a Kubelka-Munk detail took the page's main thread for 0.8-1.1 s in one piece.
// The yield is scheduler.yield() where the browser has it, else a MessageChannel message (a task
// that, unlike setTimeout, a background tab does not throttle to one a second).

type Yielder = () => Promise<void>;

function pageYielder(): Yielder {
  const scheduler = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (scheduler && typeof scheduler.yield === 'function') return () => scheduler.yield!();
  if (typeof MessageChannel === 'function') {
    return () =>
      new Promise<void>((resolve) => {
        const channel = new MessageChannel();
        channel.port1.onmessage = () => {
          channel.port1.close();
          resolve();
        };
        channel.port2.postMessage(null);
      });
  }
  return () => new Promise<void>((resolve) => setTimeout(resolve, 0));
}

/** Drives steps to its end, giving the page its main thread back after each `budgetMs` of work. */
export async function runInSlices<T>(steps: Generator<void, T, void>, budgetMs = 12, yielder: Yielder = pageYielder()): Promise<T> {
  let sliceStart = performance.now();
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
    if (performance.now() - sliceStart >= budgetMs) {
      await yielder();
      sliceStart = performance.now();
    }
  }
}
