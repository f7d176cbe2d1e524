// XR control of the glassware's tools, by controller and by hand, for XRInput:
// - a burette's stopcock, when the hand is at its handle (the reach point within STOPCOCK_REACH
//   of the handle, or a controller's ray on it) and holds nothing:
//   - the thumbstick pushed forward opens it, pulled back closes it, at up to STICK_RATE of a
//     full opening per second; it stays where it is left;
//   - the trigger's pressure opens it while pressed: open = max(set, pressure²), so a light
//     press gives single drops; let go, it goes back to where it was set;
//   - squeeze (a controller's grip) or a hand's pinch takes the handle, and the wrist's twist
//     about the forearm turns it: a quarter turn (TWIST_FULL_RAD) from closed to fully open,
//     a turn to the right (clockwise as the learner sees it) opening;
// - a held volumetric pipette's filler, by the trigger: pressed with less than the mark in it,
//   it fills to the mark from the glass its tip is in ('to-mark'); pressed when filled, it
//   delivers ('release'); let go while it draws, the filler holds;
// - a held stoppered volumetric flask: the trigger inverts it once (the model's invert).
// Everything goes through the lab model's inputs (setStopcock, setSuction, invert) via the
// callbacks. Metres, radians, seconds; the stopcock's opening 0 (closed) … 1 (fully open).

import { Box3, type Object3D, Quaternion, Raycaster, Vector3 } from 'three';

/** how close the hand must be to a stopcock's handle to work it, m */
export const STOPCOCK_REACH = 0.05;
/** the thumbstick at full deflection turns the stopcock this much of a full opening per second */
export const STICK_RATE = 0.5;
/** the thumbstick's dead zone */
const STICK_DEAD = 0.2;
/** the wrist's twist from closed to fully open, rad */
export const TWIST_FULL_RAD = Math.PI / 2;
/** the filler counts as filled within this of its mark, m³ */
const FILLED_TOL = 0.05e-6;

export interface XRToolActions {
  readonly stopcocks: readonly { readonly id: string; readonly handle: Object3D }[];
  openOf(id: string): number;
  setOpen(id: string, open: number): void;
  /** a volumetric pipette's filler: its mode, the volume it holds and at its mark (m³); null: not one */
  pipetteOf(id: string): { mode: string; volume: number; mark: number } | null;
  setSuction(id: string, mode: 'hold' | 'draw' | 'to-mark' | 'release'): void;
  /** inverts a stoppered flask once; false when `id` is none */
  invert(id: string): boolean;
}

/** What XRTools needs of one hand each frame. */
export interface XRToolHand {
  readonly index: number;
  readonly isHand: boolean;
  readonly source: XRInputSource | null;
  /** what it holds (a grabbable), or null */
  readonly held: { readonly id: string } | null;
}

interface Turning {
  id: string;
  open0: number;
  /** the hand's world orientation when it took the handle */
  readonly q0: Quaternion;
}

const _q = new Quaternion();
const _v = new Vector3();
const _box = new Box3();

/** The centre of a stopcock's drawn parts (barrel, key, tip) in scene coordinates, m. */
export function handleCentre(handle: Object3D, out: Vector3): Vector3 {
  return _box.setFromObject(handle).getCenter(out);
}

export class XRTools {
  /** per hand: the handle it has taken, and the trigger's press on a stopcock */
  private readonly turning: (Turning | null)[] = [null, null];
  private readonly pressing: ({ id: string; base: number } | null)[] = [null, null];
  private readonly raycaster = new Raycaster();
  /** what the tools did (for tests): stopcock turns by stick, trigger and twist; filler and inversions */
  readonly counts = { stick: 0, trigger: 0, twist: 0, filler: 0, invert: 0 };

  constructor(private readonly act: XRToolActions) {}

  /** The stopcock whose handle is within reach of `reach` (world m), or that the ray hits; null: none. */
  stopcockAt(reach: Vector3, rayOrigin: Vector3 | null, rayDir: Vector3 | null): string | null {
    let best: string | null = null;
    let bestD = STOPCOCK_REACH;
    for (const s of this.act.stopcocks) {
      handleCentre(s.handle, _v);
      const d = _v.distanceTo(reach);
      if (d < bestD) {
        bestD = d;
        best = s.id;
      }
    }
    if (best || !rayOrigin || !rayDir) return best;
    this.raycaster.set(rayOrigin, rayDir);
    this.raycaster.far = 3;
    let dist = Number.POSITIVE_INFINITY;
    for (const s of this.act.stopcocks) {
      const hit = this.raycaster.intersectObject(s.handle, true)[0];
      if (hit && hit.distance < dist) {
        dist = hit.distance;
        best = s.id;
      }
    }
    return best;
  }

