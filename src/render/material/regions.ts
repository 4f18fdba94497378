// Fills FugitiveMaterial's region slots: which segmentation label a slot answers to, its mockup
// layer and physical tiling, and its colour-transfer statistics (CIELAB, D65).
import type { FugitiveUniforms } from './fugitiveUniforms';
import { DataTexture, FloatType, NearestFilter, RedFormat } from 'three';
import { FADE_CURVE_SAMPLES, MAX_REGIONS } from './fugitiveUniforms';
import { shareTableOf } from '../fadeRestore';
import type { LabStats } from '../colourTransfer';

export type RotationEncoding = 'angle' | 'doubledAngle';

export interface RegionSlotParams {
  /** Label id in the segmentation atlas (1-based: regions[label - 1] of object.json). */
  label: number;
  /** Layer of the mockup texture arrays this region shows in mockup mode; -1 or absent: none. */
  mockupLayer?: number;
  /** Atlas UV → mockup UV scale (uvRepeatForPhysicalSize). */
  uvRepeat?: readonly [number, number];
  /** The roughness map's rotationRange in degrees (object.json default [0, 180]). */
  rotationRangeDeg?: readonly [number, number];
  /**
   * How the roughness map stores the anisotropy axis: 'angle' (B = rotation 0..1 onto rotationRangeDeg,
   * the default) or 'doubledAngle' (B, A = 0.5 + 0.5 (cos 2θ, sin 2θ), which filters correctly).
   */
  rotationEncoding?: RotationEncoding;
  /**
   * Issue 14: row-major 3×3 applied to the region's RGB albedo (mockup maps, transferred colour) so that
   * albedo × light colour is the spectral product under the key light (relightMatrix from the region's
   * spectra). Default identity: the per-channel product.
   */
  albedoMatrix?: ArrayLike<number>;
  /**
   * Issue 14: row-major 3×3 applied to the captured atlas colour before the colour transfer (transfer
   * modes): the spectral modes pass the white balance and relighting, so their statistics are those of
   * the relit scan and "today" is today's mode exactly. Default identity (statistics of the captured atlas).
   */
  transferMatrix?: ArrayLike<number>;
  /** Colour transfer: statistics of the region in today's atlas and of the target. */
  source?: LabStats;
  target?: LabStats;
  /** Issue 18: the region's sheen (linear RGB colour, perceptual roughness); absent: none. */
  sheen?: { colour: readonly [number, number, number]; roughness: number };
  /** Overlay tint, sRGB-encoded 0..1. */
  overlaySrgb?: readonly [number, number, number];
}

const IDENTITY3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** A row-major 3×3 into slot `slot` of a GLSL mat3 array (column-major); absent: the identity. */
function writeMat3(arr: Float32Array, slot: number, m: ArrayLike<number> = IDENTITY3, name: string): void {
  if (m.length !== 9 || !Array.from(m).every(Number.isFinite)) throw new RangeError(`setRegion: ${name} must be 9 finite numbers (row-major)`);
  for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) arr[slot * 9 + c * 3 + r] = m[r * 3 + c];
}

function write3(arr: Float32Array, slot: number, v: ArrayLike<number>): void {
  arr[slot * 3] = v[0]; arr[slot * 3 + 1] = v[1]; arr[slot * 3 + 2] = v[2];
}

