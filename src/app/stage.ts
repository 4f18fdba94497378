// The stage around the object: a plinth with a contact shadow, the three.js lights that light the
// plinth, and the gallery environment (issue 18) that FugitiveMaterial takes its ambient light from,
// all following the key light setting (the object itself is lit by FugitiveMaterial's own lights).
import { AmbientLight, CylinderGeometry, Mesh, MeshStandardMaterial, SpotLight } from 'three';
import { lightLinearSrgb } from '../colour';
import { createContactShadow, type ContactShadow } from '../render/contactShadow';
import { createGalleryEnvironment, setEnvironment, type GalleryEnvironment } from '../render/galleryEnvironment';
import { environmentOf, lightSourceOf, type LightSetting } from '../render/modes';
import type { ObjectScene } from '../render/objectScene';
import type { Viewer } from '../render/viewer';

export interface Stage {
  plinth: Mesh;
  /** The contact shadow on the plinth (a child of it). */
  shadow: ContactShadow;
  /** Follows the key light's colour temperature and intensity; lights the object's materials with the environment. */
  sync(light: LightSetting, scene?: ObjectScene): void;
  /**
   * Prefilters the gallery environment now if `light` has one: called once an object's manifest is
   * read, before its files are, so the GPU works on it while the page reads and decodes them (the
   * first frame waits for it otherwise).
   */
  prepare(light: LightSetting): void;
}

const PLINTH_RADIUS = 0.6;

export function createStage(viewer: Viewer): Stage {
  const plinth = new Mesh(new CylinderGeometry(PLINTH_RADIUS, PLINTH_RADIUS, 0.04, 64), new MeshStandardMaterial({ color: 0x3a3d44, roughness: 0.9 }));
  plinth.name = 'plinth';
  plinth.position.y = -0.02;
  const spot = new SpotLight(0xffffff, 40, 0, Math.PI / 6, 0.4, 2);
  spot.position.set(1.5, 3, 2.5);
  const ambient = new AmbientLight(0xffffff, 0.35);
  viewer.scene.add(plinth, spot, spot.target, ambient);
  const shadow = createContactShadow(0, PLINTH_RADIUS);
  // A child of the plinth, so whatever hides the plinth (read-back masks) hides its shadow too.
  shadow.plane.position.y -= plinth.position.y;
  plinth.add(shadow.plane);
  // The room is prefiltered once (on a GPU a few ms, on SwiftShader most of a page open's GPU time);
  // after a lost context its render target is gone.
  let environment: GalleryEnvironment | null = null;
  let last: { light: LightSetting; scene?: ObjectScene } | null = null;
  // Rebuilt once the viewer can draw again (viewer.contextLost false), before its first frame. A
  // 'webglcontextrestored' listener ran too early: apply() saw contextLost, left the environment
  // unbuilt and switched it off in the materials, while lightsFor still left out the ambient term
  // it replaces (the object came back lit by the spot alone).
  viewer.afterContextRestore(() => {
    environment = null; // its render target belonged to the lost context (nothing to free on the new one)
    if (last) apply(last.light, last.scene, true);
  });

  function prepare(light: LightSetting): void {
    if (environmentOf(light) > 0 && !environment && !viewer.contextLost) environment = createGalleryEnvironment(viewer.renderer);
  }

  function apply(light: LightSetting, scene: ObjectScene | undefined, forceShadow: boolean): void {
    // The same spectrum at the same luminance as the object's key light.
    const [r, g, b] = lightLinearSrgb(lightSourceOf(light));
    spot.color.setRGB(r, g, b);
    spot.intensity = 13 * light.intensity;
    const intensity = environmentOf(light);
    prepare(light);
    if (scene) {
      for (const m of [...scene.materials, ...scene.compareMaterials]) setEnvironment(m, environment, [r, g, b], intensity);
    }
    updateShadow(forceShadow);
  }

  // Only when the object moved (or was replaced or removed): a comparison of its world matrix per frame.
  function updateShadow(force: boolean): void {
    if (viewer.contextLost) return; // nothing draws; the restore renders it again
    const root = last?.scene?.root;
    if (shadow.update(viewer.renderer, viewer.scene, root && root.parent ? root : null, force)) viewer.requestRender();
  }
  viewer.onFrame(() => updateShadow(false));

  return {
    plinth,
    shadow,
    sync(light, scene) {
      last = { light, scene };
      apply(light, scene, false);
    },
    prepare,
  };
}
