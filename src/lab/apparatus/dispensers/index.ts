// The dispensers kind: dropper bottles and wash bottles (the objects in dispensers.ts beside it).
// Ops: drop (one drop at the dropper's tip), squeeze (a wash bottle squirts WASH_SQUIRT_RATE
// every step while squeezed, before the world's step). Their poses are set through the model's
// pose op and saved in the snapshot's `dispensers` (where a reset puts them back); a squeeze is
// a hand held down, never saved: a restored bottle is let go. Units: SI (m, m³, m³/s).

import { Quat } from '../../../liquid/math/quat';
import { Vec3 } from '../../../liquid/math/vec3';
import { DEFAULT_DROP_VOLUME, Dropper, WASH_SQUIRT_RATE, WashBottle } from './dispensers';
import { codec, id } from '../codec';
import type { LabSnapshot } from '../../lab-snapshot';
import { type Apparatus, type ApparatusContext, type ApparatusKind, setShare, shareOf } from '../kind';
import { type DropOp, isNumbers, type SqueezeOp } from '../ops';

export interface DispensersSnapshot {
  [id: string]: { position: number[]; orientation: number[] };
}

const _p = new Vec3();
const _v = new Vec3();
const _q = new Quat();

export class Dispensers implements Apparatus {
  readonly droppers = new Map<string, Dropper>();
  readonly washBottles = new Map<string, WashBottle>();
  readonly ops = {
    drop: (o: DropOp) => this.drop(o.dropper),
    squeeze: (o: SqueezeOp) => this.squeeze(o.id, o.on),
  };
  readonly steps = { 'before-world': () => this.squirt() };

  constructor(private readonly ctx: ApparatusContext) {
    const concOf = ctx.bench.concOf;
    for (const d of ctx.spec.droppers) {
      const dropper = new Dropper(d.id, concOf.get(d.id)!, d.dropVolume ?? DEFAULT_DROP_VOLUME);
      if (d.position) dropper.setPose(d.position, d.orientation ?? new Quat());
      this.droppers.set(d.id, dropper);
    }
    for (const w of ctx.spec.washBottles ?? []) {
      const bottle = new WashBottle(w.id, ctx.tapWater);
      bottle.setPose(w.position, w.orientation ?? new Quat());
      this.washBottles.set(w.id, bottle);
    }
  }

  private get(id: string): Dropper | WashBottle | undefined {
    return this.droppers.get(id) ?? this.washBottles.get(id);
  }

  private drop(dropperId: string): boolean {
    const d = this.droppers.get(dropperId);
    if (!d) return false;
    this.ctx.world.emit(d.dropPoint(_p), d.dropVelocity(_v), d.dropVolume, d.conc);
    this.ctx.dropped(dropperId, d.dropVolume * 1e6);
    return true;
  }

  private squeeze(id: string, on: unknown): boolean | null {
    const w = this.washBottles.get(id);
    if (!w || typeof on !== 'boolean') return false;
    if (w.squeezing === on) return null;
    w.squeezing = on;
    return true;
  }

  private squirt(): void {
    const dt = this.ctx.world.dt;
    for (const w of this.washBottles.values()) if (w.squeezing) this.ctx.world.emit(w.nozzle(_p), w.squirtVelocity(_v), WASH_SQUIRT_RATE * dt, w.conc);
  }

  pose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): boolean {
    const d = this.get(id);
    if (!d) return false;
    d.setPose(position, orientation);
    return true;
  }

  poseOf(id: string, position: Vec3, orientation: Quat): boolean {
    const d = this.get(id);
    if (!d) return false;
    position.copy(d.position);
    orientation.copy(d.orientation);
    return true;
  }

  snapshot(into: LabSnapshot): void {
    if (!this.droppers.size && !this.washBottles.size) return;
    const o: DispensersSnapshot = Object.create(null);
    for (const d of [...this.droppers.values(), ...this.washBottles.values()]) {
      const p = d.position;
      const q = d.orientation;
      o[d.id] = { position: [p.x, p.y, p.z], orientation: [q.x, q.y, q.z, q.w] };
    }
    setShare(into, 'dispensers', o);
  }

  /** the wash bottles squeezed now */
  held(): string[] {
    return [...this.washBottles.values()].filter((w) => w.squeezing).map((w) => w.id);
  }

  hold(held: unknown): void {
    const on = new Set(Array.isArray(held) ? held : []);
    for (const w of this.washBottles.values()) w.squeezing = on.has(w.id);
  }

  /** Squeezes let go; saved poses put back (a save from before poses were saved leaves them where they are). */
  restore(from: LabSnapshot): void {
    for (const w of this.washBottles.values()) w.squeezing = false;
    const saved = shareOf(from, 'dispensers');
    if (typeof saved !== 'object' || saved === null) return;
    for (const [id, s] of Object.entries(saved as Record<string, { position?: unknown; orientation?: unknown }>)) {
      const d = this.get(id);
      if (!d || !s || !isNumbers(s.position, 3) || !isNumbers(s.orientation, 4)) continue;
      const [x, y, z] = s.position;
      const [qx, qy, qz, qw] = s.orientation;
      if (!Number.isFinite(x + y + z + qx + qy + qz + qw)) continue;
      d.setPose(_p.set(x, y, z), _q.set(qx, qy, qz, qw));
    }
  }
}

export const dispensers: ApparatusKind<Dispensers> = {
  name: 'dispensers',
  codecs: [
    codec<DropOp>(
      3,
      'drop',
      (o, index) => [index(o.dropper)],
      (a, name) => ({ op: 'drop', dropper: id(a, 0, name) }),
    ),
    codec<SqueezeOp>(
      4,
      'squeeze',
      (o, index) => [index(o.id), o.on ? 1 : 0],
      (a, name) => ({ op: 'squeeze', id: id(a, 0, name), on: a[1] === 1 }),
    ),
  ],
  create: (ctx) => new Dispensers(ctx),
};
