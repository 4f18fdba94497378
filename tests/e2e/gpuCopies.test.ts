// GPU copies in the browser: the baked ASTC 4x4 and BC7 KTX2s are sampled as stored (no transcoder,
// no WASM, under the shipped CSP), take a quarter of the atlas's GPU memory, render as the PNGs do,
// and every texture drops its CPU pixels once uploaded. A broken copy falls back to the image with a
// note naming the field; the object still opens.
import { afterAll, beforeAll, describe, expect, it, inject } from 'vitest';
import { cpSync, mkdtempSync, rmSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { canvasRgba, pngOf } from './pixels';
import { openPage, waitForReady, useChromium } from './chromium';

const baseUrl = inject('baseUrl');
const datasets = new URL('../../public/datasets/', import.meta.url);
const resultsDir = new URL('../../test-results/', import.meta.url);
const VIEW = { width: 640, height: 480 };
const chromium = useChromium({ beforeAll, afterAll });
let temp: string;

beforeAll(async () => {
  temp = mkdtempSync(join(tmpdir(), 'fadeatlas-gpu-'));
  mkdirSync(resultsDir, { recursive: true });
});
afterAll(async () => {
  if (temp) rmSync(temp, { recursive: true, force: true });
});

type Shot = { data: Uint8Array; channels: number };

async function shot(page: Page, name: string): Promise<Shot> {
  const s = await canvasRgba(page);
  writeFileSync(new URL(`gpu-${name}.png`, resultsDir), pngOf(s));
  return s;
}

/** Mean |Δ| per RGB channel (0..255) and the share of pixels off by more than 24 in any channel. */
function difference(a: Shot, b: Shot): { meanAbs: number; farShare: number } {
  let sum = 0;
  let far = 0;
  const pixels = a.data.length / a.channels;
  for (let k = 0; k < a.data.length; k += a.channels) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.data[k + c] - b.data[k + c]);
      sum += d;
      worst = Math.max(worst, d);
    }
    if (worst > 24) far++;
  }
  return { meanAbs: sum / (pixels * 3), farShare: far / pixels };
}

interface TextureReport {
  name: string;
  bytes: number;
  released: boolean;
  cpuBytes: number;
  renderTarget: boolean;
}

/** Every texture the object's materials sample: its GPU estimate, and what CPU pixels it still holds. */
async function textures(page: Page): Promise<TextureReport[]> {
  return page.evaluate(() => {
    const out: TextureReport[] = [];
    const seen = new Set<unknown>();
    const bytes = new Map(window.fadeatlas.debug.gpuAssets().map((a) => [a.name, a.bytes]));
    (window.fadeatlas.debug().objectRoot as { traverse(f: (o: unknown) => void): void }).traverse((o) => {
      const mesh = o as { isMesh?: boolean; material?: { uniforms?: Record<string, { value: unknown }> } };
      if (!mesh.isMesh) return;
      for (const u of Object.values(mesh.material?.uniforms ?? {})) {
        const t = u.value as { isTexture?: boolean; isRenderTargetTexture?: boolean; name: string; userData: { released?: boolean }; image?: { data?: ArrayBufferView | null }; mipmaps?: { data?: ArrayBufferView }[] };
        if (!t?.isTexture || seen.has(t)) continue;
        seen.add(t);
        const cpu = (t.image?.data?.byteLength ?? 0) + (t.mipmaps ?? []).reduce((s, m) => s + (m?.data?.byteLength ?? 0), 0);
        out.push({ name: t.name, bytes: bytes.get(t.name) ?? -1, released: !!t.userData.released, cpuBytes: cpu, renderTarget: !!t.isRenderTargetTexture });
      }
    });
    return out;
  });
}

async function open(query: string): Promise<{ page: Page; log: Awaited<ReturnType<typeof openPage>>['log'] }> {
  const opened = await openPage(chromium.browser, `${baseUrl}?${query}`, VIEW);
  await waitForReady(opened.page);
  return opened;
}

