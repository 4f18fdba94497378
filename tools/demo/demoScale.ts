// Sizes for each generator scale: 'test' (fast, for the determinism tests), 'demo' (the app's
// default content) and 'paper' (benchmark size: >= 300k triangles and a 4096 x 4096 atlas).

export type DemoScaleName = 'test' | 'demo' | 'paper';

export interface DemoScale {
  readonly name: DemoScaleName;
  readonly atlasPx: number;
  readonly gutterPx: number;
  readonly targetTriangles: number;
  readonly mockupPx: number;
  readonly hsiPixelMm: number;
  readonly photoWidthPx: number;
  readonly probes: number;
}

export const DEMO_SCALES: Readonly<Record<DemoScaleName, DemoScale>> = {
  test: { name: 'test', atlasPx: 512, gutterPx: 8, targetTriangles: 4000, mockupPx: 128, hsiPixelMm: 2.5, photoWidthPx: 320, probes: 64 },
  demo: { name: 'demo', atlasPx: 2048, gutterPx: 12, targetTriangles: 40000, mockupPx: 512, hsiPixelMm: 1.25, photoWidthPx: 800, probes: 256 },
  paper: { name: 'paper', atlasPx: 4096, gutterPx: 16, targetTriangles: 330000, mockupPx: 1024, hsiPixelMm: 0.25, photoWidthPx: 1200, probes: 256 },
};

export function isDemoScaleName(s: string): s is DemoScaleName {
  return s === 'test' || s === 'demo' || s === 'paper';
}
