// CPU twin of shaders/sheen.glsl (issue 18): the Charlie sheen lobe (Estevez and Kulla 2017's
// distribution, Neubelt and Pettineo 2013's visibility), its directional albedo as a small table, and
// the scaling of the base lobes by what the sheen reflects. Float64; the shader reads the same table
// (set as the uniform sheenAlbedoTable).

/** Sheen roughness below this is a spike no 8-bit output resolves (three.js clamps the same). */
export const MIN_SHEEN_ROUGHNESS = 0.07;
/** Albedo table: SHEEN_E_MU cosines 0..1 by SHEEN_E_R roughnesses MIN_SHEEN_ROUGHNESS..1, both evenly spaced. */
export const SHEEN_E_MU = 16;
export const SHEEN_E_R = 8;

export interface SheenParams {
  /** Linear RGB sheen colour (KHR_materials_sheen sheenColorFactor); 0 = no sheen. */
  colour: ArrayLike<number>;
  /** Perceptual sheen roughness 0..1 (alpha = roughness^2). */
  roughness: number;
}

export function sheenAlpha(roughness: number): number {
  const r = Math.min(Math.max(roughness, MIN_SHEEN_ROUGHNESS), 1);
  return r * r;
}

/** Estevez and Kulla 2017: D = (2 + 1/a) sin^(1/a)(theta_h) / 2 pi; sin^2 floored at 2^-7 as the shader does. */
export function dCharlie(alpha: number, NoH: number): number {
  const inv = 1 / alpha;
  const sin2h = Math.max(1 - NoH * NoH, 0.0078125);
  return ((2 + inv) * Math.pow(sin2h, inv * 0.5)) / (2 * Math.PI);
}

/**
 * Neubelt and Pettineo 2013, the cloth visibility V = 1 / (4 (NoL + NoV - NoL NoV)), clamped to 1 as
 * Filament and three.js do (the shader's V_Neubelt). Chosen over Estevez and Kulla's fitted Lambda
 * (two pow and an exp per direction, 1.5x the frame on SwiftShader) for the frame cost (issue 18).
 */
export function vNeubelt(NoV: number, NoL: number): number {
  return Math.min(1, 1 / (4 * Math.max(NoL + NoV - NoL * NoV, 1e-4)));
}

/**
 * Directional albedo E(mu) = integral of D V cos over the hemisphere, by the midpoint rule on
 * (cos theta, phi); the table below was made with it (n = 256), tests re-run it.
 */
export function integrateSheenAlbedo(mu: number, roughness: number, n = 256): number {
  const alpha = sheenAlpha(roughness);
  const m = Math.min(Math.max(mu, 1e-3), 1);
  const ox = Math.sqrt(1 - m * m), oz = m;
  let sum = 0;
  const dc = 1 / n, dphi = Math.PI / n; // phi over 0..pi, doubled by symmetry
  for (let i = 0; i < n; i++) {
    const ct = (i + 0.5) * dc, st = Math.sqrt(1 - ct * ct);
    const v = vNeubelt(m, ct) * ct;
    for (let j = 0; j < n; j++) {
      const phi = (j + 0.5) * dphi;
      const hx = st * Math.cos(phi) + ox, hy = st * Math.sin(phi), hz = ct + oz;
      sum += dCharlie(alpha, hz / Math.hypot(hx, hy, hz)) * v;
    }
  }
  return 2 * sum * dc * dphi;
}

/**
 * E at mu = i / 15 (rows) and roughness 0.07 + 0.93 j / 7 (columns), from integrateSheenAlbedo(n = 256),
 * capped at 1 (the Neubelt visibility, not derived from a masking function, overshoots towards grazing:
 * up to 1.92 for the smoothest sheen at mu = 0) and below 1e-6 set to 0.
 */
