// The gas kind: the delivery tubes and each glass's gas account (src/lab/lab-chemistry.ts,
// container-kinetics.ts). Op: gas-tube (the gas a glass releases led into another's liquid, or
// the tube taken out). Its shares of the snapshot: `gas` (per glass and gas, mol in the air above
// it and mol released in all) and `tubes` (where each glass's tube leads); both only on a bench
// whose liquids can release a gas. Units: mol.

import type { LabSnapshot } from '../../lab-snapshot';
import { codec, id } from '../codec';
import { type Apparatus, type ApparatusContext, type ApparatusKind, setShare, shareOf } from '../kind';
import type { GasTubeOp } from '../ops';

export class Gas implements Apparatus {
  readonly ops = { 'gas-tube': (o: GasTubeOp) => (o.into === null || typeof o.into === 'string') && this.ctx.chemistry.setTube(o.from, o.into) };

  constructor(private readonly ctx: ApparatusContext) {
    for (const c of ctx.spec.containers) if (c.gasTo) ctx.chemistry.setTube(c.id, c.gasTo);
  }

  private get gases(): boolean {
    return !!this.ctx.chemistry.rates?.gases.length;
  }

  snapshot(into: LabSnapshot): void {
    if (!this.gases) return;
    const chem = this.ctx.chemistry;
    into.gas = Object.create(null) as NonNullable<LabSnapshot['gas']>;
    for (const cc of chem.containers) if (cc.kinetics) into.gas[cc.container.id] = cc.kinetics.snapshot();
    const tubes: Record<string, string | null> = Object.create(null);
    for (const cc of chem.containers) tubes[cc.container.id] = chem.tubeOf(cc.container.id);
    setShare(into, 'tubes', tubes);
  }

  /** The accounts (missing: none released); the tubes where saved (a save from before tubes were saved leaves them as they are). */
  restore(from: LabSnapshot): void {
    const chem = this.ctx.chemistry;
    const gas = from.gas;
    for (const cc of chem.containers) {
      cc.kinetics?.reset();
      cc.kinetics?.restore(gas && typeof gas === 'object' ? gas[cc.container.id] : undefined);
    }
    const tubes = shareOf(from, 'tubes');
    if (typeof tubes !== 'object' || tubes === null) return;
    for (const c of this.ctx.world.containers) {
      const into = (tubes as Record<string, unknown>)[c.id];
      chem.setTube(c.id, typeof into === 'string' ? into : null);
    }
  }
}

export const gas: ApparatusKind<Gas> = {
  name: 'gas',
  codecs: [
    codec<GasTubeOp>(
      13,
      'gas-tube',
      (o, index) => [index(o.from), o.into === null ? -1 : index(o.into)],
      (a, name) => ({ op: 'gas-tube', from: id(a, 0, name), into: a[1] === -1 ? null : id(a, 1, name) }),
    ),
  ],
  create: (ctx) => new Gas(ctx),
};
