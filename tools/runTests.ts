// `npm test` after the demo: Vitest's two projects as two processes side by side. The e2e project
// runs one file at a time (one Chromium on SwiftShader already fills most of 2 cores) and the unit
// project cannot share its run with a different worker count, so in one `vitest run` the unit
// files waited for the browser files (or the other way round). As two processes they overlap. On
// 2 cores that is only part of a gain: the unit files (502 s beside the browser, 214 s alone) slow
// the browser files running beside them (curator 149 -> 212 s), since SwiftShader uses both cores.
//
// The e2e output streams live; the unit output is held and printed whole when that project ends,
// so the two reporters never interleave. The exit status is non-zero when either project fails.
// A failing project's failure report (Vitest's "Failed Tests" / "Unhandled Errors" part) is printed
// again as the very last thing, since a CI log often keeps only its tail and the unit report ends
// long before the browser files do.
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

function run(name: string, args: string[], live: boolean): Promise<Run> {
  const started = performance.now();
  return new Promise((done) => {
    const child = spawn(process.execPath, [vitest, 'run', ...args], {
      cwd: root,
      stdio: live ? 'inherit' : ['ignore', 'pipe', 'pipe'],
      // The held output is a pipe: keep the colours a terminal would show (any FORCE_COLOR forces them, even '0').
      env: process.stdout.isTTY && !live && !('NO_COLOR' in process.env) ? { ...process.env, FORCE_COLOR: '1' } : process.env,
    });
    const chunks: Buffer[] = [];
    child.stdout?.on('data', (c: Buffer) => chunks.push(c));
    child.stderr?.on('data', (c: Buffer) => chunks.push(c));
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
  const only = await run('vitest', extra, true);
  process.exit(only.code);
}

console.log('tests: the unit project runs beside the e2e project; its report follows when it ends.\n');
const unit = run('unit', ['--project', 'unit'], false).then((r) => {
  process.stdout.write(`\n──── unit project (${r.seconds.toFixed(0)} s, exit ${r.code}) ────\n${r.output}\n──── end of the unit project ────\n\n`);
  return r;
});
const e2e = run('e2e', ['--project', 'e2e'], true);
const results = await Promise.all([unit, e2e]);
for (const r of results) {
  if (r.code === 0 || r.output === '') continue; // the e2e output streamed live: its report is already last
  const failures = failureReport(r.output);
  process.stdout.write(`\n──── why the ${r.name} project failed ────\n${failures}\n`);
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
