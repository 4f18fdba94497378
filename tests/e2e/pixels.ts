// Pixel measures the browser tests share.
import { decode } from 'fast-png';

export interface DecodedShot {
  data: ArrayLike<number>;
  width: number;
  height: number;
  channels: number;
}

/**
 * Fraction of pixels that differ from the top-left pixel (a corner is background) by more than a
 * few levels summed over R, G and B: how much of the frame something was drawn on.
 */
export function drawnFraction(shot: DecodedShot | Uint8Array): number {
  const img = shot instanceof Uint8Array ? (decode(shot) as unknown as DecodedShot) : shot;
  const { data: d, channels: ch } = img;
  let drawn = 0;
  for (let i = 0; i < img.width * img.height; i++) {
    const k = i * ch;
    if (Math.abs(d[k] - d[0]) + Math.abs(d[k + 1] - d[1]) + Math.abs(d[k + 2] - d[2]) > 12) drawn++;
  }
  return drawn / (img.width * img.height);
}
