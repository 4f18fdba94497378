// The region's fading curve under a light: the colour of the detail's fugitive region as made,
// aged as one piece to a share s of the object's dose today (s = 0: as made, s = 1: the object's
// dose today), in the shader's albedo space (the unadapted spectral product divided per channel by
// the light's RGB, linear sRGB). The renderer reads each scan texel's own share off this curve
// (issue 14: per-texel restoration), so a texel that had more light than the region's mean is
// restored by its own change, not by the region's mean change.
import { xyzToRenderRgb, type IlluminantOption } from '../../colour';
import { AbundanceStepper } from './abundanceStepper';
import { survivalAt } from './dyeFadingCurve';
import { ksPixelXyz } from './ksDetail';
import { KsStepper, moveConcentrations } from './ksStepper';
import { lightBandTristimulus, lightTristimulus, type LightOptions } from './lightTristimulus';
import { transitionMatrix } from './stateTransition';
import { ageAtDose } from './timelineDose';
import type { SpectralModel } from './spectralModel';

/** Samples on the curve: the shader's uniform array holds this many. */
export const FADING_CURVE_SAMPLES = 16;

export interface FadingCurve {
  /** shares[i]: dose over the object's dose today, increasing from 0 (as made). */
  shares: Float64Array;
  /** rgb[i * 3 + c]: the region's linear albedo at shares[i] under the light. */
  rgb: Float64Array;
  /** Mean share of the detail's region pixels today (their own doses over the object's): a black texel's. */
  meanShare: number;
}

const madeMeans = new WeakMap<SpectralModel, Float64Array>();

/** The mean abundances of the detail's region as made (every pixel restored to its own dose 0). */
function madeMean(model: SpectralModel): Float64Array {
  let hit = madeMeans.get(model);
  if (hit) return hit;
  const { k, regionAbundances, regionPixels } = model;
  const stepper = new AbundanceStepper(model).prepare(0);
  const a = new Float64Array(k);
  hit = new Float64Array(k);
  const n = regionPixels.length;
  for (let p = 0; p < n; p++) {
    stepper.apply(regionAbundances, p * k, model.pixelDoses.regionGroup[p], a);
    for (let j = 0; j < k; j++) hit[j] += a[j];
  }
  for (let j = 0; j < k; j++) hit[j] /= Math.max(1, n);
  madeMeans.set(model, hit);
  return hit;
}

/** The region pixels' mean share today: their own doses over the object's. */
function meanShareToday(model: SpectralModel): number {
  const { regionPixels, todayDoseLuxHours } = model;
  const n = regionPixels.length;
  if (!(n > 0 && todayDoseLuxHours > 0)) return 1;
  let share = 0;
  for (let p = 0; p < n; p++) share += model.pixelDoses.doseLuxHours[regionPixels[p]] / todayDoseLuxHours;
  return share / n;
}

/** The K/S curve averages over at most this many region pixels (an even stride): 16 spectra each per light. */
const KS_CURVE_PIXELS = 1024;

interface MadeKs {
  pixels: Int32Array;
  /** Basis concentrations as made, pixels.length x basis. */
  c: Float64Array;
}
const madeKsByModel = new WeakMap<SpectralModel, MadeKs>();

/** Region pixels (an even sample) restored to their own dose 0, in concentrations. */
function madeKs(model: SpectralModel): MadeKs {
  let hit = madeKsByModel.get(model);
  if (hit) return hit;
  const stepper = new KsStepper(model).prepare(0);
  const n = model.regionPixels.length;
  const stride = Math.max(1, Math.ceil(n / KS_CURVE_PIXELS));
  const count = Math.ceil(n / stride);
  const pixels = new Int32Array(count);
  const c = new Float64Array(count * stepper.basis);
  const scratch = new Float64Array(stepper.basis);
  for (let i = 0; i < count; i++) {
    const r = i * stride;
    pixels[i] = model.regionPixels[r];
    c.set(stepper.at(pixels[i], model.pixelDoses.regionGroup[r], scratch), i * stepper.basis);
  }
  hit = { pixels, c };
  madeKsByModel.set(model, hit);
  return hit;
}

