// The tap kind: the bench's faucet (the world's faucet TAP_ID, ../dispensers/dispensers.ts). Op: tap
// (on or off, and a new rate in m³/s). The faucet's state is the world's, so it is saved with
// the world's snapshot. Units: SI (m³/s).

import { TAP_ID } from '../dispensers/dispensers';
import { codec, num } from '../codec';
import type { Apparatus, ApparatusContext, ApparatusKind } from '../kind';
import type { TapOp } from '../ops';

export class Tap implements Apparatus {
  readonly ops = { tap: (o: TapOp) => this.set(o.on, o.flow ?? undefined) };

  constructor(private readonly ctx: ApparatusContext) {}

  private set(on: unknown, flow: number | undefined): boolean {
    if (typeof on !== 'boolean' || (flow !== undefined && !(Number.isFinite(flow) && flow >= 0))) return false;
    this.ctx.world.setFaucet(TAP_ID, on, flow);
    return true;
  }

  get on(): boolean {
    return this.ctx.world.faucetStates().some((f) => f.id === TAP_ID && f.on);
  }
}

export const tap: ApparatusKind<Tap> = {
  name: 'tap',
  codecs: [
    codec<TapOp>(
      2,
      'tap',
      (o, index) => [index(TAP_ID), o.on ? 1 : 0, o.flow ?? null],
      (a, name) => {
        name(a[0] as number);
        return { op: 'tap', on: a[1] === 1, flow: a[2] === null || a[2] === undefined ? null : num(a, 2) };
      },
    ),
  ],
  create: (ctx) => new Tap(ctx),
};
