// Synthetic objects for the timeline tests: smooth substrate and dyed-fibre spectra, a mockup ageing
// series that fades exactly first-order, and an HSI detail whose pixels faded by a known dose. The
// fading is written out here independently of the module (per-dye survival, per fibre state).
import type { HyperCube } from '../../../src/spectral';
import { seededRandom } from '../../../src/spectral';
import type { AgeingSpectrumStep, EndmemberInput } from '../../../src/spectral/timeline';

export const BANDS = 128;
/** Cube bands that do not fall on the endmembers' 5 nm grid, as a real camera's do not. */
export const CUBE_WAVELENGTHS = Float64Array.from({ length: BANDS }, (_, b) => 400 + (600 * b) / (BANDS - 1));
export const GRID_5NM = Float64Array.from({ length: 121 }, (_, i) => 400 + 5 * i);

const gauss = (w: number, c: number, s: number): number => Math.exp(-0.5 * ((w - c) / s) ** 2);

/** A spectrum that is exactly linear between 5 nm samples, so resampling to the cube is exact. */
export function onGrid(f: (w: number) => number): Float64Array {
  return Float64Array.from(GRID_5NM, f);
}

export const substrate = onGrid((w) => 0.82 - 0.18 * Math.exp(-(w - 400) / 35));
export const turquoise = onGrid((w) => 0.82 * (1 - 0.85 * gauss(w, 620, 45) - 0.3 * gauss(w, 430, 30)) * (w > 720 ? 1 : 0.97 + 0.03 * (w - 400) / 320));
export const yellowFibre = onGrid((w) => 0.8 * (1 - 0.8 * gauss(w, 430, 40)) + 0.02);
export const indigoFibre = onGrid((w) => 0.78 * (1 - 0.75 * gauss(w, 640, 55)) + 0.03);
export const greenFibre = onGrid((w) => 0.75 * (1 - 0.8 * gauss(w, 430, 40)) * (1 - 0.7 * gauss(w, 640, 55)) + 0.02);
export const redEmblem = onGrid((w) => 0.1 + 0.7 / (1 + Math.exp(-(w - 600) / 15)));

/** Rate constants per lux hour. */
export const K_TURQUOISE = 1.4e-7;
export const K_YELLOW = 1e-7;
export const K_INDIGO = 4e-7;

/** Mix abundances (per pixel, k each) of spectra on GRID_5NM into a cube on CUBE_WAVELENGTHS. */
export function cubeFrom(spectra: readonly Float64Array[], abundances: Float64Array, width: number, height: number, noise = 0, seed = 5): HyperCube {
  const k = spectra.length;
  const onCube = spectra.map((s) => resampleLinear(GRID_5NM, s, CUBE_WAVELENGTHS));
  const random = seededRandom(seed);
  const data = new Float32Array(width * height * BANDS);
  for (let p = 0; p < width * height; p++) {
    for (let b = 0; b < BANDS; b++) {
      let v = 0;
      for (let j = 0; j < k; j++) v += abundances[p * k + j] * onCube[j][b];
      if (noise > 0) v += noise * (random() + random() + random() - 1.5) * 2;
      data[p * BANDS + b] = v;
    }
  }
  return { width, height, bands: BANDS, wavelengths: Float64Array.from(CUBE_WAVELENGTHS), data };
}

/** Plain linear interpolation written out here, for reference values. */
export function resampleLinear(x: ArrayLike<number>, y: ArrayLike<number>, targets: ArrayLike<number>): Float64Array {
  return Float64Array.from(targets as ArrayLike<number>, (t) => {
    let i = 0;
    while (i < x.length - 2 && x[i + 1] < t) i++;
    const u = (t - x[i]) / (x[i + 1] - x[i]);
    return y[i] + u * (y[i + 1] - y[i]);
  });
}

export function mixSpectra(spectra: readonly Float64Array[], a: ArrayLike<number>): Float64Array {
  return Float64Array.from(spectra[0], (_, i) => spectra.reduce((s, e, j) => s + a[j] * e[i], 0));
}

// --- Single dye (a dress-like object): cotton + turquoise ----------------------------------------

export const SINGLE_ENDMEMBERS: EndmemberInput[] = [
  { id: 'cotton', wavelengthsNm: GRID_5NM, values: substrate },
  { id: 'turquoise', wavelengthsNm: GRID_5NM, values: turquoise },
];

export const SINGLE_SERIES_DOSES = [0, 1e6, 2e6, 4e6];

export function singleDyeSeries(doses: readonly number[] = SINGLE_SERIES_DOSES, k = K_TURQUOISE): AgeingSpectrumStep[] {
  return doses.map((d) => {
    const s = Math.exp(-k * d);
    return { doseLuxHours: d, wavelengthsNm: GRID_5NM, values: mixSpectra([substrate, turquoise], [1 - s, s]) };
  });
}

/**
 * A width x height detail of a single-dye fabric: dyed share dyed0[p] at making (default 1), faded
 * by doseByPixel[p] (default: all by doseLuxHours).
 */
export function singleDyeCube(width: number, height: number, doseLuxHours: number, options: { dyed0?: (p: number) => number; dose?: (p: number) => number; noise?: number } = {}) {
  const n = width * height;
  const a = new Float64Array(n * 2);
  for (let p = 0; p < n; p++) {
    const dyed = (options.dyed0?.(p) ?? 1) * Math.exp(-K_TURQUOISE * (options.dose?.(p) ?? doseLuxHours));
    a[p * 2] = 1 - dyed;
    a[p * 2 + 1] = dyed;
  }
  return { cube: cubeFrom([substrate, turquoise], a, width, height, options.noise ?? 0), abundances: a };
}

// --- Two dyes over-dyed (a kimono-like object): silk, yellow, indigo, green (yellow + indigo) ----

export const TWO_DYE_ENDMEMBERS: EndmemberInput[] = [
  { id: 'silk', wavelengthsNm: GRID_5NM, values: substrate },
  { id: 'yellow', wavelengthsNm: GRID_5NM, values: yellowFibre },
  { id: 'indigo', wavelengthsNm: GRID_5NM, values: indigoFibre },
  { id: 'green', wavelengthsNm: GRID_5NM, values: greenFibre, dyes: ['yellow', 'indigo'] },
];
export const TWO_DYE_SPECTRA = [substrate, yellowFibre, indigoFibre, greenFibre];

/** Fibre-state abundances [silk, yellow, indigo, green] of fibre that was green0 green, after a dose. */
export function twoDyeState(green0: number, doseLuxHours: number): Float64Array {
  const sy = Math.exp(-K_YELLOW * doseLuxHours);
  const si = Math.exp(-K_INDIGO * doseLuxHours);
  const g = green0 * sy * si;
  const y = green0 * sy * (1 - si);
  const i = green0 * (1 - sy) * si;
  return Float64Array.of(1 - g - y - i, y, i, g);
}

export function twoDyeSeries(doses: readonly number[]): AgeingSpectrumStep[] {
  return doses.map((d) => ({ doseLuxHours: d, wavelengthsNm: GRID_5NM, values: mixSpectra(TWO_DYE_SPECTRA, twoDyeState(1, d)) }));
}
