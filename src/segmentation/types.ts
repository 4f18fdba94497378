// Shared types of the segmentation module: HSV rule boxes (paper eq. 1), region rules with a
// priority, and the progress / abort hooks that let a Worker or the CLI drive long runs.

/**
 * One box of paper eq. 1. Hue in degrees [0, 360]; a box with `h[0] > h[1]` wraps through 0/360
 * (e.g. `[340, 20]` is red). Saturation and value in 0..1. All bounds are inclusive.
 */
export interface HsvBox {
  h: [number, number];
  s: [number, number];
  v: [number, number];
}

/** A region is the union of its boxes; where regions overlap the higher `priority` wins (ties: earlier rule). */
export interface RegionRule {
  id: string;
  boxes: HsvBox[];
  priority: number;
}

/** 8-bit RGBA texels, 4 bytes each (a canvas ImageData's Uint8ClampedArray works as well). */
export type RgbaBytes = Uint8Array | Uint8ClampedArray;

/** Plain-object abort flag (a Worker can set it from a message handler between stages). */
export interface AbortFlag {
  aborted: boolean;
}

/** `fraction` in 0..1 of the whole job; `stage` names the step running now. */
export type ProgressCallback = (fraction: number, stage: string) => void;

/** Thrown by the long-running functions when their `signal.aborted` is seen set. */
export class SegmentationAbortedError extends Error {
  constructor(stage: string) {
    super(`segmentation aborted during "${stage}"`);
    this.name = 'SegmentationAbortedError';
  }
}
