// `npm test` after the demo: Vitest's two projects, one after the other: the unit project (about
// 2 min), then the e2e project (one file at a time: one Chromium on SwiftShader already fills 2 cores).
// They ran side by side until session 10, which cost more than it saved: on this 2-core machine the
// unit files took 446 s beside the browser files and 115 s alone, and the browser files 1553 s beside
// them and 827 s alone (SwiftShader's threads and the unit workers fight for the same cores), so the
// whole run took 28 min side by side and about 18 one after the other.
//
// Both outputs stream live. The exit status is non-zero when either project fails. A failing
// project's failure report (Vitest's "Failed Tests" / "Unhandled Errors" part) is printed again as the
// very last thing, since a CI log often keeps only its tail and the unit report ends long before the
// browser files do.
// Arguments (`npm test -- tests/unit/colour`) run one plain `vitest run` with them instead.
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

const root = join(import.meta.dirname, '..');
const vitest = join(dirname(createRequire(import.meta.url).resolve('vitest/package.json')), 'vitest.mjs');

interface Run {
  name: string;
  code: number;
  seconds: number;
  output: string;
}

/** Runs vitest with args, its output streamed live and kept (for the failure report at the end). */
function run(name: string, args: string[]): Promise<Run> {
  const started = performance.now();
  return new Promise((done) => {
    const child = spawn(process.execPath, [vitest, 'run', ...args], {
      cwd: root,
      stdio: ['ignore', 'pipe', 'pipe'],
      // The output goes through a pipe: keep the colours a terminal would show (any FORCE_COLOR forces them, even '0').
      env: process.stdout.isTTY && !('NO_COLOR' in process.env) ? { ...process.env, FORCE_COLOR: '1' } : process.env,
    });
    const chunks: Buffer[] = [];
    child.stdout?.on('data', (c: Buffer) => {
      chunks.push(c);
      process.stdout.write(c);
    });
    child.stderr?.on('data', (c: Buffer) => {
      chunks.push(c);
      process.stderr.write(c);
    });
    const stop = (): void => {
      child.kill('SIGINT');
    };
    process.once('SIGINT', stop);
    process.once('SIGTERM', stop);
    child.on('close', (code, signal) => {
      process.off('SIGINT', stop);
      process.off('SIGTERM', stop);
      const seconds = (performance.now() - started) / 1000;
      done({ name, code: code ?? (signal ? 1 : 0), seconds, output: Buffer.concat(chunks).toString('utf8') });
    });
  });
}

const extra = process.argv.slice(2);
if (extra.length > 0) {
  const only = await run('vitest', extra);
  process.exit(only.code);
}

console.log('tests: the unit project, then the e2e project.\n');
const results: Run[] = [];
results.push(await run('unit', ['--project', 'unit']));
console.log(`\n──── unit project: ${results[0].code === 0 ? 'passed' : 'FAILED'} in ${results[0].seconds.toFixed(0)} s; the e2e project follows ────\n`);
results.push(await run('e2e', ['--project', 'e2e']));
for (const r of results) {
  if (r.code === 0) continue;
  process.stdout.write(`\n──── why the ${r.name} project failed ────\n${failureReport(r.output)}\n`);
}
for (const r of results) console.log(`tests: ${r.name} project ${r.code === 0 ? 'passed' : `FAILED (exit ${r.code})`} in ${r.seconds.toFixed(0)} s`);
process.exit(results.some((r) => r.code !== 0) ? 1 : 0);

/** Vitest's failure banners onward ("⎯⎯ Failed Tests 2 ⎯⎯", "⎯⎯ Unhandled Errors ⎯⎯"), else the last 6000 characters. */
function failureReport(output: string): string {
  const plain = output.replace(/\u001b\[[0-9;]*m/g, '');
  const at = plain.search(/⎯+ (Failed (Tests|Suites)|Unhandled (Errors|Rejection))/);
  const report = at >= 0 ? plain.slice(at) : plain.slice(-6000);
  return report.length > 20000 ? `${report.slice(0, 20000)}\n… (${report.length - 20000} more characters above in this log)` : report;
}