export const SHEEN_ALBEDO_TABLE: readonly number[] = Object.freeze([
  1, 1, 0.975727, 0.790572, 0.684088, 0.618011, 0.57458, 0.544714,
  0.847808, 0.986017, 0.805852, 0.685554, 0.609608, 0.56014, 0.526679, 0.503241,
  0.314919, 0.701704, 0.651145, 0.585809, 0.53722, 0.503091, 0.479013, 0.461703,
  0.0948328, 0.478419, 0.515714, 0.494534, 0.46944, 0.448961, 0.433418, 0.421764,
  0.0215385, 0.313805, 0.40261, 0.414558, 0.408678, 0.399869, 0.391822, 0.385226,
  0.00389408, 0.201793, 0.312943, 0.347524, 0.356485, 0.357243, 0.355561, 0.353361,
  0.000554134, 0.126744, 0.241544, 0.290712, 0.311001, 0.319623, 0.323399, 0.32507,
  0.0000590879, 0.0771279, 0.184338, 0.241939, 0.270713, 0.285806, 0.294305, 0.29943,
  0.00000443583, 0.0450528, 0.138476, 0.199729, 0.234609, 0.254992, 0.267595, 0.27583,
  0, 0.0249636, 0.101848, 0.163025, 0.201977, 0.226617, 0.242786, 0.253835,
  0, 0.0129063, 0.0728268, 0.131035, 0.172291, 0.200266, 0.219521, 0.233125,
  0, 0.0060728, 0.0501131, 0.103148, 0.145153, 0.175625, 0.197527, 0.213456,
  0, 0.00249474, 0.0326479, 0.078875, 0.120252, 0.152445, 0.176591, 0.194631,
  0, 0.000825778, 0.0195497, 0.0578218, 0.0973397, 0.130532, 0.15654, 0.176493,
  0, 0.000179944, 0.0100748, 0.0396603, 0.0762175, 0.109726, 0.13723, 0.15891,
  0, 0.00000777372, 0.00358797, 0.0241145, 0.0567215, 0.0898938, 0.118541, 0.141767,
]);

/** Bilinear lookup of the table, clamped; the shader's E_Sheen does exactly this. */
export function sheenAlbedo(mu: number, roughness: number): number {
  const x = Math.min(Math.max(mu, 0), 1) * (SHEEN_E_MU - 1);
  const y = ((Math.min(Math.max(roughness, MIN_SHEEN_ROUGHNESS), 1) - MIN_SHEEN_ROUGHNESS) / (1 - MIN_SHEEN_ROUGHNESS)) * (SHEEN_E_R - 1);
  const i0 = Math.min(Math.floor(x), SHEEN_E_MU - 2), j0 = Math.min(Math.floor(y), SHEEN_E_R - 2);
  const fx = x - i0, fy = y - j0, t = SHEEN_ALBEDO_TABLE;
  const at = (i: number, j: number): number => t[i * SHEEN_E_R + j];
  const a = at(i0, j0) + (at(i0 + 1, j0) - at(i0, j0)) * fx;
  const b = at(i0, j0 + 1) + (at(i0 + 1, j0 + 1) - at(i0, j0 + 1)) * fx;
  return a + (b - a) * fy;
}

const max3 = (c: ArrayLike<number>): number => Math.max(c[0], c[1], c[2]);

/**
 * Filament's sheen scaling: the base lobes scaled by 1 - max3(c) E(NoV), never below 0 (the energy the
 * sheen reflects towards the viewer). Not KHR_materials_sheen's min over both directions: that needs
 * E(NoL) per light, and the viewer's term alone already keeps a white base under a white sheen at
 * exactly the energy it receives.
 */
export function sheenScaling(sheen: SheenParams, NoV: number): number {
  return Math.max(0, 1 - max3(sheen.colour) * sheenAlbedo(NoV, sheen.roughness));
}

/** The sheen lobe c D V for unit wi, wo, n; 0 below either horizon. Written into out (RGB). */
export function sheenLobe(sheen: SheenParams, wi: ArrayLike<number>, wo: ArrayLike<number>, n: ArrayLike<number>, out: number[]): number[] {
  const NoI = wi[0] * n[0] + wi[1] * n[1] + wi[2] * n[2];
  const NoO = wo[0] * n[0] + wo[1] * n[1] + wo[2] * n[2];
  if (NoI <= 0 || NoO <= 0) { out[0] = out[1] = out[2] = 0; return out; }
  let hx = wi[0] + wo[0], hy = wi[1] + wo[1], hz = wi[2] + wo[2];
  const hl = Math.hypot(hx, hy, hz) || 1;
  hx /= hl; hy /= hl; hz /= hl;
  const NoH = Math.min(Math.max(hx * n[0] + hy * n[1] + hz * n[2], 0), 1);
  const alpha = sheenAlpha(sheen.roughness);
  const s = dCharlie(alpha, NoH) * vNeubelt(NoO, NoI);
  for (let k = 0; k < 3; k++) out[k] = sheen.colour[k] * s;
  return out;
}

/**
 * The table as FugitiveMaterial's uniform `sheenAlbedoTable` (vec4[32], entry o at [o >> 2][o & 3]),
 * shared by every material. A uniform, not a GLSL `const float[128]`: a constant array indexed per
 * fragment is copied into local memory at every call on SwiftShader (issue 18's cost).
 */
export const SHEEN_ALBEDO_TABLE_F32: Float32Array = new Float32Array(SHEEN_ALBEDO_TABLE);
