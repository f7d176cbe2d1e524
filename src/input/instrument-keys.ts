// The keyboard's keys for the instruments (the pH meter, strips and
// thermometer), pressed on a focused glass's button in the bench list (src/ui/bench-list.ts):
// - P puts the pH meter's probe into the focused glass (its tip 8 mm off the bottom, as the mouse
//   does); pressed on the glass it is in, it goes back to its holder;
// - K calibrates the meter against the standard buffer its probe is in (the stockroom's
//   buffer-*; two points at most, as the meter takes them);
// - M reads the meter and the thermometer aloud (pH to 0.01, its calibration points; °C);
// - U dips a fresh pH strip into the focused glass and says its colour and the chart's pH;
// - G puts the thermometer's probe into the focused glass, or back.
// What happened is said through `say` (the live region). Inputs go through the lab model's
// setProbe, calibrateMeter and dip (via the callbacks). pH, °C.

export interface InstrumentKeyActions {
  /** the bench's first pH meter, thermometer and pad of strips, or null */
  meter(): string | null;
  thermometer(): string | null;
  strips(): string | null;
  /** the glass a probe is in, or null */
  probeIn(id: string): string | null;
  setProbe(id: string, glass: string | null): boolean;
  /** the standard buffer's pH of a glass (its only part a stockroom buffer-*), or null */
  bufferOf(glass: string | null): number | null;
  calibrate(id: string, buffer: number): boolean;
  dip(strips: string, glass: string): boolean;
  /** the latest readings */
  meterReading(id: string): { pH: number; calibrated: number } | null;
  temperature(id: string): number | null;
  strip(id: string): { colour: string; chart_pH: number | null } | null;
  say(text: string, key?: string): void;
  /** resolves once the model has taken the inputs given so far (read its readings then) */
  settled(): Promise<void>;
  t(key: string, values?: Record<string, string | number>): string;
  nameOf(id: string): string;
  /** is `id` a glass (a container) */
  isGlass(id: string): boolean;
}

/** the keys, in the order Help lists them */
export const INSTRUMENT_KEYS = ['p', 'k', 'm', 'u', 'g'] as const;

export class InstrumentKeys {
  constructor(private readonly a: InstrumentKeyActions) {}

  /** A key on the focused object's button; true when it was one of the instruments' keys and handled. */
  key(focused: string, e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'altKey' | 'metaKey' | 'repeat'>): boolean {
    if (e.ctrlKey || e.altKey || e.metaKey || e.key.length !== 1) return false;
    const k = e.key.toLowerCase();
    if (!(INSTRUMENT_KEYS as readonly string[]).includes(k)) return false;
    const a = this.a;
    const t = a.t;
    const meter = a.meter();
    const thermo = a.thermometer();
    const strips = a.strips();
    if ((k === 'p' || k === 'k') && !meter) return this.none(t('a11y.noMeter'));
    if (k === 'g' && !thermo) return this.none(t('a11y.noThermometer'));
    if (k === 'u' && !strips) return this.none(t('a11y.noStrips'));
    if (k === 'm' && !meter && !thermo) return this.none(t('a11y.noMeter'));
    if (e.repeat) return true;
    const glass = a.isGlass(focused) ? focused : null;
    if (k === 'p' || k === 'g') {
      const id = (k === 'p' ? meter : thermo)!;
      const name = t(k === 'p' ? 'a11y.meterProbe' : 'a11y.thermometerProbe');
      if (glass && a.probeIn(id) === glass) {
        a.setProbe(id, null);
        a.say(t('a11y.probeBack', { name }), 'instrument');
      } else if (glass) {
        if (a.setProbe(id, glass)) a.say(t('a11y.probeIn', { name, target: a.nameOf(glass) }), 'instrument');
      } else a.say(t('a11y.notAGlass'), 'hint');
      return true;
    }
    if (k === 'k') {
      const b = a.bufferOf(a.probeIn(meter!));
      if (b === null) a.say(t('a11y.notInBuffer'), 'hint');
      else if (a.calibrate(meter!, b)) void a.settled().then(() => a.say(t('a11y.calibrated', { pH: b.toFixed(2), n: a.meterReading(meter!)?.calibrated ?? 1 }), 'instrument'));
      else a.say(t('a11y.calibrateRefused', { pH: b.toFixed(2) }), 'hint');
      return true;
    }
    if (k === 'm') {
      const parts: string[] = [];
      const r = meter ? a.meterReading(meter) : null;
      if (r) parts.push(t('a11y.meterReads', { pH: r.pH.toFixed(2), n: r.calibrated }));
      const c = thermo ? a.temperature(thermo) : null;
      if (c !== null) parts.push(t('a11y.thermometerReads', { c: c.toFixed(1) }));
      a.say(parts.join(t('a11y.separator')), 'instrument');
      return true;
    }
    // u: a strip
    if (!glass) {
      a.say(t('a11y.notAGlass'), 'hint');
      return true;
    }
    if (!a.dip(strips!, glass)) {
      a.say(t('a11y.stripRefused', { target: a.nameOf(glass) }), 'hint');
      return true;
    }
    void a.settled().then(() => {
      const s = a.strip(strips!);
      a.say(t('a11y.stripDipped', { target: a.nameOf(glass), colour: s?.colour ?? '', pH: s?.chart_pH ?? '?' }), 'instrument');
    });
    return true;
  }

  private none(text: string): boolean {
    this.a.say(text, 'hint');
    return true;
  }
}
