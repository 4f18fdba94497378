// The three.js viewer: one WebGL2 renderer, scene, perspective camera and orbit controls, rendering
// on demand (kiosks run for days: an idle page draws nothing). Resize follows the canvas's CSS box.
import {
  Box3,
  Color,
  PerspectiveCamera,
  Scene,
  Sphere,
  Vector3,
  WebGLRenderer,
  type Object3D,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { QualityController, type QualitySetting } from './adaptiveQuality';

/** A frame requested less than this after the previous one ended is part of a movement. */
const MOTION_IDLE_MS = 50;
/** After the last moving frame, the view is drawn again at full resolution once it has been still this long. */
const SETTLE_MS = 200;

export interface ViewerOptions {
  /** devicePixelRatio is capped here: a 3x phone would otherwise shade 9x the pixels. */
  maxPixelRatio?: number;
  background?: string;
  /** Resolution while moving: adaptive (default), full, or a fixed scale. */
  quality?: QualitySetting;
  /** The frame period adaptive quality aims at, ms (default 1000/30; a kiosk asks for 1000/60). */
  frameBudgetMs?: number;
}

export interface CameraPose {
  position: [number, number, number];
  target: [number, number, number];
  fovDeg?: number;
}

/** A before/after wipe: the left of `fraction` shows the scene as is, the right after `enter()`. */
export interface SplitView {
  fraction: number;
  enter(): void;
  leave(): void;
}

export class Viewer {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(35, 1, 0.01, 100);
  readonly controls: OrbitControls;
  /** Milliseconds the last frame's render() call took on the CPU side (SwiftShader: CPU time). */
  lastFrameMs = 0;
  frameCount = 0;
  /** WebGL context losses seen, and restores completed (programs rebuilt, every texture uploaded again). */
  contextLosses = 0;
  contextRestores = 0;
  contextLost = false;
  /**
   * Called when a lost context comes back, before anything is drawn: puts back the pixels of textures
   * that dropped their CPU copy after upload (three.js re-uploads the rest itself). Drawing resumes
   * when it resolves (or fails).
   */
  onContextRestore: (() => Promise<void>) | null = null;
  private readonly restoredListeners = new Set<() => void>();
  /** Adaptive resolution: the scale moving frames are drawn at, from their measured period. */
  readonly quality: QualityController;
  private readonly maxPixelRatio: number;
  private renderScale = 1;
  private lastFrameStart = Number.NEGATIVE_INFINITY;
  private lastFrameEnd = Number.NEGATIVE_INFINITY;
  private requestedAt = Number.NEGATIVE_INFINITY;
  private settleTimer = 0;
  private stillRequested = false;
  private readonly resizeObserver: ResizeObserver;
  private frameRequested = false;
  private readonly frameListeners = new Set<() => void>();
  private disposed = false;
  private split: SplitView | null = null;
  private readonly background: Color;

  constructor(readonly canvas: HTMLCanvasElement, options: ViewerOptions = {}) {
    this.maxPixelRatio = options.maxPixelRatio ?? 2;
    this.quality = new QualityController(options.quality ?? 'auto', options.frameBudgetMs ?? 1000 / 30);
    this.renderer = new WebGLRenderer({ canvas, antialias: true, alpha: false, powerPreference: 'high-performance' });
    this.background = new Color(options.background ?? '#202329');
    this.renderer.setClearColor(this.background, 1);
    // Asked now, while the GPU process is idle: three.js asks it (a synchronous query, cached) at the
    // first texture upload, which on a software rasteriser waited 0.5 s behind whatever the GPU was
    // drawing then (issue 16: the gallery environment's prefiltering, now only the fallback to its file).
    this.renderer.capabilities.getMaxAnisotropy();
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());
    // A lost context (GPU reset, driver update, too many tabs) comes back: three.js re-creates its
    // programs and re-uploads every texture whose image it still holds; onContextRestore puts back
    // the pixels the object's textures dropped after upload, then we draw again.
    canvas.addEventListener('webglcontextlost', this.onContextLost, false);
    canvas.addEventListener('webglcontextrestored', this.onContextRestored, false);
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(canvas);
    window.addEventListener('resize', this.onWindowResize);
    this.resize();
  }

  private readonly onWindowResize = (): void => this.resize();
  private readonly onContextLost = (e: Event): void => {
    e.preventDefault(); // without this the browser never restores the context
    this.contextLost = true;
    this.contextLosses++;
  };
  private readonly onContextRestored = (): void => {
    const restore = this.onContextRestore ? this.onContextRestore() : Promise.resolve();
    void restore
      .catch((e: unknown) => console.error('fadeatlas: restoring the textures after a lost WebGL context failed:', e))
      .then(() => {
        if (this.disposed) return;
        this.contextLost = false;
        this.contextRestores++;
        // What lived only on the GPU (render targets) is rebuilt now that the context can draw
        // again, before the first frame: not in a 'webglcontextrestored' listener, which runs while
        // contextLost is still true and the textures' pixels are not back yet.
        for (const fn of this.restoredListeners) {
          try { fn(); } catch (e) { console.error('fadeatlas: rebuilding after a lost WebGL context failed:', e); }
        }
        // three.js rebuilds its GL state on restore, but its clear colour starts again from black.
        this.renderer.setClearColor(this.background, 1);
        this.resize();
        this.requestRender();
      });
  };

  resize(): void {
    const width = Math.max(1, this.canvas.clientWidth);
    const height = Math.max(1, this.canvas.clientHeight);
    this.renderer.setPixelRatio(this.basePixelRatio() * this.renderScale);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /** The device pixel ratio, capped: what a still frame is drawn at. */
  basePixelRatio(): number {
    return Math.min(window.devicePixelRatio || 1, this.maxPixelRatio);
  }

  private applyScale(scale: number): void {
    if (scale === this.renderScale) return;
    this.renderScale = scale;
    this.renderer.setPixelRatio(this.basePixelRatio() * scale); // three resizes the drawing buffer
  }

  get pixelRatio(): number {
    return this.renderer.getPixelRatio();
  }

  /** Schedules one frame; several requests before it runs coalesce into one. */
  requestRender(): void {
    if (this.frameRequested || this.disposed) return;
    this.frameRequested = true;
    // When the request comes, not when the frame starts: the browser may hold the next animation
    // frame back until the GPU has finished the last one, and that wait is part of the movement.
    this.requestedAt = performance.now();
    requestAnimationFrame(() => {
      this.frameRequested = false;
      const still = this.stillRequested;
      this.stillRequested = false;
      this.renderNow({ moving: !still });
    });
  }

  /**
   * Renders immediately (tests and pixel read-back call this in the same task as readPixels). A
   * frame is drawn at full resolution unless `moving` is set and it follows the previous frame
   * closely (the view is moving): then at the adaptive scale, and the view is drawn once more at
   * full resolution when it has been still for a moment.
   */
  renderNow(options: { moving?: boolean } = {}): void {
    if (this.disposed) return;
    if (this.contextLost) {
      for (const fn of this.frameListeners) fn(); // nothing can draw; waiters must not hang
      return;
    }
    const t0 = performance.now();
    const moving = options.moving === true && this.requestedAt - this.lastFrameEnd < MOTION_IDLE_MS;
    const period = t0 - this.lastFrameStart;
    if (moving) this.quality.observe(period);
    this.applyScale(moving ? this.quality.scale : 1);
    this.lastFrameStart = t0;
    const split = this.split;
    if (split) {
      const w = this.canvas.clientWidth;
      const h = this.canvas.clientHeight;
      const x = Math.round(Math.min(1, Math.max(0, split.fraction)) * w);
      this.renderer.setScissorTest(true);
      this.renderer.setScissor(0, 0, x, h);
      this.renderer.render(this.scene, this.camera);
      split.enter();
      this.renderer.setScissor(x, 0, w - x, h);
      this.renderer.render(this.scene, this.camera);
      split.leave();
      this.renderer.setScissorTest(false);
    } else {
      this.renderer.render(this.scene, this.camera);
    }
    this.lastFrameEnd = performance.now();
    this.lastFrameMs = this.lastFrameEnd - t0;
    this.frameCount++;
    window.clearTimeout(this.settleTimer);
    if (this.renderScale !== 1) {
      this.settleTimer = window.setTimeout(() => {
        this.stillRequested = true;
        this.requestRender();
      }, SETTLE_MS);
    }
    for (const fn of this.frameListeners) fn();
  }

  setSplit(split: SplitView | null): void {
    this.split = split;
    this.requestRender();
  }

  get splitView(): SplitView | null {
    return this.split;
  }

  /** How many onFrame listeners are registered (teardown tests count them). */
  get frameListenerCount(): number {
    return this.frameListeners.size;
  }

  /**
   * Called after a lost context has come back and onContextRestore resolved, before anything is
   * drawn: rebuild here what has no CPU copy three.js could re-upload (render targets: a PMREM, a
   * shadow). Returns the function that removes the listener.
   */
  afterContextRestore(fn: () => void): () => void {
    this.restoredListeners.add(fn);
    return () => this.restoredListeners.delete(fn);
  }

  onFrame(fn: () => void): () => void {
    this.frameListeners.add(fn);
    return () => this.frameListeners.delete(fn);
  }

  /** Schedules a frame drawn at full resolution whatever the motion. */
  requestStillFrame(): void {
    this.stillRequested = true;
    this.requestRender();
  }

  /** Resolves after the next frame has been drawn; `still` draws it at full resolution whatever the motion. */
  nextFrame(options: { still?: boolean } = {}): Promise<void> {
    return new Promise((ok) => {
      const off = this.onFrame(() => {
        off();
        ok();
      });
      if (options.still) this.stillRequested = true;
      this.requestRender();
    });
  }

  /** Places the camera so the object's bounding sphere fills the view, looking from the front. */
  frameObject(object: Object3D, pose?: CameraPose): void {
    const box = new Box3().setFromObject(object);
    const sphere = box.getBoundingSphere(new Sphere());
    const radius = Math.max(sphere.radius, 1e-3);
    if (pose) {
      this.camera.position.set(...pose.position);
      this.controls.target.set(...pose.target);
      if (pose.fovDeg) this.camera.fov = pose.fovDeg;
    } else {
      const distance = radius / Math.sin((this.camera.fov * Math.PI) / 360);
      this.controls.target.copy(sphere.center);
      this.camera.position.copy(sphere.center).add(new Vector3(0, radius * 0.15, distance * 1.05));
    }
    this.camera.near = Math.max(radius / 100, 1e-3);
    this.camera.far = radius * 100;
    this.controls.minDistance = radius * 0.4;
    this.controls.maxDistance = radius * 6;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  dispose(): void {
    this.disposed = true;
    window.clearTimeout(this.settleTimer);
    this.resizeObserver.disconnect();
    window.removeEventListener('resize', this.onWindowResize);
    this.canvas.removeEventListener('webglcontextlost', this.onContextLost);
    this.canvas.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.controls.dispose();
    this.renderer.dispose();
  }
}
