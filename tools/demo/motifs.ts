// Resist-dyed and printed motifs as signed distances in fabric millimetres, placed on a jittered
// grid by hashing the cell, so any fabric point can be evaluated anywhere (atlas texel, HSI pixel,
// photo pixel) without a stored list. Negative distance = inside the motif.
import { hashUnit } from './prng';

/** Ring: |r - rMid| - halfWidth. */
export function ringDistanceMm(dx: number, dy: number, midRadiusMm: number, halfWidthMm: number): number {
  return Math.abs(Math.sqrt(dx * dx + dy * dy) - midRadiusMm) - halfWidthMm;
}

/** Disc: r - radius. */
export function discDistanceMm(dx: number, dy: number, radiusMm: number): number {
  return Math.sqrt(dx * dx + dy * dy) - radiusMm;
}

/** Leaf (a lens: intersection of two discs), half length along its axis, half width across. */
export function leafDistanceMm(dx: number, dy: number, angleRad: number, halfLengthMm: number, halfWidthMm: number): number {
  const c = Math.cos(angleRad);
  const s = Math.sin(angleRad);
  const u = c * dx + s * dy;
  const v = -s * dx + c * dy;
  const r = (halfLengthMm * halfLengthMm + halfWidthMm * halfWidthMm) / (2 * halfWidthMm);
  const off = r - halfWidthMm;
  const d1 = Math.sqrt(u * u + (v - off) * (v - off)) - r;
  const d2 = Math.sqrt(u * u + (v + off) * (v + off)) - r;
  return Math.max(d1, d2);
}

/** Hash helpers for one grid cell of a motif layer. */
export function cellRandom(seed: number, panel: number, cx: number, cy: number, channel: number): number {
  return hashUnit(cx * 7919 + channel, cy, seed + panel * 104729, 0x51ed);
}

/** Coverage 0..1 of a motif over a pixel footprint, from its signed distance (1-pixel linear ramp). */
export function coverageFromDistance(distanceMm: number, footprintMm: number): number {
  const c = 0.5 - distanceMm / footprintMm;
  return c <= 0 ? 0 : c >= 1 ? 1 : c;
}
