// The Victorian printed cotton dress on a mannequin: bodice (front, back) with two front flaps,
// two sleeves and a bustled skirt; a turquoise single-dye ground with red and brown circular
// emblems (non-fugitive). The flaps kept the ground beneath them nearly out of the light.
import type { DyeKinetics, Endmember, FabricSample, Garment, Panel, RegionTruth, SurfaceModel } from './garment';
import { cellRandom, coverageFromDistance, discDistanceMm, ringDistanceMm } from './motifs';
import { valueNoise } from './prng';
import { rceFadingRates } from '../../src/demo-data/rceFits';

interface DressPanel extends Panel {
  /** Physical width of the fabric across at height t (the chart is a rectangle; the cloth is not). */
  widthAtM(t: number): number;
  /** Light exposure 0..1 and fold hollowness 0..1 at (s, t), written into out[0], out[1]. */
  light(s: number, t: number, out: Float64Array): void;
  readonly kind: 'bodice-front' | 'bodice-back' | 'flap' | 'skirt' | 'sleeve';
}

const cosineBlend = (a: number, b: number, t: number): number => a + (b - a) * 0.5 * (1 - Math.cos(Math.PI * Math.min(1, Math.max(0, t))));

/** Bodice cross-section semi-axes at height y (metres): shoulders, bust, waist. */
function bodiceRadii(y: number, out: Float64Array): void {
  if (y >= 1.25) {
    const t = (1.42 - y) / 0.17;
    out[0] = cosineBlend(0.17, 0.165, t);
    out[1] = cosineBlend(0.085, 0.13, t);
  } else {
    const t = (1.25 - y) / 0.27;
    out[0] = cosineBlend(0.165, 0.14, t);
    out[1] = cosineBlend(0.13, 0.11, t);
  }
}

const BODICE_TOP = 1.42;
const BODICE_H = 0.44;
const FLAP_TOP = 1.2;
const FLAP_BOTTOM = 1.0;
const FLAP_THETA: ReadonlyArray<[number, number]> = [[-1.0, -0.3], [0.3, 1.0]];
const SKIRT_TOP = 1.0;
const SKIRT_H = 0.96;

/**
 * Angle on an ellipse (x = rx sin θ, z = rz cos θ) for a parameter φ spaced evenly in arc length,
 * to first order: the cloth's pattern coordinate then follows the cloth, and emblems stay round.
 */
function ellipseAngle(phi: number, rx: number, rz: number): number {
  return phi - ((rx - rz) / (2 * (rx + rz))) * Math.sin(2 * phi);
}

const halfEllipsePerimeter = (a: number, b: number): number => Math.PI * Math.sqrt((a * a + b * b) / 2);

function skirtRadii(t: number, back: boolean, out: Float64Array): void {
  out[0] = 0.135 + 0.315 * Math.pow(t, 0.85);
  out[1] = 0.105 + 0.27 * Math.pow(t, 0.85) + (back ? 0.16 * Math.sin(Math.PI * Math.min(1, t / 0.7)) : 0);
}

