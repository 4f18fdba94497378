// `npm run bench -- modes`: frame cost of every mode as a ratio to the original mode, original mode
// with sheen + gallery environment against it without them (issue 18), and FugitiveMaterial against
// MeshPhysicalMaterial with anisotropy, both objects at 1280 x 720. FADEATLAS_BENCH_CASES=a,b runs
// only those cases (names as in the rows: original, mockup, ..., plain, sheen+environment).
// Modes are interleaved round by round in one page, so a load change on the shared machine moves
// every mode alike and the ratios (taken within each round, then the median) stay comparable.
import { build } from 'vite';
import { cpus, loadavg } from 'node:os';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Browser, Page } from 'playwright-core';
import { startStaticServer } from '../tools/staticServer';
import { launchChromium } from '../tests/e2e/chromium';
import { type BenchRow, median } from './row';
import { cpuMs, gpuPids } from './gpuProcess';
import { setRelightScan, setSheenAndEnvironment } from './sheenCase';

const root = resolve(import.meta.dirname, '..');
const outDir = resolve(root, 'bench-results/dist-modes');
const OBJECTS = (process.env.FADEATLAS_BENCH_OBJECTS ?? 'kimono,dress').split(',');
const ROUNDS = Number(process.env.FADEATLAS_BENCH_ROUNDS ?? 5);
const FRAMES_PER_ROUND = Math.max(3, Number(process.env.FADEATLAS_BENCH_FRAMES ?? 5));
const ONLY_CASES = process.env.FADEATLAS_BENCH_CASES?.split(',');
const WIDTH = 1280;
const HEIGHT = 720;

export const MODE_CASES = [
  { name: 'original', mode: 'original', diffuseOnly: false },
  { name: 'mockup', mode: 'mockup', diffuseOnly: false },
  { name: 'spectral', mode: 'spectral', diffuseOnly: false },
  { name: 'reference', mode: 'reference', diffuseOnly: false },
  { name: 'future', mode: 'future', diffuseOnly: false },
  { name: 'diffuse-only', mode: 'original', diffuseOnly: true },
] as const;

type Case = { name: string; apply: (page: Page) => Promise<void> };
type Timing = { wall: number[]; gpu: number[] };

export async function buildApp(dir: string): Promise<void> {
  process.env.FADEATLAS_OUT_DIR = dir;
  try {
    await build({ root, configFile: resolve(root, 'vite.config.ts'), logLevel: 'warn' });
  } finally {
    delete process.env.FADEATLAS_OUT_DIR;
  }
}

/**
 * Median time of `frames` frames: `frame()` then a 1-pixel readPixels, which waits for the GPU
 * (SwiftShader) to finish. Two unmeasured frames first: a mode switch recompiles once.
 */
export async function medianFrameMs(page: Page, frames: number): Promise<number> {
  const ms = await page.evaluate(async (frames) => {
    const gl = (document.getElementById('canvas') as HTMLCanvasElement).getContext('webgl2')!;
    const px = new Uint8Array(4);
    const out: number[] = [];
    for (let i = 0; i < frames + 2; i++) {
      const t0 = performance.now();
      await window.fadeatlas.frame();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      if (i >= 2) out.push(performance.now() - t0);
    }
    return out;
  }, frames);
  return median(ms);
}

/**
 * Runs every case once per round, in order; per case and round the median wall time of a frame
 * and the GPU process's CPU time per frame (SwiftShader renders there; NaN without /proc).
 */
async function interleaved(page: Page, cases: Case[], rounds: number, gpuPid: number | undefined): Promise<Map<string, Timing>> {
  const out = new Map<string, Timing>(cases.map((c) => [c.name, { wall: [], gpu: [] }]));
  for (let r = 0; r < rounds; r++) {
    for (const c of cases) {
      await c.apply(page);
      await medianFrameMs(page, 0); // two warm-up frames: a mode switch recompiles once
      const c0 = gpuPid ? cpuMs(gpuPid) : Number.NaN;
      const wall = await medianFrameMs(page, FRAMES_PER_ROUND - 2); // FRAMES_PER_ROUND frames in all
      out.get(c.name)!.wall.push(wall);
      out.get(c.name)!.gpu.push(((gpuPid ? cpuMs(gpuPid) : Number.NaN) - c0) / FRAMES_PER_ROUND);
    }
  }
  return out;
}

