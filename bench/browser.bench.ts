// Browser benchmarks of the built app in headless Chromium (issue "Reliability and performance"):
// load to first frame, frame time per mode at 1280 x 720, FugitiveMaterial against three.js's
// MeshPhysicalMaterial, GPU and JS memory after load (demo and paper scale), initial JS (gzip).
// Figures only. Chromium here renders WebGL 2 in SwiftShader: frame times are CPU times; compare ratios.
import { build } from 'vite';
import { cpSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { spawnSync } from 'node:child_process';
import { gzipSync } from 'node:zlib';
import { pathToFileURL } from 'node:url';
import type { Browser, Page } from 'playwright-core';
import { startStaticServer, type StaticServer } from '../tools/staticServer';
import { launchChromium } from '../tests/e2e/chromium';
import { demoInputHash } from '../tools/demo/ensure';
import { type BenchRow, median } from './row';
import { MODE_CASES } from './modes.bench';
import { setSheenAndEnvironment } from './sheenCase';

const root = resolve(import.meta.dirname, '..');
const outDir = resolve(root, 'bench-results/dist');
const paperDir = resolve(root, 'bench-results/paper');
const OBJECTS = ['kimono', 'dress'] as const;
const LOADS = 3;
const FRAMES = 20;
const WARMUP_FRAMES = 3;
/** The paper's reported memory after load (MB), kimono and dress. */
const PAPER_MB: Record<string, number> = { kimono: 274, dress: 585 };
// The same mode cases as the per-mode bench (modes.bench.ts), so the two tables line up.
const MODES = MODE_CASES;

const mb = (bytes: number): number => bytes / 1e6;

async function buildApp(): Promise<void> {
  process.env.FADEATLAS_OUT_DIR = outDir;
  try {
    await build({ root, configFile: resolve(root, 'vite.config.ts'), logLevel: 'warn' });
  } finally {
    delete process.env.FADEATLAS_OUT_DIR;
  }
}

// ---- initial JavaScript ---------------------------------------------------------------------

/** Relative JS files a module imports statically (`import … from`, `import "…"`, `export … from`), not `import()`. */
export function staticImports(code: string): string[] {
  const out = new Set<string>();
  const re = /(?:^|[^\w$.])(?:import|export)\s*(?:[\w$*{}\s,]*?\s*from\s*)?["'](\.{1,2}\/[^"']+\.js)["']/g;
  for (const m of code.matchAll(re)) out.add(m[1]);
  return [...out];
}

/** Gzip bytes of the JS index.html loads before anything is lazily imported: entries + static imports. */
export function initialJs(distDir: string): { files: { file: string; bytes: number; gzipBytes: number }[]; gzipBytes: number } {
  const html = readFileSync(join(distDir, 'index.html'), 'utf8');
  const queue: string[] = [];
  for (const m of html.matchAll(/<script[^>]*\bsrc="([^"]+\.js)"/g)) queue.push(m[1]);
  for (const m of html.matchAll(/<link[^>]*rel="modulepreload"[^>]*href="([^"]+\.js)"/g)) queue.push(m[1]);
  const seen = new Map<string, { file: string; bytes: number; gzipBytes: number }>();
  const toPath = (ref: string, from: string): string => resolve(from, ref.replace(/^\//, ''));
  const pending = queue.map((ref) => toPath(ref, distDir));
  while (pending.length) {
    const file = pending.pop()!;
    if (seen.has(file)) continue;
    const code = readFileSync(file);
    seen.set(file, { file: file.slice(distDir.length + 1), bytes: code.byteLength, gzipBytes: gzipSync(code).byteLength });
    for (const ref of staticImports(code.toString('utf8'))) pending.push(toPath(ref, dirname(file)));
  }
  const files = [...seen.values()];
  return { files, gzipBytes: files.reduce((s, f) => s + f.gzipBytes, 0) };
}

// ---- in the page ------------------------------------------------------------------------------

async function newPage(browser: Browser, width: number, height: number): Promise<Page> {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
  return context.newPage();
}

async function rendererString(browser: Browser): Promise<string> {
  const page = await newPage(browser, 64, 64);
  await page.goto('about:blank');
  const s = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return 'no WebGL 2';
    const ext = gl.getExtension('WEBGL_debug_renderer_info');
    return ext ? `${gl.getParameter(ext.UNMASKED_VENDOR_WEBGL)} / ${gl.getParameter(ext.UNMASKED_RENDERER_WEBGL)}` : String(gl.getParameter(gl.RENDERER));
  });
  await page.context().close();
  return s;
}

/** ms from navigation start (performance.timeOrigin) to `ready` resolved and one more frame drawn. */
async function firstFrameMs(browser: Browser, url: string): Promise<number> {
  const page = await newPage(browser, 1280, 720);
  await page.goto(url);
  const ms = await page.evaluate(async () => {
    await window.fadeatlas.ready;
    await window.fadeatlas.frame();
    return performance.now();
  });
  await page.context().close();
  return ms;
}

async function openApp(browser: Browser, url: string, width: number, height: number): Promise<Page> {
  const page = await newPage(browser, width, height);
  await page.goto(url);
  await page.evaluate(() => window.fadeatlas.ready);
  return page;
}

/**
 * One frame's time: `frame()` (the app's own requestAnimationFrame render) then a 1-pixel
 * readPixels, which waits for the GPU (SwiftShader) to finish it. Includes the wait for the next
 * animation frame, so it overstates short frames by up to one display interval (16.7 ms).
 */
async function frameTimes(page: Page, frames: number): Promise<{ wallMs: number[]; cpuMs: number[] }> {
  return page.evaluate(async ({ frames, warmup }) => {
    const canvas = document.getElementById('canvas') as HTMLCanvasElement;
    const gl = canvas.getContext('webgl2')!; // the app's own context
    const px = new Uint8Array(4);
    const wallMs: number[] = [];
    const cpuMs: number[] = [];
    for (let i = 0; i < warmup + frames; i++) {
      const t0 = performance.now();
      await window.fadeatlas.frame();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const t1 = performance.now();
      if (i >= warmup) {
        wallMs.push(t1 - t0);
        cpuMs.push(window.fadeatlas.stats().frameMs);
      }
    }
    return { wallMs, cpuMs };
  }, { frames, warmup: WARMUP_FRAMES });
}

interface DebugHooks {
  useReferenceMaterial?: (on: boolean) => Promise<void>;
  gpuAssets?: () => { name: string; kind: string; bytes: number }[];
}

async function hooks(page: Page): Promise<{ referenceMaterial: boolean; gpuAssets: boolean }> {
  return page.evaluate(() => {
    const d = (window.fadeatlas as unknown as { debug?: DebugHooks }).debug;
    return { referenceMaterial: typeof d?.useReferenceMaterial === 'function', gpuAssets: typeof d?.gpuAssets === 'function' };
  });
}

async function memoryAfterLoad(page: Page): Promise<{ heapBytes: number | null; gpuBytes: number; assets: { name: string; kind: string; bytes: number }[] | null }> {
  return page.evaluate(async () => {
    const w = window as unknown as { gc?: () => void };
    for (let i = 0; i < 3; i++) {
      w.gc?.();
      await new Promise((ok) => setTimeout(ok, 50));
    }
    const memory = (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory;
    const d = (window.fadeatlas as unknown as { debug?: DebugHooks }).debug;
    return {
      heapBytes: w.gc && memory ? memory.usedJSHeapSize : null,
      gpuBytes: window.fadeatlas.stats().gpuBytesEstimate,
      assets: typeof d?.gpuAssets === 'function' ? d.gpuAssets() : null,
    };
  });
}

// ---- paper scale ---------------------------------------------------------------------------------

const REFERENCE_HOOK = 'window.fadeatlas.debug.useReferenceMaterial(on)';
const ASSETS_HOOK = 'window.fadeatlas.debug.gpuAssets()';

/**
 * Generates and bakes (once; cached in bench-results/paper) the paper-scale objects, as a museum
 * would deploy them (segmentation atlas, abundance maps, GPU copies), and a site serving them.
 */
function paperSite(): { dir: string } | { reason: string } {
  const datasets = join(paperDir, 'datasets');
  const bakedStamp = join(paperDir, 'baked.json');
  if (!existsSync(join(datasets, 'index.json'))) {
    if (process.env.FADEATLAS_BENCH_PAPER === '0') return { reason: 'FADEATLAS_BENCH_PAPER=0' };
    const t0 = performance.now();
    rmSync(bakedStamp, { force: true });
    const r = spawnSync(join(root, 'node_modules/.bin/tsx'), ['tools/demo/generate.ts', '--scale', 'paper', '--out', datasets, '--truth', join(paperDir, 'truth')], {
      cwd: root, stdio: ['ignore', 'inherit', 'inherit'], timeout: 30 * 60_000,
    });
    if (r.status !== 0) return { reason: `paper-scale generation failed or took over 30 min (status ${r.status}, ${((performance.now() - t0) / 1000).toFixed(0)} s)` };
  }
  const bakeHash = bakeSourcesHash();
  const stamp = existsSync(bakedStamp) ? (JSON.parse(readFileSync(bakedStamp, 'utf8')) as { hash?: string }).hash : undefined;
  if (stamp !== bakeHash) {
    for (const id of OBJECTS) {
      const r = spawnSync(join(root, 'node_modules/.bin/tsx'), ['tools/cli.ts', 'bake', join(datasets, id)], { cwd: root, stdio: ['ignore', 'inherit', 'inherit'], timeout: 30 * 60_000 });
      if (r.status !== 0) return { reason: `baking the paper-scale ${id} failed (status ${r.status})` };
    }
    writeFileSync(bakedStamp, JSON.stringify({ hash: bakeHash }) + '\n');
  }
  const site = join(paperDir, 'site');
  rmSync(site, { recursive: true, force: true });
  mkdirSync(site, { recursive: true });
  for (const entry of ['index.html', 'assets', 'decoders', 'favicon.svg']) {
    if (existsSync(join(outDir, entry))) cpSync(join(outDir, entry), join(site, entry), { recursive: true });
  }
  cpSync(datasets, join(site, 'datasets'), { recursive: true });
  return { dir: site };
}

/** The bake's inputs (its sources, as the demo stamp counts them): a changed bake re-bakes the paper objects. */
function bakeSourcesHash(): string {
  return demoInputHash(root, 'paper', 0);
}

// ---- the suite -----------------------------------------------------------------------------------

export async function runBrowserBench(): Promise<BenchRow[]> {
  const rows: BenchRow[] = [];
  await buildApp();

  const js = initialJs(outDir);
  rows.push({
    name: 'initial JS of the visitor view (gzip)',
    median: js.gzipBytes / 1024,
    unit: 'KiB',
    runs: 1,
    note: `goal <= 250 KB; ${js.files.map((f) => `${f.file} ${(f.gzipBytes / 1024).toFixed(1)}`).join(', ')}`,
  });

  const server: StaticServer = await startStaticServer(outDir);
  const browser = await launchChromium(['--enable-precise-memory-info', '--js-flags=--expose-gc']);
  try {
    const cpu = cpus();
    const renderer = await rendererString(browser);
    console.log(`browser bench machine: ${cpu[0]?.model ?? '?'}, ${cpu.length} cores; WebGL: ${renderer}`);
    rows.push({ name: 'browser machine', median: cpu.length, unit: 'cores', runs: 1, note: `${cpu[0]?.model ?? '?'}; ${renderer}` });

    for (const id of OBJECTS) {
      const times: number[] = [];
      for (let i = 0; i < LOADS; i++) times.push(await firstFrameMs(browser, `${server.url}?object=${id}`));
      rows.push({ name: `first frame, ${id} (navigation -> ready + 1 frame, 1280x720)`, median: median(times), unit: 'ms', runs: LOADS, note: times.map((t) => t.toFixed(0)).join(', ') });
    }

    for (const id of OBJECTS) {
      const page = await openApp(browser, `${server.url}?object=${id}`, 1280, 720);
      const mem = await memoryAfterLoad(page);
      rows.push({ name: `GPU estimate after load, ${id} (demo scale)`, median: mb(mem.gpuBytes), unit: 'MB', runs: 1, note: mem.assets ? mem.assets.map((a) => `${a.name} ${mb(a.bytes).toFixed(1)}`).join(', ') : `per asset: n/a (needs hook ${ASSETS_HOOK})` });
      if (mem.heapBytes !== null) rows.push({ name: `JS heap after load + GC, ${id} (demo scale)`, median: mb(mem.heapBytes), unit: 'MB', runs: 1 });
      for (const m of MODES) {
        await page.evaluate(({ mode, diffuseOnly }) => window.fadeatlas.setMode(mode, { diffuseOnly }), { mode: m.mode, diffuseOnly: m.diffuseOnly });
        const t = await frameTimes(page, FRAMES);
        rows.push({
          name: `frame ${id} ${m.name} (frame() + 1px readPixels)`,
          median: median(t.wallMs),
          unit: 'ms',
          runs: FRAMES,
          note: `render() call alone ${median(t.cpuMs).toFixed(1)} ms`,
        });
      }
      await page.evaluate(() => window.fadeatlas.setMode('original', { diffuseOnly: false }));

      // Issue 18: sheen + environment against the plain original mode, alternated in one page (A B A B).
      const plain: number[] = [], sheened: number[] = [];
      for (let round = 0; round < 2; round++) {
        await setSheenAndEnvironment(page, false);
        plain.push(...(await frameTimes(page, FRAMES / 2)).wallMs);
        await setSheenAndEnvironment(page, true);
        sheened.push(...(await frameTimes(page, FRAMES / 2)).wallMs);
      }
      rows.push({ name: `frame ${id} original, no sheen or environment`, median: median(plain), unit: 'ms', runs: plain.length });
      rows.push({ name: `frame ${id} original + sheen + environment`, median: median(sheened), unit: 'ms', runs: sheened.length });
      rows.push({ name: `frame ${id} (sheen + environment) / original`, median: median(sheened) / median(plain), unit: 'ratio', runs: sheened.length, note: 'goal <= 1.25' });
      await page.evaluate(() => window.fadeatlas.setLight({ environment: undefined }));

      const has = await hooks(page);
      if (has.referenceMaterial) {
        const fugitive = median((await frameTimes(page, FRAMES)).wallMs);
        await page.evaluate(() => (window.fadeatlas as unknown as { debug: Required<DebugHooks> }).debug.useReferenceMaterial(true));
        const physical = median((await frameTimes(page, FRAMES)).wallMs);
        await page.evaluate(() => (window.fadeatlas as unknown as { debug: Required<DebugHooks> }).debug.useReferenceMaterial(false));
        rows.push({ name: `frame ${id} FugitiveMaterial`, median: fugitive, unit: 'ms', runs: FRAMES });
        rows.push({ name: `frame ${id} MeshPhysicalMaterial (anisotropy)`, median: physical, unit: 'ms', runs: FRAMES });
        rows.push({ name: `frame ${id} Fugitive / Physical`, median: fugitive / physical, unit: 'ratio', runs: FRAMES, note: 'goal <= 1.0' });
      } else {
        rows.push({ name: `frame ${id} Fugitive / MeshPhysical`, median: NaN, unit: 'ratio', runs: 0, note: `n/a (needs hook ${REFERENCE_HOOK})` });
      }

      await page.context().close();
    }

    const paper = paperSite();
    if ('reason' in paper) {
      rows.push({ name: 'memory after load (paper scale)', median: NaN, unit: 'MB', runs: 0, note: `n/a: ${paper.reason}` });
    } else {
      const paperServer = await startStaticServer(paper.dir);
      try {
        for (const id of OBJECTS) {
          const page = await openApp(browser, `${paperServer.url}?object=${id}`, 1280, 720);
          const mem = await memoryAfterLoad(page);
          const stats = await page.evaluate(() => window.fadeatlas.stats());
          const total = (mem.heapBytes ?? 0) + mem.gpuBytes;
          rows.push({ name: `GPU estimate after load, ${id} (paper scale)`, median: mb(mem.gpuBytes), unit: 'MB', runs: 1, note: `${stats.triangles} triangles; ${mem.assets ? mem.assets.map((a) => `${a.name} ${mb(a.bytes).toFixed(1)}`).join(', ') : `per asset: n/a (needs hook ${ASSETS_HOOK})`}` });
          rows.push({ name: `JS heap after load + GC, ${id} (paper scale)`, median: mem.heapBytes === null ? NaN : mb(mem.heapBytes), unit: 'MB', runs: 1 });
          rows.push({ name: `JS heap + GPU, ${id} (paper scale)`, median: mb(total), unit: 'MB', runs: 1, note: `paper: ${PAPER_MB[id]} MB; goal < ${PAPER_MB[id] / 2} MB (ratio ${(mb(total) / PAPER_MB[id]).toFixed(2)})` });
          const t = await frameTimes(page, 10);
          rows.push({ name: `frame ${id} original (paper scale)`, median: median(t.wallMs), unit: 'ms', runs: 10 });
          await page.context().close();
        }
      } finally {
        await paperServer.close();
      }
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return rows;
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const rows = await runBrowserBench();
  for (const r of rows) console.log(`${r.name.padEnd(64)} ${Number.isFinite(r.median) ? r.median.toFixed(2) : 'n/a'} ${r.unit} (${r.runs}) ${r.note ?? ''}`);
}