function makePanels(seed: number): DressPanel[] {
  const r = new Float64Array(2);
  const phase = 2 * Math.PI * (0.5 + 0.5 * valueNoise(0.3, 0.7, seed, 5));
  const bodice = (back: boolean): DressPanel => ({
    id: back ? 'bodice-back' : 'bodice-front',
    label: back ? 'Bodice, back' : 'Bodice, front',
    widthM: 0.47,
    heightM: BODICE_H,
    side: back ? 'reverse' : 'front',
    kind: back ? 'bodice-back' : 'bodice-front',
    widthAtM: (t) => {
      bodiceRadii(BODICE_TOP - BODICE_H * t, r);
      return halfEllipsePerimeter(r[0], r[1]);
    },
    position(s, t, o) {
      const y = BODICE_TOP - BODICE_H * t;
      bodiceRadii(y, r);
      const th = ellipseAngle((back ? Math.PI / 2 : -Math.PI / 2) + Math.PI * s, r[0], r[1]);
      o[0] = r[0] * Math.sin(th);
      o[1] = y;
      o[2] = r[1] * Math.cos(th);
    },
    light(s, t, o) {
      if (back) {
        o[0] = 0.3 * (0.85 + 0.15 * (1 - t));
        o[1] = 0;
        return;
      }
      const y = BODICE_TOP - BODICE_H * t;
      bodiceRadii(y, r);
      const th = ellipseAngle(-Math.PI / 2 + Math.PI * s, r[0], r[1]);
      const rm = 0.5 * (r[0] + r[1]);
      let covered = 0;
      for (const [a, b] of FLAP_THETA) {
        // Distances to the flap's outline in metres along the cloth; 4 mm soft shadow edge.
        const inside = Math.min((th - a) * rm, (b - th) * rm, FLAP_TOP - y, y - FLAP_BOTTOM);
        covered = Math.max(covered, smoothstep(-0.004, 0.004, inside));
      }
      o[0] = 0.95 * (0.85 + 0.15 * (1 - t)) * (1 - 0.95 * covered);
      o[1] = 0.6 * covered;
    },
  });
  const flap = (i: number): DressPanel => {
    const [a, b] = FLAP_THETA[i];
    return {
      id: i === 0 ? 'flap-right' : 'flap-left',
      label: i === 0 ? 'Right bodice flap' : 'Left bodice flap',
      widthM: 0.105,
      heightM: FLAP_TOP - FLAP_BOTTOM,
      side: 'front',
      kind: 'flap',
      widthAtM: (t) => {
        bodiceRadii(FLAP_TOP - (FLAP_TOP - FLAP_BOTTOM) * t, r);
        return (b - a) * 0.5 * (r[0] + r[1]);
      },
      position(s, t, o) {
        const y = FLAP_TOP - (FLAP_TOP - FLAP_BOTTOM) * t;
        bodiceRadii(y, r);
        const th = a + (b - a) * s;
        const lift = 0.006 + 0.008 * t;
        o[0] = (r[0] + lift) * Math.sin(th);
        o[1] = y;
        o[2] = (r[1] + lift) * Math.cos(th);
      },
      light(_s, t, o) {
        o[0] = 0.97 * (0.9 + 0.1 * (1 - t));
        o[1] = 0;
      },
    };
  };
  const skirt = (back: boolean): DressPanel => ({
    id: back ? 'skirt-back' : 'skirt-front',
    label: back ? 'Skirt, back (bustle)' : 'Skirt, front',
    widthM: 1.4,
    heightM: SKIRT_H + 0.05,
    side: back ? 'reverse' : 'front',
    kind: 'skirt',
    widthAtM: (t) => {
      skirtRadii(t, back, r);
      return halfEllipsePerimeter(r[0], r[1]);
    },
    position(s, t, o) {
      skirtRadii(t, back, r);
      const th = ellipseAngle((back ? Math.PI / 2 : -Math.PI / 2) + Math.PI * s, r[0], r[1]);
      const fold = (0.003 + 0.03 * t) * Math.sin(16 * th + phase);
      o[0] = (r[0] + fold) * Math.sin(th);
      o[1] = SKIRT_TOP - SKIRT_H * t;
      o[2] = (r[1] + fold) * Math.cos(th);
    },
    light(s, t, o) {
      skirtRadii(t, back, r);
      const th = ellipseAngle((back ? Math.PI / 2 : -Math.PI / 2) + Math.PI * s, r[0], r[1]);
      const hollow = Math.min(1, (0.003 + 0.03 * t) / 0.03) * 0.5 * (1 - Math.sin(16 * th + phase));
      const facing = Math.max(0, Math.cos(th));
      o[0] = (back ? 0.28 : 0.35 + 0.6 * facing) * (0.8 + 0.2 * (1 - t)) * (1 - 0.5 * hollow);
      o[1] = hollow;
    },
  });
  const sleeve = (i: number): DressPanel => {
    const sign = i === 0 ? -1 : 1;
    const A = [sign * 0.175, 1.37, 0.0];
    const B = [sign * 0.3, 0.93, 0.07];
    const d = [B[0] - A[0], B[1] - A[1], B[2] - A[2]];
    const len = Math.hypot(d[0], d[1], d[2]);
    d[0] /= len; d[1] /= len; d[2] /= len;
    // e2 horizontal across the arm, e1 = d x e2: (d, e2, e1) right-handed keeps normals outward.
    let e2 = [d[2], 0, -d[0]];
    const n2 = Math.hypot(e2[0], e2[1], e2[2]);
    e2 = e2.map((v) => v / n2);
    const e1 = [d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]];
    const radius = (t: number): number => 0.058 - 0.016 * t;
    // Seam on the inner side of the arm (towards the body).
    const seam = Math.atan2(-sign * e2[0], -sign * e1[0]);
    const dir = (s: number, o: Float64Array): void => {
      const ph = seam + 2 * Math.PI * s;
      const c = Math.cos(ph);
      const sn = Math.sin(ph);
      o[0] = c * e1[0] + sn * e2[0];
      o[1] = c * e1[1] + sn * e2[1];
      o[2] = c * e1[2] + sn * e2[2];
    };
    const n = new Float64Array(3);
    return {
      id: i === 0 ? 'sleeve-right' : 'sleeve-left',
      label: i === 0 ? 'Right sleeve' : 'Left sleeve',
      widthM: 2 * Math.PI * 0.058,
      heightM: len,
      side: 'front',
      kind: 'sleeve',
      widthAtM: (t) => 2 * Math.PI * radius(t),
      position(s, t, o) {
        dir(s, n);
        const rr = radius(t) * (1 + 0.04 * Math.sin(6 * Math.PI * t));
        o[0] = A[0] + d[0] * len * t + rr * n[0];
        o[1] = A[1] + d[1] * len * t + rr * n[1];
        o[2] = A[2] + d[2] * len * t + rr * n[2];
      },
      light(s, t, o) {
        dir(s, n);
        o[0] = (0.25 + 0.65 * Math.max(0, n[2]) + 0.1 * Math.max(0, n[1])) * (0.9 + 0.1 * (1 - t));
        o[1] = 0.5 * Math.max(0, -n[0] * sign);
      },
    };
  };
  return [bodice(false), bodice(true), flap(0), flap(1), skirt(false), skirt(true), sleeve(0), sleeve(1)];
}

