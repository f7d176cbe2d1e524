// The objects a hand or a pointer can pick up, with their poses in model coordinates (SI m,
// bench top y = 0). Every pose change the input layer makes goes through setPose(), which
// forwards it to the lab model (LabModel.setPose: glassware, the rod, droppers, the wash
// bottle); after the model steps, syncFrom() reads every pose back, so what a script, a reset
// or a restore did to the model is what the hands and the view see.

import type { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';

export type GrabKind = 'container' | 'rod' | 'dropper' | 'wash' | 'towel' | 'solid';

export interface Grabbable {
  readonly id: string;
  /** display name in the current language (the app rewrites it on a language switch) */
  name: string;
  readonly kind: GrabKind;
  readonly position: Vec3;
  readonly orientation: Quat;
  /** where reset() puts it back */
  readonly restPosition: Vec3;
  readonly restOrientation: Quat;
  /** the grab point above the pose origin, along the object's axis, m */
  readonly grabHeight: number;
  held: boolean;
  /** a dropper or wash bottle left hanging over a container, instead of set on the bench */
  hovering: boolean;
}

/** The lab model's pose inputs and outputs (LabModel). */
export interface PoseSink {
  setPose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): boolean;
  poseOf(id: string, position: Vec3, orientation: Quat): boolean;
  /** a held solid body let go where it is: it falls, into a glass or onto the bench */
  releaseSolid?(id: string): boolean;
  /** where a glass set down at (x, z) stands instead of the bench: a funnel in a burette's top, or null */
  seatOf?(id: string, x: number, z: number, out: Vec3): Vec3 | null;
}

export class Grabbables {
  private readonly items = new Map<string, Grabbable>();

  constructor(private readonly sink: PoseSink) {}

  add(g: Omit<Grabbable, 'restPosition' | 'restOrientation' | 'held' | 'hovering'>): Grabbable {
    const item: Grabbable = { ...g, restPosition: g.position.clone(), restOrientation: g.orientation.clone(), held: false, hovering: false };
    this.items.set(item.id, item);
    return item;
  }

  get(id: string): Grabbable | undefined {
    return this.items.get(id);
  }

  all(): IterableIterator<Grabbable> {
    return this.items.values();
  }

  setPose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): void {
    const g = this.items.get(id);
    if (!g || !position.isFinite()) return;
    // a solid set down is let go where the hand holds it, and falls
    if (g.kind === 'solid' && !g.held) {
      this.sink.releaseSolid?.(id);
      this.sink.poseOf(id, g.position, g.orientation);
      return;
    }
    // a funnel set down over a burette's top stands in it, whichever hand or key let it go
    const seat = g.held ? null : this.seatFor(id, position.x, position.z, _seat);
    g.position.copy(seat ?? position);
    g.orientation.copy(orientation).normalize();
    this.sink.setPose(id, g.position, g.orientation);
  }

  /** Where glass `id` set down at (x, z) would stand instead of the bench (a funnel in a burette), or null. */
  seatFor(id: string, x: number, z: number, out: Vec3): Vec3 | null {
    return this.items.get(id)?.kind === 'container' ? (this.sink.seatOf?.(id, x, z, out) ?? null) : null;
  }

  /** Every pose read back from the model (after it stepped, was reset or restored). */
  syncFrom(): void {
    for (const g of this.items.values()) this.sink.poseOf(g.id, g.position, g.orientation);
  }

  /** Nothing held or hanging any more (after a reset or restore); the model says where things are. */
  releaseAll(): void {
    for (const g of this.items.values()) {
      g.held = false;
      g.hovering = false;
    }
    this.syncFrom();
  }

  /** Puts everything back where it started (the liquid stays where it is). */
  putBack(): void {
    for (const g of this.items.values()) {
      g.held = false;
      g.hovering = false;
      this.setPose(g.id, g.restPosition, g.restOrientation);
    }
  }

  /** The nearest object whose grab point lies within `reach` of p (model coordinates). */
  nearest(p: Readonly<Vec3>, reach: number, out: Vec3 = new Vec3()): Grabbable | null {
    let best: Grabbable | null = null;
    let bestD = reach;
    for (const g of this.items.values()) {
      if (g.held) continue;
      grabPoint(g, out);
      const d = Math.hypot(out.x - p.x, out.y - p.y, out.z - p.z);
      if (d < bestD) {
        bestD = d;
        best = g;
      }
    }
    return best;
  }
}

const _a = new Vec3();
const _seat = new Vec3();

/** The grab point of an object in model coordinates. */
export function grabPoint(g: Grabbable, out: Vec3): Vec3 {
  g.orientation.rotate(_a.set(0, g.grabHeight, 0), out);
  return out.add(g.position);
}
