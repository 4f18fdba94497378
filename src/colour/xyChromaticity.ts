// Conversions between CIE XYZ and xy chromaticity, used for white points and light colours.
import type { Vec2, Vec3, Vec3Like } from './vec3';

/** XYZ with the given luminance Y (default 100) from chromaticity x, y. */
export function xyToXyz(xy: ArrayLike<number>, luminanceY = 100): Vec3 {
  const x = xy[0], y = xy[1];
  if (!(y > 0)) throw new RangeError(`xyToXyz: chromaticity y must be > 0, got ${y}`);
  return [(x / y) * luminanceY, luminanceY, ((1 - x - y) / y) * luminanceY];
}

/** Chromaticity x, y of an XYZ; black (X+Y+Z = 0) has no chromaticity and throws. */
export function xyzToXy(xyz: Vec3Like): Vec2 {
  const sum = xyz[0] + xyz[1] + xyz[2];
  if (sum === 0 || !Number.isFinite(sum)) throw new RangeError('xyzToXy: X + Y + Z must be finite and non-zero');
  return [xyz[0] / sum, xyz[1] / sum];
}
