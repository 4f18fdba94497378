// lil-gui's stylesheet under our Content-Security-Policy: lil-gui would inject its icon font as a
// data: URL, which font-src 'self' blocks (a console error, and boxes for icons). We inject its CSS
// without the @font-face rule and register the same font from its bytes with the FontFace API.
// The package's exports map hides its CSS; the file itself is read by path.
import css from '../../../node_modules/lil-gui/dist/lil-gui.css?raw';

const FONT_FACE = /@font-face\s*\{[^}]*\}/;
const FONT_BASE64 = /base64,([A-Za-z0-9+/=]+)/;

let injected = false;

export function injectLilGuiStyles(): void {
  if (injected) return;
  injected = true;
  const rule = FONT_FACE.exec(css)?.[0] ?? '';
  const style = document.createElement('style');
  style.dataset.source = 'lil-gui';
  style.textContent = css.replace(FONT_FACE, '');
  document.head.append(style);
  const b64 = FONT_BASE64.exec(rule)?.[1];
  if (!b64 || typeof FontFace === 'undefined') return;
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  const face = new FontFace('lil-gui', bytes.buffer);
  face.load().then(
    (f) => document.fonts.add(f),
    () => undefined, // icons fall back to text glyphs; the panel still works
  );
}
