// Renders the scanned-today texture atlas: every chart texel is mapped back to its cloth point,
// the surface model says what was dyed there and how much light it had, the rich world fades its
// dyes by that dose at the cloth's own rate there and ages its substrate, and the capture colour of
// the cloth, shaded as the scan bakes it, is written in sRGB.
import type { AtlasLayout } from './atlasLayout';
import { linearToSrgb8 } from './captureColour';
import type { FabricSample, Garment } from './garment';
import { Prng } from './prng';
import type { RichCapture } from './richCapture';
import type { RichWorld } from './richWorld';

/** Neutral dark grey outside the charts: no hue, below every region's value range. */
export const ATLAS_BACKGROUND_SRGB8 = 28;

export interface AtlasProbe {
  x: number;
  y: number;
  panel: string;
  s: number;
  t: number;
  label: number;
  exposure: number;
  shading: number;
  /** Fibre-state areas as made. */
  abundance0: number[];
  /** The cloth's fading-rate multiplier there and its dose today (lx h). */
  rateMultiplier: number;
  doseLuxHours: number;
}

export interface AtlasResult {
  rgb: Uint8Array;
  /** Truth label per texel (0 outside charts and for unsegmented cloth). */
  labels: Uint8Array;
  /** Relative light exposure per texel, 0 outside charts. */
  exposure: Float32Array;
  /** The cloth's fading-rate multiplier per texel, 0 outside charts. */
  rate: Float32Array;
  /** 1 inside a chart. */
  coverage: Uint8Array;
  probes: AtlasProbe[];
}

export function renderAtlas(garment: Garment, layout: AtlasLayout, world: RichWorld, camera: RichCapture, seed: number, probeCount: number): AtlasResult {
  const n = layout.sizePx;
  const nE = garment.endmembers.length;
  const rgb = new Uint8Array(n * n * 3).fill(ATLAS_BACKGROUND_SRGB8);
  const labels = new Uint8Array(n * n);
  const exposure = new Float32Array(n * n);
  const rate = new Float32Array(n * n);
  const coverage = new Uint8Array(n * n);
  const sample: FabricSample = { abundance0: new Float64Array(nE), exposure: 0, shading: 1, label: 0 };
  const lin = new Float64Array(3);
  const footprintMm = layout.texelM * 1000;
  const doseToday = world.spec.doseTodayLuxHours;
  garment.panels.forEach((panel, pi) => {
    const c = layout.charts[pi];
    for (let y = c.y0; y < c.y0 + c.h; y++) {
      const t = (y + 0.5 - c.y0) / c.h;
      for (let x = c.x0; x < c.x0 + c.w; x++) {
        const s = (x + 0.5 - c.x0) / c.w;
        garment.surface.sample(pi, s, t, footprintMm, sample);
        const m = world.rateMultiplierAt(pi, s * panel.widthM * 1000, t * panel.heightM * 1000);
        camera.mixLinear(sample.abundance0, sample.exposure * doseToday, m, sample.shading, lin);
        const k = y * n + x;
        rgb[k * 3] = linearToSrgb8(lin[0]);
        rgb[k * 3 + 1] = linearToSrgb8(lin[1]);
        rgb[k * 3 + 2] = linearToSrgb8(lin[2]);
        labels[k] = sample.label;
        exposure[k] = sample.exposure;
        rate[k] = m;
        coverage[k] = 1;
      }
    }
  });
  // Probe texels for the physics tests: their true state, to be recomputed independently.
  const rng = new Prng(seed ^ 0x5eed);
  const probes: AtlasProbe[] = [];
  for (let i = 0; i < probeCount; i++) {
    const pi = Math.floor(rng.next() * garment.panels.length);
    const c = layout.charts[pi];
    const x = c.x0 + Math.floor(rng.next() * c.w);
    const y = c.y0 + Math.floor(rng.next() * c.h);
    const s = (x + 0.5 - c.x0) / c.w;
    const t = (y + 0.5 - c.y0) / c.h;
    garment.surface.sample(pi, s, t, footprintMm, sample);
    const panel = garment.panels[pi];
    probes.push({
      x, y, panel: panel.id, s, t,
      label: sample.label, exposure: sample.exposure, shading: sample.shading,
      abundance0: Array.from(sample.abundance0),
      rateMultiplier: world.rateMultiplierAt(pi, s * panel.widthM * 1000, t * panel.heightM * 1000),
      doseLuxHours: sample.exposure * doseToday,
    });
  }
  return { rgb, labels, exposure, rate, coverage, probes };
}
