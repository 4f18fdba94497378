// What a primitive's base colour is, as glTF 2.0 defines it: factor x texture (sampled at its UV set
// through KHR_texture_transform, with the sampler's wrap modes) x COLOR_0, the material chosen by
// KHR_materials_variants when a variant is named. The bake and the "keep the atlas" check read this.
import type { Document, Material, Primitive, Texture } from '@gltf-transform/core';
import type { KHRMaterialsVariants, MappingList, Transform } from '@gltf-transform/extensions';
import type { DecodeImage } from './image';
import { buildMipChain, type MipChain, WRAP_REPEAT } from './textureSampler';
import { InitError } from './initError';

export interface BaseColourSource {
  material: Material | null;
  /** Linear RGBA. */
  factor: [number, number, number, number];
  texture: Texture | null;
  chain: MipChain | null;
  /** The UV set the texture is sampled at (after KHR_texture_transform's texCoord override). */
  texCoord: number;
  /** Affine UV -> texture coordinate: [a, b, tx, c, d, ty] (u' = a u + b v + tx, v' = c u + d v + ty). */
  transform: Float64Array;
  identityTransform: boolean;
  wrapS: number;
  wrapT: number;
}

export function variantNames(document: Document): string[] {
  const ext = document.getRoot().listExtensionsUsed().find((e) => e.extensionName === 'KHR_materials_variants') as KHRMaterialsVariants | undefined;
  return ext ? ext.listVariants().map((v) => v.getName()) : [];
}

/** The material a primitive shows for `variant` (its default material when none is named or mapped). */
export function materialFor(prim: Primitive, variant: string | undefined): Material | null {
  if (variant !== undefined) {
    const list = prim.getExtension<MappingList>('KHR_materials_variants');
    for (const m of list?.listMappings() ?? []) {
      if (m.listVariants().some((v) => v.getName() === variant)) return m.getMaterial();
    }
  }
  return prim.getMaterial();
}

/**
 * KHR_texture_transform as translation * rotation * scale. The rotation's sign follows three.js
 * (the app's renderer, which passes Khronos's TextureTransformTest): u' = cos u + sin v, v' = -sin u + cos v.
 */
export function textureTransformMatrix(t: Transform | null): Float64Array {
  if (!t) return new Float64Array([1, 0, 0, 0, 1, 0]);
  const [ox, oy] = t.getOffset();
  const [sx, sy] = t.getScale();
  const r = t.getRotation();
  const c = Math.cos(r), s = Math.sin(r);
  return new Float64Array([c * sx, s * sy, ox, -s * sx, c * sy, oy]);
}

const chains = new WeakMap<Texture, Promise<MipChain>>();

async function chainOf(texture: Texture, decodeImage: DecodeImage): Promise<MipChain> {
  let p = chains.get(texture);
  if (!p) {
    const image = texture.getImage();
    const name = texture.getURI() || texture.getName() || 'an embedded texture';
    if (!image) throw new InitError(`${name}: the base-colour texture has no image data`);
    p = decodeImage(image, name).then(buildMipChain);
    chains.set(texture, p);
  }
  return p;
}

export async function baseColourSource(prim: Primitive, variant: string | undefined, decodeImage: DecodeImage): Promise<BaseColourSource> {
  const material = materialFor(prim, variant);
  const factor = (material?.getBaseColorFactor() ?? [1, 1, 1, 1]) as [number, number, number, number];
  const texture = material?.getBaseColorTexture() ?? null;
  const info = material?.getBaseColorTextureInfo() ?? null;
  const tt = info?.getExtension<Transform>('KHR_texture_transform') ?? null;
  const transform = textureTransformMatrix(tt);
  const identityTransform = transform[0] === 1 && transform[1] === 0 && transform[2] === 0 && transform[3] === 0 && transform[4] === 1 && transform[5] === 0;
  return {
    material,
    factor: [factor[0], factor[1], factor[2], factor[3]],
    texture,
    chain: texture ? await chainOf(texture, decodeImage) : null,
    texCoord: tt?.getTexCoord() ?? info?.getTexCoord() ?? 0,
    transform,
    identityTransform,
    wrapS: info?.getWrapS() ?? WRAP_REPEAT,
    wrapT: info?.getWrapT() ?? WRAP_REPEAT,
  };
}
