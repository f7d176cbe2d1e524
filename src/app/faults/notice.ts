// A small status line for faults and storage: the context was lost, the autosave was
// corrupt and set aside, the storage is full. textContent only (never markup), role="status"
// so screen readers announce it; styled by notice.css (a file: the CSP allows no inline style).

import './notice.css';

export class Notices {
  readonly root = document.createElement('div');
  private readonly items = new Map<string, HTMLElement>();

  constructor(parent: HTMLElement) {
    this.root.className = 'notices';
    this.root.setAttribute('role', 'status');
    this.root.setAttribute('aria-live', 'polite');
    parent.appendChild(this.root);
  }

  /** Shows (or replaces) the notice `id`; null removes it. */
  set(id: string, text: string | null): void {
    let el = this.items.get(id);
    if (text === null) {
      el?.remove();
      this.items.delete(id);
      return;
    }
    if (!el) {
      el = document.createElement('p');
      el.className = 'notice';
      el.dataset.notice = id;
      this.items.set(id, el);
      this.root.appendChild(el);
    }
    el.textContent = text;
  }

  has(id: string): boolean {
    return this.items.has(id);
  }
}
