// Small DOM helpers for the panels: elements are made with createElement and filled with
// textContent only, never innerHTML, so no lesson text, answer or launch value is ever parsed
// as HTML (the CSP has no unsafe-inline).

export function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls = '', text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

export function button(cls: string, text: string, onClick: () => void): HTMLButtonElement {
  const b = el('button', cls, text);
  b.type = 'button';
  b.addEventListener('click', onClick);
  return b;
}

/** Offers `text` as a file download (no-op where Blob URLs are unavailable). */
export function download(fileName: string, mime: string, text: string): void {
  if (typeof URL === 'undefined' || typeof URL.createObjectURL !== 'function') return;
  const url = URL.createObjectURL(new Blob([text], { type: mime }));
  const a = el('a');
  a.href = url;
  a.download = fileName;
  a.rel = 'noopener';
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 0);
}

export interface Mounted {
  readonly root: HTMLElement;
  /** redraws from the model now */
  update(): void;
  /** removes the panel and all its subscriptions */
  destroy(): void;
}
