// Saving and opening files from the curator panel: a download through a temporary object URL, and
// a one-shot hidden file input. Both must start from a user gesture (a button press).

export function downloadBlob(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  // The download has taken its copy once click() returns; keep the URL a moment for slow browsers.
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export function downloadBytes(name: string, bytes: Uint8Array | string, type: string): void {
  downloadBlob(name, new Blob([bytes as BlobPart], { type }));
}

/** Resolves with the chosen file (or null when the dialog is dismissed without one). */
export function chooseFile(accept: string, input?: HTMLInputElement): Promise<File | null> {
  const el = input ?? document.createElement('input');
  el.type = 'file';
  el.accept = accept;
  return new Promise((resolve) => {
    el.onchange = () => {
      const file = el.files?.[0] ?? null;
      el.value = '';
      resolve(file);
    };
    el.oncancel = () => resolve(null);
    el.click();
  });
}

/** A file name part from free text: letters, digits, dot, minus. */
export function fileSafe(text: string): string {
  return text.replace(/[^A-Za-z0-9.-]+/g, '_').replace(/^_+|_+$/g, '') || 'x';
}
