// Issue 15, item 6, in the curator: the workbench shows the plausibility warnings for the open
// object, computed in the browser from what it loaded (src/ui/curator/plausibilityPanel.ts, the
// same checks as `fadeatlas validate`). The dress served with metresPerUnit 0.01 (a 1.5 m dress
// read as 1.5 cm) must warn with the size found; served with the kimono's hyperspectral detail (a
// cube of another object) it must flag the detail's colour; the dress as it is must not warn.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { openPage, useChromium, waitForReady } from './chromium';

const chromium = useChromium({ beforeAll, afterAll });

async function plausibilityText(metresPerUnit: number | null, kimonoDetail = false): Promise<string> {
  const { page, log } = await openPage(chromium.browser, 'about:blank', { width: 900, height: 600 });
  if (kimonoDetail) {
    await page.route('**/datasets/dress/hsi/detail.*', async (route) => {
      const name = new URL(route.request().url()).pathname.split('/').pop()!;
      await route.fulfill({ body: readFileSync(new URL(`../../public/datasets/kimono/hsi/${name}`, import.meta.url)), contentType: 'application/octet-stream' });
    });
  }
  if (metresPerUnit !== null) {
    await page.route('**/datasets/dress/object.json', async (route) => {
      const json = (await (await route.fetch()).json()) as { model: { metresPerUnit?: number } };
      json.model.metresPerUnit = metresPerUnit;
      await route.fulfill({ contentType: 'application/json', body: JSON.stringify(json) });
    });
  }
  await page.goto(`${chromium.baseUrl}?object=dress&curator=1`);
  await waitForReady(page);
  const t0 = Date.now();
  // The size and UV findings show at once; the detail's colour once the panel has read its cube.
  await page.waitForFunction(() => !/^$|checking the hyperspectral detail/.test(document.querySelector('.curator-plausibility')?.textContent ?? ''), undefined, { timeout: 120_000 }).catch(async (e: Error) => {
    throw new Error(`${e.message}; page errors: ${log.errors.join(' | ')}; alert: ${await page.evaluate(() => document.getElementById('alert')?.textContent ?? '')}; curator: ${await page.evaluate(() => document.querySelector('.curator')?.textContent?.slice(0, 300) ?? 'none')}`);
  });
  const text = await page.evaluate(() => document.querySelector('.curator-plausibility')?.textContent ?? '');
  console.log(`after ${((Date.now() - t0) / 1000).toFixed(1)} s, metresPerUnit ${metresPerUnit ?? 'as is'}${kimonoDetail ? ', the kimono\'s detail' : ''}: ${text} | ${await page.evaluate(() => [...document.querySelectorAll('.curator-plausibility-figures div')].map((d) => d.textContent).join('; '))}`);
  expect(log.errors).toEqual([]);
  await page.context().close();
  return text;
}

describe('the curator shows plausibility warnings', () => {
  it('an implausible metresPerUnit and a detail of another object warn; the dress as it is does not', async () => {
    const scaled = await plausibilityText(0.01);
    expect(scaled).toMatch(/warning: model\.metresPerUnit: the model is 0\.0\d+ m across \([\d.]+ file units x metresPerUnit 0\.01\); a garment is 0\.2-3 m/);
    const swapped = await plausibilityText(null, true);
    expect(swapped).toMatch(/warning: hyperspectral\[0\]: the detail "detail" today .* differs from its region "ground" in the atlas .* by CIEDE2000 [\d.]+, more than 10/);
    expect(swapped).not.toContain('model.metresPerUnit');
    const plain = await plausibilityText(null);
    expect(plain).toBe('no plausibility warnings');
  });
});
