// CIELAB statistics of the HSI detail's fugitive region at a time on the timeline and under a
// light: per channel mean and standard deviation (the target of the region's colour transfer),
// today's statistics under the same light, and the CIEDE2000 of the mean colour against today.
// One pass over the region's pixels per call; the per-light XYZ tables are cached on the model.
import { deltaE2000, labCompand, type IlluminantOption } from '../../colour';
import type { DisplayConditions } from '../displayDose';
import { AbundanceStepper } from './abundanceStepper';
import { ratioBandFactors } from './dyeFadingCurve';
import { ksPixelXyz } from './ksDetail';
import { KsStepper } from './ksStepper';
import { lightBandTristimulus, lightTristimulus, type BandTristimulus, type LightOptions, type LightTristimulus } from './lightTristimulus';
import type { SpectralModel } from './spectralModel';
import { ageAtYears, doseAtYears } from './timelineDose';

export interface DetailColourStats {
  tYears: number;
  doseLuxHours: number;
  /** The dose lies beyond the mockup's last measured step: the fitted model, not a measurement. */
  extrapolated: boolean;
  /** Region pixels counted. */
  count: number;
  /** D65 CIELAB, population statistics over the region's pixels. */
  meanLab: Float64Array;
  sdLab: Float64Array;
  /** Mean per-pixel chroma C*ab. */
  meanChroma: number;
  todayMeanLab: Float64Array;
  todaySdLab: Float64Array;
  /** CIEDE2000 between meanLab and todayMeanLab. */
  deltaE00VsToday: number;
}

export function createDetailColourStats(): DetailColourStats {
  return {
    tYears: 0,
    doseLuxHours: 0,
    extrapolated: false,
    count: 0,
    meanLab: new Float64Array(3),
    sdLab: new Float64Array(3),
    meanChroma: 0,
    todayMeanLab: new Float64Array(3),
    todaySdLab: new Float64Array(3),
    deltaE00VsToday: 0,
  };
}

interface Scratch {
  stepper: AbundanceStepper;
  a: Float64Array;
  combined: Float64Array;
  sums: Float64Array;
  /** Each region pixel's abundances as made (restored to its own dose 0), the same for every t before it. */
  made: Float32Array;
}
const scratchByModel = new WeakMap<SpectralModel, Scratch>();

function scratchFor(model: SpectralModel): Scratch {
  let s = scratchByModel.get(model);
  if (!s) {
    const stepper = new AbundanceStepper(model);
    const { k, regionAbundances } = model;
    const regionGroup = model.pixelDoses.regionGroup;
    const made = new Float32Array(regionAbundances.length);
    const a = new Float64Array(k);
    stepper.prepare(0);
    for (let p = 0; p < regionGroup.length; p++) {
      stepper.apply(regionAbundances, p * k, regionGroup[p], a);
      for (let j = 0; j < k; j++) made[p * k + j] = a[j];
    }
    s = { stepper, a, combined: new Float64Array(stepper.groups * k * 3), sums: new Float64Array(7), made };
    scratchByModel.set(model, s);
  }
  return s;
}

// Imported bindings copied to module constants: under tsx (CommonJS interop) an imported binding
// can be a getter, which the per-pixel loop would call three times a pixel (measured 8x slower).
// CIELAB's f(t) by table and one Newton step (colour/labCompand: equal to the cube root to 1e-12,
// 2-3x faster), bound once for the same reason.
const labF = labCompand;

/** Adds one colour (XYZ over the white) as CIELAB to sums = [ΣL, Σa, Σb, ΣL², Σa², Σb², ΣC]. */
function addLab(sums: Float64Array, x: number, y: number, z: number): void {
  const fx = labF(x);
  const fy = labF(y);
  const fz = labF(z);
  const L = 116 * fy - 16;
  const A = 500 * (fx - fy);
  const B = 200 * (fy - fz);
  sums[0] += L;
  sums[1] += A;
  sums[2] += B;
  sums[3] += L * L;
  sums[4] += A * A;
  sums[5] += B * B;
  sums[6] += Math.sqrt(A * A + B * B);
}

