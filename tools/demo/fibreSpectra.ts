// Reflectance of every fibre state (endmember) of the two demo objects on 400-1000 nm, 5 nm steps:
// the undyed substrate, and dyed fibre by Kubelka-Munk additivity, K/S = K/S(substrate) + sum c ε.
// Indigo and berberine absorption shapes are fitted to the RCE data (src/demo-data/rceFits.ts); the
// substrates, the turquoise and the emblem dyes are physically plausible curves, documented here.
import { berberineAbsorptionShape, indigoAbsorptionShape, rceWavelengthsNm } from '../../src/demo-data/rceFits';

export const FIBRE_WAVELENGTHS_NM: readonly number[] = rceWavelengthsNm;

const grid = (f: (wavelengthNm: number) => number): Float64Array => Float64Array.from(FIBRE_WAVELENGTHS_NM, f);
const gauss = (w: number, centreNm: number, sigmaNm: number): number => Math.exp(-0.5 * ((w - centreNm) / sigmaNm) ** 2);
const ks = (r: number): number => ((1 - r) * (1 - r)) / (2 * r);
const kmReflectance = (k: number): number => 1 + k - Math.sqrt(k * k + 2 * k);

/**
 * Degummed silk: slightly cream (protein absorption rising below ~450 nm), high and flat in the
 * NIR with the weak 970 nm water band; plausible curve, not a measurement.
 */
export const silkReflectance = grid((w) => 0.84 - 0.2 * Math.exp(-(w - 400) / 32) + 0.03 * (1 - Math.exp(-(w - 400) / 300)) - 0.025 * gauss(w, 975, 25));

/** Bleached cotton: whiter than silk, a little lower in the violet, the same NIR water band; plausible. */
export const cottonReflectance = grid((w) => 0.87 - 0.12 * Math.exp(-(w - 400) / 28) + 0.02 * (1 - Math.exp(-(w - 400) / 300)) - 0.03 * gauss(w, 975, 25));

/** Normalised absorption shapes ε(λ) (K/S per unit concentration, peak 1). */
export const absorption = {
  /** Fitted to the RCE berberine print (yellowwood, MFT1). */
  yellow: Float64Array.from(berberineAbsorptionShape),
  /** Fitted to the RCE indigo print (indigo3, MFT2), NIR continuation documented in rceFits. */
  indigo: Float64Array.from(indigoAbsorptionShape),
  /** Triarylmethane basic green (malachite-green type): main band ~620 nm, weak ~425 nm; plausible. */
  turquoise: grid((w) => gauss(w, 622, 38) + 0.32 * gauss(w, 425, 30)),
  /** Alizarin-type madder red on a mordant: broad 480-570 nm absorption, transparent above 620; plausible. */
  red: grid((w) => 0.7 * gauss(w, 455, 35) + 0.8 * gauss(w, 505, 35) + gauss(w, 548, 28) + 0.15 * gauss(w, 590, 20)),
  /** Catechu-type brown: absorption falling steadily from the violet into the NIR; plausible. */
  brown: grid((w) => Math.exp(-(w - 400) / 150) + 0.05 * Math.exp(-(w - 400) / 600)),
};

export type AbsorberId = keyof typeof absorption;

/** Dyed-fibre reflectance: Kubelka-Munk sum of the substrate's K/S and each dye's c ε(λ). */
export function dyedReflectance(substrate: Float64Array, dyes: ReadonlyArray<{ id: AbsorberId; concentration: number }>): Float64Array {
  return Float64Array.from(substrate, (r, i) => {
    let k = ks(r);
    for (const d of dyes) k += d.concentration * absorption[d.id][i];
    return kmReflectance(k);
  });
}

/** Round to the 6 decimals the CSVs carry, so files and in-memory spectra are identical. */
export function roundSpectrum(values: Float64Array): Float64Array {
  return values.map((v) => Math.round(v * 1e6) / 1e6);
}
