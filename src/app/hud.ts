// The HUD: the name, volume and pH of the hovered or held container, a help overlay and a
// frame-time overlay. Built with createElement/textContent only (no innerHTML), styled by CSS.
// Every string is a locale key (src/i18n); relabel() redraws them after a language switch.
// Help lists the mouse and touch controls and every keyboard key (src/ui/key-list.ts); the
// readouts can be turned off in the preferences (`readouts`), and Help is a labelled region.

import type { I18n } from '../i18n/index';
import { keyList } from '../ui/key-list';

export interface HudActions {
  reset(): void;
  toggleFaucet(): void;
}

/** help rows: locale keys hud.help.<id>.key / .action */
const HELP = ['drag', 'tilt', 'turn', 'stir', 'drop', 'wash', 'faucet', 'camera', 'reset', 'help', 'frameTime', 'touch'] as const;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls: string, text = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  e.className = cls;
  if (text) e.textContent = text;
  return e;
}

export class Hud {
  readonly root = el('div', 'hud');
  private readonly info = el('div', 'hud-info');
  private readonly help = el('div', 'hud-help hidden');
  private readonly perf = el('pre', 'hud-perf hidden');
  readonly toolbar = el('div', 'hud-toolbar');

  private readonly buttons: [HTMLButtonElement, string][] = [];
  /** the name/volume/pH readout is shown (a preference; a lesson may lock it) */
  readouts = true;

  constructor(
    parent: HTMLElement,
    actions: HudActions & { toggleHelp?: () => void },
    private readonly i18n: I18n,
  ) {
    const button = (key: string, id: string, f: () => void) => this.addButton(key, id, f);
    button('hud.button.reset', 'reset', () => actions.reset());
    button('hud.button.faucet', 'faucet', () => actions.toggleFaucet());
    button('hud.button.help', 'help', () => this.toggleHelp());
    button('hud.button.frameTime', 'perf', () => this.toggleFrameTime());
    this.help.id = 'help-panel';
    this.help.setAttribute('role', 'region');
    this.help.tabIndex = 0; // it scrolls at 200% zoom: reachable by keyboard
    this.help.setAttribute('aria-labelledby', 'help-title');
    this.root.append(this.info, this.toolbar, this.help, this.perf);
    parent.appendChild(this.root);
    this.relabel();
  }

  /** A toolbar button labelled by a locale key (redrawn on a language switch). */
  addButton(key: string, id: string, f: () => void): HTMLButtonElement {
    const b = el('button', 'hud-button', this.i18n.t(key));
    b.id = id;
    b.addEventListener('click', f);
    this.toolbar.appendChild(b);
    this.buttons.push([b, key]);
    return b;
  }

  /** Every string in the current language. */
  relabel(): void {
    const t = this.i18n.t;
    for (const [b, key] of this.buttons) b.textContent = t(key);
    const list = el('dl', 'hud-help-list');
    for (const k of HELP) {
      list.appendChild(el('dt', '', t(`hud.help.${k}.key`)));
      list.appendChild(el('dd', '', t(`hud.help.${k}.action`)));
    }
    const title = el('h2', 'hud-help-title', t('hud.helpTitle'));
    title.id = 'help-title';
    this.help.replaceChildren(title, list, el('h3', 'hud-help-title', t('keys.title')), keyList(t, 'hud-help-list'));
  }

  toggleHelp(): void {
    this.help.classList.toggle('hidden');
  }

  toggleFrameTime(): void {
    this.perf.classList.toggle('hidden');
  }

  get frameTimeVisible(): boolean {
    return !this.perf.classList.contains('hidden');
  }

  setInfo(text: string): void {
    if (!this.readouts) text = '';
    if (this.info.textContent !== text) this.info.textContent = text;
  }

  setFrameTime(text: string): void {
    if (this.frameTimeVisible) this.perf.textContent = text;
  }
}
