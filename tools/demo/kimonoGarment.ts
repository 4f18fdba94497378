// The silk kimono on a T-bar: body (back, two overlapping fronts, sides), four sleeve faces and a
// collar band; yellow over-dyed with indigo with white shibori rings and leaves; light exposure high
// on the front and shoulders, low on the back, in fold hollows and under the front overlap.
import type { DyeKinetics, Endmember, FabricSample, Garment, Panel, RegionTruth, SurfaceModel } from './garment';
import { foldDisplacementM, foldHollow, type FoldSpec } from './foldField';
import { cellRandom, coverageFromDistance, leafDistanceMm, ringDistanceMm } from './motifs';
import { valueNoise } from './prng';
import { rceFadingRates } from '../../src/demo-data/rceFits';

const TOP_Y = 1.64;
const BODY_H = 1.5;
const HALF_W = 0.32;
const SLEEVE_W = 0.66;
const SLEEVE_H = 0.5;
const COLLAR_W = 0.06;
const COLLAR_T = 0.55;

/** Free edge of the wearer's left (over) front and of the right (under) front: a V at the neck. */
const overEdgeX = (t: number): number => -0.1 + 0.15 * Math.max(0, 1 - t / 0.35);
const underEdgeX = (t: number): number => 0.1 - 0.15 * Math.max(0, 1 - t / 0.35);

interface KimonoPanel extends Panel {
  readonly fold: FoldSpec;
  readonly baseExposure: number;
  readonly kind: 'body' | 'under' | 'sleeve' | 'side' | 'collar';
}

function panel(p: Omit<KimonoPanel, 'position'>, position: (s: number, t: number, out: Float64Array, self: KimonoPanel) => void): KimonoPanel {
  const self: KimonoPanel = { ...p, position: (s, t, out) => position(s, t, out, self) };
  return self;
}

const sleeveBulgeM = (t: number): number => 0.005 + 0.04 * Math.sqrt(Math.max(0, 1 - (2 * t - 1) ** 6));

