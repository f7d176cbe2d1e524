// "Reset asks first" (issue 6): a confirmation in the page's DOM (not window.confirm, which
// blocks the frame loop and cannot be styled, tested or shown in VR's fallback). textContent
// only. Resolves true for the confirm button, false for cancel, Escape or a click outside.

export function confirmDialog(parent: HTMLElement, text: string, ok: string, cancel: string): Promise<boolean> {
  const existing = parent.querySelector('.confirm-backdrop');
  if (existing) return Promise.resolve(false); // one question at a time
  const backdrop = document.createElement('div');
  backdrop.className = 'confirm-backdrop';
  const box = document.createElement('div');
  box.className = 'confirm-box';
  box.setAttribute('role', 'alertdialog');
  box.setAttribute('aria-modal', 'true');
  const p = document.createElement('p');
  p.id = 'confirm-text';
  p.textContent = text;
  box.setAttribute('aria-describedby', p.id);
  const buttons = document.createElement('div');
  buttons.className = 'confirm-buttons';
  const no = document.createElement('button');
  no.id = 'confirm-cancel';
  no.textContent = cancel;
  const yes = document.createElement('button');
  yes.id = 'confirm-ok';
  yes.textContent = ok;
  buttons.append(no, yes);
  box.append(p, buttons);
  backdrop.appendChild(box);
  parent.appendChild(backdrop);
  no.focus();
  return new Promise((resolve) => {
    const done = (v: boolean) => {
      window.removeEventListener('keydown', onKey, true);
      backdrop.remove();
      resolve(v);
    };
    const onKey = (e: KeyboardEvent) => {
      if (e.key === 'Escape') done(false);
      e.stopImmediatePropagation(); // the lab's keys (Backspace, Space…) do nothing while asking
    };
    window.addEventListener('keydown', onKey, true);
    no.addEventListener('click', () => done(false));
    yes.addEventListener('click', () => done(true));
    backdrop.addEventListener('pointerdown', (e) => {
      if (e.target === backdrop) done(false);
    });
  });
}
