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
          // Two files at a time: a file's page mostly waits on one renderer thread and the GPU
          // process (SwiftShader), so a second file fills the other core (measured in the note).
          fileParallelism: true,
          maxWorkers: 2,
        },
      },
    ],
  },
});
