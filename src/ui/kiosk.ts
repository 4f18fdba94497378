// Kiosk mode (?kiosk=1): touch-first, no selection, context menu or page zoom; the cursor hides
// after inactivity; after N s idle an attract loop turns the object and sweeps the timeline, and
// after M s idle the app resets to its start state. Timers come from the URL (kioskAttract,
// kioskReset, in seconds) or the defaults.
export interface KioskOptions {
  attractAfterS: number;
  resetAfterS: number;
  cursorHideAfterS: number;
  reducedMotion: boolean;
}

export interface KioskHooks {
  /** Called every animation frame while attracting, with seconds since the loop began. */
  attractStep(elapsedS: number, dtS: number): void;
  attractStart(): void;
  attractStop(): void;
  reset(): void;
}

export interface KioskController {
  readonly attracting: boolean;
  readonly resets: number;
  dispose(): void;
}

export function kioskOptionsFromUrl(params: URLSearchParams): KioskOptions {
  const num = (key: string, fallback: number): number => {
    const v = Number(params.get(key));
    return params.has(key) && Number.isFinite(v) && v > 0 ? v : fallback;
  };
  return {
    attractAfterS: num('kioskAttract', 60),
    resetAfterS: num('kioskReset', 180),
    cursorHideAfterS: num('kioskCursor', 3),
    reducedMotion: typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches,
  };
}

export function startKiosk(options: KioskOptions, hooks: KioskHooks): KioskController {
  const root = document.documentElement;
  root.classList.add('kiosk');
  const viewportMeta = document.querySelector('meta[name="viewport"]');
  viewportMeta?.setAttribute('content', 'width=device-width, initial-scale=1, maximum-scale=1, user-scalable=no');

  let lastInput = performance.now();
  let attracting = false;
  let resetDone = false;
  let resets = 0;
  let raf = 0;
  let attractBegan = 0;
  let lastFrame = 0;

  const prevent = (e: Event): void => e.preventDefault();
  // Full screen needs a user gesture: the first touch asks for it (a kiosk browser may already be).
  const goFullscreen = (): void => {
    if (!document.fullscreenElement) void root.requestFullscreen?.().catch(() => undefined);
  };
  window.addEventListener('pointerdown', goFullscreen, { once: true });
  const onInput = (): void => {
    lastInput = performance.now();
    resetDone = false;
    root.classList.remove('idle-cursor');
    if (attracting) stopAttract();
  };

  function loop(now: number): void {
    if (!attracting) return;
    const dt = lastFrame ? (now - lastFrame) / 1000 : 0;
    lastFrame = now;
    hooks.attractStep((now - attractBegan) / 1000, dt);
    raf = requestAnimationFrame(loop);
  }
  function startAttract(): void {
    attracting = true;
    attractBegan = performance.now();
    lastFrame = 0;
    hooks.attractStart();
    raf = requestAnimationFrame(loop);
  }
  function stopAttract(): void {
    attracting = false;
    cancelAnimationFrame(raf);
    hooks.attractStop();
  }

  const tick = window.setInterval(() => {
    const idleS = (performance.now() - lastInput) / 1000;
    if (idleS > options.cursorHideAfterS) root.classList.add('idle-cursor');
    if (!resetDone && idleS > options.resetAfterS) {
      resetDone = true;
      resets++;
      if (attracting) stopAttract();
      hooks.reset();
      // The attract loop resumes after the reset (the kiosk is still unattended).
      startAttract();
      return;
    }
    if (!attracting && idleS > options.attractAfterS) startAttract();
  }, 250);

  const inputs = ['pointerdown', 'pointermove', 'keydown', 'wheel', 'touchstart'] as const;
  for (const t of inputs) window.addEventListener(t, onInput, { passive: true, capture: true });
  window.addEventListener('contextmenu', prevent);
  document.addEventListener('gesturestart', prevent);
  // Ctrl+wheel and pinch on the page (not the canvas) would zoom the page itself.
  const noPageZoom = (e: WheelEvent): void => {
    if (e.ctrlKey) e.preventDefault();
  };
  window.addEventListener('wheel', noPageZoom, { passive: false });
  document.addEventListener('selectstart', prevent);

  return {
    get attracting() {
      return attracting;
    },
    get resets() {
      return resets;
    },
    dispose() {
      window.clearInterval(tick);
      if (attracting) stopAttract();
      for (const t of inputs) window.removeEventListener(t, onInput, { capture: true });
      window.removeEventListener('pointerdown', goFullscreen);
      window.removeEventListener('contextmenu', prevent);
      document.removeEventListener('gesturestart', prevent);
      window.removeEventListener('wheel', noPageZoom);
      document.removeEventListener('selectstart', prevent);
      root.classList.remove('kiosk', 'idle-cursor');
    },
  };
}
