// The visible focus ring on the 3-D object (WCAG 2.4.7): a two-tone ring laid over
// the canvas around the object whose bench button has focus (or that the keyboard holds).
// `place` takes the object's bottom and top in client pixels each frame; `hide` removes it.

import { el, type Mounted } from './dom';

export interface FocusRing extends Mounted {
  place(bottom: { x: number; y: number }, top: { x: number; y: number }): void;
  hide(): void;
}

export function mountFocusRing(parent: HTMLElement): FocusRing {
  const root = el('div', 'focus-ring hidden');
  root.setAttribute('aria-hidden', 'true');
  parent.appendChild(root);
  return {
    root,
    place(bottom, top) {
      const h = Math.max(32, Math.hypot(top.x - bottom.x, top.y - bottom.y) + 20);
      const w = Math.max(40, h * 0.75);
      const cx = (top.x + bottom.x) / 2;
      const cy = (top.y + bottom.y) / 2;
      if (!Number.isFinite(cx + cy)) return this.hide();
      root.style.left = `${Math.round(cx - w / 2)}px`;
      root.style.top = `${Math.round(cy - h / 2)}px`;
      root.style.width = `${Math.round(w)}px`;
      root.style.height = `${Math.round(h)}px`;
      root.classList.remove('hidden');
    },
    hide() {
      root.classList.add('hidden');
    },
    update() {},
    destroy() {
      root.remove();
    },
  };
}
