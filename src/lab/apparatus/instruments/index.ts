// The instruments kind: the bench's pH meters, probe thermometers and pads of pH strips (the
// objects in src/lab/instruments/). Ops: probe (a probe into a glass at (x, h) m, or into its
// holder), calibrate (a meter against a buffer), dip (a fresh strip into a glass). After the
// chemistry's step the meters sample the liquid at their tips. Its share of the snapshot is
// `instruments`, its section of the report `instruments`. Units: SI inside; pH, °C at the report.

import { ROOM_TEMPERATURE_C } from '../../heat';
import { Instruments } from '../../instruments/instruments';
import { codec, id, num } from '../codec';
import type { LabSnapshot } from '../../lab-snapshot';
import type { Apparatus, ApparatusContext, ApparatusKind } from '../kind';
import type { CalibrateOp, DipOp, ProbeOp } from '../ops';

export class InstrumentsApparatus implements Apparatus {
  readonly instruments: Instruments;
  readonly ops = {
    probe: (o: ProbeOp) => (o.container === null || typeof o.container === 'string') && this.instruments.probe(o.instrument, o.container, o.x, o.h),
    calibrate: (o: CalibrateOp) => this.calibrate(o.meter, o.buffer),
    dip: (o: DipOp) => this.instruments.dip(o.strips, o.container),
  };
  readonly steps = { 'after-chemistry': () => this.instruments.step() };

  constructor(ctx: ApparatusContext) {
    this.instruments = new Instruments(ctx.spec.instruments ?? [], ctx.world, ctx.bench.primaries);
    this.instruments.temperatureOf = (id) => ctx.chemistry.container(id).heat?.temperature_C ?? ROOM_TEMPERATURE_C;
  }

  /** False for an unknown meter, a pH outside 0..14, or a second buffer too close to the first. */
  private calibrate(id: string, buffer: number): boolean {
    const m = this.instruments.meters.get(id);
    if (!m || !(Number.isFinite(buffer) && buffer >= 0 && buffer <= 14)) return false;
    return m.calibrate(buffer);
  }

  snapshot(into: LabSnapshot): void {
    const inst = this.instruments.snapshot();
    if (inst) into.instruments = inst;
  }

  /** The saved instruments; a probe saved in its holder also keeps the tip it was saved with (for a reset: the built one). */
  restore(from: LabSnapshot): void {
    this.instruments.restore(from.instruments);
    const saved = from.instruments;
    const tip = (p: { in: string | null; x: number; h: number }, s: { x?: unknown; h?: unknown } | undefined) => {
      if (p.in !== null || !s || typeof s.x !== 'number' || typeof s.h !== 'number' || !Number.isFinite(s.x) || !Number.isFinite(s.h)) return;
      p.x = s.x;
      p.h = s.h;
    };
    for (const m of this.instruments.meters.values()) tip(m, saved?.meters?.[m.id]);
    for (const t of this.instruments.thermometers.values()) tip(t, saved?.thermometers?.[t.id]);
  }

  report(): Record<string, unknown> {
    return { instruments: this.instruments.report() };
  }
}

export const instruments: ApparatusKind<InstrumentsApparatus> = {
  name: 'instruments',
  codecs: [
    codec<ProbeOp>(
      9,
      'probe',
      (o, index) => [index(o.instrument), o.container === null ? -1 : index(o.container), o.x, o.h],
      (a, name) => ({ op: 'probe', instrument: id(a, 0, name), container: a[1] === -1 ? null : id(a, 1, name), x: num(a, 2), h: num(a, 3) }),
    ),
    codec<CalibrateOp>(
      10,
      'calibrate',
      (o, index) => [index(o.meter), o.buffer],
      (a, name) => ({ op: 'calibrate', meter: id(a, 0, name), buffer: num(a, 1) }),
    ),
    codec<DipOp>(
      11,
      'dip',
      (o, index) => [index(o.strips), index(o.container)],
      (a, name) => ({ op: 'dip', strips: id(a, 0, name), container: id(a, 1, name) }),
    ),
  ],
  create: (ctx) => new InstrumentsApparatus(ctx),
};
