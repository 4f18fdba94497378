// A demo world with richer physics than the app assumes (issue 13, items 7 and 8), so that the
// app's model is an approximation of it and its errors against the world's truth can be measured.
// It reuses a demo garment's cloth layout (where the dyed ground, resist motifs and emblems lie,
// how much light each point got, the folds' shading) and replaces its optics and its fading:
//
// - two-constant Kubelka-Munk per thread: K and S separately, the dyes adding a little scattering
//   (K/S is then not linear in concentration), a layer of finite optical thickness S X over a
//   backing (S falls with wavelength, so the thickness does too), and a Saunderson surface whose
//   constants are not the app's (k1 0.04 with a 0.02 specular share seen, k2 0.55);
// - warp and weft of different fibres (substrate, scattering, dye uptake), mixed by area at thread
//   scale, and fibre states (dyed ground, resist, emblems) mixed by area within a pixel;
// - the folds' shading scaling each pixel of the hyperspectral detail;
// - stretched-exponential fading c = c0 exp(-(m k D)^beta) with a per-pixel rate multiplier m
//   (log-normal, the detail's heterogeneity; the ageing swatch averages over the same spread);
// - the kimono's yellow fading into a brownish photoproduct that fades in turn (a coloured
//   product, not "a dye fades in shape"), its indigo fading faster than the yellow;
// - slow substrate yellowing with calendar time (light-independent, so protected parts yellow too);
// - band-dependent noise (additive, rising to the ends of the range, plus a multiplicative part).
//
// It builds, in memory, what the app reads (the endmember CSVs of unaged swatches, the ageing
// series CSV, the hyperspectral cube, an object.json's spectral part) and the truth: today's dose,
// every pixel's exposure, shade and concentrations, and the noise-free spectrum of any pixel at any
// dose and age, from which the tests compute the made, today's and future colours of a region.
// The demo generator (generateObject.ts) renders the demo objects' atlas, photographs, mockups,
// spectra and detail from it; the app never reads this module.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { spectrumToXyz, WHITE_D65_XYZ, xyzToLab } from '../../src/colour';
import type { HyperCube } from '../../src/spectral/hyperCube';
import { readEnvi } from '../../src/spectral/readEnvi';
import { writeEnvi } from '../../src/spectral/writeEnvi';
import { DEMO_SCALES } from './demoScale';
import { dressGarment } from './dressGarment';
import { absorption, cottonReflectance, FIBRE_WAVELENGTHS_NM, silkReflectance } from './fibreSpectra';
import type { FabricSample, Garment } from './garment';
import { HSI_BANDS, hsiNoiseSigma, hsiWavelengthsNm, resampleToBands } from './hsiPatch';
import { kimonoGarment } from './kimonoGarment';
import { writeFileMkdir } from './pngFile';
import { hashUnit, Prng, valueNoise } from './prng';

const W = FIBRE_WAVELENGTHS_NM;
const NW = W.length;
const ks = (r: number): number => ((1 - r) * (1 - r)) / (2 * r);

/** One thread type of the cloth. */
export interface RichThread {
  readonly id: string;
  /** Area share of this thread on the face (warp floats of a satin show mostly warp). */
  readonly share: number;
  /** Reflectance of the undyed fibre as an opaque layer (its K/S); scattering set separately. */
  readonly substrateR: Float64Array;
  /** Scattering coefficient at 560 nm per unit thickness, falling as (lambda / 560)^-scatterExponent. */
  readonly scatter560: number;
  readonly scatterExponent: number;
  /** Optical thickness S X at 560 nm of the cloth layer over its backing. */
  readonly thickness560: number;
  /** Dye uptake relative to the recipe's amount. */
  readonly uptake: number;
}

export interface RichDye {
  readonly id: string;
  /** K per unit concentration in units of the thread's S (K/S at zero dye scattering), on W. */
  readonly absorption: Float64Array;
  /** Relative scattering added per unit concentration (S = S_fibre (1 + sum c sigma)). */
  readonly scatterPerUnit: number;
  /** Recipe amount in a fibre state that holds the dye. */
  readonly concentration: number;
  /** Stretched-exponential rate (per lx h) and exponent; k 0 = not fugitive. */
  readonly kPerLuxHour: number;
  readonly beta: number;
  /** A coloured photoproduct: this share of the lost dye becomes it, and it fades first-order. */
  readonly product?: { readonly absorption: Float64Array; readonly yieldShare: number; readonly kPerLuxHour: number };
}

