// CPU time of Chromium's GPU process (Linux /proc), where SwiftShader renders: on a shared machine it
// moves less with the load than wall time does, so the modes bench reports ratios of it beside wall time.
import { readFileSync, readdirSync } from 'node:fs';
/** CPU time (user + system) of a process in ms; NaN once it is gone. */
export function cpuMs(pid: number): number {
  let stat: string;
  try {
    stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
  } catch {
    return Number.NaN;
  }
  const f = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
  return ((Number(f[11]) + Number(f[12])) * 1000) / 100; // fields 14, 15 (utime, stime) in clock ticks (100 Hz)
}
/** Every Chromium GPU process now running (the bench takes the one that appears with its browser). */
export function gpuPids(): number[] {
  const out: number[] = [];
  for (const d of readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try { if (readFileSync(`/proc/${d}/cmdline`, 'utf8').includes('--type=gpu-process')) out.push(Number(d)); } catch { /* gone */ }
  }
  return out;
}
