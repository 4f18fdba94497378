// The browser-safe model sheen of src/init, with the CLI's image decoder (fast-png, sharp).
import type { Material, Primitive } from '@gltf-transform/core';
import { modelSheen as coreModelSheen, type ModelSheen } from '../../src/init';
import { decodeImage } from './decodeImage';

export type { ModelSheen } from '../../src/init';

export function modelSheen(prims: readonly Primitive[], materials: readonly (Material | null)[]): Promise<ModelSheen | null> {
  return coreModelSheen(prims, materials, decodeImage);
}