export interface RichWorldSpec {
  readonly garment: Garment;
  readonly threads: readonly RichThread[];
  /** Aligned with garment.dyes (same ids). */
  readonly dyes: readonly RichDye[];
  /** Log-normal sigma of the per-pixel rate multiplier (mean 1). */
  readonly rateSpread: number;
  /** Substrate yellowing: K/S added at 400 nm per calendar year, shape exp(-(lambda - 400) / 45 nm). */
  readonly yellowingPerYear: number;
  readonly saunderson: { readonly k1: number; readonly k2: number; readonly specularSeen: number };
  readonly backingR: number;
  /** Object dose today at exposure 1 (lx h) and its age in years. */
  readonly doseTodayLuxHours: number;
  readonly ageYears: number;
  readonly seed: number;
}

/** Cell of the fine, uncorrelated part of the rate field, in the cloth's own millimetres. */
export const RATE_CELL_MM = 1.25;

/** A standard normal deviate recomputable anywhere from four integers (Box-Muller on two hashes). */
function hashGaussian(a: number, b: number, c: number, d: number): number {
  const u = 1 - hashUnit(a, b, c, 2 * d);
  const v = hashUnit(a, b, c, 2 * d + 1);
  return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
}

/** The yellowing's e-folding width from 400 nm towards the red (object.json's substrateYellowing.decayNm). */
export const YELLOWING_DECAY_NM = 45;
const YELLOWING_SHAPE = Float64Array.from(W, (w) => Math.exp(-(w - 400) / YELLOWING_DECAY_NM));

/** Log-normal rate multipliers (mean 1) at 8 Gauss-Hermite nodes, for the swatch's average. */
function rateQuadrature(sigma: number): { m: Float64Array; w: Float64Array } {
  // Probabilists' Gauss-Hermite, 8 nodes (weights sum to 1).
  const x = [-4.1445, -2.8025, -1.6365, -0.5391, 0.5391, 1.6365, 2.8025, 4.1445];
  const w = [8.5e-5, 0.01303, 0.18025, 0.80567, 0.80567, 0.18025, 0.01303, 8.5e-5];
  const sum = w.reduce((s, v) => s + v, 0);
  return { m: Float64Array.from(x, (z) => Math.exp(sigma * z - 0.5 * sigma * sigma)), w: Float64Array.from(w, (v) => v / sum) };
}

/** Amount of each dye (and its product) left in a fibre holding it, at dose D and rate multiplier m. */
export function dyeLeft(dye: RichDye, doseLuxHours: number, m: number): { dye: number; product: number } {
  if (!(dye.kPerLuxHour > 0)) return { dye: 1, product: 0 };
  const left = Math.exp(-Math.pow(m * dye.kPerLuxHour * doseLuxHours, dye.beta));
  if (!dye.product) return { dye: left, product: 0 };
  // The product forms as the dye is lost and fades first order; approximated as what was formed
  // times its survival over half the dose (formation spread over the dose), not integrated exactly.
  const p = dye.product;
  const productLeft = Math.exp(-m * p.kPerLuxHour * doseLuxHours * 0.5);
  return { dye: left, product: p.yieldShare * (1 - left) * productLeft };
}

export class RichWorld {
  readonly garment: Garment;
  readonly wavelengthsNm = W;
  readonly bandsNm: Float64Array;
  /** Which dyes each fibre state (garment endmember) holds, as indices into spec.dyes. */
  private readonly holds: Int32Array[];
  private readonly scatter: Float64Array[];
  private readonly substrateKs: Float64Array[];
  private readonly scratchLeft: Float64Array;
  private readonly scratchProduct: Float64Array;

  constructor(readonly spec: RichWorldSpec) {
    this.garment = spec.garment;
    this.bandsNm = hsiWavelengthsNm();
    this.holds = spec.garment.endmembers.map((e) => Int32Array.from(e.dyes, (id) => {
      const i = spec.dyes.findIndex((d) => d.id === id);
      if (i < 0) throw new Error(`richWorld: endmember ${e.id} holds unknown dye ${id}`);
      return i;
    }));
    this.scatter = spec.threads.map((t) => Float64Array.from(W, (w) => t.scatter560 * Math.pow(w / 560, -t.scatterExponent)));
    this.substrateKs = spec.threads.map((t) => Float64Array.from(t.substrateR, ks));
    this.scratchLeft = new Float64Array(spec.dyes.length);
    this.scratchProduct = new Float64Array(spec.dyes.length);
  }

