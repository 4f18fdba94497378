// Fibre defaults for texels outside every region: the non-diffuse channels of the object's own
// unaged mockup of its fibre, so the scan keeps its colour but shares the cloth's sheen.
import { srgbToLinear } from '../colour';
import type { MockupSpec } from '../dataset';
import type { MockupMapImages } from './material/mockupTextures';

export interface FibreDefaults {
  specularLinear: [number, number, number];
  f0: number;
  alphaX: number;
  alphaY: number;
  rotationRad: number;
}

/**
 * The non-diffuse channels for texels outside every region: the mean of the object's unaged mockup
 * of its most common fibre (the atlas keeps the diffuse), so the whole garment shares one cloth.
 * Null without mockups (FugitiveMaterial's silk-like FIBRE_DEFAULTS then apply).
 */
export function fibreDefaultsFrom(specs: readonly MockupSpec[], images: readonly MockupMapImages[]): FibreDefaults | null {
  if (!specs.length) return null;
  const counts = new Map<string, number>();
  for (const m of specs) counts.set(m.fibre ?? '', (counts.get(m.fibre ?? '') ?? 0) + 1);
  const fibre = [...counts.entries()].sort((a, b) => b[1] - a[1])[0][0];
  // The unaged swatch of that fibre.
  let pick = -1;
  specs.forEach((m, i) => {
    if ((m.fibre ?? '') === fibre && (pick < 0 || m.ageingHours < specs[pick].ageingHours)) pick = i;
  });
  const spec = specs[pick];
  const img = images[pick];
  const mean = (image: MockupMapImages['diffuse'], channel: number, decodeSrgb: boolean): number => {
    const n = image.width * image.height;
    const max = image.data instanceof Uint16Array ? 65535 : 255;
    const c = Math.min(channel, image.channels - 1);
    let sum = 0;
    for (let i = 0; i < n; i++) {
      const v = image.data[i * image.channels + c] / max;
      sum += decodeSrgb ? srgbToLinear(v) : v;
    }
    return sum / n;
  };
  const specSrgb = spec.maps.specular.colourSpace !== 'linear';
  // Warp and weft floats point their anisotropy 90° apart: averaged over the weave they make an
  // isotropic lobe (a mean rotation would be meaningless), of the weave's mean roughness.
  const alpha = (mean(img.roughness, 0, false) + mean(img.roughness, 1, false)) / 2;
  return {
    specularLinear: [mean(img.specular, 0, specSrgb), mean(img.specular, 1, specSrgb), mean(img.specular, 2, specSrgb)],
    f0: img.specular.channels >= 4 ? mean(img.specular, 3, false) : 0.046,
    alphaX: alpha,
    alphaY: alpha,
    rotationRad: 0,
  };
}
