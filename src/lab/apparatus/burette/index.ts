// The burette kind: each glass with a stopcock (the Burette object and its orifice law,
// burette.ts beside it). Op: stopcock (turned to 0 closed … 1 open). Before the world's step an
// opened burette runs out of its tip, drop by drop or as a stream. Its share of the snapshot is
// `stopcocks` (opening, the hanging drop, drops fallen). Units: SI (m, m³, s).

import { Vec3 } from '../../../liquid/math/vec3';
import { BURETTE_DROP_SPEED, BURETTE_TIP_BELOW, Burette } from './burette';
import type { LabSnapshot } from '../../lab-snapshot';
import { codec, id, num } from '../codec';
import type { Apparatus, ApparatusContext, ApparatusKind } from '../kind';
import type { StopcockOp } from '../ops';

const _p = new Vec3();
const _v = new Vec3();
const _s = new Vec3();

export class Burettes implements Apparatus {
  /** by the burette's container id */
  readonly burettes = new Map<string, Burette>();
  readonly ops = { stopcock: (o: StopcockOp) => this.set(o.burette, o.open) };
  readonly steps = { 'before-world': () => this.run() };

  constructor(private readonly ctx: ApparatusContext) {
    for (const c of ctx.world.containers) if (c.shape.stopcock) this.burettes.set(c.id, new Burette(c.id));
  }

  private set(id: string, open: number): boolean {
    const b = this.burettes.get(id);
    if (!b || !Number.isFinite(open)) return false;
    b.open = Math.max(0, Math.min(1, open));
    return true;
  }

  private run(): void {
    const dt = this.ctx.world.dt;
    for (const b of this.burettes.values()) if (b.open > 0) this.runOne(b, dt);
  }

  /** The orifice law on the head above the tip; drops or a stream from the tip. */
  private runOne(b: Burette, dt: number): void {
    const world = this.ctx.world;
    const c = world.container(b.id);
    const tip = c.toWorld(_s.set(0, -BURETTE_TIP_BELOW, 0), _p);
    const surface = c.toWorld(_s.set(0, c.level, 0), _v);
    const h = c.volume > 0 ? surface.y - tip.y : 0;
    const out = b.advance(h, dt, c.volume, world.gravity);
    if (!(out > 0)) return;
    const speed = b.dripping ? BURETTE_DROP_SPEED : Math.min(1, 0.97 * Math.sqrt(2 * world.gravity * Math.max(0, h)));
    b.left(world.dispense(b.id, out, tip, _v.set(0, -speed, 0)));
  }

  snapshot(into: LabSnapshot): void {
    if (!this.burettes.size) return;
    into.stopcocks = Object.create(null) as NonNullable<LabSnapshot['stopcocks']>;
    for (const b of this.burettes.values()) into.stopcocks[b.id] = { open: b.open, pendant: b.pendant, drops: b.drops };
  }

  restore(from: LabSnapshot): void {
    const saved = from.stopcocks;
    const ok = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x) && x >= 0;
    for (const b of this.burettes.values()) {
      const st = saved?.[b.id];
      b.open = st && ok(st.open) ? Math.min(1, st.open) : 0;
      b.pendant = st && ok(st.pendant) ? Math.min(st.pendant, this.ctx.world.container(b.id).volume) : 0;
      b.drops = st && ok(st.drops) ? Math.floor(st.drops) : 0;
      // the last step's flow is the next step's to work out (a closed stopcock never does)
      b.flow = 0;
      b.dripping = true;
    }
  }
}

export const burettes: ApparatusKind<Burettes> = {
  name: 'burettes',
  codecs: [
    codec<StopcockOp>(
      7,
      'stopcock',
      (o, index) => [index(o.burette), o.open],
      (a, name) => ({ op: 'stopcock', burette: id(a, 0, name), open: num(a, 1) }),
    ),
  ],
  create: (ctx) => new Burettes(ctx),
};
