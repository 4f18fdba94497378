// `npx tsx tools/lookSheen.ts [shared-data-folder] [out-folder]`: pictures for a person to look at
// (issue 18), not a test. The three Khronos sheen samples go through `fadeatlas init` as a museum's
// export would, open in the built app (sheen and gallery environment, the default light) and are
// saved beside the Khronos reference image; the two demo objects beside themselves on the paper's
// stage (environment 0: one spot and the ambient). Headless Chromium on SwiftShader,
// 640 x 480. Reads ../shared/data (the references' licences stay there; see docs/images/sheen/SOURCE.md).
import { existsSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import sharp from 'sharp';
import { build } from 'vite';
import type { Page } from 'playwright-core';
import { runInit } from './init';
import { startStaticServer } from './staticServer';
import { launchChromium } from '../tests/e2e/chromium';

const root = resolve(import.meta.dirname, '..');
const data = resolve(process.argv[2] ?? join(root, '..', 'shared', 'data'));
const out = resolve(process.argv[3] ?? join(root, 'docs', 'images', 'sheen'));
const VIEW = { width: 640, height: 480 };

interface Sample { id: string; model: string; reference: string; variant?: string; metresPerUnit?: number }
const SAMPLES: Sample[] = [
  { id: 'sheenchair', model: 'gltf-sheenchair/SheenChair.gltf', reference: 'gltf-sheenchair/reference/screenshot-large.jpg', variant: 'Mango Velvet' },
  { id: 'glamvelvetsofa', model: 'gltf-glamvelvetsofa/GlamVelvetSofa.glb', reference: 'gltf-glamvelvetsofa/reference/screenshot_variants.jpg' },
  // SheenCloth is modelled 7 cm across in file units that glTF calls metres: shown as the 0.7 m drape it depicts.
  { id: 'sheencloth', model: 'gltf-sheencloth/SheenCloth.gltf', reference: 'gltf-sheencloth/reference/sheen_technicalFabric_side.jpg', metresPerUnit: 10 },
];

async function shot(page: Page): Promise<Buffer> {
  await page.evaluate(() => window.fadeatlas.frame());
  return Buffer.from(await page.locator('#canvas').screenshot());
}

/** Two images side by side at the same height, with a small caption strip under each. */
async function sideBySide(left: Buffer, right: Buffer, captions: [string, string], file: string): Promise<void> {
  const h = VIEW.height;
  const l = await sharp(left).resize({ height: h }).png().toBuffer();
  const r = await sharp(right).resize({ height: h }).png().toBuffer();
  const lw = (await sharp(l).metadata()).width!, rw = (await sharp(r).metadata()).width!;
  const capH = 28;
  const esc = (s: string): string => s.replace(/&/g, '&amp;').replace(/</g, '&lt;');
  const caption = (text: string, w: number): Buffer => Buffer.from(
    `<svg width="${w}" height="${capH}"><rect width="100%" height="100%" fill="#111"/><text x="8" y="19" font-family="sans-serif" font-size="14" fill="#eee">${esc(text)}</text></svg>`);
  await sharp({ create: { width: lw + rw + 8, height: h + capH, channels: 3, background: '#111' } })
    .composite([
      { input: l, left: 0, top: 0 }, { input: r, left: lw + 8, top: 0 },
      { input: caption(captions[0], lw), left: 0, top: h }, { input: caption(captions[1], rw), left: lw + 8, top: h },
    ])
    .png({ compressionLevel: 9, palette: true, quality: 90 })
    .toFile(file);
}

async function main(): Promise<void> {
  for (const s of SAMPLES) if (!existsSync(join(data, s.model))) throw new Error(`${join(data, s.model)} is missing: pass the shared data folder as the first argument`);
  mkdirSync(out, { recursive: true });
  const work = mkdtempSync(join(tmpdir(), 'fadeatlas-look-'));
  try {
    const dist = join(work, 'dist');
    process.env.FADEATLAS_OUT_DIR = dist;
    await build({ root, configFile: join(root, 'vite.config.ts'), logLevel: 'warn' });
    delete process.env.FADEATLAS_OUT_DIR;
    for (const s of SAMPLES) {
      console.log(`init ${s.model}`);
      await runInit(join(data, s.model), { out: join(dist, 'datasets', 'look', s.id), id: s.id, variant: s.variant, metresPerUnit: s.metresPerUnit, atlasSize: 2048, fugitive: [], gutterPx: 4, seed: 1 }, (line) => console.log(`  ${line}`));
    }
    const server = await startStaticServer(dist);
    const browser = await launchChromium();
    try {
      const context = await browser.newContext({ viewport: VIEW, deviceScaleFactor: 1 });
      const page = await context.newPage();
      page.on('pageerror', (e) => console.error(`page error: ${e}`));
      for (const s of SAMPLES) {
        await page.goto(`${server.url}?object=look/${s.id}/object.json&quality=full`);
        await page.waitForFunction(() => ['ready', 'error'].includes(document.documentElement.dataset.state ?? ''), undefined, { timeout: 180_000 });
        const state = await page.evaluate(() => document.documentElement.dataset.state);
        if (state !== 'ready') throw new Error(`${s.id}: page state ${state}: ${await page.locator('[role="alert"]').textContent()}`);
        const ours = await shot(page);
        await sideBySide(ours, await sharp(join(data, s.reference)).png().toBuffer(), [`fadeatlas: ${s.id}, sheen + gallery light`, `Khronos reference: ${s.reference.split('/').pop()}`], join(out, `${s.id}.png`));
        console.log(`wrote ${join(out, `${s.id}.png`)}`);
      }
      for (const id of ['kimono', 'dress']) {
        await page.goto(`${server.url}?object=${id}&quality=full`);
        await page.waitForFunction(() => document.documentElement.dataset.state === 'ready', undefined, { timeout: 180_000 });
        const gallery = await shot(page);
        await page.evaluate(() => window.fadeatlas.setLight({ environment: 0 }));
        const paper = await shot(page);
        await sideBySide(gallery, paper, [`${id}: sheen + gallery light (default)`, `${id}: the paper's stage (environment 0)`], join(out, `${id}.png`));
        console.log(`wrote ${join(out, `${id}.png`)}`);
      }
      await context.close();
    } finally {
      await browser.close();
      await server.close();
    }
  } finally {
    rmSync(work, { recursive: true, force: true });
  }
}

await main();
