// Finds the system Chromium and launches it headless for the e2e tests. Never skips: a missing
// browser is an error that says how to install one.
import { existsSync } from 'node:fs';
import { chromium, type Browser, type Page } from 'playwright-core';
import { inject } from 'vitest';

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
  // The load event of a heavy page on a loaded 2-core machine can take longer than Playwright's 30 s.
  await page.goto(url, { timeout: 120_000 });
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

export interface OpenOptions {
  viewport?: { width: number; height: number };
  /** Runs in the page before any of its scripts (instrumentation). */
  init?: () => void;
}

export interface ChromiumSession {
  /** The browser launched for this test file (valid inside tests and hooks). */
  readonly browser: Browser;
  /** The built app's URL (from globalSetup). */
  readonly baseUrl: string;
  /** Opens `baseUrl?query` in a fresh context and waits for the page to be ready; page errors are kept in `errorsOf(page)`. */
  open(query: string, options?: OpenOptions): Promise<Page>;
}

const pageErrors = new WeakMap<Page, string[]>();

/** The page errors recorded since `open` (uncaught exceptions on the page). */
export function errorsOf(page: Page): string[] {
  return pageErrors.get(page) ?? [];
}

/**
 * The e2e files' shared browser set-up: launches Chromium before the file's tests and closes it after.
 * Pass Vitest's hooks so the helper registers them in the calling file.
 */
export function useChromium(
  hooks: { beforeAll(fn: () => Promise<void>, timeout?: number): void; afterAll(fn: () => Promise<void>): void },
  options: { args?: string[]; viewport?: { width: number; height: number } } = {},
): ChromiumSession {
  let browser: Browser | undefined;
  const baseUrl = inject('baseUrl');
  hooks.beforeAll(async () => {
    browser = await launchChromium(options.args ?? []);
  });
  hooks.afterAll(async () => {
    await browser?.close();
  });
  return {
    get browser(): Browser {
      if (!browser) throw new Error('useChromium: the browser is used before beforeAll ran');
      return browser;
    },
    baseUrl,
    async open(query, opened = {}) {
      if (!browser) throw new Error('useChromium: the browser is used before beforeAll ran');
      const viewport = opened.viewport ?? options.viewport ?? { width: 640, height: 480 };
      const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
      const page = await context.newPage();
      if (opened.init) await page.addInitScript(opened.init);
      const errors: string[] = [];
      pageErrors.set(page, errors);
      page.on('pageerror', (e) => errors.push(String(e)));
      await page.goto(`${baseUrl}?${query}`, { waitUntil: 'commit' });
      await waitForReady(page);
      return page;
    },
  };
}

export interface SharedPage {
  /**
   * A page showing listed object `id`, ready, with no alert, in the view the page opened with
   * (original mode, today, no comparison, the first light and adaptation). The first call opens
   * it; later calls reuse it and switch objects with `loadObject`, which skips what every page
   * open costs again (the gallery environment's prefiltering, shader compiles, the app's boot).
   */
  get(id: string): Promise<Page>;
  /** Closes the page now (tests that must see a fresh page open do not use this helper). */
  close(): Promise<void>;
}

/**
 * One page for a file's tests that only need a demo object open and put back what they change
 * (or leave only what `get` resets). Register it after useChromium; it closes in afterAll.
 */
export function useSharedPage(
  session: ChromiumSession,
  hooks: { afterAll(fn: () => Promise<void>): void },
  options: { viewport?: { width: number; height: number }; query?: string } = {},
): SharedPage {
  let opened: Promise<{ page: Page; initial: { light: unknown; adaptation: unknown } }> | undefined;
  const close = async (): Promise<void> => {
    const o = opened;
    opened = undefined;
    if (o) await (await o).page.context().close();
  };
  hooks.afterAll(close);
  return {
    async get(id) {
      if (!opened) {
        opened = (async () => {
          const page = await session.open(`object=${encodeURIComponent(id)}${options.query ? `&${options.query}` : ''}`, { viewport: options.viewport });
          const initial = await page.evaluate(() => {
            const s = window.fadeatlas.getState();
            return { light: s.light, adaptation: s.adaptation };
          });
          return { page, initial };
        })();
      }
      const { page, initial } = await opened;
      await page.evaluate(async ({ id, initial }) => {
        const api = window.fadeatlas;
        const alert = document.getElementById('alert');
        const s = api.getState();
        if (s.objectId !== id || s.state !== 'ready' || (alert && !alert.hidden)) await api.loadObject(id);
        api.setCompare(null);
        api.setMode('original', { diffuseOnly: false, overlay: false });
        api.setTime(0);
        api.setLight(initial.light as Parameters<typeof api.setLight>[0]);
        api.setAdaptation(initial.adaptation as Parameters<typeof api.setAdaptation>[0]);
        (document.activeElement as HTMLElement | null)?.blur();
        await api.frame();
      }, { id, initial });
      const state = await page.evaluate(() => ({ ...window.fadeatlas.getState(), alert: !document.getElementById('alert')?.hidden }));
      if (state.objectId !== id || state.state !== 'ready' || state.alert) {
        throw new Error(`shared page: ${id} is not shown ready (${state.objectId}, ${state.state}, ${state.errors.join('; ')})`);
      }
      return page;
    },
    close,
  };
}