  /**
   * Measured reflectance (Saunderson surface, no shade, no noise) of a patch of the cloth: area
   * shares of the fibre states, each dye's remaining fraction and photoproduct, the age (yellowing).
   * Adds into out (on W) with the given weight.
   */
  private addCloth(areas: ArrayLike<number>, left: ArrayLike<number>, product: ArrayLike<number>, ageYears: number, weight: number, out: Float64Array): void {
    const { threads, dyes, saunderson, backingR } = this.spec;
    const yellow = this.spec.yellowingPerYear * Math.max(0, ageYears);
    for (let j = 0; j < areas.length; j++) {
      const a = areas[j];
      if (!(a > 0)) continue;
      const held = this.holds[j];
      for (let t = 0; t < threads.length; t++) {
        const thread = threads[t];
        const share = a * thread.share * weight;
        const S = this.scatter[t];
        const ks0 = this.substrateKs[t];
        let scatterGain = 1;
        for (const d of held) scatterGain += dyes[d].scatterPerUnit * dyes[d].concentration * thread.uptake * left[d];
        for (let i = 0; i < NW; i++) {
          // K in units of the fibre's S: the substrate's K/S, each dye's c eps, its product, the yellowing.
          let k = ks0[i] + yellow * YELLOWING_SHAPE[i];
          for (const d of held) {
            const c = dyes[d].concentration * thread.uptake;
            k += c * left[d] * dyes[d].absorption[i];
            const p = dyes[d].product;
            if (p) k += c * product[d] * p.absorption[i];
          }
          const kOverS = k / scatterGain;
          // Finite layer over a backing (Kubelka 1948): a = 1 + K/S, b = sqrt(a^2 - 1).
          const aa = 1 + kOverS;
          const b = Math.sqrt(aa * aa - 1);
          const sx = (thread.thickness560 * scatterGain * S[i]) / thread.scatter560;
          const coth = 1 / Math.tanh(b * sx);
          const r = (1 - backingR * (aa - b * coth)) / (aa - backingR + b * coth);
          // Saunderson: light reflected at the surface (the share the instrument sees) and inside it.
          const measured = saunderson.specularSeen + ((1 - saunderson.k1) * (1 - saunderson.k2) * r) / (1 - saunderson.k2 * r);
          out[i] += share * measured;
        }
      }
    }
  }

  /** Noise-free measured reflectance (on W) of cloth with these fibre-state areas at a dose, rate multiplier and age. */
  clothReflectance(areas: ArrayLike<number>, doseLuxHours: number, rateMultiplier: number, ageYears: number, out = new Float64Array(NW)): Float64Array {
    out.fill(0);
    this.spec.dyes.forEach((d, i) => {
      const l = dyeLeft(d, doseLuxHours, rateMultiplier);
      this.scratchLeft[i] = l.dye;
      this.scratchProduct[i] = l.product;
    });
    this.addCloth(areas, this.scratchLeft, this.scratchProduct, ageYears, 1, out);
    return out;
  }

  /**
   * The fading-rate multiplier of the cloth at a point of a panel (log-normal, mean about 1): a
   * smooth field over a few centimetres plus an uncorrelated part per 1.25 mm cell, both in the
   * panel's own millimetres, so the atlas, the photographs and the detail sample one fabric.
   */
  rateMultiplierAt(panelIndex: number, xMm: number, yMm: number): number {
    const { rateSpread, seed } = this.spec;
    const z = 0.8 * valueNoise(xMm / 18, yMm / 18, seed, 71 + panelIndex) +
      0.6 * hashGaussian(Math.floor(xMm / RATE_CELL_MM), Math.floor(yMm / RATE_CELL_MM), seed ^ 0x5249, panelIndex);
    return Math.exp(rateSpread * z - 0.5 * rateSpread * rateSpread);
  }

  /** The mean amount of a dye left over the world's rate spread at a dose (what a swatch's average holds). */
  meanDyeLeft(dye: RichDye, doseLuxHours: number): number {
    const q = rateQuadrature(this.spec.rateSpread);
    let sum = 0;
    for (let n = 0; n < q.m.length; n++) sum += q.w[n] * dyeLeft(dye, doseLuxHours, q.m[n]).dye;
    return sum;
  }

