// Colourfulness metric of Hasler & Suesstrunk 2003 ("Measuring colourfulness in natural images"),
// the paper's evaluation figure, over an RGBA byte image, optionally restricted to a mask.
//
// rg = R − G, yb = (R + G)/2 − B on 0–255 values; M = sqrt(σrg² + σyb²) + 0.3·sqrt(μrg² + μyb²)
// with population standard deviations. rg and 2·yb are integers, so their sums and sums of squares
// accumulate exactly in float64 up to ~34 million counted pixels (2·yb² ≤ 510², 510²·34e6 < 2^53);
// the variance is then formed once from exact sums, which avoids the cancellation that plagues
// naive float sums, and larger images only lose the last bits.

/**
 * Colourfulness M of an RGBA8 image (row-major, 4 bytes per pixel; alpha ignored). mask, if given,
 * has one byte per pixel and only non-zero pixels are counted. No counted pixel → 0.
 */
export function colourfulness(
  rgba: Uint8Array | Uint8ClampedArray,
  width: number,
  height: number,
  mask?: ArrayLike<number>,
): number {
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 0 || height < 0) {
    throw new RangeError(`colourfulness: width and height must be non-negative integers, got ${width}×${height}`);
  }
  const pixelCount = width * height;
  if (rgba.length < pixelCount * 4) {
    throw new RangeError(`colourfulness: rgba has ${rgba.length} bytes, a ${width}×${height} RGBA image needs ${pixelCount * 4}`);
  }
  if (mask && mask.length < pixelCount) {
    throw new RangeError(`colourfulness: mask has ${mask.length} bytes, needs one per pixel (${pixelCount})`);
  }
  let n = 0;
  let sumRg = 0;
  let sumRg2 = 0;
  let sumYb2x = 0; // sum of 2·yb
  let sumYb2xSq = 0; // sum of (2·yb)²
  for (let p = 0, i = 0; p < pixelCount; p++, i += 4) {
    if (mask && mask[p] === 0) continue;
    const r = rgba[i];
    const g = rgba[i + 1];
    const rg = r - g;
    const yb2 = r + g - 2 * rgba[i + 2];
    n++;
    sumRg += rg;
    sumRg2 += rg * rg;
    sumYb2x += yb2;
    sumYb2xSq += yb2 * yb2;
  }
  if (n === 0) return 0;
  const meanRg = sumRg / n;
  const meanYb = sumYb2x / (2 * n);
  const varRg = Math.max(0, (sumRg2 - sumRg * meanRg) / n);
  const varYb = Math.max(0, (sumYb2xSq - sumYb2x * (sumYb2x / n)) / (4 * n));
  return Math.sqrt(varRg + varYb) + 0.3 * Math.sqrt(meanRg * meanRg + meanYb * meanYb);
}
