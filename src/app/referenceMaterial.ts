// The benchmark's baseline: three.js's own physically based material with anisotropy on the same
// mesh, atlas and weave normal map, lit by the stage lights and, as FugitiveMaterial is lit when it
// is switched on, by the same gallery environment (the same cube texture, through three.js's own
// image-based light) and with a sheen layer where FugitiveMaterial draws one. FugitiveMaterial's
// frame time is compared against it (debug.useReferenceMaterial), like for like.
import { DataTexture, DoubleSide, LinearMipmapLinearFilter, MeshPhysicalMaterial, RGBAFormat, RepeatWrapping, Vector2 } from 'three';
import { resolveInsideFolder } from '../dataset';
import type { ObjectScene } from '../render/objectScene';
import type { FugitiveMaterial } from '../render/material';
import { decodeImage, fetchBytes, toRgba8 } from '../render/imagePixels';

export async function referenceMaterialFor(scene: ObjectScene): Promise<MeshPhysicalMaterial> {
  const material = new MeshPhysicalMaterial({ map: scene.atlas, roughness: 0.8, metalness: 0, anisotropy: 0.6, side: DoubleSide });
  // FugitiveMaterial keeps the mockup normals in a texture array (whose CPU copy is dropped once
  // uploaded); MeshPhysicalMaterial takes a 2D map, so the baseline reads the first mockup's normal
  // map again as its own texture, tiled at the same physical size.
  const first = scene.mockups[0];
  if (first) {
    const path = first.spec.maps.normal.path;
    const image = await decodeImage(await fetchBytes(resolveInsideFolder(scene.baseUrl, path, 'mockups[0].maps.normal.path').href), path, false);
    const layer0 = new DataTexture(toRgba8(image), image.width, image.height, RGBAFormat);
    layer0.wrapS = layer0.wrapT = RepeatWrapping;
    layer0.repeat.set(...first.uvRepeat);
    layer0.generateMipmaps = true;
    layer0.minFilter = LinearMipmapLinearFilter;
    layer0.needsUpdate = true;
    material.normalMap = layer0;
    material.normalScale = new Vector2(1, 1);
  }
  material.name = 'reference MeshPhysicalMaterial';
  const dispose = material.dispose.bind(material);
  material.dispose = () => {
    material.normalMap?.dispose();
    dispose();
  };
  return material;
}

/** The baseline gets the environment and sheen FugitiveMaterial has now (three.js recompiles it where they appear or go). */
function litAs(material: MeshPhysicalMaterial, fugitive: FugitiveMaterial): void {
  const envOn = fugitive.features.environmentMaxLod > 0 && !!fugitive.uniforms.envMap.value;
  material.envMap = envOn ? fugitive.uniforms.envMap.value : null;
  // The tint (key light colour x intensity / the room's mean radiance) as one intensity.
  const c = fugitive.uniforms.environmentColour.value;
  material.envMapIntensity = envOn ? (c.x + c.y + c.z) / 3 : 1;
  const sheen = fugitive.uniforms.fibreSheen.value;
  material.sheen = fugitive.features.sheen ? 1 : 0;
  material.sheenColor.setRGB(sheen.x, sheen.y, sheen.z);
  material.sheenRoughness = sheen.w;
}

/** Swaps the open object's materials for the baseline and back; the baseline is dropped with its object. */
export interface ReferenceSwitch {
  use(scene: ObjectScene, on: boolean): Promise<void>;
  /** The object is closing: release its baseline, if one was made. */
  release(scene: ObjectScene): void;
}

export function createReferenceSwitch(): ReferenceSwitch {
  let made: { scene: ObjectScene; material: MeshPhysicalMaterial } | null = null;
  return {
    async use(scene, on) {
      if (on) {
        if (made?.scene !== scene) made = { scene, material: await referenceMaterialFor(scene) };
        const material = made.material;
        if (scene.materials[0]) litAs(material, scene.materials[0]);
        scene.meshes.forEach((m) => (m.material = material));
      } else scene.meshes.forEach((m, i) => (m.material = scene.materials[i]));
    },
    release(scene) {
      if (made?.scene !== scene) return;
      made.material.dispose();
      made = null;
    },
  };
}
