// The pipette kind: each volumetric pipette with its filler (pipette.ts beside it). Op: suction
// (the filler's mode). Before the world's step the filler draws from the glass the tip is in,
// or the pipette delivers freely through its tip. A mode is a hand on the filler, never saved:
// a restored pipette holds. Units: SI (m, m³, s).

import { Vec3 } from '../../../liquid/math/vec3';
import { PIPETTE_DRAW_RATE, Pipette, pipetteOutflow, SUCTION_MODES } from './pipette';
import { codec, id } from '../codec';
import type { Apparatus, ApparatusContext, ApparatusKind } from '../kind';
import type { SuctionOp } from '../ops';

const _p = new Vec3();
const _v = new Vec3();
const _s = new Vec3();

export class Pipettes implements Apparatus {
  /** by the pipette's container id */
  readonly pipettes = new Map<string, Pipette>();
  readonly ops = { suction: (o: SuctionOp) => this.set(o.pipette, o.mode) };
  readonly steps = { 'before-world': () => this.run() };

  constructor(private readonly ctx: ApparatusContext) {
    for (const c of ctx.world.containers) {
      const sc = c.shape.scale;
      if (c.shape.kind === 'pipette' && sc?.direction === 'mark') this.pipettes.set(c.id, new Pipette(c.id, sc.zero, sc.zero - sc.range));
    }
  }

  private set(id: string, mode: Pipette['mode']): boolean {
    const p = this.pipettes.get(id);
    if (!p || !SUCTION_MODES.includes(mode)) return false;
    p.mode = mode;
    return true;
  }

  private run(): void {
    const dt = this.ctx.world.dt;
    for (const p of this.pipettes.values()) if (p.mode !== 'hold') this.runOne(p, dt);
  }

  private runOne(p: Pipette, dt: number): void {
    const world = this.ctx.world;
    const c = world.container(p.id);
    const tip = c.toWorld(_s.set(0, 0, 0), _p);
    if (p.mode === 'release') {
      const out = Math.min(c.volume - p.residue, pipetteOutflow(c.level * c.up.y, world.gravity) * dt);
      if (out > 1e-15) world.dispense(p.id, out, tip.add(_s.set(0, -0.003, 0)), _v.set(0, -0.2, 0));
      return;
    }
    let want = PIPETTE_DRAW_RATE * dt;
    if (p.mode === 'to-mark') {
      want = Math.min(want, p.markVolume - c.volume);
      if (!(want > 1e-15)) {
        p.mode = 'hold';
        return;
      }
    }
    for (const src of world.containers) {
      if (src === c || src.volume <= 0) continue;
      const l = src.toLocal(tip, _v);
      if (l.y > 0 && l.y < src.planeOffset / Math.max(0.2, src.up.y) && l.x * l.x + l.z * l.z < src.shape.profile.radiusAt(l.y) ** 2) {
        world.transfer(src.id, p.id, want);
        return;
      }
    }
  }

  restore(): void {
    for (const p of this.pipettes.values()) p.mode = 'hold';
  }

  held(): Record<string, Pipette['mode']> {
    const o: Record<string, Pipette['mode']> = {};
    for (const p of this.pipettes.values()) o[p.id] = p.mode;
    return o;
  }

  hold(held: unknown): void {
    const o = (held ?? {}) as Record<string, unknown>;
    for (const p of this.pipettes.values()) {
      const m = o[p.id] as Pipette['mode'];
      if (SUCTION_MODES.includes(m)) p.mode = m;
    }
  }
}

export const pipettes: ApparatusKind<Pipettes> = {
  name: 'pipettes',
  codecs: [
    codec<SuctionOp>(
      8,
      'suction',
      (o, index) => [index(o.pipette), SUCTION_MODES.indexOf(o.mode)],
      (a, name) => {
        const mode = SUCTION_MODES[a[1] as number];
        if (mode === undefined) throw new Error(`suction mode ${a[1]} is not one of ${SUCTION_MODES.length}`);
        return { op: 'suction', pipette: id(a, 0, name), mode };
      },
    ),
  ],
  create: (ctx) => new Pipettes(ctx),
};