  /** A swatch (uniform areas) aged to a dose: the mean over the rate spread (Gauss-Hermite). */
  swatchReflectance(areas: ArrayLike<number>, doseLuxHours: number, ageYears: number): Float64Array {
    const q = rateQuadrature(this.spec.rateSpread);
    const out = new Float64Array(NW);
    const tmp = new Float64Array(NW);
    for (let n = 0; n < q.m.length; n++) {
      this.clothReflectance(areas, doseLuxHours, q.m[n], ageYears, tmp);
      for (let i = 0; i < NW; i++) out[i] += q.w[n] * tmp[i];
    }
    return out;
  }
}

/** Per pixel of the hyperspectral detail, what the world knows about it. */
export interface RichPixelTruth {
  readonly width: number;
  readonly height: number;
  /** Fibre-state areas as dyed, pixel-major [p * states + j]. */
  readonly areas: Float32Array;
  readonly exposure: Float32Array;
  readonly shade: Float32Array;
  readonly rateMultiplier: Float32Array;
  /** Truth label from the garment (1 = the fugitive ground). */
  readonly label: Uint8Array;
}

export interface RichDetail {
  readonly cube: HyperCube;
  /** The same pixels with shade 1 and the same noise draws (for the shading-invariance checks). */
  readonly unshadedCube: HyperCube;
  readonly truth: RichPixelTruth;
}

/** Samples the garment's HSI patch with the world's optics, today (dose = exposure x doseToday). */
export function renderRichDetail(world: RichWorld, pixelMm: number): RichDetail {
  const g = world.garment;
  const patch = g.hsiPatch;
  const panel = g.panels[patch.panelIndex];
  const width = Math.round(patch.widthMm / pixelMm);
  const height = Math.round(patch.heightMm / pixelMm);
  const nE = g.endmembers.length;
  const bands = world.bandsNm;
  const sigma = bands.map(hsiNoiseSigma);
  const n = width * height;
  const data = new Float32Array(n * HSI_BANDS);
  const flat = new Float32Array(n * HSI_BANDS);
  const truth: RichPixelTruth = {
    width,
    height,
    areas: new Float32Array(n * nE),
    exposure: new Float32Array(n),
    shade: new Float32Array(n),
    rateMultiplier: new Float32Array(n),
    label: new Uint8Array(n),
  };
  const sample: FabricSample = { abundance0: new Float64Array(nE), exposure: 0, shading: 1, label: 0 };
  const rng = new Prng(world.spec.seed ^ 0x5249);
  const spectrum = new Float64Array(NW);
  const { doseTodayLuxHours, ageYears } = world.spec;
  for (let y = 0; y < height; y++) {
    const t = (patch.y0Mm + (y + 0.5) * pixelMm) / (panel.heightM * 1000);
    for (let x = 0; x < width; x++) {
      const s = (patch.x0Mm + (x + 0.5) * pixelMm) / (panel.widthM * 1000);
      g.surface.sample(patch.panelIndex, s, t, pixelMm, sample);
      const p = y * width + x;
      const m = world.rateMultiplierAt(patch.panelIndex, patch.x0Mm + (x + 0.5) * pixelMm, patch.y0Mm + (y + 0.5) * pixelMm);
      world.clothReflectance(sample.abundance0, sample.exposure * doseTodayLuxHours, m, ageYears, spectrum);
      const onBands = resampleToBands(spectrum, bands);
      for (let b = 0; b < HSI_BANDS; b++) {
        const e = sigma[b] * rng.gaussian() + 0.003 * onBands[b] * rng.gaussian();
        data[p * HSI_BANDS + b] = sample.shading * onBands[b] + e;
        flat[p * HSI_BANDS + b] = onBands[b] + e;
      }
      for (let j = 0; j < nE; j++) truth.areas[p * nE + j] = sample.abundance0[j];
      truth.exposure[p] = sample.exposure;
      truth.shade[p] = sample.shading;
      truth.rateMultiplier[p] = m;
      truth.label[p] = sample.label;
    }
  }
  return {
    cube: { width, height, bands: HSI_BANDS, wavelengths: bands, data },
    unshadedCube: { width, height, bands: HSI_BANDS, wavelengths: bands, data: flat },
    truth,
  };
}

const fmt6 = (v: number): string => (Math.round(v * 1e6) / 1e6).toFixed(6);
function csv(columns: string[], rows: ReadonlyArray<ArrayLike<number>>): string {
  const lines = [`wavelength_nm,${columns.join(',')}`];
  W.forEach((w, i) => lines.push(`${w},${rows.map((r) => fmt6(r[i])).join(',')}`));
  return lines.join('\n') + '\n';
}

