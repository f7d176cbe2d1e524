// The bench's instruments as model objects: pH meters (ph-meter.ts), probe
// thermometers (thermometer.ts) and pads of pH test strips (ph-strip.ts), stepped by the lab
// model after the chemistry, saved in its snapshots and read into its typed report; each
// container's balance reading is in the report too (balance.ts). Inputs come only through
// LabModel (setProbe, calibrateMeter, dip). Units: SI inside; pH, °C, g, mm at the report.

import type { LiquidWorld } from '../../liquid/world';
import type { PrimaryTable } from '../primaries';
import { LocalMixture } from './local-mixture';
import { type CalibrationPoint, PH_SAMPLE_STEPS, PhMeter } from './ph-meter';
import { PhStrips, STRIP_DEPTH } from './ph-strip';
import { ROOM_TEMPERATURE_C, Thermometer } from './thermometer';

export const INSTRUMENT_KINDS = ['ph-meter', 'thermometer', 'ph-strips'] as const;
export type InstrumentKind = (typeof INSTRUMENT_KINDS)[number];

export interface InstrumentSpec {
  id: string;
  kind: InstrumentKind;
  /** the seed of a pH meter's electrode error (default 1) */
  seed?: number;
}

/** the probe's default tip height above the inside bottom, m */
export const PROBE_DEFAULT_HEIGHT = 0.008;

export interface InstrumentsSnapshot {
  meters?: Record<string, { in: string | null; lastIn?: string | null; x: number; h: number; electrode: number; local: number | null; points: CalibrationPoint[] }>;
  thermometers?: Record<string, { in: string | null; x: number; h: number; value?: number }>;
  strips?: Record<string, { in: string | null; pH: number | null; used: number }>;
}

export interface PhMeterReport {
  /** the glass the probe is in, or null */
  in: string | null;
  /** the glass it was in last (where the held reading is from), or null */
  last_in: string | null;
  /** what the display shows, pH to 0.01 (with the probe back in its holder it holds the last reading) */
  pH: number;
  /** the uncorrected electrode reading, pH */
  raw_pH: number;
  /** the true pH of the liquid at the tip when last sampled (for teachers and tests; null: no liquid there yet) */
  local_pH: number | null;
  /** calibration points taken (0, 1 or 2) and their buffers */
  calibrated: number;
  buffers: number[];
  /** the tip's position in the glass: offset from the axis and height above the inside bottom, mm */
  tip_mm: [number, number];
}

export interface InstrumentsReport {
  ph_meters: Record<string, PhMeterReport>;
  thermometers: Record<string, { in: string | null; temperature_C: number }>;
  ph_strips: Record<string, { in: string | null; pH: number | null; color: string; chart_pH: number | null; used: number }>;
}

const round = (v: number, d: 1 | 2 | 3) => {
  const f = d === 1 ? 10 : d === 2 ? 100 : 1000;
  return Math.round(v * f) / f;
};

export class Instruments {
  readonly meters = new Map<string, PhMeter>();
  readonly thermometers = new Map<string, Thermometer>();
  readonly strips = new Map<string, PhStrips>();
  private readonly local: LocalMixture;
  /** the liquid's temperature in a glass, °C (the lab's heat, heat.ts; default: the room's) */
  temperatureOf: (container: string) => number = () => ROOM_TEMPERATURE_C;

  constructor(
    specs: readonly InstrumentSpec[],
    readonly world: LiquidWorld,
    table: PrimaryTable,
  ) {
    this.local = new LocalMixture(table, world.latticeChannels);
    for (const s of specs) {
      if (s.kind === 'ph-meter') this.meters.set(s.id, new PhMeter(s.id, s.seed ?? 1, world.dt));
      else if (s.kind === 'thermometer') this.thermometers.set(s.id, new Thermometer(s.id, world.dt));
      else this.strips.set(s.id, new PhStrips(s.id));
    }
  }

  has(id: string): boolean {
    return this.meters.has(id) || this.thermometers.has(id) || this.strips.has(id);
  }

  /** Puts a probe (meter or thermometer) into glass `container` at (x, h), or back in its holder (null). */
  probe(id: string, container: string | null, x: number, h: number): boolean {
    const p = this.meters.get(id) ?? this.thermometers.get(id);
    if (!p || !Number.isFinite(x) || !Number.isFinite(h)) return false;
    if (container !== null && !this.world.hasContainer(container)) return false;
    if (container === null) {
      p.in = null;
      return true;
    }
    const prof = this.world.container(container).shape.profile;
    p.in = container;
    if (p instanceof PhMeter) p.lastIn = container;
    p.h = Math.max(0, Math.min(prof.height, h));
    const r = prof.radiusAt(p.h) * 0.9;
    p.x = Math.max(-r, Math.min(r, x));
    if (p instanceof PhMeter) p.sampleIn = 0;
    return true;
  }

  /** Dips a fresh strip of pad `id` into glass `container`; false for an unknown pad or glass, or one with no liquid. */
  dip(id: string, container: string): boolean {
    const s = this.strips.get(id);
    if (!s || !this.world.hasContainer(container)) return false;
    const c = this.world.container(container);
    const pH = this.local.pHAt(c, 0, Math.max(0, c.level - STRIP_DEPTH), this.temperatureOf(container));
    if (pH === null) return false;
    s.in = container;
    s.pH = pH;
    s.used++;
    return true;
  }

