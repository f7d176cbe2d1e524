// The volumetric-flask kind: each stoppered flask (vol-flask.ts beside it). Op: invert (once: its
// colour lattices move half way to their mean). It counts the inversions since the start (the
// view draws each one) and saves them as the snapshot's `inversions`. Units: SI.

import { hasStopper, INVERSION_MIX } from './vol-flask';
import { codec, id } from '../codec';
import type { LabSnapshot } from '../../lab-snapshot';
import { type Apparatus, type ApparatusContext, type ApparatusKind, setShare, shareOf } from '../kind';
import type { InvertOp } from '../ops';

export class VolFlasks implements Apparatus {
  /** inversions of each stoppered flask since the start or the last reset */
  readonly inversions = new Map<string, number>();
  readonly ops = { invert: (o: InvertOp) => this.invert(o.container) };

  constructor(private readonly ctx: ApparatusContext) {}

  private invert(id: string): boolean {
    const world = this.ctx.world;
    if (!world.hasContainer(id)) return false;
    const c = world.container(id);
    if (!hasStopper(c.shape) || !(c.volume > 0)) return false;
    c.mixing.blend(INVERSION_MIX);
    this.inversions.set(id, (this.inversions.get(id) ?? 0) + 1);
    return true;
  }

  private get flasks(): string[] {
    return this.ctx.world.containers.filter((c) => hasStopper(c.shape)).map((c) => c.id);
  }

  snapshot(into: LabSnapshot): void {
    const flasks = this.flasks;
    if (!flasks.length) return;
    const o: Record<string, number> = Object.create(null);
    for (const id of flasks) o[id] = this.inversions.get(id) ?? 0;
    setShare(into, 'inversions', o);
  }

  /** The saved counts; a save from before they were saved leaves them as they are. */
  restore(from: LabSnapshot): void {
    const saved = shareOf(from, 'inversions');
    if (typeof saved !== 'object' || saved === null) return;
    this.inversions.clear();
    for (const id of this.flasks) {
      const n = (saved as Record<string, unknown>)[id];
      if (typeof n === 'number' && Number.isFinite(n) && n > 0) this.inversions.set(id, Math.floor(n));
    }
  }
}

export const volFlasks: ApparatusKind<VolFlasks> = {
  name: 'vol-flasks',
  codecs: [codec<InvertOp>(12, 'invert', (o, index) => [index(o.container)], (a, name) => ({ op: 'invert', container: id(a, 0, name) }))],
  create: (ctx) => new VolFlasks(ctx),
};
