// The desktop control of the instruments: a click on a probe (the pH meter's or the
// thermometer's) or on the pad of pH strips takes it up; the next click on a glass puts the
// probe into it (its tip 8 mm above the bottom, on the axis) or dips a strip; a click on a probe
// that is in a glass puts it back in its holder; a click on a meter's box calibrates it against
// the standard buffer its probe is in (the meter recognises the stockroom's standards, as real
// meters do). It writes only the model's inputs (through the callbacks) and takes the click from
// the other desktop controls when it hits an instrument or when one is held. Pointer events in
// client px.

import { type Camera, Raycaster, Vector2 } from 'three';
import type { InstrumentTarget } from '../view/instruments-view';

export interface InstrumentActions {
  /** the glass under a client point, or null */
  glassAt(clientX: number, clientY: number): string | null;
  /** the glass a probe is in, or null */
  probeIn(id: string): string | null;
  setProbe(id: string, glass: string | null): void;
  calibrate(id: string): void;
  dip(strips: string, glass: string): void;
}

export class InstrumentControl {
  private readonly ray = new Raycaster();
  private readonly ndc = new Vector2();
  /** the probe or pad taken up, waiting for a glass */
  held: InstrumentTarget | null = null;

  constructor(
    private readonly el: HTMLElement,
    private readonly camera: Camera,
    private readonly targets: readonly InstrumentTarget[],
    private readonly act: InstrumentActions,
  ) {
    el.addEventListener('pointerdown', (e) => this.onDown(e), { capture: true });
  }

  /** The instrument part under a client point, or null. */
  at(clientX: number, clientY: number): InstrumentTarget | null {
    const r = this.el.getBoundingClientRect();
    this.ndc.set(((clientX - r.left) / Math.max(1, r.width)) * 2 - 1, 1 - ((clientY - r.top) / Math.max(1, r.height)) * 2);
    this.ray.setFromCamera(this.ndc, this.camera);
    let best: InstrumentTarget | null = null;
    let dist = Number.POSITIVE_INFINITY;
    for (const t of this.targets) {
      const hit = this.ray.intersectObject(t.object, true)[0];
      if (hit && hit.distance < dist) {
        dist = hit.distance;
        best = t;
      }
    }
    return best;
  }

  private onDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    const t = this.at(e.clientX, e.clientY);
    const held = this.held;
    if (!t && !held) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    if (held) {
      this.held = null;
      const glass = this.act.glassAt(e.clientX, e.clientY);
      if (glass && held.kind === 'probe') this.act.setProbe(held.id, glass);
      else if (glass && held.kind === 'pad') this.act.dip(held.id, glass);
      return;
    }
    if (!t) return;
    if (t.kind === 'box') this.act.calibrate(t.id);
    else if (t.kind === 'probe' && this.act.probeIn(t.id) !== null) this.act.setProbe(t.id, null);
    else this.held = t;
  }
}
