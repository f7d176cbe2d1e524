// Completion checks: pure predicates over a LabObservation. Each returns whether it
// holds and, when it does not, a short reason for the teacher's debugging and the test logs.

import type { LabObservation } from './observation';
import type { CheckData } from './schema';

export interface CheckResult {
  ok: boolean;
  /** why not, in lab units (English, for logs; the learner sees the step's hints) */
  reason?: string;
}

const OK: CheckResult = { ok: true };
const no = (reason: string): CheckResult => ({ ok: false, reason });

function within(what: string, x: number | undefined, min: number | undefined, max: number | undefined, unit: string): CheckResult {
  if (x === undefined || !Number.isFinite(x)) return no(`${what}: not measured`);
  if (min !== undefined && x < min) return no(`${what} is ${round(x)}${unit}, below ${min}${unit}`);
  if (max !== undefined && x > max) return no(`${what} is ${round(x)}${unit}, above ${max}${unit}`);
  return OK;
}

export function evaluateCheck(c: CheckData, obs: LabObservation): CheckResult {
  const containers = obs.report.containers;
  const box = (id: string) => containers[id];
  if ('all' in c) {
    for (const x of c.all) {
      const r = evaluateCheck(x, obs);
      if (!r.ok) return r;
    }
    return OK;
  }
  if ('any' in c) {
    const reasons: string[] = [];
    for (const x of c.any) {
      const r = evaluateCheck(x, obs);
      if (r.ok) return OK;
      reasons.push(r.reason ?? '');
    }
    return no(reasons.join('; or '));
  }
  if ('volume' in c) return within(`${c.volume.container} volume`, box(c.volume.container)?.volume_mL, c.volume.min_mL, c.volume.max_mL, ' mL');
  if ('species' in c) {
    const s = c.species;
    const m = box(s.container)?.species_mol_L;
    if (!m) return no(`${s.container}: no chemistry in the report`);
    return within(`[${s.id}] in ${s.container}`, m[s.id] ?? 0, s.min_mol_L, s.max_mol_L, ' M');
  }
  if ('solid' in c) {
    const s = c.solid;
    const m = box(s.container)?.solids_mg;
    if (!m) return no(`${s.container}: no chemistry in the report`);
    return within(`${s.id} in ${s.container}`, m[s.id] ?? 0, s.min_mg, s.max_mg, ' mg');
  }
  if ('pH' in c) return within(`pH in ${c.pH.container}`, box(c.pH.container)?.pH ?? undefined, c.pH.min, c.pH.max, '');
  if ('stirred' in c) return within(`stirring of ${c.stirred.container}`, obs.events.stirred_s[c.stirred.container] ?? 0, c.stirred.min_s, undefined, ' s');
  if ('mixed' in c) return within(`mixedness of ${c.mixed.container}`, box(c.mixed.container)?.mixedness, c.mixed.min_mixedness, undefined, '');
  if ('spilled' in c) return within('spilled', obs.report.totals.spilled_mL, undefined, c.spilled.max_mL, ' mL');
  if ('drops' in c) return within(`drops from ${c.drops.dropper}`, obs.events.drops[c.drops.dropper] ?? 0, c.drops.min, undefined, '');
  if ('meter' in c) {
    const m = c.meter;
    const r = obs.report.instruments?.ph_meters[m.meter];
    if (!r) return no(`${m.meter}: no such pH meter`);
    if (m.calibrated !== undefined && r.calibrated < m.calibrated) return no(`${m.meter} has ${r.calibrated} calibration point(s), needs ${m.calibrated}`);
    if (m.container !== undefined && r.last_in !== m.container) return no(`${m.meter}'s probe was last in ${r.last_in ?? 'its holder'}, not ${m.container}`);
    if (m.min === undefined && m.max === undefined) return OK;
    return within(`${m.meter} reading`, r.pH, m.min, m.max, '');
  }
  if ('dip' in c) {
    const d = c.dip;
    const r = obs.report.instruments?.ph_strips?.[d.strips];
    if (!r) return no(`${d.strips}: no such pad of pH strips`);
    if (r.used === 0 || r.in === null) return no(`no strip from ${d.strips} has been dipped yet`);
    if (d.container !== undefined && r.in !== d.container) return no(`the last strip from ${d.strips} was dipped in ${r.in}, not ${d.container}`);
    if (d.min_pH === undefined && d.max_pH === undefined) return OK;
    if (r.chart_pH === null) return no(`the last strip from ${d.strips} matches no chart colour`);
    return within(`${d.strips}'s strip (chart pH)`, r.chart_pH, d.min_pH, d.max_pH, '');
  }
  if ('temperature' in c) {
    const t = c.temperature;
    if (t.thermometer !== undefined) {
      const r = obs.report.instruments?.thermometers?.[t.thermometer];
      if (!r) return no(`${t.thermometer}: no such thermometer`);
      if (r.in !== t.container) return no(`${t.thermometer}'s probe is in ${r.in ?? 'its holder'}, not ${t.container}`);
      return within(`${t.thermometer} reading`, r.temperature_C, t.min_C, t.max_C, ' °C');
    }
    return within(`temperature in ${t.container}`, box(t.container)?.temperature_C ?? undefined, t.min_C, t.max_C, ' °C');
  }
  if ('gas' in c) {
    const g = c.gas;
    const r = box(g.container);
    if (!r) return no(`${g.container}: no such glass`);
    return within(`${g.id} released by ${g.container}`, (r.gas_released_mol?.[g.id] ?? 0) * 1e3, g.min_mmol, g.max_mmol, ' mmol');
  }
  if ('funnel' in c) {
    const f = c.funnel;
    const r = box(f.container);
    if (!r) return no(`${f.container}: no such glass`);
    if (r.stands_in === undefined) return no(`${f.container} is not a funnel`);
    if (r.stands_in === f.in) return OK;
    return no(f.in === null ? `${f.container} still stands in ${r.stands_in}` : `${f.container} stands in ${r.stands_in ?? 'nothing'}, not ${f.in}`);
  }
  if ('added' in c) return within(`added to ${c.added.container}`, obs.events.added_mL[c.added.container] ?? 0, c.added.min_mL, c.added.max_mL, ' mL');
  return no('unknown check');
}

function round(x: number): string {
  return String(Math.abs(x) >= 0.01 || x === 0 ? Math.round(x * 100) / 100 : x.toExponential(2));
}
