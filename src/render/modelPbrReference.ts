// Issue 15 item 5: the CPU twin's inputs for a mesh drawn with its own glTF metallic-roughness
// material (shaders/modelPbr.glsl): evalBrdf / shadePixel in brdfReference.ts then shade it.
import { MIN_ALPHA, type BrdfParams, type Vec3Like } from './brdfReference';
import type { SheenParams } from './sheenReference';

/** glTF 2.0 metallic-roughness inputs, linear. */
export interface MetallicRoughness {
  baseLinear: Vec3Like;
  metallic: number;
  /** Perceptual roughness (alpha = roughness^2). */
  roughness: number;
  sheen?: SheenParams;
}

/**
 * The BrdfParams of a glTF metallic-roughness surface (shaders/modelPbr.glsl): diffuse = base (1 - m),
 * F0 = mix(0.04, base, m) per channel, alpha = roughness^2 (at least MIN_ALPHA).
 */
export function modelPbrParams(mr: MetallicRoughness): BrdfParams {
  const m = Math.min(Math.max(mr.metallic, 0), 1);
  const r = Math.min(Math.max(mr.roughness, 0), 1);
  const b = mr.baseLinear;
  const alpha = Math.max(r * r, MIN_ALPHA);
  return {
    diffuseLinear: [b[0] * (1 - m), b[1] * (1 - m), b[2] * (1 - m)],
    specularLinear: [1, 1, 1],
    f0: 1,
    f0Rgb: [0.04 + (b[0] - 0.04) * m, 0.04 + (b[1] - 0.04) * m, 0.04 + (b[2] - 0.04) * m],
    alphaX: alpha,
    alphaY: alpha,
    ...(mr.sheen ? { sheen: mr.sheen } : {}),
  };
}
