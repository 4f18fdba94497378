// `npm run bake:environment`: writes src/render/assets/galleryRoom128.pmrem, the gallery room
// (three.js's RoomEnvironment) prefiltered by the app's own PMREMGenerator call in headless Chromium,
// read back from the GL texture level by level. Run it after changing three.js, the room or
// galleryEnvironment.ts's prefiltering; tests/e2e/environment.test.ts fails until the file agrees.
import { build } from 'vite';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { DataUtils } from 'three';
import { startStaticServer } from './staticServer';
import { launchChromium } from '../tests/e2e/chromium';
import { encodePmrem } from '../src/render/pmremFile';
import type { CubeLevels } from '../tests/e2e/pages/environment';

const root = resolve(import.meta.dirname, '..');
export const ENVIRONMENT_FILE = resolve(root, 'src/render/assets/galleryRoom128.pmrem');

/** Half floats (RGBA, alpha 1) of read-back RGB floats, [level][face]. */
export function toHalfTexels(levels: number[][][]): Uint16Array[][] {
  const one = DataUtils.toHalfFloat(1);
  return levels.map((faces) => faces.map((rgb) => {
    const out = new Uint16Array((rgb.length / 3) * 4);
    for (let t = 0; t < rgb.length / 3; t++) {
      for (let c = 0; c < 3; c++) out[t * 4 + c] = DataUtils.toHalfFloat(rgb[t * 3 + c]);
      out[t * 4 + 3] = one;
    }
    return out;
  }));
}

async function main(): Promise<void> {
  const outDir = mkdtempSync(join(tmpdir(), 'fadeatlas-bake-env-'));
  process.env.FADEATLAS_TEST_PAGES = '1';
  process.env.FADEATLAS_OUT_DIR = outDir;
  try {
    await build({ root, configFile: resolve(root, 'vite.config.ts'), logLevel: 'warn' });
  } finally {
    delete process.env.FADEATLAS_TEST_PAGES;
    delete process.env.FADEATLAS_OUT_DIR;
  }
  const server = await startStaticServer(outDir);
  const browser = await launchChromium();
  try {
    const page = await browser.newPage();
    await page.goto(`${server.url}tests/e2e/pages/environment.html`);
    await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading');
    const cube = (await page.evaluate('window.environmentTest.prefiltered()')) as CubeLevels;
    const file = gzipSync(encodePmrem({ size: cube.size, faces: toHalfTexels(cube.levels) }), { level: 9 });
    writeFileSync(ENVIRONMENT_FILE, file);
    const version = await page.evaluate('navigator.userAgent');
    console.log(`wrote ${ENVIRONMENT_FILE}: ${cube.size} px, ${cube.levels.length} levels, ${file.length} bytes (prefiltered in ${cube.ms.toFixed(0)} ms; ${version})`);
  } finally {
    await browser.close();
    await server.close();
    rmSync(outDir, { recursive: true, force: true });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) {
  main().catch((e) => {
    console.error(e);
    process.exit(1);
  });
}
