// The stage around the object: a plinth and the three.js lights that light it (the object itself
// is lit by FugitiveMaterial's own lights, from the same key light setting).
import { AmbientLight, CylinderGeometry, Mesh, MeshStandardMaterial, SpotLight } from 'three';
import { lightLinearSrgb } from '../colour';
import { lightSourceOf, type LightSetting } from '../render/modes';
import type { Viewer } from '../render/viewer';

export interface Stage {
  plinth: Mesh;
  /** Follows the key light's colour temperature and intensity. */
  sync(light: LightSetting): void;
}

export function createStage(viewer: Viewer): Stage {
  const plinth = new Mesh(new CylinderGeometry(0.6, 0.6, 0.04, 64), new MeshStandardMaterial({ color: 0x3a3d44, roughness: 0.9 }));
  plinth.name = 'plinth';
  plinth.position.y = -0.02;
  const spot = new SpotLight(0xffffff, 40, 0, Math.PI / 6, 0.4, 2);
  spot.position.set(1.5, 3, 2.5);
  const ambient = new AmbientLight(0xffffff, 0.35);
  viewer.scene.add(plinth, spot, spot.target, ambient);
  return {
    plinth,
    sync(light) {
      // The same spectrum at the same luminance as the object's key light.
      const [r, g, b] = lightLinearSrgb(lightSourceOf(light));
      spot.color.setRGB(r, g, b);
      spot.intensity = 13 * light.intensity;
    },
  };
}
