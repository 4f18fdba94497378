// The curator workbench cleans up after itself: mounting and unmounting it 20 times leaves no event
// listener on anything still in the page, no observed element, no subscription to the app state,
// the viewer's frames or object changes. Listeners and observers are counted by instrumenting
// EventTarget and ResizeObserver before the page's own scripts run.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { errorsOf, useChromium } from './chromium';

const chromium = useChromium({ beforeAll, afterAll });

interface Counts {
  listeners: number;
  observed: number;
  store: number;
  frame: number;
  object: number;
}

declare global {
  interface Window {
    __teardownCounts?: () => { listeners: number; observed: number };
  }
}

function instrument(): void {
  type Entry = { t: EventTarget; type: string; fn: unknown; capture: boolean };
  const entries: Entry[] = [];
  const captureOf = (o: unknown): boolean => (typeof o === 'boolean' ? o : !!(o as { capture?: boolean } | undefined)?.capture);
  const add = EventTarget.prototype.addEventListener;
  const remove = EventTarget.prototype.removeEventListener;
  EventTarget.prototype.addEventListener = function (this: EventTarget, type: string, fn: unknown, opts?: unknown) {
    const once = typeof opts === 'object' && !!(opts as { once?: boolean } | null)?.once;
    const capture = captureOf(opts);
    if (fn && !once && !entries.some((e) => e.t === this && e.type === type && e.fn === fn && e.capture === capture)) entries.push({ t: this, type, fn, capture });
    return add.call(this, type, fn as EventListener, opts as AddEventListenerOptions);
  } as typeof add;
  EventTarget.prototype.removeEventListener = function (this: EventTarget, type: string, fn: unknown, opts?: unknown) {
    const capture = captureOf(opts);
    const i = entries.findIndex((e) => e.t === this && e.type === type && e.fn === fn && e.capture === capture);
    if (i >= 0) entries.splice(i, 1);
    return remove.call(this, type, fn as EventListener, opts as EventListenerOptions);
  } as typeof remove;
  const Native = window.ResizeObserver;
  let observed = 0;
  window.ResizeObserver = class extends Native {
    private targets = new Set<Element>();
    override observe(target: Element, options?: ResizeObserverOptions): void {
      if (!this.targets.has(target)) observed++;
      this.targets.add(target);
      super.observe(target, options);
    }
    override unobserve(target: Element): void {
      if (this.targets.delete(target)) observed--;
      super.unobserve(target);
    }
    override disconnect(): void {
      observed -= this.targets.size;
      this.targets.clear();
      super.disconnect();
    }
  };
  window.__teardownCounts = () => ({
    // Listeners on what is still part of the page (an element removed with the panel is garbage).
    listeners: entries.filter((e) => e.t === window || e.t === document || (e.t instanceof Node && e.t.isConnected)).length,
    observed,
  });
}

async function counts(page: Page): Promise<Counts> {
  return page.evaluate(() => ({ ...window.__teardownCounts!(), ...window.fadeatlas.debug.subscriptions() }));
}

describe('curator teardown', () => {
  it('mounting and unmounting the workbench 20 times leaves nothing behind', async () => {
    const page = await chromium.open('object=dress&curator=1', { viewport: { width: 1280, height: 720 }, init: instrument });
    // The page is ready before the lazily imported workbench has mounted: wait for it.
    await page.evaluate(() => window.fadeatlas.ready);
    await page.waitForFunction(() => !!window.fadeatlasCurator);
    const mounted = await counts(page);
    await page.evaluate(() => window.fadeatlas.debug.unmountCurator());
    expect(await page.evaluate(() => document.querySelector('aside.curator') === null && window.fadeatlasCurator === undefined)).toBe(true);
    const baseline = await counts(page);
    // The counting sees the workbench: mounted, it holds listeners, observers and subscriptions.
    expect(mounted.listeners).toBeGreaterThan(baseline.listeners);
    expect(mounted.observed).toBeGreaterThan(baseline.observed);
    expect(mounted.object).toBeGreaterThan(baseline.object);
    expect(mounted.frame).toBeGreaterThan(baseline.frame);
    for (let i = 0; i < 20; i++) {
      await page.evaluate(async () => {
        await window.fadeatlas.debug.mountCurator();
        window.fadeatlas.debug.unmountCurator();
      });
    }
    expect(await counts(page)).toEqual(baseline);
    // Mounted once more it works as before (its panel and debug hook are back).
    await page.evaluate(() => window.fadeatlas.debug.mountCurator());
    expect(await page.evaluate(() => window.fadeatlasCurator?.regions().length ?? 0)).toBeGreaterThan(0);
    // Parts of the workbench finish mounting after mountCurator() resolves (lazily read files, the
    // plausibility check): on a loaded machine the count right after it can still be short.
    await expect.poll(() => counts(page), { timeout: 60_000 }).toEqual(mounted);
    expect(errorsOf(page)).toEqual([]);
    await page.context().close();
  });
});
