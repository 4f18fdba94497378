// Issue 18: the gallery's ambient light as an environment: three.js's neutral RoomEnvironment
// prefiltered by PMREMGenerator, handed to FugitiveMaterial with the key light's colour as its tint.
// Issue 16: the room is the same on every page, so its prefiltered mip chain ships as a file
// (assets/galleryRoom128.pmrem, written by `npm run bake:environment` from this module's own
// prefiltering; tests/e2e/environment.test.ts checks that the two agree): a page uploads 0.3 MB instead
// of rendering and convolving the room, which on a software rasteriser was a third of the first frame.
// The page prefilters the room itself only when the file cannot be read.
import { CubeTexture, DataTexture, HalfFloatType, LinearFilter, LinearMipmapLinearFilter, LinearSRGBColorSpace, PMREMGenerator, RGBAFormat, type Texture, type WebGLRenderer } from 'three';
import { RoomEnvironment } from 'three/addons/environments/RoomEnvironment.js';
import type { FugitiveMaterial } from './material';
import { decodePmrem, gunzip, PmremFileError, type PmremTexels } from './pmremFile';
import { ROOM_RADIANCE_SH, shDiffuseCoefficients, shMeanRadianceSeen } from './roomSh';
import { textureBytes } from './stats';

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
  /**
   * 'file': uploaded from the shipped mip chain (its CPU texels dropped once on the GPU, as the
   * object's are; `restore` reads them again after a lost context); 'prefiltered': rendered in this
   * page (a render target, gone with the context: prefilter again).
   */
  readonly source: 'file' | 'prefiltered';
  /** A file's texture after a lost context: reads the file again into the same texture and uploads it. */
  restore(): Promise<void>;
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
/** The room's mip chain as shipped (served from the app's own origin, hashed by the build, precached offline). */
export const GALLERY_ENVIRONMENT_URL = new URL('./assets/galleryRoom128.pmrem', import.meta.url).href;

/** PMREMGenerator at a face size below three.js's 256 px floor (its private _setSize is the one place it applies the floor). */
class GalleryPmremGenerator extends PMREMGenerator {
  _setSize(): void {
    (this as unknown as { _cubeSize: number })._cubeSize = GALLERY_ENVIRONMENT_SIZE;
  }
}

/** The room prefiltered in this page by PMREMGenerator: what the file holds (the bake tool reads this back). */
export function prefilterGalleryEnvironment(renderer: WebGLRenderer): GalleryEnvironment {
  const pmrem = new GalleryPmremGenerator(renderer);
  const room = new RoomEnvironment();
  // sigma 0.04: the blur three.js's own examples use, so the room's light panels have soft edges.
  const target = pmrem.fromScene(room, 0.04, 0.1, 100, { size: GALLERY_ENVIRONMENT_SIZE });
  room.dispose();
  pmrem.dispose();
  const texture = target.texture;
  texture.name = `gallery environment (prefiltered, ${target.width} px)`;
  if (target.width !== GALLERY_ENVIRONMENT_SIZE) {
    // A three.js that applies its floor elsewhere: still correct, only slower (and maxLod follows).
    console.warn(`gallery environment: PMREM is ${target.width} px, not ${GALLERY_ENVIRONMENT_SIZE}`);
  }
  const restore = (): Promise<void> => Promise.reject(new Error('a prefiltered environment is made again, not restored'));
  return { texture, maxLod: Math.max(1, texture.mipmaps.length - 1), source: 'prefiltered', restore, dispose: () => target.dispose() };
}