/**
 * The curve from share 0 to `maxShare` (at least 1), denser near 0 (shares grow as the square of
 * the index): most texels sit between 0 and a little above 1, the future's long tail needs fewer.
 * Null where the object has no dose today (nothing to read a share against).
 */
export function regionFadingCurve(
  model: SpectralModel,
  light: IlluminantOption,
  maxShare: number,
  lightOptions: LightOptions = { adaptation: 'albedo' },
  samples = FADING_CURVE_SAMPLES,
): FadingCurve | null {
  const d0 = model.todayDoseLuxHours;
  if (!(d0 > 0) || model.regionPixels.length === 0) return null;
  if (!(maxShare >= 1) || !Number.isFinite(maxShare)) throw new RangeError(`regionFadingCurve: maxShare must be a finite number >= 1, got ${maxShare}`);
  const { k, dyes, transitions } = model;
  const table = lightTristimulus(model, light, lightOptions);
  const made = model.ks ? null : madeMean(model);
  const ratios = new Float64Array(dyes.length);
  const T = new Float64Array(k * k);
  const shares = new Float64Array(samples);
  const rgb = new Float64Array(samples * 3);
  const xyz: [number, number, number] = [0, 0, 0];
  const out: [number, number, number] = [0, 0, 0];
  // The made region aged as one piece to share `share`, into out.
  const colourAt = (share: number): [number, number, number] => (model.ks ? ksColourAt(share) : arealColourAt(share));
  const ks = model.ks;
  const basis = ks ? ks.composition.unitKs.length : 0;
  const made_ = ks ? madeKs(model) : null;
  const bandWeights = ks ? lightBandTristimulus(model, light, lightOptions) : null;
  const c = new Float64Array(basis);
  const pixelXyz = new Float64Array(3);
  const ksColourAt = (share: number): [number, number, number] => {
    for (let d = 0; d < dyes.length; d++) ratios[d] = survivalAt(dyes[d], share * d0);
    // The yellowing follows the object's age at that share of its dose (a texel's own exposure
    // does not change its calendar age: the curve, one function of the share, can only approximate that).
    const age = model.yellowing?.applied ? ageAtDose(model, share * d0) : undefined;
    const { pixels, c: madeC } = made_!;
    xyz[0] = xyz[1] = xyz[2] = 0;
    for (let i = 0; i < pixels.length; i++) {
      for (let j = 0; j < basis; j++) c[j] = madeC[i * basis + j];
      moveConcentrations(ks!.composition, c, ratios, 0, null, age);
      ksPixelXyz(ks!, pixels[i], c, bandWeights!, pixelXyz);
      xyz[0] += pixelXyz[0] / pixels.length;
      xyz[1] += pixelXyz[1] / pixels.length;
      xyz[2] += pixelXyz[2] / pixels.length;
    }
    return xyzToRenderRgb(xyz, out);
  };
  const arealColourAt = (share: number): [number, number, number] => {
    for (let d = 0; d < dyes.length; d++) ratios[d] = survivalAt(dyes[d], share * d0);
    transitionMatrix(transitions, ratios, T);
    xyz[0] = xyz[1] = xyz[2] = 0;
    for (let t = 0; t < k; t++) {
      let v = 0;
      for (let s = 0; s < k; s++) v += T[t * k + s] * made![s];
      xyz[0] += v * table.xyz[t * 3];
      xyz[1] += v * table.xyz[t * 3 + 1];
      xyz[2] += v * table.xyz[t * 3 + 2];
    }
    // The tables hold Y = 100 for a perfect white, which the renderer's RGB takes as (1, 1, 1).
    return xyzToRenderRgb(xyz, out);
  };
  for (let i = 0; i < samples; i++) {
    const u = i / (samples - 1);
    const share = maxShare * u * u;
    shares[i] = share;
    rgb.set(colourAt(share), i * 3);
  }
  return { shares, rgb, meanShare: meanShareToday(model) };
}
