// The HUD: the name and volume of the hovered or held container, a help overlay and a
// frame-time overlay. Built with createElement/textContent only (no innerHTML), styled by CSS.

export interface HudActions {
  reset(): void;
  toggleFaucet(): void;
}

const HELP: readonly [string, string][] = [
  ['Drag', 'pick up and move glassware'],
  ['Wheel / Q E / right-drag', 'tilt the held glass to pour'],
  ['R', 'turn the pouring direction'],
  ['Drag the rod in circles', 'stir inside a beaker'],
  ['Click a dropper / Space', 'add a drop (hold it over a glass)'],
  ['Space (wash bottle)', 'squirt water'],
  ['T', 'faucet on / off (hold a glass under it)'],
  ['Drag empty space / wheel', 'orbit / zoom the camera'],
  ['Backspace', 'reset the bench'],
  ['H', 'this help'],
  ['F', 'frame-time overlay'],
  ['Touch', 'one finger drags, a second finger tilts'],
];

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

  constructor(parent: HTMLElement, actions: HudActions & { toggleHelp?: () => void }) {
    const title = el('h2', 'hud-help-title', 'Meniscus — controls');
    this.help.appendChild(title);
    const list = el('dl', 'hud-help-list');
    for (const [k, v] of HELP) {
      list.appendChild(el('dt', '', k));
      list.appendChild(el('dd', '', v));
    }
    this.help.appendChild(list);
    const mk = (label: string, id: string, f: () => void) => {
      const b = el('button', 'hud-button', label);
      b.id = id;
      b.addEventListener('click', f);
      this.toolbar.appendChild(b);
    };
    mk('Reset bench', 'reset', () => actions.reset());
    mk('Faucet', 'faucet', () => actions.toggleFaucet());
    mk('Help', 'help', () => this.toggleHelp());
    mk('Frame time', 'perf', () => this.toggleFrameTime());
    this.root.append(this.info, this.toolbar, this.help, this.perf);
    parent.appendChild(this.root);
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
    if (this.info.textContent !== text) this.info.textContent = text;
  }

  setFrameTime(text: string): void {
    if (this.frameTimeVisible) this.perf.textContent = text;
  }
}
