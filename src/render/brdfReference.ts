// CPU evaluation, in float64 TypeScript, of exactly the equations the FugitiveMaterial shader
// evaluates (METHOD.md, paper eqs. 2-7), lights and colour output included, so browser tests can
// compare the GPU's 8-bit output with an independent implementation pixel by pixel.
import { lightColourLinearSrgb, lightLinearSrgb, linearToSrgb, type LightSource } from '../colour';
import type { LightParams } from './material/lightParams';
import { MAX_LIGHTS } from './material/limits';
import { sheenAlbedo, sheenLobe, sheenScaling, type SheenParams } from './sheenReference';

export type Vec3 = [number, number, number];
export type Vec3Like = ArrayLike<number>;

/** Smallest GGX alpha either evaluation uses: keeps D finite for an 8-bit roughness of 0. */
export const MIN_ALPHA = 0.002;
/** Smallest |cos| in the Cook-Torrance denominator: the grazing limit G1(w)/|w.n| is finite, 0/0 is not. */
export const MIN_COS = 1e-4;

/** The per-texel SVBRDF in linear units (diffuse and specular are linear-light RGB). */
export interface BrdfParams {
  diffuseLinear: Vec3Like;
  specularLinear: Vec3Like;
  /** Schlick F0 (the specular map's alpha), 0..1. */
  f0: number;
  /** GGX alpha along the anisotropy axis t and across it (b). */
  alphaX: number;
  alphaY: number;
  /** Issue 18: the sheen layer (sheenReference.ts); absent or colour 0: none. */
  sheen?: SheenParams;
  /**
   * Issue 15 item 5 (shader MODEL_PBR): a glTF metallic-roughness surface's per-channel Schlick F0;
   * then rho_s = 1 and specularLinear and f0 are not read.
   */
  f0Rgb?: Vec3Like;
}

const dot = (a: Vec3Like, b: Vec3Like): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Trowbridge and Reitz 1975 / Walter et al. 2007 (GGX), anisotropic form of Burley 2012, tangent frame. */
export function dGgxAnisotropic(hx: number, hy: number, hz: number, ax: number, ay: number): number {
  const d = (hx * hx) / (ax * ax) + (hy * hy) / (ay * ay) + hz * hz;
  return 1 / (Math.PI * ax * ay * d * d);
}

/** Heitz 2014: Smith Lambda for the anisotropic GGX distribution. */
export function lambdaGgxAnisotropic(wx: number, wy: number, wz: number, ax: number, ay: number): number {
  const wz2 = Math.max(wz * wz, MIN_COS * MIN_COS);
  return (-1 + Math.sqrt(1 + (ax * ax * wx * wx + ay * ay * wy * wy) / wz2)) / 2;
}

/** Smith 1967 masking G1 = 1 / (1 + Lambda). */
export function g1SmithAnisotropic(wx: number, wy: number, wz: number, ax: number, ay: number): number {
  return 1 / (1 + lambdaGgxAnisotropic(wx, wy, wz, ax, ay));
}

/** Schlick 1994 Fresnel approximation. */
export function fSchlick(f0: number, cosIH: number): number {
  const m = 1 - Math.min(Math.max(cosIH, 0), 1);
  return f0 + (1 - f0) * m * m * m * m * m;
}

/**
 * Heitz 2014 ("Understanding the Masking-Shadowing Function", eqs. 25 and 43): the specular lobe
 * exists only where light and viewer are above the shading normal and above the microfacet (h).
 */
export function chiPlus(NoI: number, NoO: number, NoH: number, IoH: number, OoH: number): boolean {
  return NoI > 0 && NoO > 0 && NoH > 0 && IoH > 0 && OoH > 0;
}

/**
 * f(i, o) = rho_d / pi + rho_s F G D / (4 |i.n| |o.n|), as linear RGB written into `out`.
 * wi (towards the light), wo (towards the viewer), n, t, b: unit vectors; t is the anisotropy axis.
 */