/** A cube texture of a PMREM's texels, sampled as PMREMGenerator's render target is (same filters, same colour space). */
export function pmremTexture(texels: PmremTexels): { texture: CubeTexture; maxLod: number } {
  const face = (data: Uint16Array, s: number): DataTexture => new DataTexture(data, s, s, RGBAFormat, HalfFloatType);
  const [base, ...rest] = texels.faces;
  const texture = new CubeTexture(base.map((d) => face(d, texels.size)), undefined, undefined, undefined, LinearFilter, LinearMipmapLinearFilter, RGBAFormat, HalfFloatType);
  // three.js uploads an uncompressed cube's `mipmaps` as levels 1.. (its base level is `image`).
  texture.mipmaps = rest.map((level, i) => ({ image: level.map((d) => face(d, texels.size >> (i + 1))) })) as unknown as CubeTexture['mipmaps'];
  texture.generateMipmaps = false;
  texture.colorSpace = LinearSRGBColorSpace;
  texture.name = `gallery environment (file, ${texels.size} px)`;
  texture.needsUpdate = true;
  return { texture, maxLod: texels.faces.length - 1 };
}

async function readPmremFile(url: string): Promise<PmremTexels> {
  const response = await fetch(url);
  if (!response.ok) throw new PmremFileError(`HTTP ${response.status} ${response.statusText}`.trim());
  const texels = decodePmrem(await gunzip(new Uint8Array(await response.arrayBuffer())));
  if (texels.size !== GALLERY_ENVIRONMENT_SIZE) throw new PmremFileError(`${texels.size} px faces, not ${GALLERY_ENVIRONMENT_SIZE}`);
  return texels;
}

/** Every face DataTexture's image of a pmremTexture, level by level. */
function faceImages(texture: CubeTexture): { data: Uint16Array | null }[][] {
  const levels = [texture.image as DataTexture[], ...(texture.mipmaps as unknown as { image: DataTexture[] }[]).map((m) => m.image)];
  return levels.map((faces) => faces.map((d) => d.image as { data: Uint16Array | null }));
}

/**
 * Uploads the texture now (when the context can take it; else at its first use) and then drops its
 * CPU texels, keeping its GPU size for stats (as gpuTextures.uploadAndRelease does for the object's).
 */
function uploadAndReleaseCube(texture: CubeTexture, renderer: WebGLRenderer): void {
  const bytes = textureBytes(texture);
  texture.userData.released = false;
  texture.onUpdate = () => {
    texture.userData.gpuBytes = bytes;
    for (const level of faceImages(texture)) for (const image of level) image.data = null;
    texture.userData.released = true;
  };
  if (!renderer.getContext().isContextLost()) renderer.initTexture(texture);
}

/**
 * Reads the shipped mip chain and uploads it (`renderer`; its CPU texels are then dropped); throws
 * naming what is wrong with it (the caller prefilters instead).
 */
export async function fetchGalleryEnvironment(url = GALLERY_ENVIRONMENT_URL, renderer?: WebGLRenderer): Promise<GalleryEnvironment> {
  const { texture, maxLod } = pmremTexture(await readPmremFile(url));
  if (renderer) uploadAndReleaseCube(texture, renderer);
  const restore = async (): Promise<void> => {
    const texels = await readPmremFile(url);
    faceImages(texture).forEach((level, l) => level.forEach((image, f) => (image.data = texels.faces[l][f])));
    texture.needsUpdate = true;
    if (renderer) uploadAndReleaseCube(texture, renderer);
  };
  return { texture, maxLod, source: 'file', restore, dispose: () => texture.dispose() };
}

/**
 * The gallery environment for this page: the shipped mip chain, or, when it cannot be read (a
 * damaged or missing file, a browser without DecompressionStream), the room prefiltered here, with
 * a console warning naming why. Never rejects.
 */
export async function loadGalleryEnvironment(renderer: WebGLRenderer, url = GALLERY_ENVIRONMENT_URL): Promise<GalleryEnvironment> {
  try {
    return await fetchGalleryEnvironment(url, renderer);
  } catch (e) {
    console.warn(`gallery environment: ${url} could not be read (${(e as Error)?.message ?? e}); prefiltering the room in the page instead`);
    return prefilterGalleryEnvironment(renderer);
  }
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
