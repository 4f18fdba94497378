// CPU twin of shaders/sheen.glsl (issue 18): the Charlie sheen lobe (Estevez and Kulla 2017, with
// their visibility fit), its directional albedo as a small table, and the KHR_materials_sheen albedo
// scaling of the base lobes. Float64; the shader reads the same table (injected as a const array).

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

/** Estevez and Kulla 2017, the fitted exponent of their Lambda (interpolated on (1 - alpha)^2). */
function charlieL(x: number, alpha: number): number {
  const q = (1 - alpha) * (1 - alpha);
  const mix = (u: number, v: number): number => u + (v - u) * q;
  return mix(21.5473, 25.3245) / (1 + mix(3.82987, 3.32435) * Math.pow(x, mix(0.19823, 0.16801))) + mix(-1.9776, -1.27393) * x + mix(-4.32054, -4.85967);
}

/** Their Lambda(cos theta); the branch for cos >= 0.5 mirrors the fit, as they give it. */
export function lambdaCharlie(cosTheta: number, alpha: number): number {
  return cosTheta < 0.5 ? Math.exp(charlieL(cosTheta, alpha)) : Math.exp(2 * charlieL(0.5, alpha) - charlieL(1 - cosTheta, alpha));
}

/** Visibility V = G / (4 NoV NoL), height-uncorrelated Smith with their Lambda (no terminator softening). */
export function vCharlie(NoV: number, NoL: number, alpha: number): number {
  return 1 / ((1 + lambdaCharlie(NoV, alpha) + lambdaCharlie(NoL, alpha)) * (4 * Math.max(NoV, 1e-4) * Math.max(NoL, 1e-4)));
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
    const v = vCharlie(m, ct, alpha) * ct;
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
 * capped at 1 (the visibility fit overshoots at the grazing limit of the smoothest sheen) and below 1e-6 set to 0.
 */
export const SHEEN_ALBEDO_TABLE: readonly number[] = Object.freeze([
  1, 1, 0.822711, 0.746601, 0.760488, 0.813841, 0.865366, 0.864733,
  0.783987, 0.710765, 0.631186, 0.630002, 0.673011, 0.734044, 0.783745, 0.786868,
  0.218769, 0.445714, 0.465823, 0.49856, 0.551642, 0.612419, 0.659882, 0.667383,
  0.0560991, 0.287884, 0.354865, 0.406857, 0.466038, 0.526794, 0.573271, 0.584278,
  0.0123737, 0.186293, 0.27327, 0.336247, 0.399012, 0.459505, 0.505334, 0.519234,
  0.00224438, 0.119121, 0.210587, 0.279002, 0.343467, 0.403322, 0.448559, 0.464883,
  0.000320566, 0.0745384, 0.161371, 0.23123, 0.295891, 0.354723, 0.399326, 0.417697,
  0.0000343082, 0.0452433, 0.122349, 0.190695, 0.254325, 0.311777, 0.355678, 0.375781,
  0.0000025851, 0.0264056, 0.0914455, 0.15618, 0.217837, 0.273639, 0.316793, 0.338377,
  0, 0.0146992, 0.0673891, 0.12739, 0.186636, 0.240775, 0.283259, 0.30619,
  0, 0.00766497, 0.0485451, 0.102909, 0.1593, 0.21171, 0.253568, 0.277739,
  0, 0.00364578, 0.03377, 0.0817165, 0.134752, 0.185307, 0.22655, 0.251864,
  0, 0.00151565, 0.0222873, 0.0631757, 0.11233, 0.160874, 0.201502, 0.227869,
  0, 0.000507924, 0.0135351, 0.0468844, 0.091628, 0.137994, 0.178007, 0.205351,
  0, 0.00011208, 0.00707887, 0.0325817, 0.0724001, 0.116433, 0.155847, 0.184109,
  0, 0.00000491155, 0.00255975, 0.0200815, 0.0544877, 0.0960652, 0.134944, 0.16411,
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

/** KHR_materials_sheen: base lobes scaled by min(1 - max3(c) E(NoV), 1 - max3(c) E(NoL)), never below 0. */
export function sheenAlbedoScaling(sheen: SheenParams, NoV: number, NoL: number): number {
  const m = max3(sheen.colour);
  return Math.max(0, Math.min(1 - m * sheenAlbedo(NoV, sheen.roughness), 1 - m * sheenAlbedo(NoL, sheen.roughness)));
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
  const s = dCharlie(alpha, NoH) * vCharlie(NoO, NoI, alpha);
  for (let k = 0; k < 3; k++) out[k] = sheen.colour[k] * s;
  return out;
}

/**
 * The table as FugitiveMaterial's uniform `sheenAlbedoTable` (vec4[32], entry o at [o >> 2][o & 3]),
 * shared by every material. A uniform, not a GLSL `const float[128]`: a constant array indexed per
 * fragment is copied into local memory at every call on SwiftShader (issue 18's cost).
 */
export const SHEEN_ALBEDO_TABLE_F32: Float32Array = new Float32Array(SHEEN_ALBEDO_TABLE);