  /** Squeeze or pinch at a stopcock: takes its handle (true), so the grab does not take the burette. */
  grab(h: XRToolHand, reach: Vector3, handQuat: Quaternion): boolean {
    const id = this.stopcockAt(reach, null, null);
    if (!id) return false;
    this.pressing[h.index] = null;
    this.turning[h.index] = { id, open0: this.act.openOf(id), q0: handQuat.clone() };
    return true;
  }

  /** Squeeze or pinch let go: true when it held a handle. */
  release(h: XRToolHand): boolean {
    const t = this.turning[h.index];
    this.turning[h.index] = null;
    return t !== null;
  }

  /** Is this hand turning a stopcock's handle? */
  turningId(index: number): string | null {
    return this.turning[index]?.id ?? null;
  }

  /** The trigger on a held tool: the pipette's filler or the flask's inversion; true when handled. */
  trigger(h: XRToolHand, on: boolean): boolean {
    const id = h.held?.id;
    if (!id) return false;
    const p = this.act.pipetteOf(id);
    if (p) {
      if (on) this.act.setSuction(id, p.volume < p.mark - FILLED_TOL ? 'to-mark' : 'release');
      else if (p.mode === 'to-mark' || p.mode === 'draw') this.act.setSuction(id, 'hold');
      this.counts.filler++;
      return true;
    }
    if (on && this.act.invert(id)) {
      this.counts.invert++;
      return true;
    }
    return false;
  }

  /**
   * Per XR frame, for each hand: a taken handle follows the wrist's twist; a free controller at a
   * stopcock turns it by the thumbstick and opens it by the trigger's pressure.
   */
  update(h: XRToolHand, dt: number, reach: Vector3, handQuat: Quaternion, rayOrigin: Vector3 | null, rayDir: Vector3 | null): void {
    const t = this.turning[h.index];
    if (t) {
      // the twist about the hand's own z axis (the forearm's, the controller's long axis) since the grab
      _q.copy(t.q0).invert().multiply(handQuat);
      let a = 2 * Math.atan2(_q.z, _q.w);
      if (a > Math.PI) a -= 2 * Math.PI;
      if (a < -Math.PI) a += 2 * Math.PI;
      this.set(t.id, t.open0 - a / TWIST_FULL_RAD, 'twist');
      return;
    }
    const pad = h.source?.gamepad;
    if (h.held || h.isHand || !pad) {
      this.endPress(h.index);
      return;
    }
    const id = this.stopcockAt(reach, rayOrigin, rayDir);
    const press = this.pressing[h.index];
    const trig = pad.buttons[0]?.value ?? 0;
    if (press && (trig < 0.02 || press.id !== id)) this.endPress(h.index);
    if (!id) return;
    const y = pad.axes[3] ?? 0;
    if (Math.abs(y) > STICK_DEAD && !this.pressing[h.index]) this.set(id, this.act.openOf(id) - y * STICK_RATE * dt, 'stick');
    if (trig >= 0.02) {
      const p = this.pressing[h.index] ?? (this.pressing[h.index] = { id, base: this.act.openOf(id) });
      this.set(id, Math.max(p.base, trig * trig), 'trigger');
    }
  }

  private endPress(index: number): void {
    const p = this.pressing[index];
    if (!p) return;
    this.pressing[index] = null;
    this.set(p.id, p.base, 'trigger');
  }

  private set(id: string, open: number, how: 'stick' | 'trigger' | 'twist'): void {
    const o = Math.max(0, Math.min(1, open));
    if (Math.abs(o - this.act.openOf(id)) < 1e-4) return;
    this.act.setOpen(id, o);
    this.counts[how]++;
  }

  /** Lets go of every handle and press (the session ended, the page was hidden). */
  releaseAll(): void {
    for (let i = 0; i < this.turning.length; i++) {
      this.turning[i] = null;
      this.endPress(i);
    }
  }
}