export function evalBrdf(
  params: BrdfParams,
  wi: Vec3Like,
  wo: Vec3Like,
  n: Vec3Like,
  t: Vec3Like,
  b: Vec3Like,
  out: Vec3 = [0, 0, 0],
): Vec3 {
  const ax = Math.max(params.alphaX, MIN_ALPHA);
  const ay = Math.max(params.alphaY, MIN_ALPHA);
  let hx = wi[0] + wo[0], hy = wi[1] + wo[1], hz = wi[2] + wo[2];
  const hl = Math.hypot(hx, hy, hz);
  let spec = 0;
  let cosIH = 1;
  if (hl > 0) {
    hx /= hl; hy /= hl; hz /= hl;
    const h: Vec3 = [hx, hy, hz];
    const NoI = dot(n, wi), NoO = dot(n, wo), NoH = dot(n, h);
    // Heitz 2014 chi+ terms: chi+(h.n) in D, chi+(w.h / w.n) in each G1.
    if (chiPlus(NoI, NoO, NoH, dot(wi, h), dot(wo, h))) {
      const D = dGgxAnisotropic(dot(h, t), dot(h, b), NoH, ax, ay);
      const G = g1SmithAnisotropic(dot(wi, t), dot(wi, b), NoI, ax, ay) *
        g1SmithAnisotropic(dot(wo, t), dot(wo, b), NoO, ax, ay);
      cosIH = dot(wi, h);
      // With f0Rgb (MODEL_PBR) the Fresnel term is per channel: spec holds G D / (4 ...) alone.
      const F = params.f0Rgb ? 1 : fSchlick(params.f0, cosIH);
      spec = (F * G * D) / (4 * Math.max(NoI, MIN_COS) * Math.max(NoO, MIN_COS));
    }
  }
  const f0Rgb = params.f0Rgb;
  for (let c = 0; c < 3; c++) {
    out[c] = params.diffuseLinear[c] / Math.PI + (f0Rgb ? fSchlick(f0Rgb[c], cosIH) : params.specularLinear[c]) * spec;
  }
  const sh = params.sheen;
  if (sh && Math.max(sh.colour[0], sh.colour[1], sh.colour[2]) > 0) {
    // The sheen layer (shader withSheen): base scaled by 1 - max3(c) E(NoV), plus c D V.
    const k = sheenScaling(sh, Math.min(Math.max(dot(n, wo), 0), 1));
    const lobe = sheenLobe(sh, wi, wo, n, [0, 0, 0]);
    for (let c = 0; c < 3; c++) out[c] = out[c] * k + lobe[c];
  }
  return out;
}

function normalizeOr(v: Vec3, fallback: Vec3Like): Vec3 {
  const l = Math.hypot(v[0], v[1], v[2]);
  if (l < 1e-12) return [fallback[0], fallback[1], fallback[2]];
  return [v[0] / l, v[1] / l, v[2] / l];
}

function anyPerpendicular(n: Vec3Like): Vec3 {
  const a: Vec3 = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const d = dot(a, n);
  return normalizeOr([a[0] - d * n[0], a[1] - d * n[1], a[2] - d * n[2]], [0, 0, 1]);
}

/**
 * The shading frame from the geometric frame (T, B, N as the shader's tangentFrame gives them), a
 * tangent-space normal (already decoded from 0.5 n + 0.5) and the anisotropy rotation in radians:
 * perturbed normal, then Gram-Schmidt keeps t and b's handedness, then t turns by the rotation.
 */
export function shadingFrame(
  T: Vec3Like,
  B: Vec3Like,
  N: Vec3Like,
  normalTangent: Vec3Like,
  rotationRad: number,
): { n: Vec3; t: Vec3; b: Vec3 } {
  const Ng = normalizeOr([N[0], N[1], N[2]], [0, 0, 1]);
  const n = normalizeOr(
    [
      T[0] * normalTangent[0] + B[0] * normalTangent[1] + Ng[0] * normalTangent[2],
      T[1] * normalTangent[0] + B[1] * normalTangent[1] + Ng[1] * normalTangent[2],
      T[2] * normalTangent[0] + B[2] * normalTangent[1] + Ng[2] * normalTangent[2],
    ],
    Ng,
  );
  const dt = dot(n, T);
  const t0 = normalizeOr([T[0] - dt * n[0], T[1] - dt * n[1], T[2] - dt * n[2]], anyPerpendicular(n));
  const db = dot(n, B), dtb = dot(t0, B);
  const crossNT: Vec3 = [n[1] * t0[2] - n[2] * t0[1], n[2] * t0[0] - n[0] * t0[2], n[0] * t0[1] - n[1] * t0[0]];
  const b0 = normalizeOr(
    [B[0] - db * n[0] - dtb * t0[0], B[1] - db * n[1] - dtb * t0[1], B[2] - db * n[2] - dtb * t0[2]],
    crossNT,
  );
  const c = Math.cos(rotationRad), s = Math.sin(rotationRad);
  const t: Vec3 = [c * t0[0] + s * b0[0], c * t0[1] + s * b0[1], c * t0[2] + s * b0[2]];
  const b: Vec3 = [-s * t0[0] + c * b0[0], -s * t0[1] + c * b0[1], -s * t0[2] + c * b0[2]];
  return { n, t, b };
}