/** The spectral part of an object.json and its CSV texts, as the app's buildSpectralModelFromObject reads them. */
export interface RichObject {
  readonly world: RichWorld;
  readonly detail: RichDetail;
  readonly manifest: {
    id: string;
    regions: { id: string; fugitive: boolean; mockups: string[]; spectra: string; hyperspectral: string }[];
    mockups: { id: string; fibre: string }[];
    spectra: { id: string; path: string; series: { column: string; ageingHours: number }[]; dyes: { id: string; path: string }[] }[];
    ageing: {
      illuminanceLux: number;
      hours: number;
      display: { illuminanceLux: number; hoursPerDay: number; daysPerYear: number };
      substrateYellowing?: SubstrateYellowingRecord;
    };
    hyperspectral: { id: string; protected: boolean }[];
  };
  readonly texts: Record<string, string>;
  /** The endmember spectra as the CSVs hold them (unaged swatches of each fibre state, on W). */
  readonly endmemberSpectra: Float64Array[];
}

/** object.json's ageing.substrateYellowing. */
export interface SubstrateYellowingRecord {
  ageYears: number;
  ksAt400NmPerYear: number;
  decayNm: number;
  source: string;
}

/**
 * Issue 13 item 5: the world's substrate yellowing as object.json states it, a term of its own: the
 * world's rate and age, as a museum would give them from the literature or a dated undyed area. The
 * app reads them in single-constant K/S; the world adds them to the two-constant K of each thread.
 */
export function substrateYellowingRecord(world: RichWorld): SubstrateYellowingRecord {
  return { ageYears: world.spec.ageYears, ksAt400NmPerYear: world.spec.yellowingPerYear, decayNm: YELLOWING_DECAY_NM, source: "the demo world's own rate" };
}

/** Builds the object the app reads: unaged swatches of each fibre state, the ageing series, the detail. */
export function buildRichObject(world: RichWorld, pixelMm: number): RichObject {
  const g = world.garment;
  const nE = g.endmembers.length;
  const oneState = (j: number): Float64Array => Float64Array.from({ length: nE }, (_, i) => (i === j ? 1 : 0));
  // The swatches are new cloth (age 0) measured before ageing; the accelerated ageing takes weeks.
  const endmemberSpectra = g.endmembers.map((_, j) => world.swatchReflectance(oneState(j), 0, 0));
  const stem = g.info.mockupStem;
  const texts: Record<string, string> = {};
  const dyes = g.endmembers.map((e, j) => {
    const path = `spectra/endmember-${e.id}.csv`;
    texts[path] = csv(['reflectance'], [endmemberSpectra[j]]);
    return { id: e.id, path };
  });
  const series = g.ageing.seriesHours.map((h) => world.swatchReflectance(g.mockupAbundance, g.ageing.illuminanceLux * h, 0));
  const seriesPath = `spectra/${stem}-ageing.csv`;
  texts[seriesPath] = csv(g.ageing.seriesHours.map((h) => `h${h}`), series);
  const mockupIds = g.ageing.mockupHours.map((h) => (h === 0 ? `${stem}-unaged` : `${stem}-aged-${h}h`));
  const manifest: RichObject['manifest'] = {
    id: `${g.id}-rich`,
    regions: [{ id: 'ground', fugitive: true, mockups: mockupIds, spectra: `${stem}-ageing`, hyperspectral: 'detail' }],
    mockups: mockupIds.map((id) => ({ id, fibre: g.info.fibre })),
    spectra: [{ id: `${stem}-ageing`, path: seriesPath, series: g.ageing.seriesHours.map((h) => ({ column: `h${h}`, ageingHours: h })), dyes }],
    ageing: { illuminanceLux: g.ageing.illuminanceLux, hours: g.ageing.hours, display: { ...g.ageing.display }, substrateYellowing: substrateYellowingRecord(world) },
    hyperspectral: [{ id: 'detail', protected: true }],
  };
  return { world, detail: renderRichDetail(world, pixelMm), manifest, texts, endmemberSpectra };
}

