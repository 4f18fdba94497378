// Vite build of the static app. Test-only pages (tests/e2e/pages/*.html) join the build only when
// FADEATLAS_TEST_PAGES=1, so the shipped dist/ holds the product alone.
import { defineConfig, type Plugin } from 'vite';
import { readdirSync, existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { createHash } from 'node:crypto';

const root = import.meta.dirname;

/**
 * Serves three.js's Draco and Basis decoders, and xatlas (init's UV unwrapper, a worker script and its
 * WASM), from the app's own origin (no CDN): in dev from node_modules, in the build as files under
 * decoders/ with stable names, as the loaders expect a folder.
 */
function ownOriginDecoders(): Plugin {
  const libs = resolve(root, 'node_modules/three/examples/jsm/libs');
  const folders: Record<string, string> = {
    draco: resolve(libs, 'draco/gltf'),
    basis: resolve(libs, 'basis'),
    xatlas: resolve(root, 'node_modules/xatlasjs/dist'),
  };
  const files = (dir: string) => readdirSync(dir).filter((f) => /\.(js|wasm)$/.test(f));
  return {
    name: 'fadeatlas-own-origin-decoders',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const m = /^\/decoders\/(draco|basis|xatlas)\/([\w.-]+)$/.exec((req.url ?? '').split('?')[0]);
        const dir = m && folders[m[1]];
        if (!m || !dir || !files(dir).includes(m[2])) return next();
        res.setHeader('content-type', m[2].endsWith('.wasm') ? 'application/wasm' : 'text/javascript');
        res.end(readFileSync(resolve(dir, m[2])));
      });
    },
    generateBundle() {
      for (const [name, dir] of Object.entries(folders)) {
        for (const f of files(dir)) {
          this.emitFile({ type: 'asset', fileName: `decoders/${name}/${f}`, source: readFileSync(resolve(dir, f)) });
        }
      }
    },
  };
}

/**
 * Kiosk offline support: builds src/sw/serviceWorker.ts to sw.js at the site root (a stable name,
 * so the browser's update check finds it) and writes into it the precache manifest — every shell
 * file of this build (not the datasets, not the test pages) and a version hashed from their bytes.
 */
function serviceWorker(): Plugin {
  const placeholder = /(["'`])__FADEATLAS_PRECACHE_MANIFEST__\1/;
  let publicDir = '';
  return {
    name: 'fadeatlas-service-worker',
    apply: 'build',
    enforce: 'post',
    configResolved(config) {
      publicDir = config.publicDir;
    },
    buildStart() {
      this.emitFile({ type: 'chunk', id: resolve(root, 'src/sw/serviceWorker.ts'), fileName: 'sw.js' });
    },
    generateBundle(_options, bundle) {
      const isTestFile = (f: string) => f.startsWith('tests/') || /(^|\/)test-[^/]*$/.test(f);
      const files = Object.keys(bundle).filter((f) => f !== 'sw.js' && !f.endsWith('.map') && !isTestFile(f));
      if (!files.includes('index.html')) throw new Error('fadeatlas-service-worker: index.html is not in the bundle yet');
      const publicFiles = existsSync(publicDir) ? readdirSync(publicDir, { withFileTypes: true }).filter((d) => d.isFile()).map((d) => d.name) : [];
      const all = [...new Set([...files, ...publicFiles])].sort();
      const hash = createHash('sha256');
      for (const f of all) {
        const out = bundle[f];
        const bytes = out ? (out.type === 'chunk' ? out.code : out.source) : readFileSync(resolve(publicDir, f));
        hash.update(f).update('\0').update(bytes).update('\0');
      }
      const sw = bundle['sw.js'];
      if (!sw || sw.type !== 'chunk' || !placeholder.test(sw.code)) throw new Error('fadeatlas-service-worker: sw.js lacks the manifest placeholder');
      const manifest = { version: hash.digest('hex').slice(0, 16), files: all };
      sw.code = sw.code.replace(placeholder, () => JSON.stringify(JSON.stringify(manifest)));
    },
  };
}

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

/**
 * The built app's Content-Security-Policy (a meta tag, so any static host serves it): no
 * 'unsafe-eval' — only 'wasm-unsafe-eval' for the Draco/Basis/meshopt WASM decoders; workers from
 * our origin or blob: (three's DRACOLoader builds its worker from a blob). Extra origins for
 * `?object=` come from FADEATLAS_ALLOWED_ORIGINS at build time (space-separated), none by default.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "worker-src 'self' blob:",
  "img-src 'self' blob: data:",
  "style-src 'self' 'unsafe-inline'",
  `connect-src 'self' blob: data: ${process.env.FADEATLAS_ALLOWED_ORIGINS ?? ''}`.trim(),
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

function contentSecurityPolicy(): Plugin {
  return {
    name: 'fadeatlas-csp',
    apply: 'build',
    transformIndexHtml(html) {
      return html.replace(
        '<meta charset="utf-8" />',
        `<meta charset="utf-8" />\n    <meta http-equiv="Content-Security-Policy" content="${CONTENT_SECURITY_POLICY}" />`,
      );
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [ownOriginDecoders(), contentSecurityPolicy(), serviceWorker()],
  define: {
    __FADEATLAS_ALLOWED_ORIGINS__: JSON.stringify((process.env.FADEATLAS_ALLOWED_ORIGINS ?? '').split(/\s+/).filter(Boolean)),
  },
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