const ratioRow = (name: string, num: number[], den: number[], note: string): BenchRow => {
  const ratios = num.map((n, i) => n / den[i]);
  return { name, median: median(ratios), unit: 'ratio', runs: ratios.length, note: `${note}; per round ${ratios.map((r) => r.toFixed(2)).join(' ')}` };
};

async function modeRows(browser: Browser, url: string, id: string, gpuBefore: Set<number>): Promise<BenchRow[]> {
  const context = await browser.newContext({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  try {
    // quality=full: adaptive quality must not lower the resolution of slow (SwiftShader) frames.
    await page.goto(`${url}?object=${id}&quality=full`);
    await page.evaluate(() => window.fadeatlas.ready);
    const gpuPid = gpuPids().find((p) => !gpuBefore.has(p));
    const setMode = (mode: string, diffuseOnly: boolean) => async (p: Page) => {
      await p.evaluate(async ({ mode, diffuseOnly }) => {
        const d = (window.fadeatlas as unknown as { debug: { useReferenceMaterial(on: boolean): Promise<void> } }).debug;
        await d.useReferenceMaterial(false);
        // Every mode case with the default light (the gallery environment on; the plain case turns it off).
        window.fadeatlas.setLight({ environment: undefined } as never);
        window.fadeatlas.setMode(mode as never, { diffuseOnly });
      }, { mode, diffuseOnly });
    };
    const cases: Case[] = MODE_CASES.map((m) => ({ name: m.name, apply: setMode(m.mode, m.diffuseOnly) }));
    cases.push({
      name: 'MeshPhysicalMaterial',
      apply: async (p) => {
        await setMode('original', false)(p);
        await p.evaluate(() => (window.fadeatlas as unknown as { debug: { useReferenceMaterial(on: boolean): Promise<void> } }).debug.useReferenceMaterial(true));
      },
    });
    // Issue 18: original mode as it was before sheen and environment, and with both, side by side.
    cases.push(
      { name: 'plain', apply: async (p) => { await setMode('original', false)(p); await setSheenAndEnvironment(p, false); } },
      // The baseline lit as plain is (no environment, no sheen: the stage lights only).
      {
        name: 'MeshPhysicalMaterial-plain',
        apply: async (p) => {
          await setMode('original', false)(p);
          await setSheenAndEnvironment(p, false);
          await p.evaluate(() => (window.fadeatlas as unknown as { debug: { useReferenceMaterial(on: boolean): Promise<void> } }).debug.useReferenceMaterial(true));
        },
      },
      { name: 'sheen+environment', apply: async (p) => { await setMode('original', false)(p); await setSheenAndEnvironment(p, true); } },
      // A breakdown, run only when named in FADEATLAS_BENCH_CASES.
      { name: 'sheen-only', apply: async (p) => { await setMode('original', false)(p); await setSheenAndEnvironment(p, true, false); } },
      { name: 'environment-only', apply: async (p) => { await setMode('original', false)(p); await setSheenAndEnvironment(p, false, true); } },
      // Issue 14: the original mode without RELIGHT_SCAN (main's shader before the relit scan) and with it
      // set explicitly (a mode switch to the mode already shown changes nothing), run only when named.
      { name: 'original-unrelit-only', apply: async (p) => { await setMode('original', false)(p); await setRelightScan(p, false); } },
      { name: 'original-relit-only', apply: async (p) => { await setMode('original', false)(p); await setRelightScan(p, true); } },
    );
    const chosen = ONLY_CASES ? cases.filter((c) => ONLY_CASES.includes(c.name)) : cases.filter((c) => !c.name.endsWith('-only'));
    const t = await interleaved(page, chosen, ROUNDS, gpuPid);
    const rows: BenchRow[] = [];
    const both = (name: string, num: Timing, den: Timing, goal: string): BenchRow[] => [
      ratioRow(`${name}, GPU-process CPU`, num.gpu, den.gpu, goal),
      ratioRow(`${name}, wall`, num.wall, den.wall, goal),
    ];
    const original = t.get('original');
    if (original) {
      rows.push(
        { name: `frame ${id} original (${WIDTH}x${HEIGHT}), wall`, median: median(original.wall), unit: 'ms', runs: ROUNDS, note: `median of ${ROUNDS} rounds x ${FRAMES_PER_ROUND} frames` },
        { name: `frame ${id} original, GPU-process CPU`, median: median(original.gpu), unit: 'ms', runs: ROUNDS, note: 'SwiftShader: CPU ms per frame, all its threads' },
      );
      for (const m of MODE_CASES.slice(1)) if (t.has(m.name)) rows.push(...both(`frame ${id} ${m.name} / original`, t.get(m.name)!, original, m.name === 'diffuse-only' ? 'goal < 1' : 'goal <= 1.3'));
      // Like for like: the baseline takes the environment and sheen FugitiveMaterial has when it is switched on.
      if (t.has('MeshPhysicalMaterial')) rows.push(...both(`frame ${id} FugitiveMaterial (original) / MeshPhysicalMaterial (anisotropy, same environment and sheen)`, original, t.get('MeshPhysicalMaterial')!, 'goal <= 1.0'));
      const plainCase = t.get('plain');
      if (plainCase && t.has('MeshPhysicalMaterial-plain')) rows.push(...both(`frame ${id} FugitiveMaterial (original, no environment or sheen) / MeshPhysicalMaterial (anisotropy, stage lights only)`, plainCase, t.get('MeshPhysicalMaterial-plain')!, 'goal <= 1.0'));
    }
    const plain = t.get('plain'), sheened = t.get('sheen+environment');
    if (plain && sheened) {
      rows.push({ name: `frame ${id} original without sheen or environment, GPU-process CPU`, median: median(plain.gpu), unit: 'ms', runs: ROUNDS });
      rows.push(...both(`frame ${id} original (sheen + environment) / original without them`, sheened, plain, 'goal <= 1.25'));
    }
    const unrelit = t.get('original-unrelit-only'), relit = t.get('original-relit-only');
    if (relit && unrelit) rows.push(...both(`frame ${id} original (relit regions) / original without RELIGHT_SCAN`, relit, unrelit, 'issue 14: the relit scan\'s cost'));
    for (const part of ['sheen-only', 'environment-only']) {
      if (plain && t.has(part)) rows.push(...both(`frame ${id} original (${part}) / original without sheen or environment`, t.get(part)!, plain, 'breakdown'));
    }
    return rows;
  } finally {
    await context.close();
  }
}

export async function runModesBench(): Promise<BenchRow[]> {
  await buildApp(outDir);
  const server = await startStaticServer(outDir);
  const gpuBefore = new Set(gpuPids());
  const browser = await launchChromium();
  const rows: BenchRow[] = [];
  try {
    const before = loadavg()[0];
    for (const id of OBJECTS) rows.push(...(await modeRows(browser, server.url, id, gpuBefore)));
    rows.push({ name: 'modes bench machine load (1-min load average, before / after)', median: loadavg()[0], unit: 'load', runs: 1, note: `${before.toFixed(2)} before; ${cpus().length} cores` });
  } finally {
    await browser.close();
    await server.close();
  }
  return rows;
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  for (const r of await runModesBench()) console.log(`${r.name.padEnd(72)} ${Number.isFinite(r.median) ? r.median.toFixed(2) : 'n/a'} ${r.unit} (${r.runs}) ${r.note ?? ''}`);
}
