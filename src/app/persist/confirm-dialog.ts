// "Reset asks first": a confirmation in the page's DOM (not window.confirm, which
// blocks the frame loop and cannot be styled, tested or shown beside VR). textContent only.
// ask() resolves true for the confirm button, false for cancel, Escape or a click outside. The
// dialog is built once and shown or hidden, so asking allocates no nodes or listeners (the soak
// counts them).

export class ConfirmDialog {
  private readonly backdrop = document.createElement('div');
  private readonly text = document.createElement('p');
  private readonly no = document.createElement('button');
  private readonly yes = document.createElement('button');
  private pending: ((v: boolean) => void) | null = null;

  constructor(parent: HTMLElement) {
    const b = this.backdrop;
    b.className = 'confirm-backdrop hidden';
    const box = document.createElement('div');
    box.className = 'confirm-box';
    box.setAttribute('role', 'alertdialog');
    box.setAttribute('aria-modal', 'true');
    this.text.id = 'confirm-text';
    box.setAttribute('aria-describedby', this.text.id);
    const buttons = document.createElement('div');
    buttons.className = 'confirm-buttons';
    this.no.id = 'confirm-cancel';
    this.yes.id = 'confirm-ok';
    buttons.append(this.no, this.yes);
    box.append(this.text, buttons);
    b.appendChild(box);
    parent.appendChild(b);
    this.no.addEventListener('click', () => this.done(false));
    this.yes.addEventListener('click', () => this.done(true));
    b.addEventListener('pointerdown', (e) => {
      if (e.target === b) this.done(false);
    });
    window.addEventListener(
      'keydown',
      (e) => {
        if (!this.pending) return;
        if (e.key === 'Escape') this.done(false);
        e.stopImmediatePropagation(); // the lab's keys (Backspace, Space…) do nothing while asking
      },
      true,
    );
  }

  get open(): boolean {
    return this.pending !== null;
  }

  /** Asks; a second question while one is open is answered no. */
  ask(text: string, ok: string, cancel: string): Promise<boolean> {
    if (this.pending) return Promise.resolve(false);
    this.text.textContent = text;
    this.yes.textContent = ok;
    this.no.textContent = cancel;
    this.backdrop.classList.remove('hidden');
    this.no.focus();
    return new Promise((resolve) => (this.pending = resolve));
  }

  private done(v: boolean): void {
    const p = this.pending;
    if (!p) return;
    this.pending = null;
    this.backdrop.classList.add('hidden');
    p(v);
  }
}
