// The hot-plate kind: each plate's magnetic stirrer (stirrers.ts beside it) and heater
// (hotplate.ts). Ops: stirrer (rpm), hotplate (a setting in °C, or off). Before
// the world's step the stirrers tell the world which glass stands on a running plate; after it
// the tops follow their settings and heat the glasses standing on them. Its shares of the
// snapshot are `stirrers` and `hotplates`, its section of the report `hotplates`. Units: SI
// inside, °C, rpm.

import { Heaters } from './hotplate';
import { Stirrers } from './stirrers';
import { codec, id, num } from '../codec';
import type { LabSnapshot } from '../../lab-snapshot';
import type { Apparatus, ApparatusContext, ApparatusKind } from '../kind';
import type { HotplateOp, StirrerOp } from '../ops';

export class Hotplates implements Apparatus {
  readonly stirrers: Stirrers;
  readonly heaters: Heaters;
  readonly ops = {
    stirrer: (o: StirrerOp) => this.stirrers.set(o.plate, o.rpm),
    hotplate: (o: HotplateOp) => (o.set_C === null || typeof o.set_C === 'number') && this.heaters.set(o.plate, o.set_C),
  };
  readonly steps = {
    'before-world': () => {
      if (this.ctx.world.solids.bodies.length) this.stirrers.apply(this.ctx.world);
    },
    'after-world': () => this.heaters.step(this.ctx.chemistry),
  };

  constructor(private readonly ctx: ApparatusContext) {
    this.stirrers = new Stirrers(ctx.spec.plates ?? []);
    this.heaters = new Heaters(ctx.spec.plates ?? [], ctx.world.dt);
  }

  snapshot(into: LabSnapshot): void {
    const stir = this.stirrers.snapshot();
    if (stir) into.stirrers = stir;
    const heat = this.heaters.snapshot();
    if (heat) into.hotplates = heat;
  }

  restore(from: LabSnapshot): void {
    this.stirrers.restore(from.stirrers as Record<string, unknown> | undefined);
    this.heaters.restore(from.hotplates);
  }

  report(): Record<string, unknown> {
    return { hotplates: this.heaters.report(this.ctx.chemistry) };
  }
}

export const hotplates: ApparatusKind<Hotplates> = {
  name: 'hotplates',
  codecs: [
    codec<StirrerOp>(22, 'stirrer', (o, index) => [index(o.plate), o.rpm], (a, name) => ({ op: 'stirrer', plate: id(a, 0, name), rpm: num(a, 1) })),
    codec<HotplateOp>(
      14,
      'hotplate',
      (o, index) => [index(o.plate), o.set_C],
      (a, name) => ({ op: 'hotplate', plate: id(a, 0, name), set_C: a[1] === null ? null : num(a, 1) }),
    ),
  ],
  create: (ctx) => new Hotplates(ctx),
};
