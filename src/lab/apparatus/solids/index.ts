// The solids kind: the bodies the bench starts with — ice cubes, marble chips, zinc granules,
// stir bars (the world's rigid solids, src/liquid/solids; solids.ts beside it). Ops:
// drop-solid (let go just over a glass's mouth), release-solid (a held body let go, falling with
// the speed it moved at); holding one is the model's pose op. Ice melts into the bench's water,
// at 0 °C and less the latent heat it took from the liquid (heat.ts). The bodies are saved with
// the world; its section of the report is `solids`. Units: SI inside; mm, g, mL in the report.

import type { Quat } from '../../../liquid/math/quat';
import type { Vec3 } from '../../../liquid/math/vec3';
import { LATENT_HEAT } from '../../../liquid/solids/melt';
import { MELT_WATER_DENSITY } from '../../../liquid/solids/kinds';
import { RHO_CP, ROOM_TEMPERATURE_C } from '../../heat';
import { solidsReport } from './solids';
import { codec, id } from '../codec';
import type { Apparatus, ApparatusContext, ApparatusKind } from '../kind';
import type { DropSolidOp, ReleaseSolidOp } from '../ops';

export class Solids implements Apparatus {
  readonly ops = {
    'drop-solid': (o: DropSolidOp) => this.dropInto(o.solid, o.into),
    'release-solid': (o: ReleaseSolidOp) => this.release(o.solid),
  };

  constructor(private readonly ctx: ApparatusContext) {
    const { world, chemistry, bench } = ctx;
    const melt = world.solids.meltConc;
    melt.set(ctx.tapWater);
    if (bench.heat) melt[bench.heat.index] += RHO_CP * (0 - ROOM_TEMPERATURE_C) - LATENT_HEAT * MELT_WATER_DENSITY;
    const heatOf = world.containers.map((c) => chemistry.containers.find((cc) => cc.container === c)?.heat ?? null);
    world.solids.heat = { temperature: (i) => heatOf[i]?.temperature_C ?? ROOM_TEMPERATURE_C };
    for (const s of ctx.spec.solids ?? []) world.addSolid({ id: s.id, kind: s.kind, size: s.size, position: s.position, orientation: s.orientation });
  }

  private dropInto(solid: string, into: string): boolean {
    const world = this.ctx.world;
    const b = world.solids.body(solid);
    if (!b?.present || !world.hasContainer(into)) return false;
    world.solids.dropInto(b, world.containers.indexOf(world.container(into)));
    return true;
  }

  private release(solid: string): boolean {
    const b = this.ctx.world.solids.body(solid);
    if (!b) return false;
    this.ctx.world.solids.release(b);
    return true;
  }

  pose(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): boolean {
    const b = this.ctx.world.solids.body(id);
    if (!b) return false;
    this.ctx.world.solids.hold(b, position, orientation);
    return true;
  }

  poseOf(id: string, position: Vec3, orientation: Quat): boolean {
    const b = this.ctx.world.solids.body(id);
    if (!b) return false;
    this.ctx.world.solids.worldPose(b, position, orientation);
    return true;
  }

  report(): Record<string, unknown> {
    return { solids: solidsReport(this.ctx.world) };
  }
}

export const solids: ApparatusKind<Solids> = {
  name: 'solids',
  codecs: [
    codec<DropSolidOp>(
      20,
      'drop-solid',
      (o, index) => [index(o.solid), index(o.into)],
      (a, name) => ({ op: 'drop-solid', solid: id(a, 0, name), into: id(a, 1, name) }),
    ),
    codec<ReleaseSolidOp>(21, 'release-solid', (o, index) => [index(o.solid)], (a, name) => ({ op: 'release-solid', solid: id(a, 0, name) })),
  ],
  create: (ctx) => new Solids(ctx),
};
