// A perceptually ordered colour scale for abundance and RMSE maps (a five-stop approximation of
// viridis, van der Walt & Smith 2015), and the map → canvas painting with a legend bar.

const STOPS: readonly [number, number, number][] = [
  [68, 1, 84],
  [59, 82, 139],
  [33, 145, 140],
  [94, 201, 98],
  [253, 231, 37],
];

/** Scale colour of t in 0..1 (clamped), written into out[o..o+2]. */
export function scaleColourInto(t: number, out: Uint8ClampedArray, o: number): void {
  const x = (t < 0 ? 0 : t > 1 ? 1 : t) * (STOPS.length - 1);
  const i = Math.min(STOPS.length - 2, Math.floor(x));
  const f = x - i;
  const a = STOPS[i];
  const b = STOPS[i + 1];
  out[o] = a[0] + (b[0] - a[0]) * f;
  out[o + 1] = a[1] + (b[1] - a[1]) * f;
  out[o + 2] = a[2] + (b[2] - a[2]) * f;
}

/**
 * A canvas showing values[p * stride + offset] for the width x height map, scaled from `lo` to
 * `hi`, with a legend bar and its end labels underneath.
 */
export function mapCanvas(
  values: Float32Array, stride: number, offset: number, width: number, height: number,
  lo: number, hi: number, title: string, format: (x: number) => string,
): HTMLElement {
  const figure = document.createElement('figure');
  figure.className = 'curator-map';
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d')!;
  const img = ctx.createImageData(width, height);
  const span = hi - lo || 1;
  for (let p = 0; p < width * height; p++) {
    scaleColourInto((values[p * stride + offset] - lo) / span, img.data, p * 4);
    img.data[p * 4 + 3] = 255;
  }
  ctx.putImageData(img, 0, 0);
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', `${title}, ${format(lo)} to ${format(hi)}`);
  const legend = document.createElement('canvas');
  legend.className = 'curator-legend';
  legend.width = 64;
  legend.height = 1;
  const lctx = legend.getContext('2d')!;
  const bar = lctx.createImageData(64, 1);
  for (let i = 0; i < 64; i++) {
    scaleColourInto(i / 63, bar.data, i * 4);
    bar.data[i * 4 + 3] = 255;
  }
  lctx.putImageData(bar, 0, 0);
  const caption = document.createElement('figcaption');
  const name = document.createElement('span');
  name.textContent = title;
  const ends = document.createElement('span');
  ends.className = 'curator-legend-ends';
  const l = document.createElement('span');
  l.textContent = format(lo);
  const h = document.createElement('span');
  h.textContent = format(hi);
  ends.append(l, legend, h);
  caption.append(name, ends);
  figure.append(canvas, caption);
  return figure;
}
