// Asset loaders for the browser: glTF/GLB with Draco and meshopt decoders served from our own origin,
// and textures with the colour space their role requires (base colour sRGB; data maps linear).
import {
  LinearMipmapLinearFilter,
  LinearFilter,
  NearestFilter,
  NoColorSpace,
  RepeatWrapping,
  ClampToEdgeWrapping,
  SRGBColorSpace,
  Texture,
  TextureLoader,
  type ColorSpace,
  type WebGLRenderer,
} from 'three';
import { GLTFLoader, type GLTF } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { KTX2Loader } from 'three/addons/loaders/KTX2Loader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
import './virtualFiles'; // dropped objects resolve through the default loading manager

export type TextureRole = 'baseColour' | 'diffuse' | 'normal' | 'roughness' | 'f0' | 'specular' | 'labels' | 'data';

/** The colour space of each texture role; `specular` follows what the manifest declares. */
export function colourSpaceForRole(role: TextureRole, declared?: 'srgb' | 'linear'): ColorSpace {
  switch (role) {
    case 'baseColour':
    case 'diffuse':
      return SRGBColorSpace;
    case 'specular':
      return declared === 'linear' ? NoColorSpace : SRGBColorSpace;
    default:
      return NoColorSpace;
  }
}

const decoderBase = new URL('decoders/', document.baseURI).href;
let draco: DRACOLoader | undefined;
let ktx2: KTX2Loader | undefined;

export function createGltfLoader(renderer?: WebGLRenderer): GLTFLoader {
  const loader = new GLTFLoader();
  draco ??= new DRACOLoader().setDecoderPath(`${decoderBase}draco/`);
  loader.setDRACOLoader(draco);
  loader.setMeshoptDecoder(MeshoptDecoder);
  if (renderer) {
    ktx2 ??= new KTX2Loader().setTranscoderPath(`${decoderBase}basis/`).detectSupport(renderer);
    loader.setKTX2Loader(ktx2);
  }
  return loader;
}

export async function loadGltf(url: string, renderer?: WebGLRenderer): Promise<GLTF> {
  return createGltfLoader(renderer).loadAsync(url);
}

export interface TextureOptions {
  role: TextureRole;
  declared?: 'srgb' | 'linear';
  repeat?: boolean;
  /** glTF convention: UV (0,0) is the image's top-left, so images are not flipped on upload. */
  flipY?: boolean;
}

export async function loadTexture(url: string, options: TextureOptions): Promise<Texture> {
  const texture = await new TextureLoader().loadAsync(url);
  configureTexture(texture, options);
  return texture;
}

export function configureTexture(texture: Texture, options: TextureOptions): Texture {
  texture.colorSpace = colourSpaceForRole(options.role, options.declared);
  texture.flipY = options.flipY ?? false;
  const wrap = options.repeat ? RepeatWrapping : ClampToEdgeWrapping;
  texture.wrapS = wrap;
  texture.wrapT = wrap;
  if (options.role === 'labels') {
    // Label ids must never be interpolated or mip-mapped into each other.
    texture.magFilter = NearestFilter;
    texture.minFilter = NearestFilter;
    texture.generateMipmaps = false;
  } else {
    texture.magFilter = LinearFilter;
    texture.minFilter = LinearMipmapLinearFilter;
    texture.generateMipmaps = true;
    texture.anisotropy = 4;
  }
  texture.needsUpdate = true;
  return texture;
}
