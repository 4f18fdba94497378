// Soft vertical folds of hanging fabric: a sinusoid across the panel whose amplitude grows towards
// the hem. The same phase drives the mesh displacement, the baked ambient occlusion and the lower
// light exposure inside the folds, so shading and fading agree with the geometry.

export interface FoldSpec {
  /** Wavelength of the folds across the fabric, metres. */
  readonly wavelengthM: number;
  /** Displacement amplitude at the top and the bottom of the panel, metres. */
  readonly amplitudeTopM: number;
  readonly amplitudeBottomM: number;
  readonly phaseRad: number;
}

/** Displacement along the outward normal (metres) at fabric coordinates (xM across, t down 0..1). */
export function foldDisplacementM(f: FoldSpec, xM: number, t: number): number {
  return foldAmplitudeM(f, t) * Math.sin((2 * Math.PI * xM) / f.wavelengthM + f.phaseRad);
}

export function foldAmplitudeM(f: FoldSpec, t: number): number {
  return f.amplitudeTopM + (f.amplitudeBottomM - f.amplitudeTopM) * t;
}

/** 0 on a fold's crest, 1 deep in its trough, weighted by how deep the fold is (0..1 of 3 cm). */
export function foldHollow(f: FoldSpec, xM: number, t: number): number {
  const depth = Math.min(1, foldAmplitudeM(f, t) / 0.03);
  return depth * 0.5 * (1 - Math.sin((2 * Math.PI * xM) / f.wavelengthM + f.phaseRad));
}