function smoothstep(e0: number, e1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}

const EMBLEM_CELL_MM = 150;

class DressSurface implements SurfaceModel {
  private readonly light = new Float64Array(2);

  constructor(private readonly panels: readonly DressPanel[], private readonly seed: number) {}

  sample(panelIndex: number, s: number, t: number, footprintMm: number, out: FabricSample): void {
    const p = this.panels[panelIndex];
    const widthM = p.widthAtM(t);
    // Pattern in true cloth millimetres, so emblems stay round where the chart is stretched.
    const xMm = (s - 0.5) * widthM * 1000 + 5000;
    const yMm = t * p.heightM * 1000;
    const footprint = footprintMm * Math.max(0.3, widthM / p.widthM);
    const cx = Math.floor(xMm / EMBLEM_CELL_MM);
    const cy = Math.floor(yMm / EMBLEM_CELL_MM);
    let emblemDist = 1e9;
    let emblemKind = 0;
    let ringDist = 1e9;
    for (let j = cy - 1; j <= cy + 1; j++) {
      for (let i = cx - 1; i <= cx + 1; i++) {
        const k = cellRandom(this.seed, panelIndex, i, j, 0);
        if (k > 0.8) continue;
        const mx = (i + 0.5 + (j & 1) * 0.5) * EMBLEM_CELL_MM + (cellRandom(this.seed, panelIndex, i, j, 1) - 0.5) * 30;
        const my = (j + 0.5) * EMBLEM_CELL_MM + (cellRandom(this.seed, panelIndex, i, j, 2) - 0.5) * 30;
        const radius = 30 + 12 * cellRandom(this.seed, panelIndex, i, j, 3);
        const d = discDistanceMm(xMm - mx, yMm - my, radius);
        if (d < emblemDist) {
          emblemDist = d;
          emblemKind = k < 0.45 ? 2 : 3;
          // A reserved white ring 8 mm wide: wider than the clean-up closing bridges.
          ringDist = ringDistanceMm(xMm - mx, yMm - my, 0.6 * radius, 4);
        }
      }
    }
    const emblem = coverageFromDistance(emblemDist, footprint);
    const white = emblem * coverageFromDistance(ringDist, footprint);
    const dyedEmblem = emblem - white;
    const uneven = 0.5 + 0.5 * valueNoise(xMm / 50, yMm / 50, this.seed, 13 + panelIndex);
    const ground = (1 - emblem) * (0.985 - 0.05 * uneven);
    const a = out.abundance0;
    a[1] = ground;
    a[2] = emblemKind === 2 ? 0.93 * dyedEmblem : 0;
    a[3] = emblemKind === 3 ? 0.93 * dyedEmblem : 0;
    a[0] = 1 - a[1] - a[2] - a[3];
    // The reserved white ring inside an emblem is undyed cotton: no region.
    out.label = emblemDist > 0 ? 1 : ringDist > 0 ? emblemKind : 0;

    p.light(s, t, this.light);
    const exposure = this.light[0] * (1 + 0.04 * valueNoise(xMm / 130, yMm / 130, this.seed, 31 + panelIndex));
    out.exposure = Math.min(1, Math.max(0.02, exposure));
    const grain = 1 + 0.03 * valueNoise(xMm / 1.5, yMm / 1.5, this.seed, 43) + 0.02 * valueNoise(xMm / 6, yMm / 6, this.seed, 44);
    out.shading = (1 - 0.25 * this.light[1]) * grain;
  }
}