/**
 * The geometric UV frame from a mesh tangent (glTF TANGENT, w = ±1 handedness) as the shader's
 * tangentFrame builds it for a front face, and turned over for a back face (backFaceFrame).
 */
export function meshTangentFrame(N: Vec3Like, tangent: Vec3Like, w: number, frontFacing: boolean): { T: Vec3; B: Vec3; N: Vec3 } {
  const n = normalizeOr([N[0], N[1], N[2]], [0, 0, 1]);
  const d = dot(tangent, n);
  const T = normalizeOr([tangent[0] - d * n[0], tangent[1] - d * n[1], tangent[2] - d * n[2]], anyPerpendicular(n));
  const sgn = w < 0 ? -1 : 1;
  const B: Vec3 = [sgn * (n[1] * T[2] - n[2] * T[1]), sgn * (n[2] * T[0] - n[0] * T[2]), sgn * (n[0] * T[1] - n[1] * T[0])];
  const frame = { T, B, N: n };
  return frontFacing ? frame : backFaceFrame(frame);
}

/**
 * The one back-face convention, for mesh tangents and derivative frames alike: the front frame turned
 * over whole, (T, B, N) -> (-T, -B, -N). The perturbed normal T nx + B ny + N nz is then exactly the
 * front one reversed, and the anisotropy axis cos θ T + sin θ B the same line on the cloth.
 */
export function backFaceFrame(f: { T: Vec3Like; B: Vec3Like; N: Vec3Like }): { T: Vec3; B: Vec3; N: Vec3 } {
  return {
    T: [-f.T[0], -f.T[1], -f.T[2]],
    B: [-f.B[0], -f.B[1], -f.B[2]],
    N: [-f.N[0], -f.N[1], -f.N[2]],
  };
}

/** 8-bit normals at mip 0 are unit only to about 1/128: only a shortfall beyond that counts (shader NORMAL_LENGTH_SLACK). */
export const NORMAL_LENGTH_SLACK = 1 / 128;

/**
 * Toksvig 2005: a filtered normal of length r < 1 widens a Blinn-Phong lobe of exponent s to
 * s r / (r + s (1 - r)); through s = 2 / alpha^2 - 2, the widened GGX alpha.
 */
export function toksvigAlpha(alpha: number, normalLength: number): number {
  const r = Math.min(Math.max(normalLength + NORMAL_LENGTH_SLACK, 1e-4), 1);
  const a = Math.max(alpha, MIN_ALPHA);
  const s = 2 / (a * a) - 2;
  const sf = (s * r) / (r + s * (1 - r));
  return Math.sqrt(2 / (sf + 2));
}

/** The anisotropy axis angle (radians) from a doubled-angle vector (cos 2θ, sin 2θ); 0 for a zero vector. */
export function rotationFromDoubled(c2: number, s2: number): number {
  return c2 * c2 + s2 * s2 < 1e-12 ? 0 : 0.5 * Math.atan2(s2, c2);
}

/** Doubled-angle bytes (B, A = 0.5 + 0.5 (cos 2θ, sin 2θ), rounded) of an axis angle in degrees. */
export function doubledAngleBytes(rotationDeg: number): [number, number] {
  const t = (2 * rotationDeg * Math.PI) / 180;
  return [Math.round(255 * (0.5 + 0.5 * Math.cos(t))), Math.round(255 * (0.5 + 0.5 * Math.sin(t)))];
}

/**
 * What the shader makes of one (filtered) roughness and normal texel, as 0..1 values: the alphas
 * (toward isotropic as far as the doubled-angle vector is short, then Toksvig-widened by the normal's
 * length) and the axis angle. `rotationRangeDeg` applies to the 'angle' encoding only.
 */
