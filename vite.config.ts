// Vite build of the static app. Test-only pages (tests/e2e/pages/*.html) join the build only when
// FADEATLAS_TEST_PAGES=1, so the shipped dist/ holds the product alone.
import { defineConfig } from 'vite';
import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';

const root = import.meta.dirname;

function inputs(): Record<string, string> {
  const out: Record<string, string> = { main: resolve(root, 'index.html') };
  const pagesDir = resolve(root, 'tests/e2e/pages');
  if (process.env.FADEATLAS_TEST_PAGES === '1' && existsSync(pagesDir)) {
    for (const f of readdirSync(pagesDir)) {
      if (f.endsWith('.html')) out[`test-${f.replace(/\.html$/, '')}`] = resolve(pagesDir, f);
    }
  }
  return out;
}

export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    outDir: process.env.FADEATLAS_OUT_DIR ?? 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1500,
    rolldownOptions: { input: inputs() },
  },
  worker: { format: 'es' },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
});