export function setRegion(material: { uniforms: FugitiveUniforms }, slot: number, p: RegionSlotParams): void {
  if (!(Number.isInteger(slot) && slot >= 0 && slot < MAX_REGIONS)) {
    throw new RangeError(`setRegion: slot must be 0..${MAX_REGIONS - 1}, got ${slot}`);
  }
  if (!(Number.isInteger(p.label) && p.label >= 1 && p.label <= 255)) {
    throw new RangeError(`setRegion: label must be an 8-bit id 1..255, got ${p.label}`);
  }
  const u = material.uniforms;
  u.regionLabel.value[slot] = p.label;
  u.regionMockupLayer.value[slot] = p.mockupLayer ?? -1;
  const repeat = p.uvRepeat ?? [1, 1];
  u.regionUvRepeat.value[slot * 2] = repeat[0];
  u.regionUvRepeat.value[slot * 2 + 1] = repeat[1];
  const range = p.rotationRangeDeg ?? [0, 180];
  u.regionRotationRangeDeg.value[slot * 2] = range[0];
  u.regionRotationRangeDeg.value[slot * 2 + 1] = range[1];
  const encoding = p.rotationEncoding ?? 'angle';
  if (encoding !== 'angle' && encoding !== 'doubledAngle') throw new RangeError(`setRegion: rotationEncoding must be 'angle' or 'doubledAngle', got ${String(encoding)}`);
  u.regionRotationEncoding.value[slot] = encoding === 'doubledAngle' ? 1 : 0;
  writeMat3(u.regionAlbedoMatrix.value, slot, p.albedoMatrix, 'albedoMatrix');
  writeMat3(u.regionTransferMatrix.value, slot, p.transferMatrix, 'transferMatrix');
  // Without statistics the transfer is the identity (same mean and spread).
  const src = p.source ?? { meanLab: [0, 0, 0], sdLab: [1, 1, 1] };
  const dst = p.target ?? src;
  write3(u.regionSourceMeanLab.value, slot, src.meanLab);
  write3(u.regionSourceSdLab.value, slot, src.sdLab);
  write3(u.regionTargetMeanLab.value, slot, dst.meanLab);
  write3(u.regionTargetSdLab.value, slot, dst.sdLab);
  if (p.overlaySrgb) write3(u.regionOverlayColour.value, slot, p.overlaySrgb);
  writeSheen(u.regionSheen.value, slot * 4, p.sheen, 'setRegion');
}

/** Sheen colour (linear RGB, each 0..1) and roughness 0..1 into four floats; absent: no sheen. */
function writeSheen(out: { [i: number]: number }, o: number, sheen: RegionSlotParams['sheen'], who: string): void {
  if (!sheen) { out[o] = out[o + 1] = out[o + 2] = 0; out[o + 3] = 0.5; return; }
  const c = sheen.colour;
  if (!(c.length === 3 && [...c, sheen.roughness].every((v) => Number.isFinite(v) && v >= 0 && v <= 1))) {
    throw new RangeError(`${who}: sheen colour and roughness must be numbers 0..1, got ${JSON.stringify(sheen)}`);
  }
  out[o] = c[0]; out[o + 1] = c[1]; out[o + 2] = c[2]; out[o + 3] = sheen.roughness;
}

/** Issue 18: the sheen of every texel outside the regions (the model's own, from KHR_materials_sheen); absent: none. */
export function setFibreSheen(material: { uniforms: FugitiveUniforms }, sheen: RegionSlotParams['sheen']): void {
  const v = material.uniforms.fibreSheen.value;
  const tmp = [0, 0, 0, 0];
  writeSheen(tmp, 0, sheen, 'setFibreSheen');
  v.set(tmp[0], tmp[1], tmp[2], tmp[3]);
}

/** Empties a slot (label 0 never matches: the region shows as "not fugitive"). */
export function clearRegion(material: { uniforms: FugitiveUniforms }, slot: number): void {
  material.uniforms.regionAlbedoMatrix.value.set(IDENTITY3, slot * 9);
  material.uniforms.regionTransferMatrix.value.set(IDENTITY3, slot * 9);
  material.uniforms.regionLabel.value[slot] = 0;
  material.uniforms.regionMockupLayer.value[slot] = -1;
  material.uniforms.regionSheen.value.fill(0, slot * 4, slot * 4 + 4);
}

export function clearRegions(material: { uniforms: FugitiveUniforms }): void {
  for (let s = 0; s < MAX_REGIONS; s++) clearRegion(material, s);
  material.uniforms.fadeCurveSlot.value = -1;
}

/**
 * Issue 14: the viewing adaptation, a row-major 3×3 in linear sRGB applied to the radiance: the identity
 * ('camera', the light's cast shows) or viewAdaptationMatrixRgb(light, { mode: 'eye' }) (a CAT to D65).
 */