/** Noise-free spectrum of detail pixel p (shade included, on the cube's bands) at an object dose and age. */
export function pixelSpectrumAt(obj: RichObject, p: number, objectDoseLuxHours: number, ageYears: number, scratch = new Float64Array(NW)): Float64Array {
  const { truth } = obj.detail;
  const nE = obj.world.garment.endmembers.length;
  obj.world.clothReflectance(truth.areas.subarray(p * nE, (p + 1) * nE), truth.exposure[p] * objectDoseLuxHours, truth.rateMultiplier[p], ageYears, scratch);
  const onBands = resampleToBands(scratch, obj.world.bandsNm);
  for (let b = 0; b < onBands.length; b++) onBands[b] *= truth.shade[p];
  return onBands;
}

/** Each dye's concentration today in pixel p, as a share of the recipe amount (thread-weighted uptake). */
export function pixelConcentrationsToday(obj: RichObject, p: number): Float64Array {
  const { spec } = obj.world;
  const { truth } = obj.detail;
  const g = obj.world.garment;
  const nE = g.endmembers.length;
  const uptake = spec.threads.reduce((s, t) => s + t.share * t.uptake, 0);
  return Float64Array.from(spec.dyes, (d) => {
    let area = 0;
    g.endmembers.forEach((e, j) => {
      if (e.dyes.includes(d.id)) area += truth.areas[p * nE + j];
    });
    return area * uptake * dyeLeft(d, truth.exposure[p] * spec.doseTodayLuxHours, truth.rateMultiplier[p]).dye;
  });
}

/** Mean CIELAB (D65, CIE 1931 2 deg, the app's default) of noise-free pixels, each with its own shade. */
function meanLab(obj: RichObject, pixels: ArrayLike<number>, objectDoseLuxHours: number, ageYears: number): [number, number, number] {
  const bands = obj.world.bandsNm;
  const m: [number, number, number] = [0, 0, 0];
  const scratch = new Float64Array(NW);
  for (let i = 0; i < pixels.length; i++) {
    const lab = xyzToLab(spectrumToXyz(bands, pixelSpectrumAt(obj, pixels[i], objectDoseLuxHours, ageYears, scratch)), WHITE_D65_XYZ);
    m[0] += lab[0];
    m[1] += lab[1];
    m[2] += lab[2];
  }
  return [m[0] / pixels.length, m[1] / pixels.length, m[2] / pixels.length];
}

/** What the world knows about its fugitive ground (truth label 1) in the detail, for the tests and truth.json. */
export interface RichTruth {
  id: string;
  seed: number;
  note: string;
  doseTodayLuxHours: number;
  ageYears: number;
  display: { illuminanceLux: number; hoursPerDay: number; daysPerYear: number };
  physics: {
    threads: { id: string; share: number; scatter560: number; scatterExponent: number; thickness560: number; uptake: number }[];
    dyes: { id: string; concentration: number; kPerLuxHour: number; beta: number; scatterPerUnit: number; product: null | { yieldShare: number; kPerLuxHour: number } }[];
    rateSpread: number;
    yellowingPerYear: number;
    saunderson: { k1: number; k2: number; specularSeen: number };
    backingR: number;
    noise: string;
  };
  region: {
    id: 'ground';
    pixels: number;
    /** 95th percentile of the pixels' doses today: the detail's most exposed part. */
    exposedDoseLuxHours: number;
    /** 5th percentile: the best-protected part. */
    protectedDoseLuxHours: number;
    /** Mean CIELAB as made (dose 0, age 0), as made but with today's yellowing, and today. */
    madeLab: [number, number, number];
    madeWithTodaysYellowingLab: [number, number, number];
    todayLab: [number, number, number];
    /** Each pixel at dose exposure x (doseToday + display dose of t years), aged t more years. */
    future: { years: number; lab: [number, number, number] }[];
  };
}

export const RICH_TRUTH_YEARS: readonly number[] = [10, 25, 50, 100];

