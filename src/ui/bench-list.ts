// The bench's parallel DOM (WCAG 2.1.1 / 2.4.3): a visually hidden list with one
// focusable button per object on the bench, in bench order (left to right), each named by
// its label and state ("Beaker 250 mL, 150 mL, blue, pH 4.4"). The focused button shows
// itself as a caption and the app draws a ring on the object in the 3-D view; its keys go to
// `onKey` (the keyboard input), which says whether it handled them.

import type { I18n } from '../i18n/index';
import { el, type Mounted } from './dom';

export interface BenchItem {
  id: string;
  /** the accessible name: label and state */
  label: string;
}

export interface BenchListOptions {
  i18n: I18n;
  /** the objects in bench order */
  items: readonly string[];
  /** an object's label and state now */
  label(id: string): string;
  /** a key on an object's button (keydown when `down`); true when handled */
  onKey(id: string, e: KeyboardEvent, down: boolean): boolean;
  /** focus moved to an object's button (null: left the list) */
  onFocus(id: string | null): void;
}

export interface BenchList extends Mounted {
  /** the focused object, or null */
  readonly focused: string | null;
  focus(id: string): void;
}

export function mountBenchList(parent: HTMLElement, opts: BenchListOptions): BenchList {
  const { i18n } = opts;
  const root = el('section', 'bench-list');
  root.id = 'bench-objects';
  const heading = el('h2', 'sr-only');
  heading.id = 'bench-list-title';
  root.setAttribute('aria-labelledby', heading.id);
  const help = el('p', 'sr-only');
  help.id = 'bench-list-help';
  const list = el('ul', 'bench-list-items');
  root.append(heading, help, list);
  parent.appendChild(root);
  const buttons = new Map<string, HTMLButtonElement>();
  let focused: string | null = null;
  for (const id of opts.items) {
    const li = el('li');
    const b = el('button', 'bench-object');
    b.type = 'button';
    b.dataset.object = id;
    b.setAttribute('aria-describedby', help.id);
    let keyedAt = -Infinity;
    b.addEventListener('keydown', (e) => {
      if (e.key === 'Enter' || e.key === ' ') keyedAt = performance.now();
      if (opts.onKey(id, e, true)) {
        e.preventDefault();
        e.stopPropagation();
      }
    });
    b.addEventListener('keyup', (e) => {
      if (opts.onKey(id, e, false)) e.preventDefault();
    });
    // Enter and Space are handled on keydown; a click without them (a screen reader's activation) picks up too
    b.addEventListener('click', () => {
      if (performance.now() - keyedAt < 1000) return;
      opts.onKey(id, new KeyboardEvent('keydown', { key: 'Enter' }), true);
    });
    b.addEventListener('focus', () => {
      focused = id;
      opts.onFocus(id);
    });
    b.addEventListener('blur', () => {
      if (focused === id) focused = null;
      queueMicrotask(() => {
        if (focused === null) opts.onFocus(null);
      });
    });
    li.append(b);
    list.append(li);
    buttons.set(id, b);
  }
  // a text written only when it changed: a write, even of the same words, is a change in the
  // page's accessibility tree, and this runs four times a second
  const write = (node: HTMLElement, text: string) => {
    if (node.textContent !== text) node.textContent = text;
  };
  const render = () => {
    write(heading, i18n.t('a11y.benchTitle'));
    write(help, i18n.t('a11y.benchHelp'));
    for (const [id, b] of buttons) write(b, opts.label(id));
  };
  const off = i18n.onChange(render);
  render();
  return {
    root,
    update: render,
    get focused() {
      return focused;
    },
    focus(id) {
      buttons.get(id)?.focus();
    },
    destroy() {
      off();
      root.remove();
    },
  };
}
