// The desktop control of a burette's stopcock: the wheel over the stopcock's handle
// turns it (a notch 0.02 of a full opening; with Shift 0.005, for single drops), and a vertical
// drag on the handle turns it (200 px from closed to fully open, up opens). It writes only the
// model's input (setStopcock, through `setOpen`) and takes the pointer from the other desktop
// controls while it is over the handle. Pointer events in client px.

import { type Camera, type Object3D, Raycaster, Vector2 } from 'three';

export const WHEEL_STEP = 0.02;
export const WHEEL_FINE_STEP = 0.005;
export const DRAG_PX_FULL = 200;

export interface StopcockTarget {
  /** the burette's id */
  readonly id: string;
  /** the handle's meshes */
  readonly handle: Object3D;
}

export class StopcockControl {
  private readonly ray = new Raycaster();
  private readonly ndc = new Vector2();
  private drag: { id: string; y0: number; open0: number; pointer: number } | null = null;

  constructor(
    private readonly el: HTMLElement,
    private readonly camera: Camera,
    private readonly targets: readonly StopcockTarget[],
    private readonly openOf: (id: string) => number,
    private readonly setOpen: (id: string, open: number) => void,
  ) {
    el.addEventListener('wheel', (e) => this.onWheel(e), { capture: true, passive: false });
    el.addEventListener('pointerdown', (e) => this.onDown(e), { capture: true });
    el.addEventListener('pointermove', (e) => this.onMove(e), { capture: true });
    el.addEventListener('pointerup', (e) => this.onUp(e), { capture: true });
    el.addEventListener('pointercancel', (e) => this.onUp(e), { capture: true });
  }

  /** The burette whose stopcock handle is under a client point, or null. */
  at(clientX: number, clientY: number): string | null {
    const r = this.el.getBoundingClientRect();
    this.ndc.set(((clientX - r.left) / Math.max(1, r.width)) * 2 - 1, 1 - ((clientY - r.top) / Math.max(1, r.height)) * 2);
    this.ray.setFromCamera(this.ndc, this.camera);
    let best: string | null = null;
    let dist = Number.POSITIVE_INFINITY;
    for (const t of this.targets) {
      const hit = this.ray.intersectObject(t.handle, true)[0];
      if (hit && hit.distance < dist) {
        dist = hit.distance;
        best = t.id;
      }
    }
    return best;
  }

  private onWheel(e: WheelEvent): void {
    const id = this.at(e.clientX, e.clientY);
    if (!id) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    const step = e.shiftKey ? WHEEL_FINE_STEP : WHEEL_STEP;
    this.setOpen(id, Math.max(0, Math.min(1, this.openOf(id) - Math.sign(e.deltaY) * step)));
  }

  private onDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    const id = this.at(e.clientX, e.clientY);
    if (!id) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    this.drag = { id, y0: e.clientY, open0: this.openOf(id), pointer: e.pointerId };
    this.el.setPointerCapture?.(e.pointerId);
  }

  private onMove(e: PointerEvent): void {
    const d = this.drag;
    if (!d || e.pointerId !== d.pointer) return;
    e.stopImmediatePropagation();
    this.setOpen(d.id, Math.max(0, Math.min(1, d.open0 + (d.y0 - e.clientY) / DRAG_PX_FULL)));
  }

  private onUp(e: PointerEvent): void {
    const d = this.drag;
    if (!d || e.pointerId !== d.pointer) return;
    e.stopImmediatePropagation();
    this.drag = null;
    this.el.releasePointerCapture?.(e.pointerId);
  }
}