/** sums = [ΣL, Σa, Σb, ΣL², Σa², Σb², ΣC] over the region at the stepper's prepared dose. */
function regionLabSums(model: SpectralModel, table: LightTristimulus, scratch: Scratch): Float64Array {
  const { k, regionAbundances } = model;
  const n = model.regionPixels.length;
  const regionGroup = model.pixelDoses.regionGroup;
  const { stepper, a, combined, sums, made } = scratch;
  const madeGroup = stepper.madeGroup;
  const xyz = table.xyz;
  const wx = 1 / table.whiteXyz[0];
  const wy = 1 / table.whiteXyz[1];
  const wz = 1 / table.whiteXyz[2];
  const restoringGroup = stepper.restoringGroup;
  // Groups that need no clean-up: XYZ = (XYZ_E T_g) a, one 3 x k matrix per dose group.
  const T = stepper.matrices;
  const kk = k * k;
  for (let g = 0; g < stepper.groups; g++) {
    if (restoringGroup[g]) continue;
    const base = g * kk;
    const out = g * k * 3;
    for (let j = 0; j < k; j++) {
      let x = 0;
      let y = 0;
      let z = 0;
      for (let i = 0; i < k; i++) {
        const t = T[base + i * k + j];
        x += xyz[i * 3] * t;
        y += xyz[i * 3 + 1] * t;
        z += xyz[i * 3 + 2] * t;
      }
      combined[out + j * 3] = x;
      combined[out + j * 3 + 1] = y;
      combined[out + j * 3 + 2] = z;
    }
  }
  sums.fill(0, 0, 7);
  for (let p = 0; p < n; p++) {
    const o = p * k;
    const g = regionGroup[p];
    let X = 0;
    let Y = 0;
    let Z = 0;
    if (madeGroup[g]) {
      for (let j = 0; j < k; j++) {
        const v = made[o + j];
        X += v * xyz[j * 3];
        Y += v * xyz[j * 3 + 1];
        Z += v * xyz[j * 3 + 2];
      }
    } else if (restoringGroup[g]) {
      stepper.apply(regionAbundances, o, g, a);
      for (let j = 0; j < k; j++) {
        const v = a[j];
        X += v * xyz[j * 3];
        Y += v * xyz[j * 3 + 1];
        Z += v * xyz[j * 3 + 2];
      }
    } else {
      const m = g * k * 3;
      for (let j = 0; j < k; j++) {
        const v = regionAbundances[o + j];
        X += v * combined[m + j * 3];
        Y += v * combined[m + j * 3 + 1];
        Z += v * combined[m + j * 3 + 2];
      }
    }
    addLab(sums, X * wx, Y * wy, Z * wz);
  }
  return sums;
}

interface KsScratch {
  stepper: KsStepper;
  c: Float64Array;
  xyz: Float64Array;
  sums: Float64Array;
  /** Every stride-th region pixel is counted (at most KS_STATS_PIXELS of them). */
  stride: number;
}

/**
 * The Kubelka-Munk statistics average over at most this many region pixels (an even stride): a
 * pixel costs a K/S evaluation per visible band there, not a 3 x k product, and a timeline takes
 * some 200 passes. The mean of 4096 of a detail's pixels is within a few hundredths of a CIELAB
 * unit of all of them.
 */
export const KS_STATS_PIXELS = 4096;
const ksScratchByModel = new WeakMap<SpectralModel, KsScratch>();

function ksScratchFor(model: SpectralModel): KsScratch {
  let s = ksScratchByModel.get(model);
  if (!s) {
    const stepper = new KsStepper(model);
    s = { stepper, c: new Float64Array(stepper.basis), xyz: new Float64Array(3), sums: new Float64Array(8), stride: Math.max(1, Math.ceil(model.regionPixels.length / KS_STATS_PIXELS)) };
    ksScratchByModel.set(model, s);
  }
  return s;
}

/** The same sums in the Kubelka-Munk model: each region pixel's concentrations at the prepared dose, through K/S to its spectrum. */
function regionLabSumsKs(model: SpectralModel, bandWeights: BandTristimulus, whiteXyz: readonly number[], scratch: KsScratch): Float64Array {
  const { regionPixels } = model;
  const regionGroup = model.pixelDoses.regionGroup;
  const ks = model.ks!;
  const { stepper, c, xyz, sums, stride } = scratch;
  let count = 0;
  const wx = 1 / whiteXyz[0];
  const wy = 1 / whiteXyz[1];
  const wz = 1 / whiteXyz[2];
  sums.fill(0, 0, 7);
  for (let n = 0; n < regionPixels.length; n += stride) {
    const p = regionPixels[n];
    count++;
    stepper.at(p, regionGroup[n], c);
    ksPixelXyz(ks, p, c, bandWeights, xyz);
    addLab(sums, xyz[0] * wx, xyz[1] * wy, xyz[2] * wz);
  }
  sums[7] = count;
  return sums;
}