function makePanels(seed: number): KimonoPanel[] {
  const ph = (i: number): number => 2 * Math.PI * valueNoiseUnit(seed, i);
  const bodyFold = (i: number, wl: number): FoldSpec => ({ wavelengthM: wl, amplitudeTopM: 0.004, amplitudeBottomM: 0.026, phaseRad: ph(i) });
  const sleeveFold = (i: number): FoldSpec => ({ wavelengthM: 0.22, amplitudeTopM: 0.003, amplitudeBottomM: 0.012, phaseRad: ph(i) });
  const sideFold = (i: number): FoldSpec => ({ wavelengthM: 0.1, amplitudeTopM: 0.002, amplitudeBottomM: 0.008, phaseRad: ph(i) });
  const under = panel({ id: 'front-right', label: 'Right front (under)', widthM: 0.42, heightM: BODY_H, side: 'front', fold: bodyFold(1, 0.17), baseExposure: 1, kind: 'under' },
    (s, t, o, self) => {
      const x0 = -HALF_W;
      o[0] = x0 + s * (underEdgeX(t) - x0);
      o[1] = TOP_Y - BODY_H * t;
      o[2] = 0.06 + 0.012 * Math.sin(Math.PI * s) + foldDisplacementM(self.fold, s * self.widthM, t);
    });
  const over = panel({ id: 'front-left', label: 'Left front (over)', widthM: 0.42, heightM: BODY_H, side: 'front', fold: bodyFold(2, 0.17), baseExposure: 1, kind: 'body' },
    (s, t, o, self) => {
      const x0 = overEdgeX(t);
      o[0] = x0 + s * (HALF_W - x0);
      o[1] = TOP_Y - BODY_H * t;
      o[2] = 0.075 + 0.012 * Math.sin(Math.PI * s) + foldDisplacementM(self.fold, s * self.widthM, t);
    });
  const panels: KimonoPanel[] = [
    panel({ id: 'back', label: 'Back', widthM: 0.64, heightM: BODY_H, side: 'reverse', fold: bodyFold(0, 0.2), baseExposure: 0.3, kind: 'body' },
      (s, t, o, self) => {
        o[0] = HALF_W - 2 * HALF_W * s;
        o[1] = TOP_Y - BODY_H * t;
        o[2] = -0.065 - 0.015 * Math.sin(Math.PI * s) - foldDisplacementM(self.fold, s * self.widthM, t);
      }),
    under,
    over,
    panel({ id: 'side-right', label: 'Right side', widthM: 0.125, heightM: BODY_H, side: 'front', fold: sideFold(3), baseExposure: 0.5, kind: 'side' },
      (s, t, o, self) => {
        o[0] = -HALF_W - 0.01 * Math.sin(Math.PI * s) - foldDisplacementM(self.fold, s * self.widthM, t);
        o[1] = TOP_Y - BODY_H * t;
        o[2] = -0.065 + 0.125 * s;
      }),
    panel({ id: 'side-left', label: 'Left side', widthM: 0.125, heightM: BODY_H, side: 'front', fold: sideFold(4), baseExposure: 0.5, kind: 'side' },
      (s, t, o, self) => {
        o[0] = HALF_W + 0.01 * Math.sin(Math.PI * s) + foldDisplacementM(self.fold, s * self.widthM, t);
        o[1] = TOP_Y - BODY_H * t;
        o[2] = 0.06 - 0.125 * s;
      }),
    panel({ id: 'sleeve-right-front', label: 'Right sleeve, front', widthM: SLEEVE_W, heightM: SLEEVE_H, side: 'front', fold: sleeveFold(5), baseExposure: 0.85, kind: 'sleeve' },
      (s, t, o, self) => {
        o[0] = -HALF_W - SLEEVE_W + SLEEVE_W * s;
        o[1] = TOP_Y - SLEEVE_H * t;
        o[2] = sleeveBulgeM(t) + foldDisplacementM(self.fold, s * self.widthM, t);
      }),
    panel({ id: 'sleeve-right-back', label: 'Right sleeve, back', widthM: SLEEVE_W, heightM: SLEEVE_H, side: 'reverse', fold: sleeveFold(6), baseExposure: 0.25, kind: 'sleeve' },
      (s, t, o, self) => {
        o[0] = -HALF_W - SLEEVE_W * s;
        o[1] = TOP_Y - SLEEVE_H * t;
        o[2] = -sleeveBulgeM(t) - foldDisplacementM(self.fold, s * self.widthM, t);
      }),
    panel({ id: 'sleeve-left-front', label: 'Left sleeve, front', widthM: SLEEVE_W, heightM: SLEEVE_H, side: 'front', fold: sleeveFold(7), baseExposure: 0.85, kind: 'sleeve' },
      (s, t, o, self) => {
        o[0] = HALF_W + SLEEVE_W * s;
        o[1] = TOP_Y - SLEEVE_H * t;
        o[2] = sleeveBulgeM(t) + foldDisplacementM(self.fold, s * self.widthM, t);
      }),
    panel({ id: 'sleeve-left-back', label: 'Left sleeve, back', widthM: SLEEVE_W, heightM: SLEEVE_H, side: 'reverse', fold: sleeveFold(8), baseExposure: 0.25, kind: 'sleeve' },
      (s, t, o, self) => {
        o[0] = HALF_W + SLEEVE_W - SLEEVE_W * s;
        o[1] = TOP_Y - SLEEVE_H * t;
        o[2] = -sleeveBulgeM(t) - foldDisplacementM(self.fold, s * self.widthM, t);
      }),
    panel({ id: 'collar', label: 'Collar', widthM: COLLAR_W, heightM: COLLAR_T * BODY_H, side: 'front', fold: { wavelengthM: 1, amplitudeTopM: 0, amplitudeBottomM: 0, phaseRad: 0 }, baseExposure: 0.95, kind: 'collar' },
      (s, t, o) => {
        const tb = COLLAR_T * t;
        const x0 = overEdgeX(tb);
        over.position((COLLAR_W * s) / (HALF_W - x0), tb, o);
        o[2] += 0.006;
      }),
  ];
  return panels;
}