export function richTruth(obj: RichObject, years: readonly number[] = RICH_TRUTH_YEARS): RichTruth {
  const { spec } = obj.world;
  const { truth } = obj.detail;
  const n = truth.width * truth.height;
  const region: number[] = [];
  for (let p = 0; p < n; p++) if (truth.label[p] === 1) region.push(p);
  const doses = Float64Array.from(region, (p) => truth.exposure[p] * spec.doseTodayLuxHours).sort();
  const at = (q: number): number => doses[Math.min(doses.length - 1, Math.max(0, Math.round((q / 100) * (doses.length - 1))))];
  const d = spec.garment.ageing.display;
  const perYear = d.illuminanceLux * d.hoursPerDay * d.daysPerYear;
  return {
    id: `${spec.garment.id}-rich`,
    seed: spec.seed,
    note: 'tools/demo/richWorld.ts: the truth of a world with richer physics than the app assumes; never read by the app',
    doseTodayLuxHours: spec.doseTodayLuxHours,
    ageYears: spec.ageYears,
    display: { ...d },
    physics: {
      threads: spec.threads.map((t) => ({ id: t.id, share: t.share, scatter560: t.scatter560, scatterExponent: t.scatterExponent, thickness560: t.thickness560, uptake: t.uptake })),
      dyes: spec.dyes.map((x) => ({
        id: x.id, concentration: x.concentration, kPerLuxHour: x.kPerLuxHour, beta: x.beta, scatterPerUnit: x.scatterPerUnit,
        product: x.product ? { yieldShare: x.product.yieldShare, kPerLuxHour: x.product.kPerLuxHour } : null,
      })),
      rateSpread: spec.rateSpread,
      yellowingPerYear: spec.yellowingPerYear,
      saunderson: { ...spec.saunderson },
      backingR: spec.backingR,
      noise: 'additive N(0, hsiNoiseSigma(band)) plus multiplicative 0.3 %',
    },
    region: {
      id: 'ground',
      pixels: region.length,
      exposedDoseLuxHours: at(95),
      protectedDoseLuxHours: at(5),
      madeLab: meanLab(obj, region, 0, 0),
      madeWithTodaysYellowingLab: meanLab(obj, region, 0, spec.ageYears),
      todayLab: meanLab(obj, region, spec.doseTodayLuxHours, spec.ageYears),
      future: years.map((y) => ({ years: y, lab: meanLab(obj, region, spec.doseTodayLuxHours + perYear * y, spec.ageYears + y) })),
    },
  };
}

/**
 * Writes the spectral part of the object (spectra CSVs, the ENVI detail, spectral.json: the
 * object.json fields the spectral model reads) and, next to it, truth.json and the per-pixel truth
 * (float32 little-endian, pixel-major): concentrations today, exposure, shade, truth labels.
 */
export function writeRichObject(obj: RichObject, dir: string, truth: RichTruth = richTruth(obj)): string[] {
  const files: string[] = [];
  const put = (rel: string, data: string | Uint8Array): void => {
    writeFileMkdir(join(dir, rel), data);
    files.push(rel);
  };
  for (const [path, text] of Object.entries(obj.texts)) put(path, text);
  const envi = writeEnvi(obj.detail.cube, { interleave: 'bip', dataType: 4, byteOrder: 0, description: `fadeatlas rich world ${obj.manifest.id}` });
  put('hsi/detail.hdr', envi.header);
  put('hsi/detail.raw', new Uint8Array(envi.data));
  put('spectral.json', JSON.stringify({ ...obj.manifest, hyperspectral: [{ ...obj.manifest.hyperspectral[0], header: 'hsi/detail.hdr', data: 'hsi/detail.raw' }] }, null, 2) + '\n');
  const { truth: t } = obj.detail;
  const n = t.width * t.height;
  const dyes = obj.world.spec.dyes.length;
  const conc = new Float32Array(n * dyes);
  for (let p = 0; p < n; p++) conc.set(pixelConcentrationsToday(obj, p), p * dyes);
  const bytes = (a: Float32Array | Uint8Array): Uint8Array => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  put('truth/concentrations.f32', bytes(conc));
  put('truth/exposure.f32', bytes(t.exposure));
  put('truth/shade.f32', bytes(t.shade));
  put('truth/labels.u8', bytes(t.label));
  put('truth.json', JSON.stringify({ ...truth, width: t.width, height: t.height, dyeOrder: obj.world.spec.dyes.map((d) => d.id), files }, null, 2) + '\n');
  return files;
}

/** Silk warp and a creamier, less absorbent silk weft; cotton warp and a linen-like weft. */
const silkWeftR = Float64Array.from(silkReflectance, (r, i) => Math.max(0.05, r - 0.06 * Math.exp(-(W[i] - 400) / 60) - 0.02));
const linenWeftR = Float64Array.from(cottonReflectance, (r, i) => Math.max(0.05, r - 0.1 * Math.exp(-(W[i] - 400) / 90) - 0.05));