/** The region's Lab sums at a dose (and band scale) under the light, in the model's own mixing. */
function labSumsAt(model: SpectralModel, table: LightTristimulus, light: IlluminantOption, lightOptions: LightOptions, dose: number, scale?: Float64Array, ageYears?: number): Float64Array {
  if (model.ks) {
    const scratch = ksScratchFor(model);
    scratch.stepper.prepare(dose, scale, ageYears);
    return regionLabSumsKs(model, lightBandTristimulus(model, light, lightOptions), table.whiteXyz, scratch);
  }
  const scratch = scratchFor(model);
  scratch.stepper.prepare(dose, scale);
  return regionLabSums(model, table, scratch);
}

function writeStats(sums: Float64Array, regionCount: number, mean: Float64Array, sd: Float64Array): number {
  // The Kubelka-Munk sums count their own (sampled) pixels.
  const n = sums.length > 7 ? sums[7] : regionCount;
  for (let c = 0; c < 3; c++) {
    mean[c] = sums[c] / n;
    sd[c] = Math.sqrt(Math.max(0, sums[3 + c] / n - mean[c] * mean[c]));
  }
  return sums[6] / n;
}

interface TodayStats {
  meanLab: Float64Array;
  sdLab: Float64Array;
}

/** Statistics of the detail's region at tYears from today (negative = past) under the light. */
export function detailColourStats(
  model: SpectralModel,
  tYears: number,
  display: DisplayConditions = model.display,
  light: IlluminantOption = 'D65',
  out: DetailColourStats = createDetailColourStats(),
  lightOptions: LightOptions = {},
): DetailColourStats {
  const table = lightTristimulus(model, light, lightOptions);
  const n = model.regionPixels.length;
  let today = table.today as TodayStats | undefined;
  if (!today) {
    today = { meanLab: new Float64Array(3), sdLab: new Float64Array(3) };
    writeStats(labSumsAt(model, table, light, lightOptions, model.todayDoseLuxHours), n, today.meanLab, today.sdLab);
    table.today = today;
  }
  const dose = doseAtYears(model, tYears, display);
  out.meanChroma = writeStats(labSumsAt(model, table, light, lightOptions, dose, undefined, ageAtYears(model, tYears, display)), n, out.meanLab, out.sdLab);
  out.tYears = tYears;
  out.doseLuxHours = dose;
  out.extrapolated = dose > model.maxMeasuredDoseLuxHours;
  out.count = n;
  out.todayMeanLab.set(today.meanLab);
  out.todaySdLab.set(today.sdLab);
  out.deltaE00VsToday = deltaE2000(out.meanLab, today.meanLab);
  return out;
}

export interface DetailColourBand {
  /** CIEDE2000 of the region's mean colour against today's at the band's two edges, lower first. */
  lower: number;
  upper: number;
  level: number;
}

/**
 * The band of detailColourStats' deltaE00VsToday at tYears: every dye's change from today moved to
 * its bootstrap percentile edge (ratioBandFactors), all dyes to the same side at once (they share
 * the measurement and the light, so their errors are taken as moving together), and the colour
 * difference against today recomputed at each edge. It is the spread the mockup series' noise
 * allows, not the error of the kinetic family (docs/science.md section 5).
 */
export function detailColourBand(
  model: SpectralModel,
  tYears: number,
  display: DisplayConditions = model.display,
  light: IlluminantOption = 'D65',
  level = 0.95,
  lightOptions: LightOptions = {},
  /** detailColourStats at the same time, light and display, when the caller has it (saves a pass). */
  given?: DetailColourStats,
): DetailColourBand {
  const stats = given && given.tYears === tYears ? given : detailColourStats(model, tYears, display, light, bandScratch, lightOptions);
  const central = stats.deltaE00VsToday;
  const dose = stats.doseLuxHours;
  const dyeCount = model.dyes.length;
  const lowScale = new Float64Array(dyeCount);
  const highScale = new Float64Array(dyeCount);
  const f = new Float64Array(2);
  let any = false;
  for (let d = 0; d < dyeCount; d++) {
    ratioBandFactors(model.dyes[d], model.todayDoseLuxHours, dose, level, f);
    lowScale[d] = f[0];
    highScale[d] = f[1];
    if (f[0] !== 1 || f[1] !== 1) any = true;
  }
  if (!any) return { lower: central, upper: central, level };
  const table = lightTristimulus(model, light, lightOptions);
  const n = model.regionPixels.length;
  const edge = (scale: Float64Array): number => {
    writeStats(labSumsAt(model, table, light, lightOptions, dose, scale, ageAtYears(model, tYears, display)), n, bandMean, bandSd);
    return deltaE2000(bandMean, stats.todayMeanLab);
  };
  const a = edge(lowScale);
  const b = edge(highScale);
  return { lower: Math.min(a, b, central), upper: Math.max(a, b, central), level };
}

const bandScratch = createDetailColourStats();
const bandMean = new Float64Array(3);
const bandSd = new Float64Array(3);
