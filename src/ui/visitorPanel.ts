// The visitor controls: plain-language mode buttons, the timeline in years, light presets and a
// kelvin slider, compare and reset. Pure DOM, text only through textContent, keyboard operable.
import { STRINGS } from './strings';
import { DEFAULT_KEY_LIGHT, type ModeName } from '../render/modes';

export interface ModeChoice {
  mode: ModeName;
  /** For reference mode: which photo. */
  photoId?: string;
  label: string;
  help: string;
}

export interface TimelineConfig {
  /** Years before today the object was made (the left end). */
  pastYears: number;
  futureYears: number;
  madeLabel: string;
  /** Years (relative to today) beyond which the curve is extrapolated; null if nothing is. */
  extrapolatedFromYears: number | null;
  /** Years at which the just-noticeable fade is crossed; null if never within range. */
  noticeableAtYears: number | null;
  displayLux: number;
  /**
   * The predicted CIEDE2000 against today over the timeline with its band (from the spectral
   * model), drawn above the slider; the value label reads it with its +/- at the slider's time.
   */
  curve?: TimelineCurve | null;
  /** How "made" was placed, named beside the timeline (light-protected evidence or the kinetics run back). */
  madeFrom?: string;
}

export interface TimelineCurve {
  years: readonly number[];
  deltaE00: readonly number[];
  lower: readonly number[];
  upper: readonly number[];
  /** Band coverage, e.g. 0.95. */
  level: number;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** Linear interpolation of a sampled curve at x (clamped to its ends). */
function curveAt(xs: readonly number[], ys: readonly number[], x: number): number {
  const n = xs.length;
  if (x <= xs[0]) return ys[0];
  if (x >= xs[n - 1]) return ys[n - 1];
  let i = 1;
  while (xs[i] < x) i++;
  const t = (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return ys[i - 1] + t * (ys[i] - ys[i - 1]);
}

export interface VisitorCallbacks {
  onMode(choice: ModeChoice): void;
  onTime(years: number): void;
  /** A colour temperature (the slider), or a preset's named spectrum with its nominal kelvin. */
  onKelvin(kelvin: number, spd?: string): void;
  onResetView(): void;
  onCompare(active: boolean): void;
  onDiffuseOnly(on: boolean): void;
}

export interface VisitorPanel {
  setModes(choices: ModeChoice[], active: ModeChoice): void;
  setActive(choice: ModeChoice): void;
  configureTimeline(config: TimelineConfig): void;
  setTime(years: number): void;
  /** Shows the light: the slider at `kelvin`, the preset of that spectrum (or kelvin) pressed. */
  setKelvin(kelvin: number, spd?: string): void;
  setCompare(active: boolean): void;
  setDiffuseOnly(on: boolean): void;
  timeLabel(years: number): string;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Partial<HTMLElementTagNameMap[K]> = {}, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  Object.assign(e, props);
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * The light presets: a museum LED as the CIE's 3000 K white LED spectrum (LED-B2, phosphor-type), a
 * halogen lamp and daylight as colour temperatures on their own loci (Planckian, CIE daylight).
 */
const KELVIN_PRESETS: { key: keyof typeof STRINGS.lightPresets; kelvin: number; spd?: string }[] = [
  { key: 'led', kelvin: 2998, spd: 'LED-B2' },
  { key: 'halogen', kelvin: 3500 },
  { key: 'daylight', kelvin: 6600 },
];

export function createVisitorPanel(host: HTMLElement, cb: VisitorCallbacks): VisitorPanel {
  host.replaceChildren();

  // Modes
  const modeGroup = el('div', { className: 'group modes', role: 'group' } as Partial<HTMLDivElement>);
  modeGroup.setAttribute('aria-label', STRINGS.modesLabel);
  const modeButtons = el('div', { className: 'buttons' });
  const modeHelp = el('p', { className: 'help', id: 'mode-help' });
  modeHelp.setAttribute('aria-live', 'polite');
  modeGroup.append(el('h2', {}, STRINGS.modesLabel), modeButtons, modeHelp);
  let choices: ModeChoice[] = [];
  const sameChoice = (a: ModeChoice, b: ModeChoice) => a.mode === b.mode && (a.photoId ?? '') === (b.photoId ?? '');

  const diffuse = el('label', { className: 'check' });
  const diffuseBox = el('input', { type: 'checkbox', id: 'diffuse-only' });
  diffuse.append(diffuseBox, document.createTextNode(' ' + STRINGS.diffuseOnly));
  diffuseBox.addEventListener('change', () => cb.onDiffuseOnly(diffuseBox.checked));
  modeGroup.append(diffuse);

  // Timeline
  const timeGroup = el('div', { className: 'group timeline' });
  const timeId = 'timeline';
  const timeLabel = el('label', { htmlFor: timeId }, STRINGS.timelineLabel);
  const timeTrack = el('div', { className: 'track' });
  const time = el('input', { type: 'range', id: timeId, min: '-30', max: '30', step: '0.1', value: '0' });
  const shade = el('div', { className: 'extrapolated', title: STRINGS.extrapolated });
  const todayMark = el('div', { className: 'mark today' });
  const jndMark = el('div', { className: 'mark jnd', title: STRINGS.justNoticeable });
  // The predicted change (CIEDE2000 against today) and its band, in a strip above the slider.
  const curveSvg = document.createElementNS(SVG_NS, 'svg');
  curveSvg.setAttribute('class', 'curve');
  curveSvg.setAttribute('viewBox', '0 0 100 20');
  curveSvg.setAttribute('preserveAspectRatio', 'none');
  curveSvg.setAttribute('aria-hidden', 'true');
  const bandPath = document.createElementNS(SVG_NS, 'path');
  bandPath.setAttribute('class', 'band');
  const linePath = document.createElementNS(SVG_NS, 'path');
  linePath.setAttribute('class', 'line');
  curveSvg.append(bandPath, linePath);
  curveSvg.style.display = 'none';
  const predictedValue = el('p', { className: 'predicted' });
  predictedValue.hidden = true;
  const madeFrom = el('p', { className: 'made-from' });
  madeFrom.hidden = true;
  timeTrack.append(shade, todayMark, jndMark, time);
  const timeValue = el('output', { className: 'value' });
  timeValue.htmlFor.add(timeId);
  const ends = el('div', { className: 'ends' });
  const madeEnd = el('span');
  const todayEnd = el('span', {}, STRINGS.timeToday);
  const futureEnd = el('span');
  ends.append(madeEnd, todayEnd, futureEnd);
  timeGroup.append(timeLabel, curveSvg, timeTrack, ends, timeValue, predictedValue, madeFrom);
  let timeline: TimelineConfig = { pastYears: 30, futureYears: 30, madeLabel: '', extrapolatedFromYears: null, noticeableAtYears: null, displayLux: 50 };

  const labelFor = (years: number): string => {
    if (Math.abs(years) < 0.05) return STRINGS.timeToday;
    if (years <= -timeline.pastYears + 0.05) return timeline.madeLabel;
    return years < 0 ? STRINGS.timeYearsAgo(-years) : STRINGS.timeYearsAhead(years, timeline.displayLux);
  };
  /** The predicted change at a time with its +/-, and "(extrapolated)" beyond the measured ageing; '' today or without a curve. */
  const predictedFor = (y: number): string => {
    const c = timeline.curve;
    if (!c || c.years.length < 2 || Math.abs(y) < 0.05) return '';
    const mid = curveAt(c.years, c.deltaE00, y);
    const lo = curveAt(c.years, c.lower, y);
    const hi = curveAt(c.years, c.upper, y);
    const extrapolated = timeline.extrapolatedFromYears !== null && y > timeline.extrapolatedFromYears;
    return `${STRINGS.predictedChange(mid, lo, hi, c.level)}${extrapolated ? ` (${STRINGS.extrapolatedShort})` : ''}`;
  };
  // The time stays alone in the output (the compare labels repeat it); the change has its own line.
  const showTime = (): void => {
    const y = Number(time.value);
    const predicted = predictedFor(y);
    timeValue.textContent = labelFor(y);
    predictedValue.textContent = predicted;
    predictedValue.hidden = predicted === '';
    time.setAttribute('aria-valuetext', predicted ? `${labelFor(y)}: ${predicted}` : labelFor(y));
  };
  const drawCurve = (config: TimelineConfig): void => {
    const c = config.curve;
    if (!c || c.years.length < 2) {
      curveSvg.style.display = 'none';
      return;
    }
    curveSvg.style.display = '';
    const span = config.pastYears + config.futureYears;
    let top = 1e-9;
    for (const v of c.upper) if (v > top) top = v;
    const x = (y: number): string => ((100 * (y + config.pastYears)) / span).toFixed(3);
    const yOf = (v: number): string => (20 - (19 * v) / top).toFixed(3);
    const upper = c.years.map((y, i) => `${x(y)},${yOf(c.upper[i])}`);
    const lower = c.years.map((y, i) => `${x(y)},${yOf(c.lower[i])}`).reverse();
    bandPath.setAttribute('d', `M${upper.join('L')}L${lower.join('L')}Z`);
    linePath.setAttribute('d', `M${c.years.map((y, i) => `${x(y)},${yOf(c.deltaE00[i])}`).join('L')}`);
    curveSvg.setAttribute('aria-label', STRINGS.curveLabel(c.level));
  };
  time.addEventListener('input', () => {
    showTime();
    cb.onTime(Number(time.value));
  });

  // Light
  const lightGroup = el('div', { className: 'group light' });
  const presetRow = el('div', { className: 'buttons' });
  const presetButtons = KELVIN_PRESETS.map((p) => {
    const b = el('button', { type: 'button' }, STRINGS.lightPresets[p.key]);
    b.dataset.kelvin = String(p.kelvin);
    if (p.spd) b.dataset.spd = p.spd;
    b.addEventListener('click', () => {
      setKelvin(p.kelvin, p.spd);
      cb.onKelvin(p.kelvin, p.spd);
    });
    presetRow.append(b);
    return b;
  });
  const kelvinId = 'kelvin';
  const kelvin = el('input', { type: 'range', id: kelvinId, min: '1500', max: '10000', step: '50', value: String(DEFAULT_KEY_LIGHT.kelvin) });
  const kelvinValue = el('output', { className: 'value' });
  kelvinValue.htmlFor.add(kelvinId);
  kelvin.addEventListener('input', () => {
    setKelvin(Number(kelvin.value));
    cb.onKelvin(Number(kelvin.value));
  });
  lightGroup.append(el('h2', {}, STRINGS.lightLabel), presetRow, el('label', { htmlFor: kelvinId }, STRINGS.kelvinLabel), kelvin, kelvinValue);

  // View
  const viewGroup = el('div', { className: 'group view' });
  const compare = el('button', { type: 'button', id: 'compare' }, STRINGS.compareOff);
  compare.setAttribute('aria-pressed', 'false');
  compare.addEventListener('click', () => {
    const on = compare.getAttribute('aria-pressed') !== 'true';
    setCompare(on);
    cb.onCompare(on);
  });
  const reset = el('button', { type: 'button', id: 'reset-view' }, STRINGS.resetView);
  reset.addEventListener('click', () => cb.onResetView());
  viewGroup.append(compare, reset);

  host.append(modeGroup, timeGroup, lightGroup, viewGroup);

  function setKelvin(k: number, spd?: string): void {
    kelvin.value = String(k);
    kelvinValue.textContent = spd ? STRINGS.kelvinOfSpectrum(Math.round(k), spd) : STRINGS.kelvinValue(Math.round(k));
    for (const b of presetButtons) b.setAttribute('aria-pressed', String((b.dataset.spd ?? '') === (spd ?? '') && (spd !== undefined || Number(b.dataset.kelvin) === Math.round(k))));
  }
  function setCompare(on: boolean): void {
    compare.setAttribute('aria-pressed', String(on));
    compare.textContent = on ? STRINGS.compareOn : STRINGS.compareOff;
  }
  function setActive(choice: ModeChoice): void {
    for (const b of modeButtons.querySelectorAll('button')) {
      const c = choices[Number(b.dataset.index)];
      b.setAttribute('aria-pressed', String(sameChoice(c, choice)));
    }
    modeHelp.textContent = choice.help;
  }
  setKelvin(DEFAULT_KEY_LIGHT.kelvin);
  showTime();

  return {
    setModes(list, active) {
      choices = list;
      modeButtons.replaceChildren(
        ...list.map((c, i) => {
          const b = el('button', { type: 'button' }, c.label);
          b.dataset.index = String(i);
          b.dataset.mode = c.mode;
          if (c.photoId) b.dataset.photo = c.photoId;
          b.title = c.help;
          b.addEventListener('click', () => {
            setActive(c);
            cb.onMode(c);
          });
          return b;
        }),
      );
      setActive(active);
    },
    setActive,
    configureTimeline(config) {
      timeline = config;
      time.min = String(-config.pastYears);
      time.max = String(config.futureYears);
      const span = config.pastYears + config.futureYears;
      const at = (y: number) => `${(100 * (y + config.pastYears)) / span}%`;
      todayMark.style.left = at(0);
      if (config.extrapolatedFromYears !== null) {
        shade.hidden = false;
        shade.style.left = at(config.extrapolatedFromYears);
        shade.style.right = '0';
      } else shade.hidden = true;
      if (config.noticeableAtYears !== null) {
        jndMark.hidden = false;
        jndMark.style.left = at(config.noticeableAtYears);
      } else jndMark.hidden = true;
      madeEnd.textContent = config.madeLabel;
      drawCurve(config);
      madeFrom.hidden = !config.madeFrom;
      madeFrom.textContent = config.madeFrom ?? '';
      futureEnd.textContent = STRINGS.timeYearsAhead(config.futureYears, config.displayLux);
      showTime();
    },
    setTime(years) {
      time.value = String(years);
      showTime();
    },
    setKelvin,
    setCompare,
    setDiffuseOnly(on) {
      diffuseBox.checked = on;
    },
    timeLabel: labelFor,
  };
}
