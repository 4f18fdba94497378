// Spawns tests/support/cliCases.ts once with a list of CLI runs and reads back its one JSON line per
// run: many `fadeatlas` commands for the price of one process start (tsx takes about 2 s to start).
import { execFile } from 'node:child_process';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = fileURLToPath(new URL('../../', import.meta.url));
const tsx = join(repo, 'node_modules/.bin/tsx');

export interface CliCaseResult {
  id: string;
  /** main()'s exit code. */
  code: number;
  ms: number;
  /** The child's peak RSS so far, after this run. */
  maxRssMB: number;
  stderr: string;
}

/** Runs each `{ id, args }` through the CLI's main() in one child, in order; rejects unless every run reported. */
export function runCliBatch(runs: { id: string; args: string[] }[], timeoutMs = 120_000): Promise<CliCaseResult[]> {
  return new Promise((ok, fail) => {
    execFile(tsx, ['tests/support/cliCases.ts', JSON.stringify(runs)], { cwd: repo, timeout: timeoutMs, maxBuffer: 1 << 24 }, (error, stdout, stderr) => {
      const results = String(stdout).split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l) as CliCaseResult);
      if (error || results.length !== runs.length) {
        fail(new Error(`the CLI batch reported ${results.length} of ${runs.length} runs (${error?.message ?? 'no error'}):\n${String(stderr).slice(-2000)}`));
      } else ok(results);
    });
  });
}