function valueNoiseUnit(seed: number, i: number): number {
  return 0.5 + 0.5 * valueNoise(i * 3.7 + 0.5, 0.25, seed, 77);
}

const MOTIF_CELL_MM = 110;

class KimonoSurface implements SurfaceModel {
  constructor(private readonly panels: readonly KimonoPanel[], private readonly seed: number) {}

  /** Signed distance (mm) to the nearest white resist motif; +large where there is none. */
  resistDistanceMm(panelIndex: number, xMm: number, yMm: number): number {
    const cx = Math.floor(xMm / MOTIF_CELL_MM);
    const cy = Math.floor(yMm / MOTIF_CELL_MM);
    let best = 1e9;
    for (let j = cy - 1; j <= cy + 1; j++) {
      for (let i = cx - 1; i <= cx + 1; i++) {
        const kind = cellRandom(this.seed, panelIndex, i, j, 0);
        if (kind > 0.86) continue;
        const mx = (i + 0.5) * MOTIF_CELL_MM + (cellRandom(this.seed, panelIndex, i, j, 1) - 0.5) * 40;
        const my = (j + 0.5) * MOTIF_CELL_MM + (cellRandom(this.seed, panelIndex, i, j, 2) - 0.5) * 40;
        const dx = xMm - mx;
        const dy = yMm - my;
        if (dx * dx + dy * dy > 60 * 60) continue;
        const a = cellRandom(this.seed, panelIndex, i, j, 3);
        const b = cellRandom(this.seed, panelIndex, i, j, 4);
        const d = kind < 0.5
          ? ringDistanceMm(dx, dy, 13 + 7 * a, 3 + 1.2 * b)
          : leafDistanceMm(dx, dy, Math.PI * a, 30 + 14 * b, 10 + 5 * a);
        if (d < best) best = d;
      }
    }
    return best;
  }

  sample(panelIndex: number, s: number, t: number, footprintMm: number, out: FabricSample): void {
    const p = this.panels[panelIndex];
    const xM = s * p.widthM;
    const xMm = xM * 1000;
    const yMm = t * p.heightM * 1000;
    const dist = p.kind === 'collar' ? 1e9 : this.resistDistanceMm(panelIndex, xMm, yMm);
    const resist = coverageFromDistance(dist, footprintMm);
    // Uneven dye uptake: a little undyed silk showing through, varying over a few centimetres.
    const uneven = 0.5 + 0.5 * valueNoise(xMm / 45, yMm / 45, this.seed, 11 + panelIndex);
    const green = (1 - resist) * (0.99 - 0.09 * uneven);
    const a = out.abundance0;
    a[0] = 1 - green; // silk
    a[1] = 0; // yellow-only fibre
    a[2] = 0; // indigo-only fibre
    a[3] = green; // yellow over-dyed with indigo
    out.label = dist > 0 ? 1 : 0;

    const hollow = foldHollow(p.fold, xM, t);
    let exposure = p.baseExposure;
    let occlusion = 1 - 0.22 * hollow;
    if (p.kind === 'sleeve') exposure *= 0.85 + 0.15 * (1 - t);
    else exposure *= 0.8 + 0.2 * (1 - t) * (1 - t);
    if (p.kind === 'under') {
      // The over front lies on this part: it has been in the dark (the "inner folds").
      const pos = this.tmp;
      p.position(s, t, pos);
      const covered = smoothstep(-0.01, 0.01, pos[0] - overEdgeX(t));
      exposure *= 1 - 0.97 * covered;
      occlusion *= 1 - 0.25 * covered;
    }
    exposure *= (1 - 0.55 * hollow) * (1 + 0.04 * valueNoise(xMm / 120, yMm / 120, this.seed, 31 + panelIndex));
    out.exposure = Math.min(1, Math.max(0.02, exposure));
    const grain = 1 + 0.035 * valueNoise(xMm / 1.7, yMm / 1.7, this.seed, 41) + 0.02 * valueNoise(xMm / 7, yMm / 7, this.seed, 42);
    out.shading = occlusion * grain;
  }

  private readonly tmp = new Float64Array(3);
}

