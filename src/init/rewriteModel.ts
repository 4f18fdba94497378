// The model as the app reads it after init: the chosen UV set moved to TEXCOORD_0 (the app puts the
// atlas there), the other sets shifted up with every texture reference renumbered, and the base
// colour (now in the atlas) taken off the materials, so the GLB carries no second copy of it.
import type { Document, Material, Primitive, TextureInfo } from '@gltf-transform/core';
import { dequantize, prune } from '@gltf-transform/functions';
import type { Transform } from '@gltf-transform/extensions';

/** New index of old set `s` when `chosen` becomes 0: the sets below it shift up by one. */
export function remapSet(s: number, chosen: number): number {
  if (s === chosen) return 0;
  return s < chosen ? s + 1 : s;
}

function remapInfo(info: TextureInfo | null, chosen: number): void {
  if (!info) return;
  info.setTexCoord(remapSet(info.getTexCoord(), chosen));
  const t = info.getExtension<Transform>('KHR_texture_transform');
  const tc = t?.getTexCoord();
  if (t && tc !== null && tc !== undefined) t.setTexCoord(remapSet(tc, chosen));
}

export function moveUvSetToZero(prims: Primitive[], materials: Material[], chosen: number): void {
  if (chosen === 0) return;
  for (const prim of prims) {
    const sets: [number, ReturnType<Primitive['getAttribute']>][] = [];
    for (let s = 0; s < 8; s++) {
      const a = prim.getAttribute(`TEXCOORD_${s}`);
      if (a) sets.push([s, a]);
      prim.setAttribute(`TEXCOORD_${s}`, null);
    }
    for (const [s, a] of sets) prim.setAttribute(`TEXCOORD_${remapSet(s, chosen)}`, a);
  }
  for (const m of materials) {
    for (const info of [m.getBaseColorTextureInfo(), m.getNormalTextureInfo(), m.getOcclusionTextureInfo(), m.getEmissiveTextureInfo(), m.getMetallicRoughnessTextureInfo()]) remapInfo(info, chosen);
    // extension textures (sheen, clearcoat, ...) keep their own infos: renumber those too
    for (const ext of m.listExtensions()) {
      const anyExt = ext as unknown as Record<string, unknown>;
      for (const name of ['getSheenColorTextureInfo', 'getSheenRoughnessTextureInfo', 'getClearcoatTextureInfo', 'getClearcoatRoughnessTextureInfo', 'getClearcoatNormalTextureInfo', 'getTransmissionTextureInfo', 'getSpecularTextureInfo', 'getSpecularColorTextureInfo', 'getAnisotropyTextureInfo', 'getThicknessTextureInfo']) {
        const f = anyExt[name];
        if (typeof f === 'function') remapInfo((f as () => TextureInfo | null).call(ext), chosen);
      }
    }
  }
}

/** Base colour now lives in the atlas: factor to white (alpha kept), texture dropped, unused textures pruned. */
export async function dropBaseColour(document: Document): Promise<void> {
  for (const m of document.getRoot().listMaterials()) {
    const a = m.getBaseColorFactor()[3];
    m.setBaseColorFactor([1, 1, 1, a]);
    m.setBaseColorTexture(null);
  }
  await document.transform(prune({ propertyTypes: ['Texture'], keepAttributes: true, keepLeaves: true }));
}

/**
 * Floats throughout (quantised meshopt attributes dequantised) and no extension required: a reader
 * that needs only the geometry (the bake) opens the GLB without knowing texture transforms; the app's
 * loader still applies KHR_texture_transform to the normal and sheen maps, required or not.
 */
export async function relaxForReaders(document: Document): Promise<void> {
  await document.transform(dequantize());
  for (const ext of document.getRoot().listExtensionsUsed()) {
    if (ext.extensionName === 'KHR_mesh_quantization') ext.dispose();
    else ext.setRequired(false);
  }
}
