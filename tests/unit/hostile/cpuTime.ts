// CPU time of this test process, in ms. The hostile-input tests ask "did the parser do a bounded
// amount of work?", which wall time answers badly on a shared machine: beside the browser tests
// (SwiftShader fills both cores) a 12 ms parse took 90 ms of wall time, and a ratio of wall times
// failed a linearity bound that CPU time keeps. Vitest runs each unit file in its own process
// (the forks pool), so other files' work is not counted here; this process's GC threads are.
export function cpuNowMs(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}
