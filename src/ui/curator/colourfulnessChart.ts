// Colourfulness of the object against the timeline for each time-dependent mode (the paper's
// Figure 12): the view is rendered at N steps through the automation API, measured, and the state
// restored; the chart is drawn on a canvas and exported as CSV and PNG.
import type GUI from 'lil-gui';
import type { CuratorPort } from './port';
import type { ModeName } from '../../render/modes';
import { displayOf } from '../../dataset';
import { yearsFromDose } from '../../spectral';
import { chartCsv, timeSteps, type ChartSeries } from './chartCsv';
import { createProgressRow } from './progressRow';
import { downloadBlob, downloadBytes, fileSafe } from './download';

const SERIES_COLOURS = ['#e8a33d', '#5bc0eb', '#c3e88d', '#f07178'];

export interface ChartHooks {
  beforeRun(): void;
  afterRun(): void;
}

function drawChart(canvas: HTMLCanvasElement, times: number[], series: ChartSeries[]): void {
  const ctx = canvas.getContext('2d')!;
  const w = canvas.width;
  const h = canvas.height;
  const m = { l: 36, r: 8, t: 10, b: 28 };
  ctx.fillStyle = '#1b1d22';
  ctx.fillRect(0, 0, w, h);
  const vals = series.flatMap((s) => s.values.filter(Number.isFinite));
  if (!vals.length || times.length < 2) return;
  let lo = Math.min(...vals);
  let hi = Math.max(...vals);
  if (hi - lo < 1) {
    lo -= 0.5;
    hi += 0.5;
  }
  const x = (t: number): number => m.l + ((t - times[0]) / (times[times.length - 1] - times[0])) * (w - m.l - m.r);
  const y = (v: number): number => h - m.b - ((v - lo) / (hi - lo)) * (h - m.t - m.b);
  ctx.strokeStyle = '#666';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(m.l, m.t);
  ctx.lineTo(m.l, h - m.b);
  ctx.lineTo(w - m.r, h - m.b);
  ctx.stroke();
  ctx.fillStyle = '#bbb';
  ctx.font = '10px system-ui, sans-serif';
  ctx.textAlign = 'right';
  ctx.fillText(hi.toFixed(0), m.l - 4, m.t + 8);
  ctx.fillText(lo.toFixed(0), m.l - 4, h - m.b);
  ctx.textAlign = 'center';
  ctx.fillText(`${times[0].toFixed(0)} y`, m.l, h - m.b + 12);
  ctx.fillText(`${times[times.length - 1].toFixed(0)} y`, w - m.r - 10, h - m.b + 12);
  if (times[0] < 0 && times[times.length - 1] > 0) {
    ctx.strokeStyle = '#444';
    ctx.beginPath();
    ctx.moveTo(x(0), m.t);
    ctx.lineTo(x(0), h - m.b);
    ctx.stroke();
    ctx.fillText('today', x(0), h - m.b + 12);
  }
  ctx.fillText('colourfulness (object) over years', w / 2, h - 4);
  series.forEach((s, k) => {
    ctx.strokeStyle = SERIES_COLOURS[k % SERIES_COLOURS.length];
    ctx.lineWidth = 2;
    ctx.beginPath();
    let pen = false;
    s.values.forEach((v, i) => {
      if (!Number.isFinite(v)) {
        pen = false;
        return;
      }
      if (pen) ctx.lineTo(x(times[i]), y(v));
      else ctx.moveTo(x(times[i]), y(v));
      pen = true;
    });
    ctx.stroke();
    ctx.fillStyle = ctx.strokeStyle;
    ctx.textAlign = 'left';
    ctx.fillText(s.mode, m.l + 6 + k * 64, m.t + 8);
  });
}

/** Mounts the chart folder; the returned function unsubscribes it and stops a run in progress. */
export function mountChart(gui: GUI, host: CuratorPort, hooks: ChartHooks): () => void {
  const folder = gui.addFolder('Colourfulness over time (Fig. 12)');
  const settings = { steps: 9, fromYears: -100, toYears: 50 };
  const progress = createProgressRow();
  const canvas = document.createElement('canvas');
  canvas.className = 'curator-chart';
  canvas.width = 300;
  canvas.height = 160;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'Chart of the object\u2019s colourfulness over the timeline (run it first)');
  let last: { times: number[]; series: ChartSeries[] } | null = null;
  let cancelled = false;
  let running = false;
  const offObject = host.onObjectChange((scene) => {
    const sp = host.spectral();
    const past = sp ? yearsFromDose(displayOf(scene.manifest), sp.todayDoseLuxHours) : 100;
    settings.fromYears = -Math.round(past);
    settings.toYears = Math.max(10, Math.round(past / 2));
    folder.controllersRecursive().forEach((c) => c.updateDisplay());
  });
  const run = async (): Promise<void> => {
    const scene = host.current();
    if (!scene || running) return;
    running = true;
    cancelled = false;
    const modes: ModeName[] = [];
    if (scene.mockups.length) modes.push('mockup');
    if (host.spectral()) modes.push('spectral');
    const times = timeSteps(settings.fromYears, settings.toYears, Math.max(2, Math.round(settings.steps)));
    const saved = { ...host.appearance(), light: { ...host.appearance().light } };
    const series: ChartSeries[] = modes.map((mode) => ({ mode, values: new Array<number>(times.length).fill(Number.NaN) }));
    hooks.beforeRun();
    progress.start('Rendering the timeline', () => (cancelled = true));
    try {
      // The first step can take long (its mode's shaders and textures on first use): yield first, so
      // the click that started the run returns and the progress row shows before it.
      await new Promise((resolve) => setTimeout(resolve, 0));
      const total = modes.length * times.length;
      for (let k = 0; k < modes.length && !cancelled; k++) {
        host.setMode(modes[k]);
        for (let i = 0; i < times.length && !cancelled; i++) {
          host.setTime(times[i]);
          series[k].values[i] = (await host.colourfulness()).object;
          progress.update((k * times.length + i + 1) / total, `${modes[k]} ${times[i].toFixed(0)} y`);
          // Each step renders synchronously: yield a task so the progress shows and input (Cancel) is heard.
          await new Promise((resolve) => setTimeout(resolve, 0));
        }
      }
    } finally {
      host.setMode(saved.mode, { photoId: saved.photoId ?? undefined, mockupId: saved.mockupId ?? undefined });
      host.setTime(saved.timeYears);
      host.setAppearance(saved);
      hooks.afterRun();
      running = false;
    }
    last = { times, series };
    drawChart(canvas, times, series);
    progress.finish(cancelled ? 'Cancelled (partial chart).' : modes.length ? `${modes.join(' and ')} at ${times.length} steps.` : 'This object has no time-dependent mode.');
  };
  folder.add(settings, 'steps', 2, 40, 1).name('steps');
  folder.add(settings, 'fromYears', -500, 0, 1).name('from (years)');
  folder.add(settings, 'toYears', 0, 500, 1).name('to (years)');
  folder.add({ run: () => void run() }, 'run').name('render the chart');
  folder.add({
    csv: () => {
      if (!last) return;
      downloadBytes(`${fileSafe(host.current()?.id ?? 'object')}-colourfulness.csv`, chartCsv(last.times, last.series), 'text/csv');
    },
  }, 'csv').name('export CSV');
  folder.add({
    png: () => canvas.toBlob((b) => b && downloadBlob(`${fileSafe(host.current()?.id ?? 'object')}-colourfulness.png`, b), 'image/png'),
  }, 'png').name('export PNG');
  folder.$children.append(progress.element, canvas);
  folder.close();
  return () => {
    cancelled = true;
    offObject();
  };
}
