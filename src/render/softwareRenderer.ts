// Whether WebGL runs on a software rasteriser: the GPU-copy choice (gpuTextures.ts) and stats() read it.
import type { WebGLRenderer } from 'three';

const SOFTWARE_RENDERERS = /swiftshader|llvmpipe|softpipe|software rasterizer|microsoft basic render/i;
const softwareNames = new WeakMap<WebGLRenderer, string | null>();

/**
 * The renderer's name when it is a software rasteriser (SwiftShader, Mesa's llvmpipe or softpipe,
 * Windows's Basic Render Driver: what a browser falls back to without a usable GPU), else null.
 * From WEBGL_debug_renderer_info where the browser exposes it, else gl.RENDERER.
 */
export function softwareRendererName(renderer: WebGLRenderer): string | null {
  if (softwareNames.has(renderer)) return softwareNames.get(renderer)!;
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String((info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : null) ?? gl.getParameter(gl.RENDERER) ?? '');
  const software = SOFTWARE_RENDERERS.test(name) ? name : null;
  softwareNames.set(renderer, software);
  return software;
}
