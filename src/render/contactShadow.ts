// Issue 18: a soft contact shadow on the plinth, as model-viewer and three.js's webgl_shadow_contact
// make it: the object's height above the plinth rendered from below into a small target (darker
// where closer), blurred twice, shown on a transparent plane. Re-rendered only when the object (its
// identity or world matrix) changes: seen from below it does not depend on the camera at all.
import {
  Box3, DoubleSide, Matrix4, Mesh, MeshBasicMaterial, OrthographicCamera, PlaneGeometry, ShaderMaterial, Vector3, WebGLRenderTarget,
  type Object3D, type Scene, type WebGLRenderer,
} from 'three';
import { HorizontalBlurShader } from 'three/addons/shaders/HorizontalBlurShader.js';
import { VerticalBlurShader } from 'three/addons/shaders/VerticalBlurShader.js';

const SIZE = 256;
/** Shadow opacity right under a point touching the plinth. */
const DARKNESS = 0.8;

export interface ContactShadow {
  /** The plane at the plinth's top; add it to the scene. */
  readonly plane: Mesh;
  /** Renders the shadow of `object` if it moved since the last call (or `force`); true if it rendered. */
  update(renderer: WebGLRenderer, scene: Scene, object: Object3D | null, force?: boolean): boolean;
  /** How many times the shadow was rendered (tests: not once per frame). */
  readonly renders: number;
  dispose(): void;
}

export function createContactShadow(plinthTopY: number, plinthRadius: number): ContactShadow {
  const target = new WebGLRenderTarget(SIZE, SIZE);
  const blurTarget = new WebGLRenderTarget(SIZE, SIZE);
  target.texture.generateMipmaps = false;
  blurTarget.texture.generateMipmaps = false;
  const width = 2 * plinthRadius;
  const plane = new Mesh(
    new PlaneGeometry(width, width).rotateX(-Math.PI / 2),
    new MeshBasicMaterial({ map: target.texture, transparent: true, depthWrite: false, color: 0x000000, side: DoubleSide }),
  );
  plane.name = 'contact-shadow';
  plane.position.y = plinthTopY + 5e-4; // above the plinth's top, below anything standing on it
  plane.renderOrder = 1;
  // The camera below sees world x as u and world z as v; the rotated plane's v runs along -z, so mirror it
  // (double-sided, since the mirror turns its face down).
  plane.scale.z = -1;
  // near 1 mm: the plinth's own top face (at the camera) stays out.
  const camera = new OrthographicCamera(-width / 2, width / 2, width / 2, -width / 2, 1e-3, 1);
  camera.position.set(0, plinthTopY, 0);
  camera.up.set(0, 0, 1);
  camera.lookAt(0, plinthTopY + 1, 0);
  // Height above the plinth as opacity: DARKNESS at contact, 0 at the camera's far plane.
  const heightMaterial = new ShaderMaterial({
    uniforms: { base: { value: plinthTopY }, range: { value: 1 }, darkness: { value: DARKNESS } },
    vertexShader: 'varying float vHeight; uniform float base; void main() { vec4 w = modelMatrix * vec4(position, 1.0); vHeight = w.y - base; gl_Position = projectionMatrix * viewMatrix * w; }',
    fragmentShader: 'varying float vHeight; uniform float range; uniform float darkness; void main() { float a = darkness * pow(clamp(1.0 - vHeight / range, 0.0, 1.0), 2.0); gl_FragColor = vec4(vec3(0.0), a); }',
    // The lowest surface (nearest the camera below) wins, so layers of cloth do not darken twice.
    depthTest: true,
    depthWrite: true,
    side: DoubleSide, // open cloth shows its inside from below
  });
  const hBlur = new ShaderMaterial({ ...HorizontalBlurShader, uniforms: { tDiffuse: { value: null }, h: { value: 0 } }, depthTest: false });
  const vBlur = new ShaderMaterial({ ...VerticalBlurShader, uniforms: { tDiffuse: { value: null }, v: { value: 0 } }, depthTest: false });
  const quad = new Mesh(new PlaneGeometry(2, 2));
  const quadCamera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  let lastObject: Object3D | null = null;
  const lastMatrix = new Matrix4();
  const box = new Box3();
  const size = new Vector3();
  let renders = 0;

  const blurPass = (renderer: WebGLRenderer, from: WebGLRenderTarget, to: WebGLRenderTarget, material: ShaderMaterial): void => {
    material.uniforms.tDiffuse.value = from.texture;
    quad.material = material;
    renderer.setRenderTarget(to);
    renderer.render(quad, quadCamera);
  };

  return {
    plane,
    get renders() { return renders; },
    update(renderer, scene, object, force = false) {
      if (!object) { plane.visible = false; lastObject = null; return false; }
      object.updateMatrixWorld();
      if (!force && object === lastObject && lastMatrix.equals(object.matrixWorld)) return false;
      lastObject = object;
      lastMatrix.copy(object.matrixWorld);
      box.setFromObject(object).getSize(size);
      // Shadow fades out over half the object's height (at least 5 cm): a contact shadow, not a cast one.
      const range = Math.max(0.05, 0.5 * (box.max.y - plinthTopY));
      heightMaterial.uniforms.range.value = range;
      camera.far = range;
      camera.updateProjectionMatrix();
      const prevTarget = renderer.getRenderTarget();
      const prevOverride = scene.overrideMaterial, prevBackground = scene.background;
      const prevClear = renderer.getClearAlpha();
      plane.visible = false;
      scene.overrideMaterial = heightMaterial;
      scene.background = null;
      renderer.setClearAlpha(0);
      renderer.setRenderTarget(target);
      renderer.clear();
      renderer.render(scene, camera);
      scene.overrideMaterial = prevOverride;
      scene.background = prevBackground;
      // Two separable Gaussian passes, then once more at half the radius to round the kernel.
      for (const scale of [1.5, 0.75]) {
        hBlur.uniforms.h.value = scale / SIZE;
        vBlur.uniforms.v.value = scale / SIZE;
        blurPass(renderer, target, blurTarget, hBlur);
        blurPass(renderer, blurTarget, target, vBlur);
      }
      renderer.setRenderTarget(prevTarget);
      renderer.setClearAlpha(prevClear);
      plane.visible = true;
      renders++;
      return true;
    },
    dispose() {
      target.dispose(); blurTarget.dispose(); heightMaterial.dispose(); hBlur.dispose(); vBlur.dispose();
      plane.geometry.dispose(); (plane.material as MeshBasicMaterial).dispose(); quad.geometry.dispose();
    },
  };
}
