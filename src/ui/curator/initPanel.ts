// "Made from a model": where init made the open object from a dropped model, the curator can run
// init on the same files again with other options (the CLI's flags): which KHR_materials_variants
// variant, which UV set holds the atlas (or a fresh layout by xatlas), the atlas size and the model's
// unit. The object is made again and opens in place of this one (as a drop: a failure names what is
// wrong and keeps the object open). Hidden for an object that was not made here.
import type GUI from 'lil-gui';
import type { CuratorPort } from './port';

const DEFAULT_VARIANT = '(default materials)';
const AUTO_UV = 'auto (the set that fits)';
const FRESH_UV = 'fresh layout (xatlas)';
const SIZES = [512, 1024, 2048, 4096];

export function mountInitPanel(gui: GUI, host: CuratorPort): () => void {
  const folder = gui.addFolder('Made from a model (init)');
  const note = document.createElement('div');
  note.className = 'curator-readout curator-init';
  note.setAttribute('aria-live', 'polite');
  folder.$children.append(note);
  const state = { variant: DEFAULT_VARIANT, uv: AUTO_UV, atlasSize: 2048, metresPerUnit: 1, rerun: () => void rerun() };
  const controllers: { destroy(): void }[] = [];
  let running = false;

  const rerun = async (): Promise<void> => {
    if (running) return;
    running = true;
    note.textContent = 'running init again…';
    try {
      const uv = state.uv === AUTO_UV || state.uv === FRESH_UV ? undefined : Number(/\d+/.exec(state.uv)![0]);
      await host.rerunInit({
        variant: state.variant === DEFAULT_VARIANT ? undefined : state.variant,
        uv,
        unwrap: state.uv === FRESH_UV || undefined,
        atlasSize: state.atlasSize,
        metresPerUnit: state.metresPerUnit,
      });
    } catch {
      // the page's alert names what went wrong; the object stays
      note.textContent = 'init did not make a new object: see the message above';
    } finally {
      running = false;
    }
  };

  const build = (): void => {
    for (const c of controllers.splice(0)) c.destroy();
    const made = host.madeModel();
    folder.show(!!made);
    if (!made) return;
    const o = made.options;
    state.variant = o.variant ?? DEFAULT_VARIANT;
    state.uv = o.unwrap ? FRESH_UV : o.uv !== undefined ? `UV set ${o.uv}` : AUTO_UV;
    state.atlasSize = o.atlasSize;
    state.metresPerUnit = o.metresPerUnit ?? 1;
    note.textContent = `${made.name}: ${made.variants.length ? `${made.variants.length} variants, ` : ''}UV sets ${made.uvSets.length ? made.uvSets.join(', ') : 'none'}`;
    if (made.variants.length) controllers.push(folder.add(state, 'variant', [DEFAULT_VARIANT, ...made.variants]).name('variant'));
    controllers.push(folder.add(state, 'uv', [AUTO_UV, ...made.uvSets.map((s) => `UV set ${s}`), FRESH_UV]).name('atlas layout'));
    controllers.push(folder.add(state, 'atlasSize', SIZES).name('atlas size (px)'));
    controllers.push(folder.add(state, 'metresPerUnit').min(1e-6).name('metres per unit'));
    controllers.push(folder.add(state, 'rerun').name('Run init again'));
  };
  build();
  return host.onObjectChange(() => build());
}
