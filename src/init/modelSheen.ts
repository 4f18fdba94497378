// Issue 18: the model's cloth sheen for object.json's `model.sheen`, read from KHR_materials_sheen:
// the sheen material covering the most surface (world area), its colour factor times the mean of its
// sheen colour texture (sRGB-decoded) and its roughness factor times the mean texture alpha. One value
// for the whole model: the atlas keeps no per-texel sheen map yet.
import type { Material, Primitive, Texture } from '@gltf-transform/core';
import type { Sheen } from '@gltf-transform/extensions';
import { srgbToLinear } from '../colour';
import type { SheenSpec } from '../dataset';
import type { DecodeImage } from './image';

/** World-independent area of a primitive's triangles (model units²), for choosing the dominant material. */
export function primitiveArea(prim: Primitive): number {
  const pos = prim.getAttribute('POSITION');
  if (!pos) return 0;
  const idx = prim.getIndices();
  const n = idx ? idx.getCount() : pos.getCount();
  const a = [0, 0, 0], b = [0, 0, 0], c = [0, 0, 0];
  let area = 0;
  for (let t = 0; t + 2 < n; t += 3) {
    pos.getElement(idx ? idx.getScalar(t) : t, a);
    pos.getElement(idx ? idx.getScalar(t + 1) : t + 1, b);
    pos.getElement(idx ? idx.getScalar(t + 2) : t + 2, c);
    const ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2], vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    area += 0.5 * Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
  }
  return area;
}

/** Mean of one texture's channels (RGB sRGB-decoded when `srgb`, alpha linear), or null without a texture. */
async function textureMean(texture: Texture | null, srgb: boolean, decodeImage: DecodeImage): Promise<[number, number, number, number] | null> {
  const bytes = texture?.getImage();
  if (!texture || !bytes) return null;
  const img = await decodeImage(bytes, texture.getURI() || 'a sheen texture');
  const sum = [0, 0, 0, 0];
  const n = img.width * img.height;
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 3; k++) sum[k] += srgb ? srgbToLinear(img.data[i * 4 + k] / 255) : img.data[i * 4 + k] / 255;
    sum[3] += img.data[i * 4 + 3] / 255;
  }
  return [sum[0] / n, sum[1] / n, sum[2] / n, sum[3] / n];
}

export interface ModelSheen {
  sheen: SheenSpec;
  material: string;
  /** Share of the model's surface its material covers. */
  share: number;
}

/** The dominant sheen of the primitives' (variant-chosen) materials, or null when none has KHR_materials_sheen. */
/** `areas`: each primitive's primitiveArea, when the caller has them already. */
export async function modelSheen(
  prims: readonly Primitive[], materials: readonly (Material | null)[], decodeImage: DecodeImage, areas: readonly number[] = prims.map(primitiveArea),
): Promise<ModelSheen | null> {
  const areaOf = new Map<Material, number>();
  let total = 0;
  prims.forEach((p, i) => {
    const a = areas[i];
    total += a;
    const m = materials[i];
    if (m && m.getExtension<Sheen>('KHR_materials_sheen')) areaOf.set(m, (areaOf.get(m) ?? 0) + a);
  });
  let best: Material | null = null;
  for (const [m, a] of areaOf) if (!best || a > areaOf.get(best)!) best = m;
  if (!best) return null;
  const ext = best.getExtension<Sheen>('KHR_materials_sheen')!;
  const factor = ext.getSheenColorFactor();
  const colourMean = await textureMean(ext.getSheenColorTexture(), true, decodeImage);
  const roughMean = await textureMean(ext.getSheenRoughnessTexture(), false, decodeImage);
  const round = (v: number): number => +Math.min(1, Math.max(0, v)).toFixed(4);
  const colour = [0, 1, 2].map((k) => round(factor[k] * (colourMean ? colourMean[k] : 1))) as [number, number, number];
  // KHR_materials_sheen: the roughness is the texture's alpha channel times the factor.
  const roughness = round(ext.getSheenRoughnessFactor() * (roughMean ? roughMean[3] : 1));
  return { sheen: { colour, roughness }, material: best.getName() || 'unnamed', share: total > 0 ? areaOf.get(best)! / total : 0 };
}
