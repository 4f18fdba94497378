// xatlas's options, the same for the CLI and the browser (xatlasjs's defaults, which are xatlas's,
// spelled out; its wrapper takes every field). The pack fits one atlas of about `resolution` texels
// a side (texelsPerUnit 0: xatlas picks the density that fills it) with `padding` texels between
// charts, the bake's gutter, so a bilinear sample at a chart's edge never reads its neighbour.

export const XATLAS_CHART_OPTIONS = {
  fixWinding: false,
  maxBoundaryLength: 0,
  maxChartArea: 0,
  maxCost: 2,
  maxIterations: 1,
  normalDeviationWeight: 2,
  normalSeamWeight: 4,
  roundnessWeight: 0.01,
  straightnessWeight: 6,
  textureSeamWeight: 0.5,
  useInputMeshUvs: false,
};

export function xatlasPackOptions(o: { resolution: number; padding: number }): Record<string, number | boolean> {
  return {
    bilinear: true,
    blockAlign: false,
    bruteForce: false,
    createImage: false,
    maxChartSize: 0,
    padding: o.padding,
    resolution: o.resolution,
    rotateCharts: true,
    rotateChartsToAxis: true,
    texelsPerUnit: 0,
  };
}
