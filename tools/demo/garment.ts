// The shape every generated garment shares: panels of fabric (each a parametric surface with its
// own UV chart), a dye system (fibre states and each dye's base rate; the optics and the kinetics
// are the rich world's, richWorld.ts) and a surface model that says, for any fabric point, what was
// dyed there, how much light reaches it and how the scan shades it.

/** One piece of fabric: a rectangle (s across, t down, both 0..1) mapped into 3D, seen from outside. */
export interface Panel {
  readonly id: string;
  readonly label: string;
  /** Fabric size of the chart (metres), so every chart gets the same texel density. */
  readonly widthM: number;
  readonly heightM: number;
  /** 'front' or 'reverse' half of the garment, for the dated photographs. */
  readonly side: 'front' | 'reverse';
  /** Position in metres (y up, +z towards the front viewer) at fabric coordinates (s, t). */
  position(s: number, t: number, out: Float64Array): void;
}

/** What the surface model returns for one fabric point; filled in place (no allocation per texel). */
export interface FabricSample {
  /** Endmember abundances before any light (sum 1), in the dye system's endmember order. */
  readonly abundance0: Float64Array;
  /** Relative light exposure 0..1 (1 = the most exposed place on the object). */
  exposure: number;
  /** Multiplicative shading the capture bakes in (ambient occlusion x weave grain), ~0.6..1.1. */
  shading: number;
  /** Truth label: 0 = not a segmented region, i = regions[i-1] of the object. */
  label: number;
}

export interface Endmember {
  readonly id: string;
  readonly label: string;
  /** The dyes this fibre state holds; [] is the undyed substrate. */
  readonly dyes: readonly string[];
}

export interface DyeKinetics {
  readonly id: string;
  readonly label: string;
  /** Base loss rate of the dye per photometric dose, 1/(Mlx h), fitted first order to RCE data; the rich world scales it (its kPerLuxHour, stretched); 0 = non-fugitive. */
  readonly kPerMlxh: number;
  readonly source: string;
}

export interface SurfaceModel {
  /** footprintMm: the size of the pixel that samples the point (edges are antialiased over it). */
  sample(panelIndex: number, s: number, t: number, footprintMm: number, out: FabricSample): void;
}

export interface RegionTruth {
  readonly id: string;
  readonly label: string;
  readonly fugitive: boolean;
  readonly priority: number;
  readonly boxes: ReadonlyArray<{ h: [number, number]; s: [number, number]; v: [number, number] }>;
}

export interface PhotoPlan {
  readonly id: string;
  readonly year: number;
  readonly side: 'front' | 'reverse';
  /** Cumulative object dose at that date as a fraction of today's. */
  readonly doseFraction: number;
  /** Light of the photograph and the camera's white-balance error (linear RGB gains). */
  readonly illuminant: { kelvin: number; locus: 'planckian' | 'daylight' };
  readonly whiteBalanceGain: [number, number, number];
}

export interface AgeingPlan {
  readonly illuminanceLux: number;
  readonly hours: number;
  /** Ageing times of the spectral series (and of the mockups, a subset). */
  readonly seriesHours: readonly number[];
  readonly mockupHours: readonly number[];
  readonly display: { illuminanceLux: number; hoursPerDay: number; daysPerYear: number };
}

export interface GarmentInfo {
  readonly title: string;
  readonly date: string;
  readonly description: string;
  readonly accession: string;
  readonly fibre: 'silk' | 'cotton';
  readonly dyeLabel: string;
  readonly mockupStem: string;
  readonly regionLabel: string;
  readonly weave: 'satin' | 'plain';
  /** Dates for the dose history: the object's making and today. */
  readonly madeYear: number;
  readonly todayYear: number;
}

export interface Garment {
  readonly id: 'kimono' | 'dress';
  readonly info: GarmentInfo;
  readonly panels: readonly Panel[];
  readonly endmembers: readonly Endmember[];
  /** Abundances of the mockup swatch before ageing. */
  readonly mockupAbundance: Float64Array;
  readonly ageing: AgeingPlan;
  readonly photos: readonly PhotoPlan[];
  /** Where the HSI patch lies: a panel and the fabric point (mm) of its top-left corner. */
  readonly hsiPatch: { panelIndex: number; x0Mm: number; y0Mm: number; widthMm: number; heightMm: number };
  readonly dyes: readonly DyeKinetics[];
  readonly regions: readonly RegionTruth[];
  readonly surface: SurfaceModel;
  /** Object dose today at exposure 1, Mlx h. */
  readonly doseTodayMlxh: number;
}
