// One `vitest run` runs both projects: `unit` (plain Node, pure modules and tools) and `e2e`
// (builds the app, serves it on 127.0.0.1 and drives the system Chromium with playwright-core).
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          environment: 'node',
          include: ['tests/unit/**/*.test.ts'],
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
          // One file at a time. (Two at a time needs the unit project's maxWorkers to match, or
          // Vitest refuses to run both projects in one run; not measured to pay on 2 cores yet.)
          fileParallelism: false,
          maxWorkers: 1,
        },
      },
    ],
  },
});
