// Builds the app once (with the test-only pages) into dist-test/, serves it on 127.0.0.1 and hands
// the URL to every e2e test through Vitest's provide/inject.
import { build } from 'vite';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import type { TestProject } from 'vitest/node';
import { startStaticServer, type StaticServer } from '../../tools/staticServer';
import { findChromium } from './chromium';

declare module 'vitest' {
  export interface ProvidedContext {
    baseUrl: string;
  }
}

let server: StaticServer | undefined;
const root = resolve(import.meta.dirname, '../..');

export async function setup(project: TestProject): Promise<void> {
  findChromium(); // fail early, with the install hint, before spending a minute on the build
  if (!existsSync(resolve(root, 'public/datasets/index.json'))) {
    throw new Error('The demo objects are missing: run `npm run demo` (npm test does it first).');
  }
  const outDir = resolve(root, 'dist-test');
  process.env.FADEATLAS_TEST_PAGES = '1';
  process.env.FADEATLAS_OUT_DIR = outDir;
  await build({ root, configFile: resolve(root, 'vite.config.ts'), logLevel: 'warn' });
  delete process.env.FADEATLAS_TEST_PAGES;
  delete process.env.FADEATLAS_OUT_DIR;
  server = await startStaticServer(outDir);
  project.provide('baseUrl', server.url);
}

export async function teardown(): Promise<void> {
  await server?.close();
}