export function decodeRoughnessTexel(
  rgba: Vec3Like | readonly [number, number, number, number],
  normalTangent: Vec3Like,
  encoding: 'angle' | 'doubledAngle',
  rotationRangeDeg: readonly [number, number] = [0, 180],
): { alphaX: number; alphaY: number; rotationRad: number } {
  let ax = rgba[0], ay = rgba[1], rotationRad: number;
  if (encoding === 'doubledAngle') {
    const c2 = rgba[2] * 2 - 1, s2 = (rgba as ArrayLike<number>)[3] * 2 - 1;
    const coherence = Math.min(Math.max(Math.hypot(c2, s2), 0), 1);
    const mean = 0.5 * (ax + ay);
    ax = mean + (ax - mean) * coherence;
    ay = mean + (ay - mean) * coherence;
    rotationRad = rotationFromDoubled(c2, s2);
  } else {
    const deg = rotationRangeDeg[0] + rgba[2] * (rotationRangeDeg[1] - rotationRangeDeg[0]);
    rotationRad = rotationFromDoubled(Math.cos((2 * deg * Math.PI) / 180), Math.sin((2 * deg * Math.PI) / 180));
  }
  const len = Math.hypot(normalTangent[0], normalTangent[1], normalTangent[2]);
  return { alphaX: toksvigAlpha(ax, len), alphaY: toksvigAlpha(ay, len), rotationRad };
}

/** GLSL smoothstep, with the degenerate edge pair the shader guards against guarded the same way. */
function smoothstep(e0: number, e1: number, x: number): number {
  const t = Math.min(Math.max((x - e0) / (e1 - e0), 0), 1);
  return t * t * (3 - 2 * t);
}

/** Cosine of the spot's outer edge and of where its full-intensity core ends (three.js convention). */
export function spotCosines(angleDeg: number, penumbra: number): [number, number] {
  const out: [number, number] = [0, 0];
  spotCosinesInto(angleDeg, penumbra, out, 0);
  return out;
}

/** spotCosines written into out[offset], out[offset + 1] (for uniform arrays, no allocation). */
export function spotCosinesInto(angleDeg: number, penumbra: number, out: { [i: number]: number }, offset: number): void {
  const angle = (angleDeg * Math.PI) / 180;
  const coneCos = Math.cos(angle);
  // smoothstep needs edge0 < edge1: a hard-edged spot (penumbra 0) gets a 1e-4 wide ramp.
  out[offset] = coneCos;
  out[offset + 1] = Math.max(Math.cos(angle * (1 - penumbra)), coneCos + 1e-4);
}

/**
 * The linear-sRGB colour of a light as both evaluations use it: lightLinearSrgb(source) (constant
 * luminance) when the light carries a source, else the legacy lightColourLinearSrgb(kelvin, locus).
 * `kelvin` overrides the source's temperature (a hemisphere's ground) when given.
 */
export function lightColourOf(light: { kelvin: number; locus?: 'planckian' | 'daylight'; source?: LightSource }, kelvin?: number): Vec3 {
  if (light.source) return lightLinearSrgb(kelvin === undefined ? light.source : { kelvin });
  // Integrating Planck's law per pixel made the reference images slow: cached per kelvin and locus.
  const key = `${kelvin ?? light.kelvin}|${light.locus ?? 'planckian'}`;
  let c = legacyColourCache.get(key);
  if (!c) {
    c = lightColourLinearSrgb(kelvin ?? light.kelvin, light.locus ?? 'planckian');
    if (legacyColourCache.size > 256) legacyColourCache.clear();
    legacyColourCache.set(key, c);
  }
  return [c[0], c[1], c[2]];
}
const legacyColourCache = new Map<string, Vec3>();

/** Radiance-colour scale a light contributes at a point: colour x intensity x distance and cone falloff. */
export function lightArrival(
  light: LightParams,
  position: Vec3Like,
  outDirection: Vec3,
): Vec3 | null {
  if (light.type === 'ambient' || light.type === 'hemisphere') return null;
  const colour = lightColourOf(light);
  let scale = light.intensity;
  if (light.type === 'directional') {
    const d = normalizeOr(
      [light.position[0] - light.target[0], light.position[1] - light.target[1], light.position[2] - light.target[2]],
      [0, 0, 1],
    );
    outDirection[0] = d[0]; outDirection[1] = d[1]; outDirection[2] = d[2];
  } else {
    const v: Vec3 = [light.position[0] - position[0], light.position[1] - position[1], light.position[2] - position[2]];
    const dist = Math.hypot(v[0], v[1], v[2]);
    const l = normalizeOr(v, [0, 0, 1]);
    outDirection[0] = l[0]; outDirection[1] = l[1]; outDirection[2] = l[2];
    scale /= Math.max(Math.pow(dist, light.decay ?? 2), 1e-4);
    if (light.type === 'spot') {
      const axis = normalizeOr(
        [light.target[0] - light.position[0], light.target[1] - light.position[1], light.target[2] - light.position[2]],
        [0, 0, -1],
      );
      const [coneCos, penumbraCos] = spotCosines(light.angleDeg, light.penumbra ?? 0);
      scale *= smoothstep(coneCos, penumbraCos, -dot(l, axis));
    }
  }
  return [colour[0] * scale, colour[1] * scale, colour[2] * scale];
}

