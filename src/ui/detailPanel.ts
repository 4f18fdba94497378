// "The measured detail": the hyperspectral patch as it looks today beside how the spectral model
// shows it at the chosen time, so a visitor sees the evidence behind the spectral modes.
import { detailImageSrgb, type SpectralModel } from '../spectral/timeline';
import type { DisplayConditions } from '../spectral';
import { STRINGS } from './strings';

export interface DetailPanel {
  show(model: SpectralModel | null, display: DisplayConditions, sizeMm: readonly [number, number] | null): void;
  update(tYears: number, kelvin: number, label: string): void;
  setVisible(visible: boolean): void;
}

export function createDetailPanel(host: HTMLElement): DetailPanel {
  const figure = document.createElement('figure');
  figure.className = 'group detail';
  figure.hidden = true;
  const caption = document.createElement('figcaption');
  caption.textContent = STRINGS.detailTitle;
  const row = document.createElement('div');
  row.className = 'detail-row';
  const make = (): { wrap: HTMLDivElement; canvas: HTMLCanvasElement; label: HTMLSpanElement } => {
    const wrap = document.createElement('div');
    const canvas = document.createElement('canvas');
    canvas.setAttribute('role', 'img');
    const label = document.createElement('span');
    wrap.append(canvas, label);
    row.append(wrap);
    return { wrap, canvas, label };
  };
  const today = make();
  const at = make();
  const note = document.createElement('p');
  note.className = 'help';
  figure.append(caption, note, row);
  host.append(figure);

  let model: SpectralModel | null = null;
  let display: DisplayConditions | null = null;
  let buffer: Uint8ClampedArray | null = null;
  let lastKey = '';

  const draw = (canvas: HTMLCanvasElement, tYears: number, kelvin: number): void => {
    if (!model || !display || !buffer) return;
    detailImageSrgb(model, tYears, display, { kelvin, locus: 'planckian' }, buffer);
    canvas.getContext('2d')!.putImageData(new ImageData(buffer, model.width, model.height), 0, 0);
  };

  return {
    show(m, d, sizeMm) {
      model = m;
      display = d;
      lastKey = '';
      figure.hidden = !m;
      if (!m) return;
      buffer = new Uint8ClampedArray(m.width * m.height * 4);
      for (const c of [today.canvas, at.canvas]) {
        c.width = m.width;
        c.height = m.height;
      }
      today.label.textContent = STRINGS.timeToday;
      const size = sizeMm ? STRINGS.detailSize(sizeMm[0] / 10, sizeMm[1] / 10) : '';
      today.canvas.setAttribute('aria-label', `${STRINGS.detailTitle}, ${size}, ${STRINGS.timeToday}`);
      note.textContent = size;
    },
    update(tYears, kelvin, label) {
      if (!model) return;
      const key = `${tYears}|${kelvin}`;
      if (key === lastKey) return;
      if (!lastKey || !lastKey.endsWith(`|${kelvin}`)) draw(today.canvas, 0, kelvin);
      draw(at.canvas, tYears, kelvin);
      at.label.textContent = label;
      at.canvas.setAttribute('aria-label', `${STRINGS.detailTitle}, ${label}`);
      lastKey = key;
    },
    setVisible(visible) {
      figure.hidden = !visible || !model;
    },
  };
}
