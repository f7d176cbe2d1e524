// The funnel kind: each funnel on the bench (funnel.ts beside it). No ops of its own — it is
// posed, and set down in a narrow glass's mouth where `seatOf` says. Before the world's step
// its liquid runs out through its stem by the orifice law on the head above the stem's end.
// Nothing to save beyond the world's liquid. Units: SI (m, m³, s).

import { Vec3 } from '../../../liquid/math/vec3';
import { orificeOutflow } from '../../../liquid/volumetric/delivery';
import { FUNNEL_STEM_BORE } from '../../../liquid/volumetric/glassware';
import { funnelHead, funnelSeat, isFunnel } from './funnel';
import type { Apparatus, ApparatusContext, ApparatusKind } from '../kind';

const _p = new Vec3();
const _v = new Vec3();
const _s = new Vec3();

export class Funnels implements Apparatus {
  /** the funnels' container ids */
  readonly funnels: string[] = [];
  readonly steps = { 'before-world': () => this.run() };

  constructor(private readonly ctx: ApparatusContext) {
    for (const c of ctx.world.containers) if (isFunnel(c.shape)) this.funnels.push(c.id);
  }

  /** Where a funnel set down at (x, z) stands: in the mouth of the narrow glass under it, into `out`; null for anything else, or no such glass. */
  seatOf(id: string, x: number, z: number, out: Vec3): Vec3 | null {
    if (!this.funnels.includes(id)) return null;
    const world = this.ctx.world;
    return funnelSeat(world.container(id).shape, world.containers, x, z, out);
  }

  private run(): void {
    const dt = this.ctx.world.dt;
    for (const id of this.funnels) this.runOne(id, dt);
  }

  /** What the stem lets through under the head of the funnel's liquid: a stream from the stem's end. */
  private runOne(id: string, dt: number): void {
    const world = this.ctx.world;
    const c = world.container(id);
    if (!(c.volume > 0)) return;
    const tip = c.toWorld(_s.set(0, 0, 0), _p);
    const surface = c.toWorld(_s.set(0, c.level, 0), _v).y;
    const h = funnelHead(c, world.containers, tip, surface);
    const out = Math.min(c.volume, orificeOutflow(FUNNEL_STEM_BORE, h, world.gravity) * dt);
    if (!(out > 1e-15)) return;
    const speed = Math.min(1.5, 0.97 * Math.sqrt(2 * world.gravity * h));
    c.toWorld(_s.set(0, -0.002, 0), _p);
    world.dispense(id, out, _p, _v.set(0, -speed, 0));
  }
}

export const funnels: ApparatusKind<Funnels> = { name: 'funnels', create: (ctx) => new Funnels(ctx) };
