// Finds the system Chromium and launches it headless for the e2e tests. Never skips: a missing
// browser is an error that says how to install one.
import { existsSync } from 'node:fs';
import { chromium, type Browser, type Page } from 'playwright-core';

export const CHROMIUM_CANDIDATES = ['/usr/bin/chromium', '/usr/bin/chromium-browser'];

export function findChromium(): string {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) {
    if (!existsSync(fromEnv)) throw new Error(`CHROMIUM_PATH=${fromEnv} does not exist.`);
    return fromEnv;
  }
  const found = CHROMIUM_CANDIDATES.find((p) => existsSync(p));
  if (!found) {
    throw new Error(
      'Chromium was not found (looked at $CHROMIUM_PATH, ' + CHROMIUM_CANDIDATES.join(', ') + ').\n' +
        'Install it: on Debian/Ubuntu `sudo apt-get update && sudo apt-get install -y chromium`;\n' +
        'elsewhere set CHROMIUM_PATH to a Chromium or Chrome executable.',
    );
  }
  return found;
}

export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
];

export async function launchChromium(extraArgs: string[] = []): Promise<Browser> {
  return chromium.launch({
    executablePath: findChromium(),
    headless: true,
    args: [...CHROMIUM_ARGS, ...extraArgs],
  });
}

export interface PageLog {
  errors: string[];
  console: string[];
  requests: string[];
}

/** Opens a page that records console errors, page errors and every request URL. */
export async function openPage(
  browser: Browser,
  url: string,
  viewport = { width: 960, height: 600 },
): Promise<{ page: Page; log: PageLog }> {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const log: PageLog = { errors: [], console: [], requests: [] };
  page.on('pageerror', (e) => log.errors.push(String(e)));
  page.on('console', (m) => {
    log.console.push(`${m.type()}: ${m.text()}`);
    if (m.type() === 'error') log.errors.push(m.text());
  });
  page.on('request', (r) => log.requests.push(r.url()));
  await page.goto(url);
  return { page, log };
}

/** Waits until the page's state is ready (or error, which fails with the alert text). */
export async function waitForReady(page: Page, timeoutMs = 120_000): Promise<void> {
  await page.waitForFunction(
    () => ['ready', 'error'].includes(document.documentElement.dataset.state ?? ''),
    undefined,
    { timeout: timeoutMs },
  );
  const state = await page.evaluate(() => document.documentElement.dataset.state);
  if (state !== 'ready') {
    const alert = await page.evaluate(() => document.querySelector('[role="alert"]')?.textContent ?? '');
    throw new Error(`page state is ${state}: ${alert}`);
  }
}