describe('GPU copies (ASTC 4x4, BC7)', () => {
  it('on a software renderer (this SwiftShader) the default samples the images: no GPU copy is fetched, and stats() says why', async () => {
    const { page, log } = await open('object=kimono');
    const stats = await page.evaluate(() => window.fadeatlas.stats());
    console.log(`renderer: ${stats.softwareRenderer}`);
    expect(stats.softwareRenderer).toMatch(/SwiftShader/i);
    expect(log.requests.filter((u) => u.endsWith('.ktx2'))).toEqual([]);
    const atlas = (await textures(page)).find((t) => /^atlas /.test(t.name));
    expect(atlas?.name).toBe('atlas atlas.png');
    expect(log.errors).toEqual([]);
    await page.context().close();
  });

  it('the kimono samples its ASTC copies (and BC7) when asked, and renders as its PNGs do in every texture the modes use', async () => {
    const results: Record<string, { original: Shot; mockup: Shot; textures: TextureReport[] }> = {};
    for (const choice of ['astc4x4', 'bc7', 'off'] as const) {
      const { page, log } = await open(`object=kimono&gpuCopies=${choice}`);
      const original = await shot(page, `${choice}-original`);
      await page.evaluate(() => window.fadeatlas.setMode('mockup'));
      const mockup = await shot(page, `${choice}-mockup`);
      results[choice] = { original, mockup, textures: await textures(page) };
      expect(log.errors, choice).toEqual([]);
      // No transcoder: nothing from decoders/basis, and the copies came from the object's folder.
      expect(log.requests.filter((u) => u.includes('decoders/basis/'))).toEqual([]);
      const ktx2 = log.requests.filter((u) => u.endsWith('.ktx2')).map((u) => u.slice(u.lastIndexOf('/') + 1));
      if (choice === 'off') expect(ktx2).toEqual([]);
      else expect(ktx2).toContain(`atlas.${choice}.ktx2`);
      const alert = await page.locator('[role="alert"]').first().textContent().catch(() => '');
      expect(alert ?? '', 'no fallback note').not.toMatch(/compressed texture/);
      await page.context().close();
    }
    const byName = (choice: string, re: RegExp) => results[choice].textures.find((t) => re.test(t.name));
    expect(byName('astc4x4', /^atlas .*\(astc4x4\)$/), 'the atlas is the ASTC copy').toBeTruthy();
    expect(byName('bc7', /^atlas .*\(bc7\)$/), 'the atlas is the BC7 copy').toBeTruthy();
    expect(byName('off', /^atlas atlas\.png$/), 'the atlas is the PNG').toBeTruthy();
    for (const role of ['diffuse', 'specular', 'roughness']) {
      expect(byName('astc4x4', new RegExp(`^mockups ${role} .*GPU copy`)), role).toBeTruthy();
      expect(byName('off', new RegExp(`^mockups ${role} \\(3 layers\\)$`)), role).toBeTruthy();
    }
    // A quarter of the GPU memory: 1 byte per texel against 4 (both with full mip chains).
    const atlasAuto = byName('astc4x4', /^atlas /)!.bytes;
    const atlasPng = byName('off', /^atlas /)!.bytes;
    expect(atlasAuto / atlasPng).toBeCloseTo(0.25, 2);
    // Visitor mode keeps no CPU pixels of any texture once it is on the GPU.
    for (const choice of ['astc4x4', 'off'] as const) {
      for (const t of results[choice].textures) {
        expect(t.cpuBytes, `${choice}: ${t.name} CPU bytes`).toBe(0);
        // Drawn on the GPU (the gallery environment's PMREM, issue 18): never had CPU pixels to release.
        if (t.renderTarget) continue;
        expect(t.released, `${choice}: ${t.name} released`).toBe(true);
        expect(t.bytes, `${choice}: ${t.name} keeps its GPU estimate`).toBeGreaterThan(0);
      }
    }
    for (const choice of ['astc4x4', 'bc7'] as const) {
      for (const mode of ['original', 'mockup'] as const) {
        const d = difference(results.off[mode], results[choice][mode]);
        console.log(`${choice} vs PNG, ${mode}: mean |Δ| ${d.meanAbs.toFixed(3)}/255, pixels off by >24: ${(100 * d.farShare).toFixed(3)} %`);
        // UASTC costs a mean ΔE00 of ~0.1 on the atlas (the bake's report): well under 0.5/255 on screen.
        expect(d.meanAbs, `${choice} ${mode}`).toBeLessThan(0.5);
        expect(d.farShare, `${choice} ${mode}`).toBeLessThan(0.002);
      }
    }
    // The measure sees a real change: the same view in another mode.
    const control = difference(results.off.original, results.off.mockup);
    console.log(`control (original vs mockup mode): mean |Δ| ${control.meanAbs.toFixed(3)}/255, far ${(100 * control.farShare).toFixed(2)} %`);
    expect(control.meanAbs).toBeGreaterThan(0.5);
    expect(control.farShare).toBeGreaterThan(0.002);
  });

  it('a broken GPU copy is replaced by its image with a note naming the field; the object opens and draws', async () => {
    const folder = join(temp, 'kimono-broken-copy');
    cpSync(new URL('kimono', datasets), folder, { recursive: true });
    writeFileSync(join(folder, 'atlas.astc4x4.ktx2'), new Uint8Array(300).fill(7));
    // Asked for by name: on this software renderer the default would not fetch a copy at all.
    const { page, log } = await open('object=dress&gpuCopies=astc4x4');
    await page.setInputFiles('#open-files', folder);
    await page.waitForFunction(() => window.fadeatlas.getState().objectId === 'kimono' && window.fadeatlas.getState().state === 'ready', undefined, { timeout: 60_000 });
    const alert = (await page.locator('[role="alert"]').first().textContent()) ?? '';
    expect(alert).toContain('model.atlas.gpu.astc4x4 (atlas.astc4x4.ktx2)');
    expect(alert).toContain('is not a readable KTX2 file');
    expect(alert).toContain('atlas.png is used instead');
    const names = (await textures(page)).map((t) => t.name);
    expect(names).toContain('atlas atlas.png');
    expect(names.some((n) => /mockups diffuse .*GPU copy/.test(n)), 'the other copies still load').toBe(true);
    expect(log.errors).toEqual([]);
    await page.context().close();
  });
});