function smoothstep(e0: number, e1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}

export const KIMONO_ENDMEMBERS: readonly Endmember[] = [
  { id: 'silk', label: 'Undyed silk (substrate)', dyes: [] },
  { id: 'yellow', label: 'Silk dyed yellow (berberine-type)', dyes: ['yellow'] },
  { id: 'indigo', label: 'Silk dyed with indigo', dyes: ['indigo'] },
  { id: 'green', label: 'Silk dyed yellow, over-dyed with indigo', dyes: ['yellow', 'indigo'] },
];

const kYellow = rceFadingRates.berberineOnPaper.kPerMlxh;
export const KIMONO_DYES: readonly DyeKinetics[] = [
  { id: 'yellow', label: 'Yellow (berberine-type)', kPerMlxh: kYellow, source: 'first-order rate fitted to the RCE berberine (yellowwood) microfading series' },
  {
    id: 'indigo',
    label: 'Indigo',
    kPerMlxh: 4 * kYellow,
    source: 'set to 4x the yellow: the kimono loses indigo first (green -> brown -> yellowish); the RCE indigo print on paper shows no resolvable loss over 1.4 Mlx h',
  },
];

export const KIMONO_REGIONS: readonly RegionTruth[] = [
  {
    id: 'ground',
    label: 'Green ground (yellow over-dyed with indigo)',
    fugitive: true,
    priority: 1,
    // s from 0.27: the resist's white silk, yellowed with age, reaches 0.25-0.27 under the capture light.
    boxes: [{ h: [28, 80], s: [0.27, 1], v: [0.12, 1] }],
  },
];

export function kimonoGarment(seed: number): Garment {
  const panels = makePanels(seed);
  return {
    id: 'kimono',
    info: {
      title: 'Silk kimono on a T-bar (generated demo)',
      date: '1992',
      description:
        'A generated stand-in for a shibori-dyed silk kimono: green from a yellow dye over-dyed with indigo, with white resist rings and leaves. ' +
        'The front and shoulders have faded to brown and yellowish where indigo was lost first; the back and the inside of the front overlap kept more green.',
      accession: 'DEMO.KIMONO.1',
      fibre: 'silk',
      dyeLabel: 'berberine-type yellow over-dyed with indigo',
      mockupStem: 'silk-green',
      regionLabel: 'Green ground (yellow over-dyed with indigo)',
      weave: 'satin',
      madeYear: 1992,
      todayYear: 2024,
    },
    panels,
    endmembers: KIMONO_ENDMEMBERS,
    mockupAbundance: Float64Array.of(0, 0, 0, 1),
    // 7000 lx x 259 h = 1.81 Mlx h, stated as 2.5 years of display at 200 lx, 10 h/day, 363 days/year.
    ageing: {
      illuminanceLux: 7000,
      hours: 259,
      seriesHours: [0, 25, 50, 100, 150, 200, 259],
      mockupHours: [0, 100, 259],
      display: { illuminanceLux: 200, hoursPerDay: 10, daysPerYear: 363 },
    },
    photos: [
      { id: '2006-front', year: 2006, side: 'front', doseFraction: 0.22, illuminant: { kelvin: 3200, locus: 'planckian' }, whiteBalanceGain: [1.07, 1, 0.88] },
      { id: '2019-front', year: 2019, side: 'front', doseFraction: 0.7, illuminant: { kelvin: 6500, locus: 'daylight' }, whiteBalanceGain: [0.95, 1, 1.06] },
      { id: '2024-reverse', year: 2024, side: 'reverse', doseFraction: 1, illuminant: { kelvin: 4000, locus: 'planckian' }, whiteBalanceGain: [0.98, 1.04, 0.97] },
    ],
    // On the right (under) front, straddling the edge of the over front: kept green inside, faded outside.
    hsiPatch: { panelIndex: 1, x0Mm: 155, y0Mm: 600, widthMm: 130, heightMm: 170 },
    dyes: KIMONO_DYES,
    regions: KIMONO_REGIONS,
    surface: new KimonoSurface(panels, seed),
    doseTodayMlxh: 4.0,
  };
}