export const DRESS_ENDMEMBERS: readonly Endmember[] = [
  { id: 'cotton', label: 'Undyed cotton (substrate)', dyes: [] },
  { id: 'turquoise', label: 'Cotton dyed turquoise (triarylmethane basic green)', dyes: ['turquoise'] },
  { id: 'red', label: 'Cotton printed red (madder-type)', dyes: ['red'] },
  { id: 'brown', label: 'Cotton printed brown (catechu-type)', dyes: ['brown'] },
];

export const DRESS_DYES: readonly DyeKinetics[] = [
  {
    id: 'turquoise',
    label: 'Turquoise (triarylmethane)',
    kPerMlxh: 2 * rceFadingRates.bw1Wool.kPerMlxh,
    source: 'twice the first-order rate fitted to the RCE Blue Wool 1 series (triarylmethanes fade at or below BW1)',
  },
  { id: 'red', label: 'Red (madder-type)', kPerMlxh: 0, source: 'non-fugitive by construction' },
  { id: 'brown', label: 'Brown (catechu-type)', kPerMlxh: 0, source: 'non-fugitive by construction' },
];

export const DRESS_REGIONS: readonly RegionTruth[] = [
  { id: 'ground', label: 'Turquoise ground', fugitive: true, priority: 1, boxes: [{ h: [70, 200], s: [0.1, 1], v: [0.15, 1] }] },
  { id: 'emblem-red', label: 'Red emblems', fugitive: false, priority: 2, boxes: [{ h: [325, 20], s: [0.15, 1], v: [0.15, 1] }] },
  { id: 'emblem-brown', label: 'Brown emblems', fugitive: false, priority: 2, boxes: [{ h: [20, 60], s: [0.1, 1], v: [0.1, 0.85] }] },
];

export function dressGarment(seed: number): Garment {
  const panels = makePanels(seed);
  return {
    id: 'dress',
    info: {
      title: 'Victorian printed cotton dress on a mannequin (generated demo)',
      date: '1887',
      description:
        'A generated stand-in for a roller-printed cotton dress: a turquoise triarylmethane ground with red and brown circular emblems. ' +
        'The ground has faded to a pale blue-green wherever light reached it; under the two bodice flaps it is nearly as it was.',
      accession: 'DEMO.DRESS.1',
      fibre: 'cotton',
      dyeLabel: 'triarylmethane basic green (turquoise)',
      mockupStem: 'cotton-turquoise',
      regionLabel: 'Turquoise ground',
      weave: 'plain',
      madeYear: 1887,
      todayYear: 2024,
    },
    panels,
    endmembers: DRESS_ENDMEMBERS,
    mockupAbundance: Float64Array.of(0, 1, 0, 0),
    // Xenon, 45 klx x 203 h = 9.1 Mlx h (the paper's 203 h); at 50 lx, 8 h/day, 300 days/year, 76 years.
    ageing: {
      illuminanceLux: 45000,
      hours: 203,
      seriesHours: [0, 25, 50, 100, 150, 203],
      mockupHours: [0, 100, 203],
      display: { illuminanceLux: 50, hoursPerDay: 8, daysPerYear: 300 },
    },
    photos: [
      { id: '2024-reverse', year: 2024, side: 'reverse', doseFraction: 1, illuminant: { kelvin: 3500, locus: 'planckian' }, whiteBalanceGain: [1.05, 1, 0.92] },
    ],
    // On the front bodice, straddling the inner edge of the left flap: protected and exposed ground.
    hsiPatch: { panelIndex: 0, x0Mm: 215, y0Mm: 250, widthMm: 130, heightMm: 170 },
    regions: DRESS_REGIONS,
    dyes: DRESS_DYES,
    surface: new DressSurface(panels, seed),
    doseTodayMlxh: 5.0,
  };
}
