// Pixels of a width x height image whose centres (x + 0.5, y + 0.5) lie inside a polygon,
// by the even-odd rule, as y * width + x in raster order. Scanline crossing, so the cost is
// per row and edge rather than per pixel and edge.

export function polygonPixels(width: number, height: number, polygon: readonly (readonly [number, number])[]): Uint32Array {
  if (polygon.length < 3) throw new Error(`a polygon needs at least 3 vertices, got ${polygon.length}`);
  const found: number[] = [];
  const crossings: number[] = [];
  let minY = Infinity;
  let maxY = -Infinity;
  for (const [, y] of polygon) {
    minY = Math.min(minY, y);
    maxY = Math.max(maxY, y);
  }
  const rowStart = Math.max(0, Math.floor(minY - 0.5));
  const rowEnd = Math.min(height - 1, Math.ceil(maxY - 0.5));
  for (let row = rowStart; row <= rowEnd; row++) {
    const cy = row + 0.5;
    crossings.length = 0;
    for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
      const [xi, yi] = polygon[i];
      const [xj, yj] = polygon[j];
      // Half-open on y so a vertex on the scanline is counted once.
      if (yi > cy !== yj > cy) crossings.push(xi + ((cy - yi) * (xj - xi)) / (yj - yi));
    }
    crossings.sort((p, q) => p - q);
    for (let c = 0; c + 1 < crossings.length; c += 2) {
      // Centres strictly left of the entering crossing are outside; x + 0.5 >= left is inside.
      const first = Math.max(0, Math.ceil(crossings[c] - 0.5));
      const last = Math.min(width - 1, Math.ceil(crossings[c + 1] - 0.5) - 1);
      for (let x = first; x <= last; x++) found.push(row * width + x);
    }
  }
  return Uint32Array.from(found);
}
