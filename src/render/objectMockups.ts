// The mockups of an object: their SVBRDF maps read (decoded images, or the GPU copies the GPU
// samples), packed into one texture array per role, and each mockup's tiling and "keep pattern"
// colour statistics, each white-balanced from its own capture light (issue 14). Nothing here keeps
// decoded pixels once the arrays are built.
import type { CompressedTexture, Texture, WebGLRenderer } from 'three';
import { TexelLedger, imageHeader, resolveInsideFolder, type MockupSpec, type ObjectManifest } from '../dataset';
import { linearColourToSrgbInPlace } from '../colour';
import { fetchBytes, decodeImage, toRgba8, imageKind } from './imagePixels';
import { loadGpuCopy, pickGpuCopy, compressedArrayFromLayers, type GpuFormat, type GpuCopyPreference } from './gpuTextures';
import {
  packMockupRole,
  configureMockupArray,
  mockupRoleIsSrgb,
  uvRepeatForPhysicalSize,
  type MockupMapImages,
  type MockupTextureArrays,
  type MockupRole,
} from './material';
import { regionLabStats, type RegionLabStats } from './colourTransfer';
import { fibreDefaultsFrom } from './fibreDefaults';
import { regionSamples } from './regionSamples';
import { AssetError, guarded } from './assetError';
import { captureWhiteXyz, whiteBalanceLinearSrgb } from './material/whiteBalance';
import { applyMatrix3ToRgba8 } from './whiteBalancePixels';
import type { MeshArrays } from './meshArrays';

export interface MockupEntry {
  spec: MockupSpec;
  layer: number;
  uvRepeat: [number, number];
  /** CIELAB statistics of its diffuse map, white-balanced from its capture light by Bradford (the "keep pattern" target where no spectra are known). */
  diffuseStats: RegionLabStats;
  /**
   * Issue 14: an even sample of its diffuse map as captured (linear RGB, 3 floats a texel, regionSamples.ts):
   * where the region's spectra are known the "keep pattern" statistics are those of this sample relit
   * through them from the capture light to the key light, not of the Bradford-balanced map.
   */
  diffuseSample: Float32Array | null;
  /**
   * Row-major linear-sRGB 3x3 from the map's capture light to D65 (Bradford; identity when none is
   * stated): the shader applies it to the mockup's diffuse through the region's albedo matrix.
   */
  whiteBalance: number[];
}

const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** The mockup's white balance (row-major), from its stated capture light. */
export function mockupWhiteBalance(spec: MockupSpec): number[] {
  return spec.captureIlluminant ? whiteBalanceLinearSrgb(captureWhiteXyz(spec.captureIlluminant)) : IDENTITY.slice();
}

