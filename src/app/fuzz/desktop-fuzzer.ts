// Seeded random desktop input: real DOM events dispatched on the canvas and
// the window, so they take the same path as a learner's mouse and keyboard (DesktopInput's
// listeners): pointer moves, drags of glassware (aimed at a random object's grab point half the
// time), right-drags, wheel, keys, clicks on droppers and on the toolbar's buttons. One action
// per tick; a drag spans several ticks.

import { Rng } from '../../liquid/math/rng';

export interface FuzzTarget {
  readonly canvas: HTMLCanvasElement;
  /** ids of the objects that can be picked up */
  readonly ids: readonly string[];
  /** client pixels of an object's grab point (dy m up its axis) */
  clientPoint(id: string, dy: number): { x: number; y: number } | null;
  /** toolbar buttons the fuzzer may click (never Enter VR on desktop) */
  buttons(): HTMLElement[];
}

const KEYS = ['q', 'e', 'r', 't', ' ', 'h', 'f', 'Backspace', 'x', 'Escape'] as const;
/** the pointer id Chromium gives the mouse: pointer capture accepts it */
const MOUSE = 1;

export class DesktopFuzzer {
  private readonly rng: Rng;
  private down: { button: number; x: number; y: number; left: number } | null = null;
  private readonly keysDown = new Set<string>();
  events = 0;

  constructor(
    private readonly t: FuzzTarget,
    seed: number,
  ) {
    this.rng = new Rng(seed);
  }

  private r(n: number): number {
    return Math.floor(this.rng.next() * n);
  }

  private point(): { x: number; y: number } {
    const rect = this.t.canvas.getBoundingClientRect();
    if (this.rng.next() < 0.5) {
      const id = this.t.ids[this.r(this.t.ids.length)];
      const p = id ? this.t.clientPoint(id, 0.02 + this.rng.next() * 0.06) : null;
      if (p && Number.isFinite(p.x) && Number.isFinite(p.y)) return { x: p.x + this.rng.signed() * 6, y: p.y + this.rng.signed() * 6 };
    }
    // sometimes off the canvas, to exercise the clamps
    return { x: rect.left + (this.rng.next() * 1.2 - 0.1) * rect.width, y: rect.top + (this.rng.next() * 1.2 - 0.1) * rect.height };
  }

  private pointer(type: string, x: number, y: number, button: number, buttons: number): void {
    this.t.canvas.dispatchEvent(
      new PointerEvent(type, { pointerId: MOUSE, pointerType: 'mouse', isPrimary: true, clientX: x, clientY: y, button, buttons, bubbles: true, cancelable: true, composed: true }),
    );
  }

  private key(type: 'keydown' | 'keyup', key: string): void {
    window.dispatchEvent(new KeyboardEvent(type, { key, bubbles: true, cancelable: true }));
  }

  /** One random action. */
  tick(): void {
    this.events++;
    if (this.down) {
      this.continueDrag();
      return;
    }
    const u = this.rng.next();
    if (u < 0.3) {
      const p = this.point();
      this.pointer('pointermove', p.x, p.y, -1, 0);
    } else if (u < 0.55) {
      const p = this.point();
      const button = this.rng.next() < 0.85 ? 0 : 2;
      this.down = { button, x: p.x, y: p.y, left: 3 + this.r(25) };
      this.pointer('pointerdown', p.x, p.y, button, button === 0 ? 1 : 2);
    } else if (u < 0.7) {
      const p = this.point();
      this.t.canvas.dispatchEvent(new WheelEvent('wheel', { clientX: p.x, clientY: p.y, deltaY: this.rng.signed() * 300, bubbles: true, cancelable: true }));
    } else if (u < 0.85) {
      const k = KEYS[this.r(KEYS.length)];
      if (this.keysDown.has(k)) {
        this.keysDown.delete(k);
        this.key('keyup', k);
      } else {
        this.keysDown.add(k);
        this.key('keydown', k);
      }
    } else if (u < 0.97) {
      // a click: on a dropper when aimed at one, it squeezes a drop
      const p = this.point();
      this.pointer('pointerdown', p.x, p.y, 0, 1);
      this.pointer('pointerup', p.x, p.y, 0, 0);
    } else {
      const b = this.t.buttons();
      b[this.r(b.length)]?.click();
    }
  }

  private continueDrag(): void {
    const d = this.down!;
    if (--d.left <= 0) {
      this.pointer('pointerup', d.x, d.y, d.button, 0);
      this.down = null;
      return;
    }
    if (this.rng.next() < 0.2) {
      this.t.canvas.dispatchEvent(new WheelEvent('wheel', { clientX: d.x, clientY: d.y, deltaY: this.rng.signed() * 200, bubbles: true, cancelable: true }));
      return;
    }
    const jump = this.rng.next() < 0.1 ? 400 : 40;
    d.x += this.rng.signed() * jump;
    d.y += this.rng.signed() * jump;
    this.pointer('pointermove', d.x, d.y, -1, d.button === 0 ? 1 : 2);
  }

  /** Lets go of everything (the end of a run). */
  stop(): void {
    if (this.down) this.pointer('pointerup', this.down.x, this.down.y, this.down.button, 0);
    this.down = null;
    for (const k of this.keysDown) this.key('keyup', k);
    this.keysDown.clear();
  }
}