  /** After each world and chemistry step: the meters sample the liquid at their tips and their electrodes respond. */
  step(): void {
    for (const m of this.meters.values()) {
      if (m.in !== null && --m.sampleIn <= 0) {
        m.sampleIn = PH_SAMPLE_STEPS;
        m.local = this.local.pHAt(this.world.container(m.in), m.x, m.h, this.temperatureOf(m.in));
      }
      m.advance();
    }
    for (const t of this.thermometers.values()) {
      const c = t.in === null ? null : this.world.container(t.in);
      t.advance(c && c.volume > 0 && t.h <= c.level ? this.temperatureOf(c.id) : null);
    }
  }

  /** Everything back to how it was built (probes in their holders, calibrations cleared). */
  reset(): void {
    for (const m of this.meters.values()) {
      m.in = null;
      m.lastIn = null;
      m.local = null;
      m.electrode = 7;
      m.points = [];
    }
    for (const t of this.thermometers.values()) {
      t.in = null;
      t.value = ROOM_TEMPERATURE_C;
    }
    for (const s of this.strips.values()) {
      s.in = null;
      s.pH = null;
      s.used = 0;
    }
  }

  snapshot(): InstrumentsSnapshot | undefined {
    if (!this.meters.size && !this.thermometers.size && !this.strips.size) return undefined;
    const out: InstrumentsSnapshot = {};
    const rec = <T>() => Object.create(null) as Record<string, T>;
    if (this.meters.size) {
      out.meters = rec();
      for (const m of this.meters.values()) out.meters[m.id] = { in: m.in, lastIn: m.lastIn, x: m.x, h: m.h, electrode: m.electrode, local: m.local, points: m.points.map((p) => ({ ...p })) };
    }
    if (this.thermometers.size) {
      out.thermometers = rec();
      for (const t of this.thermometers.values()) out.thermometers[t.id] = { in: t.in, x: t.x, h: t.h, value: t.value };
    }
    if (this.strips.size) {
      out.strips = rec();
      for (const s of this.strips.values()) out.strips[s.id] = { in: s.in, pH: s.pH, used: s.used };
    }
    return out;
  }

  /** Restores saved instruments; anything missing or malformed goes back to its built state. */
  restore(raw: unknown): void {
    this.reset();
    if (typeof raw !== 'object' || raw === null) return;
    const o = raw as InstrumentsSnapshot;
    const num = (v: unknown, d: number) => (typeof v === 'number' && Number.isFinite(v) ? v : d);
    const glass = (v: unknown) => (typeof v === 'string' && this.world.hasContainer(v) ? v : null);
    for (const m of this.meters.values()) {
      const s = o.meters?.[m.id];
      if (!s) continue;
      this.probe(m.id, glass(s.in), num(s.x, 0), num(s.h, PROBE_DEFAULT_HEIGHT));
      m.lastIn = glass(s.lastIn) ?? m.in;
      m.electrode = Math.max(-2, Math.min(16, num(s.electrode, 7)));
      m.local = typeof s.local === 'number' && Number.isFinite(s.local) ? s.local : null;
      m.points = Array.isArray(s.points) ? s.points.slice(0, 2).filter((p) => Number.isFinite(p?.raw) && Number.isFinite(p?.buffer)).map((p) => ({ raw: p.raw, buffer: p.buffer })) : [];
      if (m.points.length === 2 && !(Math.abs(m.points[1].raw - m.points[0].raw) > 0)) m.points = [];
    }
    for (const t of this.thermometers.values()) {
      const s = o.thermometers?.[t.id];
      if (!s) continue;
      this.probe(t.id, glass(s.in), num(s.x, 0), num(s.h, PROBE_DEFAULT_HEIGHT));
      t.value = Math.max(-50, Math.min(500, num(s.value, ROOM_TEMPERATURE_C)));
    }
    for (const st of this.strips.values()) {
      const s = o.strips?.[st.id];
      if (!s) continue;
      st.in = glass(s.in);
      st.pH = typeof s.pH === 'number' && Number.isFinite(s.pH) ? s.pH : null;
      st.used = Math.max(0, Math.floor(num(s.used, 0)));
    }
  }

  report(): InstrumentsReport {
    const r: InstrumentsReport = { ph_meters: Object.create(null), thermometers: Object.create(null), ph_strips: Object.create(null) };
    for (const m of this.meters.values()) {
      r.ph_meters[m.id] = {
        in: m.in,
        last_in: m.lastIn,
        pH: round(m.reading, 2),
        raw_pH: round(m.raw, 2),
        local_pH: m.local === null ? null : round(m.local, 3),
        calibrated: m.points.length,
        buffers: m.points.map((p) => p.buffer),
        tip_mm: [round(m.x * 1e3, 2), round(m.h * 1e3, 2)],
      };
    }
    for (const t of this.thermometers.values()) r.thermometers[t.id] = { in: t.in, temperature_C: round(t.reading, 1) };
    for (const s of this.strips.values()) r.ph_strips[s.id] = { in: s.in, pH: s.pH === null ? null : round(s.pH, 2), color: s.color, chart_pH: s.chartPH, used: s.used };
    return r;
  }
}
