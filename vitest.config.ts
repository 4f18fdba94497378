// Two projects: `unit` (plain Node, pure modules and tools) and `e2e` (builds the app, serves it on
// 127.0.0.1 and drives the system Chromium with playwright-core). `npm test` runs them one after
// the other (tools/runTests.ts); `vitest run` alone runs both in one process.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          environment: 'node',
          include: ['tests/unit/**/*.test.ts'],
          // Files share their worker's module cache: each file no longer imports the pure modules,
          // three.js and the tools anew. Measured on this 2-core machine: 281 s isolated, 161 s not
          // (the imports alone 61 s of worker time against 6 s). A file that changes shared state
          // (a fixture on disk, a module's settings) must put it back.
          isolate: false,
          testTimeout: 60_000,
          hookTimeout: 120_000,
        },
      },
      {
        test: {
          name: 'e2e',
          environment: 'node',
          include: ['tests/e2e/**/*.test.ts'],
          globalSetup: ['tests/e2e/globalSetup.ts'],
          testTimeout: 180_000,
          hookTimeout: 300_000,
          // One file at a time: one Chromium on SwiftShader keeps 2 cores busy. Two e2e files at once
          // took 369 s against 318 s one after the other (quality + gpuCopies, loaded machine), and
          // a test timed out.
          fileParallelism: false,
          maxWorkers: 1,
          // One module cache for every file (playwright-core and the helpers imported once, not per
          // file: 30 s of the project's time in the last isolated run). Each file still launches its own browser.
          isolate: false,
        },
      },
    ],
  },
});
