// Issue 18: the bench's switch between original mode as it was before the sheen and the gallery
// environment (`plain`: no sheen layer compiled, environment 0, the ambient term back) and with both
// (the object's sheen, or a silk-like one where it states none, and the default environment).
import type { Page } from 'playwright-core';

/**
 * `environment` apart from the sheen: for a breakdown. Materials are reached through debug().objectRoot after the state change, so viewSync does not put
 * the features back until the next change.
 */
export async function setSheenAndEnvironment(page: Page, on: boolean, environment = on): Promise<void> {
  await page.evaluate(async ({ on, environment }) => {
    const api = window.fadeatlas as unknown as { setLight(l: { environment?: number }): void; frame(): Promise<void>; debug(): { objectRoot: { traverse(fn: (o: unknown) => void): void } | null } };
    api.setLight({ environment: environment ? undefined : 0 });
    await api.frame();
    api.debug().objectRoot?.traverse((o) => {
      const m = (o as { material?: { isFugitiveMaterial?: boolean; setFeatures(f: { sheen: boolean }): void; uniforms: { fibreSheen: { value: { x: number; y: number; z: number; w: number; set(...v: number[]): void } } } } }).material;
      if (!m?.isFugitiveMaterial) return;
      m.setFeatures({ sheen: on });
      const s = m.uniforms.fibreSheen.value;
      if (on && Math.max(s.x, s.y, s.z) === 0) s.set(0.3, 0.3, 0.3, 0.35);
    });
  }, { on, environment });
}

/** Issue 14: today's mode with or without RELIGHT_SCAN, set on the materials after the state change (as above). */
export async function setRelightScan(page: Page, on: boolean): Promise<void> {
  await page.evaluate(async (on) => {
    const api = window.fadeatlas as unknown as { frame(): Promise<void>; debug(): { objectRoot: { traverse(fn: (o: unknown) => void): void } | null } };
    await api.frame();
    api.debug().objectRoot?.traverse((o) => {
      const m = (o as { material?: { isFugitiveMaterial?: boolean; setFeatures(f: { relightScan: boolean }): void } }).material;
      if (m?.isFugitiveMaterial) m.setFeatures({ relightScan: on });
    });
  }, on);
}
