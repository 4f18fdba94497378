// The stage around the object: a plinth with a contact shadow, the three.js lights that light the
// plinth, and the gallery environment (issue 18) that FugitiveMaterial takes its ambient light from,
// all following the key light setting (the object itself is lit by FugitiveMaterial's own lights).
import { AmbientLight, CylinderGeometry, Mesh, MeshStandardMaterial, SpotLight } from 'three';
import { lightLinearSrgb } from '../colour';
import { createContactShadow, type ContactShadow } from '../render/contactShadow';
import { loadGalleryEnvironment, setEnvironment, type GalleryEnvironment } from '../render/galleryEnvironment';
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
   * Starts reading the gallery environment (its shipped mip chain; the room prefiltered in the page
   * if that fails) if it is not read yet: called at boot and once an object's manifest is read.
   * Resolves once it is ready where `light` uses it (at once where it does not); never rejects. An
   * object's first frame waits for it, so that it is drawn as it will stay.
   */
  prepare(light: LightSetting): Promise<void>;
  /**
   * After a lost context, before anything is drawn (the viewer's onContextRestore): a file's
   * environment reads its texels again into the same texture. Never rejects (on failure the room is
   * read or prefiltered anew by the restore's sync).
   */
  restore(): Promise<void>;
  /** Where the environment came from: 'file', 'prefiltered' (the file could not be read), or null while none is ready. */
  readonly environmentSource: GalleryEnvironment['source'] | null;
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
  // The room's mip chain is read once (a 0.3 MB file; prefiltering it here, the fallback, is most of a
  // page open's GPU time on SwiftShader). After a lost context a texture from the file reads its texels
  // again (restore); a prefiltered render target is gone with the context and is made again.
  let environment: GalleryEnvironment | null = null;
  let loading: Promise<void> | null = null;
  let last: { light: LightSetting; scene?: ObjectScene } | null = null;
  // Rebuilt once the viewer can draw again (viewer.contextLost false), before its first frame. A
  // 'webglcontextrestored' listener ran too early: apply() saw contextLost, left the environment
  // unbuilt and switched it off in the materials, while lightsFor still left out the ambient term
  // it replaces (the object came back lit by the spot alone).
  viewer.afterContextRestore(() => {
    if (environment?.source === 'prefiltered') {
      environment = null; // its render target belonged to the lost context (nothing to free on the new one)
      loading = null;
    }
    if (last) apply(last.light, last.scene, true);
  });

  function load(): Promise<void> {
    if (!loading) {
      const mine = (loading = loadGalleryEnvironment(viewer.renderer).then((env) => {
        if (loading !== mine || (env.source === 'prefiltered' && viewer.contextLost)) {
          env.dispose(); // superseded by a lost context, or prefiltered into one
          if (loading === mine) loading = null;
          return;
        }
        environment = env;
        // Materials synced while it loaded were written without it.
        if (last && environmentOf(last.light) > 0) apply(last.light, last.scene, false);
      }).catch((e: unknown) => {
        // The fallback prefiltering failed too (a context lost meanwhile): lit without the room, tried again on the next prepare.
        console.warn('gallery environment:', (e as Error)?.message ?? e);
        if (loading === mine) loading = null;
      }));
    }
    return loading;
  }

  function prepare(light: LightSetting): Promise<void> {
    if (environment) return Promise.resolve();
    const ready = load(); // a file is cheap to read: started whatever this light asks for
    return environmentOf(light) > 0 && !viewer.contextLost ? ready : Promise.resolve();
  }

  function apply(light: LightSetting, scene: ObjectScene | undefined, forceShadow: boolean): void {
    // The same spectrum at the same luminance as the object's key light.
    const [r, g, b] = lightLinearSrgb(lightSourceOf(light));
    spot.color.setRGB(r, g, b);
    spot.intensity = 13 * light.intensity;
    const intensity = environmentOf(light);
    void prepare(light);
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
    async restore() {
      const env = environment;
      if (env?.source !== 'file') return;
      try {
        await env.restore();
      } catch (e) {
        console.warn('gallery environment: could not be read again after a lost context:', (e as Error)?.message ?? e);
        if (environment === env) {
          environment = null;
          loading = null;
        }
      }
    },
    get environmentSource() {
      return environment?.source ?? null;
    },
  };
}
