// Browser half of the gallery environment check (issue 16) and of `npm run bake:environment`: the
// room prefiltered here by PMREMGenerator (what the app did on every page open), and the shipped file
// as the app uploads it, both read back from the GL textures themselves, level by level and face by
// face (a framebuffer on each face's mip level, readPixels as float), so the test compares what the
// shader samples, orientation and mip order included.
import { WebGLRenderer, type Texture } from 'three';
import { fetchGalleryEnvironment, GALLERY_ENVIRONMENT_SIZE, GALLERY_ENVIRONMENT_URL, prefilterGalleryEnvironment, type GalleryEnvironment } from '../../../src/render/galleryEnvironment';
import { pmremLevelCount } from '../../../src/render/pmremFile';

export interface CubeLevels {
  size: number;
  maxLod: number;
  source: GalleryEnvironment['source'];
  /** [level][face]: RGB floats, rows from t = 0. */
  levels: number[][][];
  /** Milliseconds from the call to the texture on the GPU (readPixels of one texel waits for it). */
  ms: number;
}

declare global {
  interface Window {
    environmentTest?: {
      url: string;
      prefiltered(): Promise<CubeLevels>;
      file(url?: string): Promise<CubeLevels>;
    };
  }
}

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const renderer = new WebGLRenderer({ canvas, antialias: false });
const gl = renderer.getContext() as WebGL2RenderingContext;

function readCube(texture: Texture, size: number): number[][][] {
  const glTexture = (renderer.properties.get(texture) as { __webglTexture?: WebGLTexture }).__webglTexture;
  if (!glTexture) throw new Error('the environment texture is not on the GPU');
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  const levels: number[][][] = [];
  try {
    for (let l = 0; l < pmremLevelCount(size); l++) {
      const s = size >> l;
      const faces: number[][] = [];
      const px = new Float32Array(s * s * 4);
      for (let f = 0; f < 6; f++) {
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, glTexture, l);
        const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
        if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`level ${l} face ${f}: framebuffer status 0x${status.toString(16)}`);
        gl.readPixels(0, 0, s, s, gl.RGBA, gl.FLOAT, px);
        const rgb: number[] = new Array(s * s * 3);
        for (let t = 0; t < s * s; t++) for (let c = 0; c < 3; c++) rgb[t * 3 + c] = px[t * 4 + c];
        faces.push(rgb);
      }
      levels.push(faces);
    }
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteFramebuffer(fb);
    renderer.resetState();
  }
  return levels;
}

function waitForGpu(): void {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

async function measure(make: () => Promise<GalleryEnvironment> | GalleryEnvironment): Promise<CubeLevels> {
  waitForGpu();
  const t0 = performance.now();
  const env = await make();
  renderer.initTexture(env.texture);
  waitForGpu();
  const ms = performance.now() - t0;
  const levels = readCube(env.texture, GALLERY_ENVIRONMENT_SIZE);
  env.dispose();
  return { size: GALLERY_ENVIRONMENT_SIZE, maxLod: env.maxLod, source: env.source, levels, ms };
}

window.environmentTest = {
  url: GALLERY_ENVIRONMENT_URL,
  prefiltered: () => measure(() => prefilterGalleryEnvironment(renderer)),
  // As the app reads it: uploaded, then its CPU texels dropped (what is read back is the GPU's copy).
  file: (url?: string) => measure(() => fetchGalleryEnvironment(url, renderer)),
};
document.documentElement.dataset.state = 'ready';
