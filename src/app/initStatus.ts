// The status line of an init run on a dropped model: a progress bar with the stage while the Worker
// works, then what it made (and how long it took) or nothing (the alert says what went wrong).
import { STRINGS } from '../ui/strings';

export interface InitStatus {
  start(name: string): void;
  progress(fraction: number, stage?: string): void;
  /** `warnings`: init's plausibility warnings (as the CLI prints them), shown under the summary. */
  done(name: string, ms: number, regions: number, warnings?: readonly string[]): void;
  fail(): void;
}

export function createInitStatus(host: HTMLElement): InitStatus {
  const box = document.createElement('div');
  box.className = 'init-status';
  box.setAttribute('role', 'status');
  box.hidden = true;
  const text = document.createElement('span');
  const bar = document.createElement('progress');
  bar.max = 1;
  box.append(text, bar);
  host.append(box);
  let label = '';
  return {
    start(name) {
      label = STRINGS.initRunning(name);
      box.hidden = false;
      bar.hidden = false;
      bar.value = 0;
      box.dataset.state = 'running';
      delete box.dataset.ms;
      text.textContent = `${label}…`;
    },
    progress(fraction, stage) {
      bar.value = fraction;
      text.textContent = `${label}: ${Math.round(fraction * 100)} %${stage ? ` (${stage})` : ''}`;
    },
    done(name, ms, regions, warnings = []) {
      bar.hidden = true;
      box.dataset.state = 'done';
      box.dataset.ms = String(Math.round(ms));
      text.textContent = [STRINGS.initDone(name, ms / 1000, regions), ...warnings.map((w) => `warning: ${w}`)].join('\n');
      text.style.whiteSpace = 'pre-line';
    },
    fail() {
      box.hidden = true;
      box.dataset.state = 'failed';
    },
  };
}
