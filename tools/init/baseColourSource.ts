// The browser-safe base-colour reading of src/init, with the CLI's image decoder (fast-png, sharp).
import type { Primitive } from '@gltf-transform/core';
import { baseColourSource as coreBaseColourSource, type BaseColourSource } from '../../src/init';
import { decodeImage } from './decodeImage';

export { materialFor, variantNames, textureTransformMatrix, type BaseColourSource } from '../../src/init';

export function baseColourSource(prim: Primitive, variant: string | undefined): Promise<BaseColourSource> {
  return coreBaseColourSource(prim, variant, decodeImage);
}