/** Sky and ground radiance of the ambient term (ambient lights are a hemisphere with equal halves). */
export function ambientRadiance(lights: readonly LightParams[]): { sky: Vec3; ground: Vec3; up: Vec3 } {
  const sky: Vec3 = [0, 0, 0], ground: Vec3 = [0, 0, 0];
  let up: Vec3 = [0, 1, 0];
  for (const light of lights) {
    if (light.type !== 'ambient' && light.type !== 'hemisphere') continue;
    const c = lightColourOf(light);
    const g = light.type === 'hemisphere' ? lightColourOf(light, light.groundKelvin) : c;
    const gi = light.type === 'hemisphere' ? light.groundIntensity : light.intensity;
    for (let k = 0; k < 3; k++) {
      sky[k] += c[k] * light.intensity;
      ground[k] += g[k] * gi;
    }
    if (light.type === 'hemisphere' && light.up) up = normalizeOr([light.up[0], light.up[1], light.up[2]], [0, 1, 0]);
  }
  return { sky, ground, up };
}

/** What the shader knows at one pixel, the geometric frame as its tangentFrame returns it. */
export interface PixelInput {
  positionWorld: Vec3Like;
  /** Geometric frame before normal mapping (T, B may be unnormalised, as the cotangent frame gives them). */
  tangent: Vec3Like;
  bitangent: Vec3Like;
  normal: Vec3Like;
  cameraPositionWorld: Vec3Like;
  params: BrdfParams;
  /** Tangent-space normal, decoded (2 c - 1), not necessarily unit. */
  normalTangent: Vec3Like;
  rotationRad: number;
  /** Issue 15 item 5: glTF occlusion (1 = none), on the ambient term only (shader surfaceOcclusion). */
  occlusion?: number;
}

/** Outgoing radiance (linear RGB, before exposure) at one pixel: sum over lights of f L max(i.n, 0) plus ambient. */
export function shadePixel(input: PixelInput, lights: readonly LightParams[], out: Vec3 = [0, 0, 0]): Vec3 {
  const { n, t, b } = shadingFrame(input.tangent, input.bitangent, input.normal, input.normalTangent, input.rotationRad);
  const p = input.positionWorld, c = input.cameraPositionWorld;
  const wo = normalizeOr([c[0] - p[0], c[1] - p[1], c[2] - p[2]], n);
  out[0] = 0; out[1] = 0; out[2] = 0;
  const wi: Vec3 = [0, 0, 0];
  const f: Vec3 = [0, 0, 0];
  let direct = 0;
  for (const light of lights) {
    const L = lightArrival(light, p, wi);
    if (!L) continue;
    if (++direct > MAX_LIGHTS) throw new RangeError(`shadePixel: at most ${MAX_LIGHTS} direct lights`);
    const NoL = dot(n, wi);
    if (NoL <= 0) continue;
    evalBrdf(input.params, wi, wo, n, t, b, f);
    for (let k = 0; k < 3; k++) out[k] += f[k] * L[k] * NoL;
  }
  const amb = ambientRadiance(lights);
  const w = 0.5 + 0.5 * dot(n, amb.up);
  // The sheen layer over the ambient (shader ambientLight): base scaled by 1 - max3(c) E(NoV), plus c E(NoV) L.
  const sh = input.params.sheen, sc = sh?.colour ?? [0, 0, 0];
  const Ev = sheenAlbedo(Math.min(Math.max(dot(n, wo), 0), 1), sh?.roughness ?? 0.5);
  const base = Math.max(0, 1 - Math.max(sc[0], sc[1], sc[2]) * Ev);
  const ao = input.occlusion ?? 1;
  for (let k = 0; k < 3; k++) {
    const L = (amb.ground[k] + (amb.sky[k] - amb.ground[k]) * w) * ao;
    out[k] += input.params.diffuseLinear[k] * L * base + sc[k] * Ev * L;
  }
  return out;
}