export function setViewAdaptation(material: { uniforms: FugitiveUniforms }, rowMajor: ArrayLike<number>): void {
  if (rowMajor.length !== 9 || !Array.from(rowMajor).every(Number.isFinite)) throw new RangeError('setViewAdaptation: expected 9 finite numbers (row-major)');
  const m = rowMajor;
  material.uniforms.viewAdaptation.value.set(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}

/** Issue 14: per-texel restoration along a fading curve for one region slot (spectral modes). */
export interface FadeCurveParams {
  /** Curve shares (increasing from 0) and linear albedo, FADE_CURVE_SAMPLES of each (rgb: 3 per sample). */
  shares: ArrayLike<number>;
  rgb: ArrayLike<number>;
  calibration: ArrayLike<number>;
  doseRatio: number;
  meanShare: number;
}

/** Restores slot `slot` along the curve; null: no slot does (every slot takes its statistics transfer). */
export function setFadeCurve(material: { uniforms: FugitiveUniforms }, slot: number, p: FadeCurveParams | null): void {
  const u = material.uniforms;
  if (!p) {
    u.fadeCurveSlot.value = -1;
    return;
  }
  if (!(Number.isInteger(slot) && slot >= 0 && slot < MAX_REGIONS)) throw new RangeError(`setFadeCurve: slot must be 0..${MAX_REGIONS - 1}, got ${slot}`);
  const n = FADE_CURVE_SAMPLES;
  if (p.shares.length !== n || p.rgb.length !== n * 3) throw new RangeError(`setFadeCurve: the curve needs ${n} shares and ${n * 3} colour values, got ${p.shares.length} and ${p.rgb.length}`);
  const numbers = [...Array.from(p.shares), ...Array.from(p.rgb), ...Array.from(p.calibration), p.doseRatio, p.meanShare];
  if (p.calibration.length !== 3 || !numbers.every(Number.isFinite)) throw new RangeError('setFadeCurve: every share, colour, calibration factor and ratio must be a finite number');
  // The shader finds a share's segment from the index directly: shares[i] = shares[n - 1] (i / (n - 1))^2, as regionFadingCurve samples them.
  const last = p.shares[n - 1];
  for (let i = 0; i < n; i++) {
    const want = last * (i / (n - 1)) ** 2;
    if (!(last > 0) || Math.abs(p.shares[i] - want) > 1e-9 * last) throw new RangeError(`setFadeCurve: shares must grow as the square of the index from 0 to the last (shares[${i}] is ${p.shares[i]}, not ${want})`);
  }
  const v = u.fadeCurve.value;
  for (let i = 0; i < n; i++) {
    const r = p.rgb[i * 3], g = p.rgb[i * 3 + 1], b = p.rgb[i * 3 + 2];
    if (!(Math.abs(r + g + b) > 1e-9)) throw new RangeError(`setFadeCurve: sample ${i} is black; its chromaticity is undefined`);
    v[i * 4] = r;
    v[i * 4 + 1] = g;
    v[i * 4 + 2] = b;
    v[i * 4 + 3] = p.shares[i];
  }
  // The share table: one R32F texture per material, its pixels replaced when the curve changes.
  const table = shareTableOf(p);
  let tex = u.fadeShareTable.value;
  if (!tex || tex.image.width !== table.size) {
    tex?.dispose();
    tex = new DataTexture(new Float32Array(table.size * table.size), table.size, table.size, RedFormat, FloatType);
    tex.minFilter = tex.magFilter = NearestFilter;
    tex.generateMipmaps = false;
    u.fadeShareTable.value = tex;
  }
  if (tex.userData.table !== table) {
    (tex.image.data as Float32Array).set(table.shares);
    tex.userData.table = table;
    tex.needsUpdate = true;
  }
  u.fadeShareWindow.value.set(table.origin[0], table.origin[1], table.extent);
  u.fadeCurveCalibration.value.set(p.calibration[0], p.calibration[1], p.calibration[2]);
  u.fadeCurveDoseRatio.value = Math.max(0, p.doseRatio);
  u.fadeCurveMeanShare.value = p.meanShare;
  u.fadeCurveSlot.value = slot;
}
