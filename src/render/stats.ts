// Render statistics for the automation API and the benchmarks: renderer.info counters plus an
// estimate of GPU memory from every live texture (with its mip chain) and geometry buffer.
import { FloatType, HalfFloatType, type BufferGeometry, type Mesh, type Texture } from 'three';
import type { Viewer } from './viewer';
import type { QualityReport } from './adaptiveQuality';
import { softwareRendererName } from './softwareRenderer';

export interface RenderStats {
  frameMs: number;
  drawCalls: number;
  triangles: number;
  textures: number;
  geometries: number;
  gpuBytesEstimate: number;
  jsHeapBytes: number | null;
  /** Adaptive resolution: the setting, the scale moving frames use, the budget and the measured median period. */
  quality: QualityReport & { pixelRatio: number };
  /** The renderer's name when it is a software rasteriser (SwiftShader, llvmpipe), else null: then 'auto' samples images, not GPU copies. */
  softwareRenderer: string | null;
}

const BYTES_PER_TEXEL_RGBA8 = 4;

/**
 * Estimated GPU bytes of a texture: every layer (a cube's six faces), with its mip chain. A compressed
 * texture counts its blocks as stored; an uncompressed one its texels at the bytes its data holds
 * (images and render targets at their type's RGBA size). A texture whose CPU pixels were dropped
 * after upload keeps its figure in userData.gpuBytes.
 */
export function textureBytes(texture: Texture): number {
  const kept = texture.userData?.gpuBytes;
  if (texture.userData?.released && typeof kept === 'number') return kept;
  const mipmaps = (texture.mipmaps ?? []) as { data?: ArrayBufferView }[];
  if ((texture as Texture & { isCompressedTexture?: boolean }).isCompressedTexture) {
    return mipmaps.reduce((sum, m) => sum + (m?.data?.byteLength ?? 0), 0);
  }
  type Image = { width?: number; height?: number; data?: ArrayBufferView | null; isDataTexture?: boolean; image?: Image };
  // A cube's faces: DataTextures (their image holds the texels), images, or a render target's sizes.
  const cube = (texture as Texture & { isCubeTexture?: boolean }).isCubeTexture && Array.isArray(texture.image);
  const face = (cube ? (texture.image as Image[])[0] : texture.image) as Image | undefined;
  const image = face?.isDataTexture ? face.image : face;
  const w = image?.width ?? 0;
  const h = image?.height ?? 0;
  if (!w || !h) return 0;
  // data holds every layer of an array texture, so its bytes per (w x h) texel include the depth.
  const bpp = image?.data ? Math.max(1, image.data.byteLength / (w * h)) : bytesPerTexel(texture);
  const base = (cube ? 6 : 1) * w * h * bpp;
  // A full mip chain adds one third (a cube's mipmaps list the levels below its base, a 2D texture's include it).
  return texture.generateMipmaps || mipmaps.length > (cube ? 0 : 1) ? Math.ceil((base * 4) / 3) : base;
}

/** Bytes per texel of an uncompressed texture with no CPU data to measure (an image, a render target). */
function bytesPerTexel(texture: Texture): number {
  const channels = 4; // images decode to RGBA8; three.js renders targets as RGBA
  return texture.type === HalfFloatType ? 2 * channels : texture.type === FloatType ? 4 * channels : BYTES_PER_TEXEL_RGBA8;
}

export function geometryBytes(geometry: BufferGeometry): number {
  let bytes = geometry.index ? geometry.index.array.byteLength : 0;
  for (const attribute of Object.values(geometry.attributes)) {
    bytes += (attribute.array as ArrayBufferView).byteLength;
  }
  return bytes;
}

/** Every live texture and geometry under the scene, with its estimated GPU bytes, largest first. */
export function gpuBreakdown(viewer: Viewer): { name: string; kind: 'texture' | 'geometry'; bytes: number }[] {
  const { textures, geometries } = liveResources(viewer);
  const rows: { name: string; kind: 'texture' | 'geometry'; bytes: number }[] = [];
  for (const t of textures) rows.push({ name: t.name || `texture ${t.id}`, kind: 'texture', bytes: textureBytes(t) });
  for (const g of geometries) rows.push({ name: g.name || `geometry ${g.id}`, kind: 'geometry', bytes: geometryBytes(g) });
  return rows.sort((a, b) => b.bytes - a.bytes);
}

function liveResources(viewer: Viewer): { textures: Set<Texture>; geometries: Set<BufferGeometry> } {
  const textures = new Set<Texture>();
  const geometries = new Set<BufferGeometry>();
  viewer.scene.traverse((o) => {
    const mesh = o as Mesh;
    if (!mesh.isMesh) return;
    geometries.add(mesh.geometry);
    const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
    for (const material of materials) {
      for (const value of Object.values(material as unknown as Record<string, unknown>)) {
        if ((value as Texture | null)?.isTexture) textures.add(value as Texture);
      }
      const uniforms = (material as unknown as { uniforms?: Record<string, { value: unknown }> }).uniforms;
      for (const u of Object.values(uniforms ?? {})) {
        if ((u.value as Texture | null)?.isTexture) textures.add(u.value as Texture);
      }
    }
  });
  return { textures, geometries };
}

export function collectStats(viewer: Viewer): RenderStats {
  const info = viewer.renderer.info;
  const { textures, geometries } = liveResources(viewer);
  let gpuBytes = 0;
  for (const t of textures) gpuBytes += textureBytes(t);
  for (const g of geometries) gpuBytes += geometryBytes(g);
  const memory = (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory;
  return {
    frameMs: viewer.lastFrameMs,
    drawCalls: info.render.calls,
    triangles: info.render.triangles,
    textures: info.memory.textures,
    geometries: info.memory.geometries,
    gpuBytesEstimate: gpuBytes,
    jsHeapBytes: memory ? memory.usedJSHeapSize : null,
    quality: { ...viewer.quality.report(), pixelRatio: viewer.pixelRatio },
    softwareRenderer: softwareRendererName(viewer.renderer),
  };
}
