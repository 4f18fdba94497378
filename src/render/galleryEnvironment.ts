// Issue 18: the gallery's ambient light as an environment: three.js's neutral RoomEnvironment
// prefiltered by PMREMGenerator in the page (no files), handed to FugitiveMaterial with the key
// light's colour as its tint. Rebuilt after a lost WebGL context (render targets do not survive it).
import { PMREMGenerator, type Texture, type WebGLRenderer } from 'three';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';
import type { FugitiveMaterial } from './material';
import { ROOM_RADIANCE_SH, shDiffuseCoefficients, shMeanRadianceSeen } from './roomSh';

/**
 * The mean radiance a white diffuser reflects under the room, over the normals of a sphere seen from
 * the front and a little above (the room is brighter overhead), from the room's spherical harmonics
 * (tests/e2e/sheen.test.ts measures it on the rendered sphere): dividing by it makes environment
 * intensity 1 light a white diffuser about as an ambient term of intensity 1 in the same light colour does.
 */
export const ROOM_MEAN_RADIANCE = shMeanRadianceSeen(ROOM_RADIANCE_SH);

export interface GalleryEnvironment {
  /** The PMREM cube texture (mipmapped: level k prefiltered for roughness lodToRoughness(k)). */
  readonly texture: Texture;
  /** Its last mip level (FugitiveMaterial's environmentMaxLod). */
  readonly maxLod: number;
  dispose(): void;
}

/**
 * The PMREM's face size. three.js prefilters at 256 px at least; fabrics sample the room at
 * roughness 0.2 and above (silk's smoother axis), where a 128 px chain is as good: its levels are
 * 128 px (mirror), 64 px (GGX, roughness 0.13), then 32, 16 and 8 px (integrated, 0.29, 0.5, 1).
 * Prefiltering is most of a page open's GPU time on a software rasteriser: at 128 px it costs
 * about 0.4 of the 256 px chain (measured in one page, alternating, SwiftShader on 2 cores).
 */
export const GALLERY_ENVIRONMENT_SIZE = 128;
/** Its last mip level: log2(size) - 3 (three.js keeps levels down to 8 px). */
export const GALLERY_ENVIRONMENT_MAX_LOD = Math.log2(GALLERY_ENVIRONMENT_SIZE) - 3;

/** PMREMGenerator at a face size below three.js's 256 px floor (its private _setSize is the one place it applies the floor). */
class GalleryPmremGenerator extends PMREMGenerator {
  _setSize(): void {
    (this as unknown as { _cubeSize: number })._cubeSize = GALLERY_ENVIRONMENT_SIZE;
  }
}

export function createGalleryEnvironment(renderer: WebGLRenderer): GalleryEnvironment {
  const pmrem = new GalleryPmremGenerator(renderer);
  const room = new RoomEnvironment();
  // sigma 0.04: the blur three.js's own examples use, so the room's light panels have soft edges.
  const target = pmrem.fromScene(room, 0.04, 0.1, 100, { size: GALLERY_ENVIRONMENT_SIZE });
  room.dispose();
  pmrem.dispose();
  const texture = target.texture;
  if (target.width !== GALLERY_ENVIRONMENT_SIZE) {
    // A three.js that applies its floor elsewhere: still correct, only slower (and maxLod follows).
    console.warn(`gallery environment: PMREM is ${target.width} px, not ${GALLERY_ENVIRONMENT_SIZE}`);
  }
  return { texture, maxLod: Math.max(1, texture.mipmaps.length - 1), dispose: () => target.dispose() };
}

/**
 * Writes the environment into a material: `colourLinear` is the key light's linear-sRGB colour (its
 * SPD at constant luminance, as the spot's), `intensity` 0 (or no environment) turns it off, which
 * recompiles the material once without the image-based terms.
 */
export function setEnvironment(material: FugitiveMaterial, env: GalleryEnvironment | null, colourLinear: readonly number[], intensity: number): void {
  const on = env !== null && intensity > 0;
  const k = on ? intensity / ROOM_MEAN_RADIANCE : 0;
  material.uniforms.envMap.value = on ? env.texture : null;
  const tint = [colourLinear[0] * k, colourLinear[1] * k, colourLinear[2] * k];
  material.uniforms.environmentColour.value.fromArray(tint);
  shDiffuseCoefficients(ROOM_RADIANCE_SH, tint, material.uniforms.environmentDiffuseSh.value);
  material.setFeatures({ environmentMaxLod: on ? env.maxLod : 0 });
}