export { MAX_LIGHTS };

/** Khronos PBR Neutral tone mapping (Khronos 2024), on linear RGB, in place. */
export function toneMapPbrNeutral(rgb: Vec3): Vec3 {
  const startCompression = 0.8 - 0.04;
  const desaturation = 0.15;
  const x = Math.min(rgb[0], rgb[1], rgb[2]);
  const offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  for (let k = 0; k < 3; k++) rgb[k] -= offset;
  const peak = Math.max(rgb[0], rgb[1], rgb[2]);
  if (peak < startCompression) return rgb;
  const d = 1 - startCompression;
  const newPeak = 1 - (d * d) / (peak + d - startCompression);
  const g = 1 - 1 / (desaturation * (peak - newPeak) + 1);
  for (let k = 0; k < 3; k++) {
    const v = (rgb[k] * newPeak) / peak;
    rgb[k] = v + (newPeak - v) * g;
  }
  return rgb;
}

export type ToneMapping = 'none' | 'pbrNeutral';

/** Linear radiance → 8-bit sRGB exactly as the shader's output stage does it (exposure, tone map, clamp, encode). */
export function outputSrgb8(linear: Vec3, exposure: number, toneMapping: ToneMapping, out: Uint8Array, offset: number): void {
  const v: Vec3 = [linear[0] * exposure, linear[1] * exposure, linear[2] * exposure];
  if (toneMapping === 'pbrNeutral') toneMapPbrNeutral(v);
  for (let k = 0; k < 3; k++) out[offset + k] = Math.round(linearToSrgb(Math.min(Math.max(v[k], 0), 1)) * 255);
  out[offset + 3] = 255;
}

/** Per-pixel geometry of a rendered scene as Float32 RGBA images (alpha 1 where a surface was drawn). */
export interface GeometryBuffers {
  width: number;
  height: number;
  positionWorld: Float32Array;
  normal: Float32Array;
  tangent: Float32Array;
  bitangent: Float32Array;
}

export interface UniformSurface {
  params: BrdfParams;
  normalTangent: Vec3Like;
  rotationRad: number;
  /** Issue 15 item 5: glTF occlusion (1 = none), on the ambient term only (shader surfaceOcclusion). */
  occlusion?: number;
}

/**
 * The expected 8-bit sRGB RGBA image of a scene whose surfaces carry one uniform SVBRDF, given the
 * geometry the GPU rasterised (read back from the material's debug outputs). Uncovered pixels stay 0.
 */
export function expectedSrgb8Image(
  geometry: GeometryBuffers,
  surface: UniformSurface,
  lights: readonly LightParams[],
  cameraPositionWorld: Vec3Like,
  exposure = 1,
  toneMapping: ToneMapping = 'none',
  /** Issue 14: row-major 3×3 applied to the radiance before exposure (the shader's viewAdaptation); default identity. */
  viewAdaptation?: ArrayLike<number>,
): Uint8Array {
  const n = geometry.width * geometry.height;
  const out = new Uint8Array(n * 4);
  const radiance: Vec3 = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    const o = i * 4;
    if (geometry.positionWorld[o + 3] < 0.5) continue;
    shadePixel(
      {
        positionWorld: geometry.positionWorld.subarray(o, o + 3),
        normal: geometry.normal.subarray(o, o + 3),
        tangent: geometry.tangent.subarray(o, o + 3),
        bitangent: geometry.bitangent.subarray(o, o + 3),
        cameraPositionWorld,
        params: surface.params,
        normalTangent: surface.normalTangent,
        rotationRad: surface.rotationRad,
        occlusion: surface.occlusion,
      },
      lights,
      radiance,
    );
    if (viewAdaptation) {
      const m = viewAdaptation, [r, g, b] = radiance;
      radiance[0] = m[0] * r + m[1] * g + m[2] * b;
      radiance[1] = m[3] * r + m[4] * g + m[5] * b;
      radiance[2] = m[6] * r + m[7] * g + m[8] * b;
    }
    outputSrgb8(radiance, exposure, toneMapping, out, o);
  }
  return out;
}
