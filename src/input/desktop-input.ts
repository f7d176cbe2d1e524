// Mouse, keyboard and touch (pointer events) → poses of the held object. Hover highlights;
// a drag lifts the object and moves it over the bench; the wheel, Q/E, a right-drag or a
// second finger tilts it to pour; release sets it down. The rod, dragged over a beaker, dips
// in and stirs as it is moved. A click on a dropper bottle squeezes a drop. A drag on empty
// space orbits the camera; the wheel there zooms. All input is turned into poses in update().
// The single-key shortcuts (T, H, F, R, Q/E, Space, Backspace) never fire while typing in a
// field, in a dialog, with Ctrl/Alt/Meta, or when `shortcuts` is off (src/input/shortcut-guard.ts).

import { Vector3 } from 'three';
import { Quat, tiltQuat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import { type Grabbable, type Grabbables, grabPoint } from './grabbables';
import type { OrbitCamera } from './orbit-camera';
import { shortcutAllowed } from './shortcut-guard';

export interface PickView {
  readonly domElement: HTMLElement;
  pick(ndcX: number, ndcY: number): string | null;
  rayModel(ndcX: number, ndcY: number, origin: Vector3, dir: Vector3): void;
  setHighlight(id: string | null): void;
}

export interface DesktopActions {
  /** one drop from a dropper bottle */
  drop(dropperId: string): void;
  /** start or stop squeezing a held dispenser (the wash bottle) */
  squeeze(id: string, on: boolean): void;
  toggleFaucet(): void;
  reset(): void;
  toggleHelp(): void;
  toggleFrameTime(): void;
}

/** A container's opening, for the rod to dip into (model coordinates). */
export interface Opening {
  id: string;
  x: number;
  z: number;
  /** inside bottom height, m */
  floorY: number;
  rimY: number;
  innerRadius: number;
}

export const LIFT = 0.12;
/** fastest tilt change, rad/s, so that a flick never dumps a beaker in one frame */
const TILT_RATE = 2.2;
const MAX_TILT = 2.1;
const CLICK_PX = 5;

const _o = new Vector3();
const _d = new Vector3();
const _p = new Vec3();
const _q = new Quat();
const _g = new Vec3();

export class DesktopInput {
  hovered: string | null = null;
  held: Grabbable | null = null;
  /** current and requested tilt of the held object, rad, and the pour azimuth */
  tilt = 0;
  tiltTarget = 0;
  pourAzimuth = 0;
  private mode: 'idle' | 'orbit' | 'drag' = 'idle';
  private readonly pointers = new Map<number, { x: number; y: number; button: number }>();
  private downAt = { x: 0, y: 0 };
  private moved = 0;
  private readonly pivot = new Vec3();
  private readonly pivotTarget = new Vec3();
  private readonly dragOffset = new Vec3();
  private readonly keys = new Set<string>();
  private squeezing = false;
  enabled = true;
  /** the single-key shortcuts are on (the preferences) */
  shortcuts = true;

  constructor(
    private readonly view: PickView,
    private readonly grabbables: Grabbables,
    private readonly orbit: OrbitCamera,
    private readonly actions: DesktopActions,
    private readonly openings: () => readonly Opening[],
  ) {
    const el = view.domElement;
    el.addEventListener('pointerdown', (e) => this.onDown(e));
    el.addEventListener('pointermove', (e) => this.onMove(e));
    el.addEventListener('pointerup', (e) => this.onUp(e));
    el.addEventListener('pointercancel', (e) => this.onUp(e));
    el.addEventListener('contextmenu', (e) => e.preventDefault());
    el.addEventListener('wheel', (e) => this.onWheel(e), { passive: false });
    window.addEventListener('keydown', (e) => this.onKey(e, true));
    window.addEventListener('keyup', (e) => this.onKey(e, false));
    window.addEventListener('blur', () => this.keys.clear());
  }

  private ndc(e: { clientX: number; clientY: number }): [number, number] {
    const r = this.view.domElement.getBoundingClientRect();
    return [((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1];
  }

  private onDown(e: PointerEvent): void {
    if (!this.enabled) return;
    this.view.domElement.setPointerCapture?.(e.pointerId);
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY, button: e.button });
    if (this.pointers.size > 1) return; // a second finger or button tilts or orbits, see onMove
    this.downAt = { x: e.clientX, y: e.clientY };
    this.moved = 0;
    const [nx, ny] = this.ndc(e);
    const id = e.button === 0 ? this.view.pick(nx, ny) : null;
    const g = id ? this.grabbables.get(id) : undefined;
    if (g) {
      const wasHanging = g.hovering;
      this.grab(g);
      this.dragOffset.set(0, 0, 0);
      this.followPointer(nx, ny);
      // a dropper hanging over a glass is clicked where it is: keep it there, not under the ray
      if (wasHanging) this.dragOffset.copy(grabPoint(g, _g)).sub(this.pivotTarget);
      this.followPointer(nx, ny);
      this.pivot.copy(this.pivotTarget);
    } else this.mode = 'orbit';
  }

  private onMove(e: PointerEvent): void {
    if (!this.enabled) return;
    const p = this.pointers.get(e.pointerId);
    const [nx, ny] = this.ndc(e);
    if (!p) {
      if (this.mode === 'idle') this.hover(this.view.pick(nx, ny));
      return;
    }
    const dx = e.clientX - p.x;
    const dy = e.clientY - p.y;
    p.x = e.clientX;
    p.y = e.clientY;
    this.moved = Math.max(this.moved, Math.hypot(e.clientX - this.downAt.x, e.clientY - this.downAt.y));
    const first = this.pointers.keys().next().value === e.pointerId;
    if (this.mode === 'drag') {
      if (first && p.button === 0) this.followPointer(nx, ny);
      else this.tiltTarget = clamp(this.tiltTarget + dx * 0.01, 0, MAX_TILT); // right-drag or 2nd finger
    } else if (this.mode === 'orbit') {
      if (this.pointers.size > 1) this.orbit.zoom(1 + dy * 0.005);
      else this.orbit.rotate(-dx * 0.005, -dy * 0.005);
    }
  }

  private onUp(e: PointerEvent): void {
    const p = this.pointers.get(e.pointerId);
    if (!p) return;
    const first = this.pointers.keys().next().value === e.pointerId;
    this.pointers.delete(e.pointerId);
    if (!first && this.pointers.size > 0) return;
    if (this.mode === 'drag' && this.held) {
      const g = this.held;
      if (this.moved < CLICK_PX && g.kind === 'dropper') this.actions.drop(g.id);
      this.release();
    }
    this.pointers.clear();
    this.mode = 'idle';
  }

  private onWheel(e: WheelEvent): void {
    if (!this.enabled) return;
    e.preventDefault();
    const step = Math.sign(e.deltaY) * Math.min(1, Math.abs(e.deltaY) / 100);
    if (this.held) this.tiltTarget = clamp(this.tiltTarget + step * 0.18, 0, MAX_TILT);
    else this.orbit.zoom(1 + step * 0.08);
  }

  private onKey(e: KeyboardEvent, down: boolean): void {
    if (!this.enabled || e.repeat) return;
    const k = e.key.toLowerCase();
    if (down && !shortcutAllowed(e, this.shortcuts)) return;
    if (down) this.keys.add(k);
    else this.keys.delete(k);
    if (!down) {
      if (k === ' ' && this.squeezing && this.held) {
        this.squeezing = false;
        this.actions.squeeze(this.held.id, false);
      }
      return;
    }
    if (k === 'r') this.pourAzimuth = (this.pourAzimuth + Math.PI / 2) % (2 * Math.PI);
    else if (k === 'h' || k === '?') this.actions.toggleHelp();
    else if (k === 'f') this.actions.toggleFrameTime();
    else if (k === 't') this.actions.toggleFaucet();
    else if (k === 'backspace' || k === 'home') {
      this.release();
      this.orbit.reset();
      this.actions.reset();
    } else if (k === ' ' && this.held) {
      e.preventDefault();
      if (this.held.kind === 'dropper') this.actions.drop(this.held.id);
      else {
        this.squeezing = true;
        this.actions.squeeze(this.held.id, true);
      }
    }
  }

  private hover(id: string | null): void {
    if (id === this.hovered) return;
    this.hovered = id;
    this.view.setHighlight(id);
    this.view.domElement.classList.toggle('can-grab', id !== null);
  }

  private grab(g: Grabbable): void {
    this.held = g;
    g.held = true;
    g.hovering = false;
    this.mode = 'drag';
    this.tilt = this.tiltTarget = 0;
    this.hover(g.id);
  }

  release(): void {
    const g = this.held;
    if (!g) return;
    if (this.squeezing) this.actions.squeeze(g.id, false);
    this.squeezing = false;
    g.held = false;
    this.held = null;
    this.tilt = this.tiltTarget = 0;
    // Droppers and the wash bottle stay hanging where they were let go over a container.
    const over = this.openingUnder(this.pivot.x, this.pivot.z);
    if ((g.kind === 'dropper' || g.kind === 'wash') && over) {
      g.hovering = true;
      this.poseHeld(g, this.pivot, 0);
      return;
    }
    _p.set(this.pivot.x, 0, this.pivot.z);
    // Set down where it started if let go near there (the rack, for a test tube).
    if (Math.hypot(_p.x - g.restPosition.x, _p.z - g.restPosition.z) < 0.03) _p.copy(g.restPosition);
    if (g.kind === 'rod' && !over) this.grabbables.setPose(g.id, _p.set(_p.x, g.restPosition.y, _p.z), g.restOrientation);
    else if (g.kind === 'rod' && over) this.poseRod(g, this.pivot);
    else this.grabbables.setPose(g.id, _p, _q.set(0, 0, 0, 1));
  }

  /** Where the held object's grab point should go for the pointer at (nx, ny). */
  private followPointer(nx: number, ny: number): void {
    const g = this.held;
    if (!g) return;
    this.view.rayModel(nx, ny, _o, _d);
    const planeY = g.kind === 'rod' ? 0.1 : LIFT + g.grabHeight;
    if (Math.abs(_d.y) < 1e-4) return;
    const t = (planeY - _o.y) / _d.y;
    if (!(t > 0)) return;
    const o = this.dragOffset;
    this.pivotTarget.set(clamp(_o.x + _d.x * t + o.x, -0.8, 1.0), planeY + o.y, clamp(_o.z + _d.z * t + o.z, -0.35, 0.45));
    // over a glass whose rim stands above the carrying height (a funnel in a burette's top), the
    // glass is lifted to pour into it: the pointer's ray meets a plane just above that rim
    if (g.kind !== 'container') return;
    const over = this.openingUnder(this.pivotTarget.x, this.pivotTarget.z);
    const high = over && over.id !== g.id ? over.rimY + 0.03 + g.grabHeight : 0;
    if (!(high > planeY)) return;
    const t2 = (high - _o.y) / _d.y;
    if (!(t2 > 0)) return;
    const x = clamp(_o.x + _d.x * t2 + o.x, -0.8, 1.0);
    const z = clamp(_o.z + _d.z * t2 + o.z, -0.35, 0.45);
    if (this.openingUnder(x, z)?.id === over?.id) this.pivotTarget.set(x, high + o.y, z);
  }

  private openingUnder(x: number, z: number): Opening | null {
    for (const o of this.openings()) if (Math.hypot(x - o.x, z - o.z) < o.innerRadius) return o;
    return null;
  }

  /** Per frame: ease toward the pointer and the requested tilt, and write the pose. */
  update(dt: number): void {
    const g = this.held;
    if (!g) return;
    const keyTilt = (this.keys.has('e') ? 1 : 0) - (this.keys.has('q') ? 1 : 0);
    if (keyTilt) this.tiltTarget = clamp(this.tiltTarget + keyTilt * 1.2 * dt, 0, MAX_TILT);
    const maxStep = TILT_RATE * dt;
    this.tilt += clamp(this.tiltTarget - this.tilt, -maxStep, maxStep);
    this.pivot.lerp(this.pivotTarget, Math.min(1, dt * 25));
    if (g.kind === 'rod') this.poseRod(g, this.pivot);
    else this.poseHeld(g, this.pivot, this.tilt);
  }

  private poseHeld(g: Grabbable, pivot: Readonly<Vec3>, tilt: number): void {
    const a = this.pourAzimuth;
    tiltQuat(tilt, a, -a, _q);
    _q.rotate(_g.set(0, g.grabHeight, 0), _p);
    _p.scale(-1).add(pivot);
    this.grabbables.setPose(g.id, _p, _q);
  }

  /** The rod stands upright; over an opening its tip dips to just above the floor. */
  private poseRod(g: Grabbable, pivot: Readonly<Vec3>): void {
    const o = this.openingUnder(pivot.x, pivot.z);
    _p.copy(pivot);
    if (o) {
      const r = Math.hypot(pivot.x - o.x, pivot.z - o.z);
      const rMax = Math.max(0, o.innerRadius - 0.006);
      const k = r > rMax && r > 0 ? rMax / r : 1;
      _p.set(o.x + (pivot.x - o.x) * k, o.floorY + 0.008, o.z + (pivot.z - o.z) * k);
    } else _p.y = LIFT;
    this.grabbables.setPose(g.id, _p, _q.set(0, 0, 0, 1));
  }

  /** The held object's grab point (for the HUD), or null. */
  heldPoint(out: Vec3): Vec3 | null {
    return this.held ? grabPoint(this.held, out) : null;
  }
}

function clamp(v: number, lo: number, hi: number): number {
  return Math.max(lo, Math.min(hi, v));
}