export function kimonoRichSpec(seed = 1887, garment: Garment = kimonoGarment(seed)): RichWorldSpec {
  const kYellow = garment.dyes.find((d) => d.id === 'yellow')!.kPerMlxh / 1e6;
  return {
    garment,
    threads: [
      { id: 'warp (silk)', share: 0.75, substrateR: silkReflectance, scatter560: 1, scatterExponent: 0.6, thickness560: 12, uptake: 1 },
      { id: 'weft (silk, another batch)', share: 0.25, substrateR: silkWeftR, scatter560: 1, scatterExponent: 0.9, thickness560: 10, uptake: 0.8 },
    ],
    dyes: [
      {
        id: 'yellow', absorption: absorption.yellow, scatterPerUnit: 0.008, concentration: 6, kPerLuxHour: 1.3 * kYellow, beta: 0.7,
        // A brownish photoproduct: the green goes olive-brown (hue ~85-93, L* ~50) before it pales to a yellowish beige.
        product: { absorption: absorption.brown, yieldShare: 0.4, kPerLuxHour: 0.5 * kYellow },
      },
      { id: 'indigo', absorption: absorption.indigo, scatterPerUnit: 0.012, concentration: 3, kPerLuxHour: 4 * kYellow, beta: 0.75 },
    ],
    rateSpread: 0.25,
    yellowingPerYear: 2e-4,
    saunderson: { k1: 0.04, k2: 0.55, specularSeen: 0.02 },
    backingR: 0.45,
    doseTodayLuxHours: garment.doseTodayMlxh * 1e6,
    ageYears: garment.info.todayYear - garment.info.madeYear,
    seed,
  };
}

export function dressRichSpec(seed = 1887, garment: Garment = dressGarment(seed)): RichWorldSpec {
  const kTurquoise = garment.dyes.find((d) => d.id === 'turquoise')!.kPerMlxh / 1e6;
  return {
    garment,
    threads: [
      { id: 'warp (cotton)', share: 0.5, substrateR: cottonReflectance, scatter560: 1, scatterExponent: 0.5, thickness560: 14, uptake: 1 },
      { id: 'weft (linen-like bast)', share: 0.5, substrateR: linenWeftR, scatter560: 1, scatterExponent: 0.8, thickness560: 10, uptake: 0.7 },
    ],
    dyes: [
      { id: 'turquoise', absorption: absorption.turquoise, scatterPerUnit: 0.01, concentration: 5, kPerLuxHour: kTurquoise, beta: 0.65 },
      { id: 'red', absorption: absorption.red, scatterPerUnit: 0.01, concentration: 5, kPerLuxHour: 0, beta: 1 },
      { id: 'brown', absorption: absorption.brown, scatterPerUnit: 0.01, concentration: 5, kPerLuxHour: 0, beta: 1 },
    ],
    rateSpread: 0.25,
    yellowingPerYear: 1.2e-4,
    saunderson: { k1: 0.04, k2: 0.55, specularSeen: 0.015 },
    backingR: 0.45,
    doseTodayLuxHours: garment.doseTodayMlxh * 1e6,
    ageYears: garment.info.todayYear - garment.info.madeYear,
    seed,
  };
}

/** The rich world of a demo garment (the demo generator's physics). */
export function richSpecFor(garment: Garment, seed: number): RichWorldSpec {
  return garment.id === 'kimono' ? kimonoRichSpec(seed, garment) : dressRichSpec(seed, garment);
}

/** A written rich object read back as the app reads it: spectral.json, every CSV it names, the ENVI detail, truth.json. */
export interface RichObjectFiles {
  // The object.json fields the spectral model reads (buildSpectralModelFromObject takes it as it is).
  manifest: RichObject['manifest'] & { hyperspectral: { id: string; protected: boolean; header: string; data: string }[] };
  texts: Record<string, string>;
  cube: HyperCube;
  truth: RichTruth;
}

export function readRichObject(dir: string): RichObjectFiles {
  const manifest = JSON.parse(readFileSync(join(dir, 'spectral.json'), 'utf8')) as RichObjectFiles['manifest'];
  const texts: Record<string, string> = {};
  for (const s of manifest.spectra) for (const path of [s.path, ...s.dyes.map((d) => d.path)]) texts[path] = readFileSync(join(dir, path), 'utf8');
  const h = manifest.hyperspectral[0];
  const cube = readEnvi(readFileSync(join(dir, h.header), 'utf8'), readFileSync(join(dir, h.data)));
  return { manifest, texts, cube, truth: JSON.parse(readFileSync(join(dir, 'truth.json'), 'utf8')) as RichTruth };
}

/** The default pixel size of the rich detail: the demo scale's. */
export const RICH_PIXEL_MM = DEMO_SCALES.demo.hsiPixelMm;