/** Column-major (three.js Matrix3.elements order) of a row-major 3x3. */
function columnMajor(m: readonly number[]): number[] {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

/** An asset's URL by the path rule, checked again after resolution (it must stay in the folder). */
export const inside = (baseUrl: URL, path: string): string => resolveInsideFolder(baseUrl, path).href;

export async function loadMockups(manifest: ObjectManifest, baseUrl: URL, ledger?: TexelLedger): Promise<{ images: MockupMapImages[]; specs: MockupSpec[] }> {
  const specs = manifest.mockups ?? [];
  const images = await Promise.all(
    specs.map(async (m, i) => {
      const load = async (role: keyof MockupSpec['maps']) => {
        const map = m.maps[role];
        // Diffuse (and sRGB-declared specular) arrays are decoded as sRGB by the GPU.
        const srgb = role === 'diffuse' || (role === 'specular' && map.colourSpace !== 'linear');
        return guarded(`mockups[${i}].maps.${role} (${map.path})`, async () => {
          const bytes = await fetchBytes(inside(baseUrl, map.path));
          const { width, height } = imageHeader(bytes);
          ledger?.add(width * height, 'this map');
          const image = await decodeImage(bytes, map.path, srgb);
          // The diffuse array is sampled as sRGB: a diffuse map declared linear has its 8/16-bit samples
          // re-encoded (float maps come out of decodeImage sRGB-encoded already).
          const kind = imageKind(bytes, map.path);
          if (role === 'diffuse' && map.colourSpace === 'linear' && kind !== 'exr' && kind !== 'hdr') linearColourToSrgbInPlace(image.data, image.channels);
          return image;
        });
      };
      const [diffuse, normal, specular, roughness] = await Promise.all([load('diffuse'), load('normal'), load('specular'), load('roughness')]);
      return { diffuse, normal, specular, roughness, specularColourSpace: m.maps.specular.colourSpace } satisfies MockupMapImages;
    }),
  );
  return { images, specs };
}

/** The GPU format every mockup has a copy of for `role` and this renderer samples, or null. */
export function mockupRoleFormat(specs: readonly MockupSpec[], role: MockupRole, renderer: WebGLRenderer, preference: GpuCopyPreference): GpuFormat | null {
  const first = pickGpuCopy(specs[0]?.maps[role].gpu, renderer, preference);
  if (!first || !specs.every((m) => m.maps[role].gpu?.[first.format])) return null;
  return first.format;
}

/** Every mockup's GPU copy of one role, fetched together; on any failure the others are disposed. */
export async function loadMockupLayers(specs: readonly MockupSpec[], role: MockupRole, format: GpuFormat, baseUrl: URL): Promise<CompressedTexture[]> {
  const settled = await Promise.allSettled(
    specs.map((m, i) => {
      const path = m.maps[role].gpu![format]!;
      return guarded(`mockups[${i}].maps.${role}.gpu.${format} (${path})`, () => loadGpuCopy(inside(baseUrl, path), format));
    }),
  );
  const failed = settled.find((r): r is PromiseRejectedResult => r.status === 'rejected');
  if (failed) {
    for (const r of settled) if (r.status === 'fulfilled') r.value.dispose();
    throw failed.reason;
  }
  return settled.map((r) => (r as PromiseFulfilledResult<CompressedTexture>).value);
}

/**
 * The GPU copies of one mockup role as one compressed array texture (with the format it holds), when
 * every mockup has one this GPU samples and they load at the images' size; otherwise null and a
 * warning (the role's array is then packed from the decoded images).
 */
export async function loadMockupGpuRole(
  specs: readonly MockupSpec[],
  role: MockupRole,
  baseUrl: URL,
  renderer: WebGLRenderer,
  imageSize: { width: number; height: number },
  warnings: string[],
  preference: GpuCopyPreference,
): Promise<{ texture: Texture; format: GpuFormat } | null> {
  const format = specs.length ? mockupRoleFormat(specs, role, renderer, preference) : null;
  if (!format) return null;
  let layers: CompressedTexture[] = [];
  try {
    layers = await loadMockupLayers(specs, role, format, baseUrl);
    layers.forEach((t, i) => {
      if (t.image.width !== imageSize.width || t.image.height !== imageSize.height) {
        throw new AssetError(`mockups[${i}].maps.${role}.gpu.${format}`, `is ${t.image.width} x ${t.image.height} px but the mockup images are ${imageSize.width} x ${imageSize.height}`);
      }
    });
    const array = compressedArrayFromLayers(layers);
    configureMockupArray(array, mockupRoleIsSrgb(role, specs[0].maps.specular.colourSpace));
    return { texture: array, format };
  } catch (e) {
    warnings.push(`${(e as Error).message}; the ${role} maps' images are used instead`);
    return null;
  } finally {
    layers.forEach((t) => t.dispose());
  }
}

/**
 * Packs the decoded mockup maps into texture arrays (or takes the compressed arrays given) and measures
 * what the materials need from them. Its own function so that no closure of openObjectScene keeps
 * the decoded pixels alive once uploaded.
 */
export function buildMockups(
  data: { images: MockupMapImages[]; specs: MockupSpec[] },
  compressed: Partial<Record<MockupRole, Texture>>,
  mesh: MeshArrays,
  metresPerUnit: number,
): { arrays: MockupTextureArrays | null; mockups: MockupEntry[]; fibre: ReturnType<typeof fibreDefaultsFrom> } {
  if (!data.images.length) return { arrays: null, mockups: [], fibre: null };
  const pick = (role: MockupRole): Texture => compressed[role] ?? packMockupRole(data.images, role);
  const arrays: MockupTextureArrays = { diffuse: pick('diffuse'), normal: pick('normal'), specular: pick('specular'), roughness: pick('roughness') };
  for (const [role, t] of Object.entries(arrays)) t.name = `mockups ${role} (${data.specs.length} layers${compressed[role as MockupRole] ? ', GPU copy' : ''})`;
  const mockups = data.specs.map((spec, layer): MockupEntry => {
    const img = data.images[layer].diffuse;
    const whiteBalance = mockupWhiteBalance(spec);
    // The statistics of the balanced map, as the shader shows it after the same matrix.
    const rgba = spec.captureIlluminant ? applyMatrix3ToRgba8(toRgba8(img), columnMajor(whiteBalance)) : toRgba8(img);
    const everyTexel = new Uint8Array(img.width * img.height).fill(1);
    const stats = regionLabStats(rgba, everyTexel, 1)[1];
    const diffuseSample = regionSamples(toRgba8(img), everyTexel, 1, IDENTITY)[1];
    return {
      spec,
      layer,
      uvRepeat: uvRepeatForPhysicalSize(mesh.positions, mesh.uvs, mesh.indices, metresPerUnit, spec.sizeMm),
      diffuseStats: stats,
      diffuseSample,
      whiteBalance,
    };
  });
  return { arrays, mockups, fibre: fibreDefaultsFrom(data.specs, data.images) };
}

