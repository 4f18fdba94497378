// `npm run bench`: runs every benchmark and prints one table (medians of several runs; ratios
// against the baseline measured in the same run). Figures only: nothing here passes or fails.
import { cpus, totalmem, platform, release } from 'node:os';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { type BenchRow } from './row';

type BenchModule = Record<string, unknown>;

const here = import.meta.dirname;
const suites: { file: string; fn: string }[] = [
  { file: 'segmentation.bench.ts', fn: 'runSegmentationBench' },
  { file: 'unmix.bench.ts', fn: 'runUnmixBench' },
  { file: 'unmixWorkers.bench.ts', fn: 'runUnmixWorkersBench' },
  { file: 'unmixKs.bench.ts', fn: 'runKsUnmixBench' },
  { file: 'stream.bench.ts', fn: 'runStreamBench' },
  { file: 'timeline.bench.ts', fn: 'runTimelineBench' },
  { file: 'browser.bench.ts', fn: 'runBrowserBench' },
  { file: 'modes.bench.ts', fn: 'runModesBench' },
  { file: 'peer.bench.ts', fn: 'runPeerBench' },
];

function fmt(n: number): string {
  if (!Number.isFinite(n)) return String(n);
  const abs = Math.abs(n);
  if (abs >= 1e6) return n.toExponential(3);
  if (abs >= 100) return n.toFixed(0);
  if (abs >= 1) return n.toFixed(2);
  return n.toPrecision(3);
}

async function main(): Promise<void> {
  const only = process.argv.slice(2);
  const cpu = cpus();
  console.log(`machine: ${cpu[0]?.model ?? 'unknown CPU'}, ${cpu.length} cores, ${(totalmem() / 2 ** 30).toFixed(0)} GiB, ${platform()} ${release()}, Node ${process.version}`);
  const rows: BenchRow[] = [];
  for (const suite of suites) {
    if (only.length && !only.some((o) => suite.file.includes(o))) continue;
    const path = resolve(here, suite.file);
    if (!existsSync(path)) continue;
    const mod = (await import(path)) as BenchModule;
    const run = mod[suite.fn] as (() => Promise<BenchRow[]>) | undefined;
    if (typeof run !== 'function') {
      console.log(`${suite.file}: does not export ${suite.fn}()`);
      continue;
    }
    process.stdout.write(`running ${suite.file} …\n`);
    try {
      rows.push(...(await run()));
    } catch (e) {
      rows.push({ name: `${suite.file} failed`, median: NaN, unit: '', runs: 0, note: String((e as Error).message ?? e) });
    }
  }
  const w = Math.max(...rows.map((r) => r.name.length), 10);
  console.log('\n' + 'benchmark'.padEnd(w) + '  ' + 'median'.padStart(12) + '  unit        runs  note');
  console.log('-'.repeat(w + 50));
  for (const r of rows) {
    console.log(`${r.name.padEnd(w)}  ${fmt(r.median).padStart(12)}  ${r.unit.padEnd(10)}  ${String(r.runs).padStart(4)}  ${r.note ?? ''}`);
  }
}

await main();
