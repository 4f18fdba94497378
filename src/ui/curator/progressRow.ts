// A progress bar with a stage label and a Cancel button, for the panel's long jobs (segmentation,
// unmixing, the chart). Hidden while idle.

export interface ProgressRow {
  element: HTMLElement;
  start(label: string, cancel: (() => void) | null): void;
  update(fraction: number, stage?: string): void;
  finish(message: string): void;
}

export function createProgressRow(): ProgressRow {
  const element = document.createElement('div');
  element.className = 'curator-progress';
  const text = document.createElement('span');
  text.className = 'curator-progress-text';
  text.setAttribute('aria-live', 'polite');
  const bar = document.createElement('progress');
  bar.max = 1;
  bar.value = 0;
  const cancelButton = document.createElement('button');
  cancelButton.type = 'button';
  cancelButton.textContent = 'Cancel';
  cancelButton.className = 'curator-cancel';
  let label = '';
  let onCancel: (() => void) | null = null;
  cancelButton.addEventListener('click', () => onCancel?.());
  element.append(text, bar, cancelButton);
  bar.hidden = true;
  cancelButton.hidden = true;
  return {
    element,
    start: (l, cancel) => {
      label = l;
      onCancel = cancel;
      bar.hidden = false;
      bar.value = 0;
      cancelButton.hidden = !cancel;
      text.textContent = `${label}…`;
    },
    update: (fraction, stage) => {
      bar.value = fraction;
      text.textContent = `${label}: ${Math.round(fraction * 100)}%${stage ? ` (${stage})` : ''}`;
    },
    finish: (message) => {
      bar.hidden = true;
      cancelButton.hidden = true;
      onCancel = null;
      text.textContent = message;
    },
  };
}
