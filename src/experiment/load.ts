// parseExperiment: text → a validated, normalised Experiment in SI. Four stages, each
// reporting every problem with the file name and the JSON path (errors.ts):
//   1. guard.ts: size, JSON syntax (line and column), depth, sizes, `__proto__` keys;
//   2. the zod schema (schema.ts);
//   3. cross-references: unique ids, ids that exist, stockroom solutions, capacities;
//   4. the schedule: no two actions move one object at the same time, and every action starts
//      and ends within the longest run (LIMITS.maxTime_s).
// Every value taken from the file is quoted with quote() in a message.

import { beaker, type ContainerShape, cylinder, erlenmeyer, graduatedCylinder, PRESETS, type PresetName, testTube } from '../liquid/geometry/shape';
import { capacityAt, type LipPoint } from '../liquid/geometry/tilted';
import { Quat, tiltQuat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import { ExperimentError, type ExperimentIssue, formatPath, quote, zodIssues } from './errors';
import { checkStructure, parseJsonText } from './guard';
import { LIMITS } from './limits';
import type { ActionBody, ActionSpec, ContainerSpec, ContentsSpec, DropperSpec, Experiment, FrameSpec, HotplateModelSpec, InstrumentModelSpec, RodSpec, SolidModelSpec } from './model';
import { ACTION_KINDS, type ContainerData, type ContentsData, ExperimentFile, type ExperimentFileData, type OrientationData, type ShapeData } from './schema';
import { actionDuration, actionObjects, DRIP_INTERVAL_S, FAUCET_FLOW, PIPETTE_TOUCH_OFF_S, PROBE_DEFAULT_HEIGHT_MM } from './timing';

/** what an id may name: glassware, a dropper, a rod, or an instrument */
type RefKind = 'container' | 'dropper' | 'rod' | 'ph-meter' | 'thermometer' | 'ph-strips' | 'solid' | 'hotplate';
import { PIPETTE_DRAW_RATE, pipetteDeliveryTime } from '../liquid/volumetric/delivery';
import { funnelSeat, isFunnel } from '../liquid/volumetric/funnel';

/**
 * The stockroom ids accepted when the caller gives none (`iodine` is in the chemistry
 * stockroom too). The caller may pass the live list from src/chem instead; the tests check
 * that every id here is in that stockroom.
 */
export const DEFAULT_KNOWN_SOLUTIONS: readonly string[] = [
  'HCl', 'NaOH', 'CH3COOH', 'NH3', 'NaCl', 'AgNO3', 'Pb(NO3)2', 'KI', 'CuSO4', 'FeCl3', 'KSCN',
  'Na2CO3', 'BaCl2', 'Na2SO4', 'KMnO4', 'water', 'phenolphthalein', 'BTB', 'methyl-orange',
  'methyl-red', 'universal', 'iodine', 'buffer-4.01', 'buffer-6.86', 'buffer-10.01',
  // redox
  'FeSO4', 'H2O2', 'starch', 'Na2S2O3', 'H2C2O4', 'Na2C2O4',
  // the ion tests
  'H2SO4', 'HNO3', 'ZnSO4', 'Al2(SO4)3', 'CaCl2', 'MgSO4', 'NH4Cl', 'KBr', 'limewater',
];

export interface ParseOptions {
  /** the stockroom's solution ids (default DEFAULT_KNOWN_SOLUTIONS) */
  knownSolutions?: readonly string[];
}

const MM = 1e-3;
const ML = 1e-6;
const DEG = Math.PI / 180;
const DROP_M3 = 0.05 * ML;
const ROD_LENGTH = 0.2;
const ROD_RADIUS = 0.003;
/** the least glass a spout must leave below it, mm: a spout as deep as the glass holds nothing */
const MIN_WALL_ABOVE_BOTTOM_MM = 1;
/** the least a glass may hold upright, m³ (0.01 mL) */
const MIN_CAPACITY = 0.01 * ML;

export function parseExperiment(text: string, fileName: string, opts: ParseOptions = {}): Experiment {
  const parsed = parseJsonText(text);
  if ('issue' in parsed) throw new ExperimentError(fileName, [parsed.issue]);
  return parseExperimentValue(parsed.value, fileName, opts);
}

/** The same, for JSON that is already parsed (e.g. an experiment embedded in a lesson). */
export function parseExperimentValue(value: unknown, fileName: string, opts: ParseOptions = {}): Experiment {
  const structural = checkStructure(value);
  if (structural) throw new ExperimentError(fileName, [structural]);
  const result = ExperimentFile.safeParse(value);
  if (!result.success) throw new ExperimentError(fileName, zodIssues(result.error));
  return normalise(result.data, fileName, opts.knownSolutions ?? DEFAULT_KNOWN_SOLUTIONS);
}


class Issues {
  readonly list: ExperimentIssue[] = [];
  add(path: readonly PropertyKey[], message: string): void {
    this.list.push({ path: formatPath(path), message });
  }
}

function normalise(d: ExperimentFileData, fileName: string, known: readonly string[]): Experiment {
  const issues = new Issues();
  const knownSet = new Set(known);
  const kinds = new Map<string, { kind: RefKind; path: string }>();
  const claim = (id: string, kind: RefKind, path: PropertyKey[]) => {
    const prev = kinds.get(id);
    if (prev) issues.add(path, `duplicate id ${quote(id)} (already used by ${prev.path})`);
    else kinds.set(id, { kind, path: formatPath(path) });
  };
  const solution = (id: string, path: PropertyKey[]) => {
    if (!knownSet.has(id)) issues.add(path, `unknown solution ${quote(id)} (the stockroom has ${known.join(', ')})`);
  };

  const containers: ContainerSpec[] = [];
  d.containers.forEach((c, i) => {
    const p = ['containers', i];
    claim(c.id, 'container', [...p, 'id']);
    const shape = buildShape(c, p, issues);
    if (c.position_mm[1] < 0) issues.add([...p, 'position_mm', 1], 'expected y ≥ 0 (the bench top is y = 0)');
    const contents = buildContents(c, p, issues, solution);
    const q = orientation(c, p, issues) ?? new Quat();
    if (shape) checkCapacity(shape, q, contents, c, p, issues);
    if (shape) containers.push({ id: c.id, shape, preset: (c.preset as PresetName | undefined) ?? null, pose: { position: mm(c.position_mm), quaternion: q }, contents, gasTo: c.gas_to ?? null });
  });
  // a funnel placed over a burette's top or a volumetric flask's neck stands in its mouth
  for (const f of containers) {
    if (isFunnel(f.shape)) funnelSeat(f.shape, containers.map((c) => ({ shape: c.shape, position: c.pose.position, orientation: c.pose.quaternion })), f.pose.position.x, f.pose.position.z, f.pose.position);
  }
  d.containers.forEach((c, i) => {
    if (c.gas_to === undefined) return;
    if (c.gas_to === c.id) issues.add(['containers', i, 'gas_to'], 'a delivery tube leads the gas into another glass');
    else if (!d.containers.some((o) => o.id === c.gas_to)) issues.add(['containers', i, 'gas_to'], `unknown container ${quote(c.gas_to)} (have ${d.containers.map((o) => quote(o.id)).join(', ')})`);
  });

  const box = benchBox(d);
  const droppers: DropperSpec[] = (d.droppers ?? []).map((dr, i) => {
    const p = ['droppers', i];
    claim(dr.id, 'dropper', [...p, 'id']);
    solution(dr.solution, [...p, 'solution']);
    const rest = dr.position_mm ? mm(dr.position_mm) : new Vec3(box.minX + i * 0.04, 0.02, box.minZ - 0.12);
    return { id: dr.id, solution: dr.solution, concM: dr.conc_M ?? null, color: dr.color ? hex6(dr.color) : null, dropVolume: dr.drop_mL ? dr.drop_mL * ML : DROP_M3, pose: { position: rest, quaternion: new Quat() } };
  });

  const rodData = d.rods ?? [{ id: 'rod' }];
  const rods: RodSpec[] = rodData.map((r, i) => {
    const p = ['rods', i];
    claim(r.id, 'rod', [...p, 'id']);
    const rest = r.position_mm ? mm(r.position_mm) : new Vec3(box.maxX + 0.12 + i * 0.03, 0, box.minZ - 0.12);
    return { id: r.id, length: (r.length_mm ?? ROD_LENGTH / MM) * MM, radius: (r.radius_mm ?? ROD_RADIUS / MM) * MM, pose: { position: rest, quaternion: new Quat() } };
  });

  const instruments: InstrumentModelSpec[] = (d.instruments ?? []).map((ins, i) => {
    claim(ins.id, ins.kind, ['instruments', i, 'id']);
    return { id: ins.id, kind: ins.kind, seed: ins.seed ?? 1 };
  });

  // solids: by default in a row on the bench in front of the glassware
  const solids: SolidModelSpec[] = (d.solids ?? []).map((s, i) => {
    const p = ['solids', i];
    claim(s.id, 'solid', [...p, 'id']);
    const size = s.size_mm * MM;
    const at = s.position_mm ? mm(s.position_mm) : new Vec3(box.minX + i * 0.03, 0.5 * size, 0.12);
    if (at.y < 0) issues.add([...p, 'position_mm', 1], 'expected y ≥ 0 (the bench top is y = 0)');
    return { id: s.id, kind: s.kind, size, position: at };
  });
  const hotplates: HotplateModelSpec[] = (d.hotplates ?? []).map((h, i) => {
    const p = ['hotplates', i];
    claim(h.id, 'hotplate', [...p, 'id']);
    if (h.position_mm[1] < 0) issues.add([...p, 'position_mm', 1], 'expected y ≥ 0 (the bench top is y = 0)');
    return { id: h.id, position: mm(h.position_mm) };
  });

  const ref = (id: string, want: readonly RefKind[], path: PropertyKey[]) => {
    const k = kinds.get(id);
    if (!k) {
      const ids = [...kinds.entries()].filter(([, v]) => want.includes(v.kind)).map(([n]) => n);
      issues.add(path, `unknown ${want.join(' or ')} ${quote(id)} (have ${ids.join(', ') || 'none'})`);
    } else if (!want.includes(k.kind)) issues.add(path, `${quote(id)} is a ${k.kind}; expected a ${want.join(' or ')}`);
  };

  const shapes = new Map(containers.map((c) => [c.id, c.shape]));
  const actions: ActionSpec[] = [];
  let prevEnd = 0;
  (d.actions ?? []).forEach((a, i) => {
    const p = ['actions', i];
    const present = ACTION_KINDS.filter((k) => a[k] !== undefined);
    if (present.length !== 1) {
      issues.add(p, present.length === 0 ? `expected one of ${ACTION_KINDS.join(', ')}` : `expected exactly one action, got ${present.join(' and ')}`);
      return;
    }
    const body = buildAction(a, present[0], [...p, present[0]], issues, ref, rods[0]?.id ?? 'rod', shapes, (id) => kinds.get(id)?.kind);
    if (!body) return;
    const start = a.at_s ?? prevEnd;
    const end = start + actionDuration(body);
    prevEnd = end;
    // Implied starts (no at_s) and every end count too: no file asks for more than the limit.
    if (end > LIMITS.maxTime_s + 1e-9) {
      const implied = a.at_s === undefined && i > 0;
      const how = implied ? `starts at ${fmt(start)} s (when the action before it ends) and ` : '';
      issues.add(implied ? p : [...p, present[0]], `${how}ends at ${fmt(end)} s, past the ${LIMITS.maxTime_s} s an experiment may last`);
      return;
    }
    actions.push({ ...body, index: i, start, end });
  });

  // A probe or a strip needs liquid: a glass empty at the start must have had something run into it before.
  const startVolume = new Map(containers.map((c) => [c.id, c.contents.volume]));
  for (const a of actions) {
    if (a.kind !== 'probe' && a.kind !== 'dip' && a.kind !== 'invert') continue;
    const glass = a.kind === 'invert' ? a.container : a.in;
    if (!(startVolume.get(glass) === 0)) continue;
    const filled = actions.some((b) => b.start < a.start && (b.kind === 'faucet' || b.kind === 'stopcock' || ((b.kind === 'pour' || b.kind === 'drip' || b.kind === 'pipette') && b.into === glass)));
    const what = a.kind === 'probe' ? 'a probe reads' : a.kind === 'dip' ? 'a strip is dipped in' : 'inverting mixes';
    if (!filled) issues.add(['actions', a.index, a.kind, a.kind === 'invert' ? 'container' : 'in'], `${quote(glass)} is empty: ${what} liquid (fill it first)`);
  }

  // Two actions may not move one object at once.
  const busy = new Map<string, ActionSpec>();
  const byStart = [...actions].sort((x, y) => x.start - y.start || x.index - y.index);
  for (const a of byStart) {
    for (const obj of actionObjects(a)) {
      const b = busy.get(obj);
      if (b && a.start < b.end - 1e-9) {
        const what = obj.endsWith('#stopcock') ? `the stopcock of ${quote(obj.slice(0, -9))}` : quote(obj);
        issues.add(['actions', a.index, 'at_s'], `starts at ${fmt(a.start)} s, but ${what} is busy with actions[${b.index}] (${b.kind}) until ${fmt(b.end)} s`);
      } else busy.set(obj, a);
    }
  }
  const lastEnd = actions.reduce((m, a) => Math.max(m, a.end), 0);
  if (issues.list.length > 0) throw new ExperimentError(fileName, issues.list);
  return { fileName, title: d.title ?? '', untilS: d.until_s ?? Math.min(LIMITS.maxTime_s, Math.max(1, lastEnd + 2)), containers, droppers, rods, instruments, solids, hotplates, actions };
}

function buildShape(c: ContainerData, p: PropertyKey[], issues: Issues): ContainerShape | null {
  if ((c.preset === undefined) === (c.shape === undefined)) {
    issues.add(p, c.preset === undefined ? 'expected "preset" or "shape"' : 'expected "preset" or "shape", not both');
    return null;
  }
  if (c.preset !== undefined) return PRESETS[c.preset as PresetName]();
  const s = c.shape as ShapeData;
  const w = s.wall_mm !== undefined ? s.wall_mm * MM : undefined;
  try {
    switch (s.kind) {
      case 'cylinder':
        return cylinder({ radius: s.inner_radius_mm * MM, height: s.height_mm * MM }, w);
      case 'beaker':
        if (s.spout_depth_mm !== undefined && s.spout_depth_mm > s.height_mm - MIN_WALL_ABOVE_BOTTOM_MM) {
          issues.add([...p, 'shape', 'spout_depth_mm'], `expected a spout at most ${fmt(s.height_mm - MIN_WALL_ABOVE_BOTTOM_MM)} mm deep (the glass is ${fmt(s.height_mm)} mm high)`);
          return null;
        }
        return beaker({ radius: s.inner_radius_mm * MM, height: s.height_mm * MM, spoutDepth: s.spout_depth_mm !== undefined ? s.spout_depth_mm * MM : undefined }, w);
      case 'erlenmeyer':
        if (s.neck_radius_mm > s.base_radius_mm) {
          issues.add([...p, 'shape', 'neck_radius_mm'], 'expected a neck no wider than the base');
          return null;
        }
        return erlenmeyer({ baseRadius: s.base_radius_mm * MM, neckRadius: s.neck_radius_mm * MM, coneHeight: s.cone_height_mm * MM, neckHeight: s.neck_height_mm * MM }, w);
      case 'test-tube':
        return testTube({ radius: s.inner_radius_mm * MM, height: s.height_mm * MM }, w);
      case 'graduated-cylinder':
        return graduatedCylinder({ radius: s.inner_radius_mm * MM, height: s.height_mm * MM }, w);
    }
  } catch (e) {
    issues.add([...p, 'shape'], `impossible dimensions (${e instanceof Error ? e.message : String(e)})`);
    return null;
  }
}

/**
 * A glass must hold something, and its contents must fit below the lowest point of its rim
 * (the spout) at its starting tilt: more would spill at t = 0.
 */
function checkCapacity(shape: ContainerShape, q: Quat, contents: ContentsSpec, c: ContainerData, p: PropertyKey[], issues: Issues): void {
  const upright = capacityAt(shape, 0, 1, 0, _lip);
  if (!(upright >= MIN_CAPACITY)) {
    issues.add([...p, c.shape ? 'shape' : 'preset'], `the glass holds ${fmt(upright / ML)} mL; expected at least ${fmt(MIN_CAPACITY / ML)} mL`);
    return;
  }
  const up = q.unrotate(new Vec3(0, 1, 0), new Vec3());
  const cap = capacityAt(shape, up.x, up.y, up.z, _lip);
  if (contents.volume > cap * (1 + 1e-9) + 1e-12) {
    const field = c.contents?.mix ? ['contents', 'mix'] : ['contents', 'volume_mL'];
    const where = Math.abs(up.y - 1) < 1e-9 ? (shape.spout ? 'below its spout' : 'below its rim') : 'at its starting tilt';
    issues.add([...p, ...field], `${fmt(contents.volume / ML)} mL is more than the container holds ${where}: its capacity is ${fmt(cap / ML)} mL`);
  }
}

const _lip: LipPoint = { s: 0, phi: 0 };

function buildContents(c: ContainerData, p: PropertyKey[], issues: Issues, solution: (id: string, path: PropertyKey[]) => void): ContentsSpec {
  const k: ContentsData = c.contents ?? {};
  const cp = [...p, 'contents'];
  if (c.inflow_color !== undefined && k.inflow_color !== undefined) issues.add([...cp, 'inflow_color'], 'given twice (also on the container)');
  const inflow = k.inflow_color ?? c.inflow_color;
  const out: ContentsSpec = { volume: 0, color: k.color ? hex6(k.color) : null, parts: [], inflowColor: inflow ? hex6(inflow) : null };
  if (k.mix) {
    for (const f of ['volume_mL', 'solution', 'conc_M'] as const) if (k[f] !== undefined) issues.add([...cp, f], 'not allowed with "mix" (give it in each part)');
    k.mix.forEach((m, j) => {
      solution(m.solution, [...cp, 'mix', j, 'solution']);
      out.parts.push({ solution: m.solution, concM: m.conc_M ?? null, volume: m.volume_mL * ML });
      out.volume += m.volume_mL * ML;
    });
    return out;
  }
  if (c.contents === undefined) return out;
  if (k.volume_mL === undefined) {
    issues.add([...cp, 'volume_mL'], 'expected a volume in mL');
    return out;
  }
  out.volume = k.volume_mL * ML;
  if (k.solution !== undefined) solution(k.solution, [...cp, 'solution']);
  else if (k.conc_M !== undefined) issues.add([...cp, 'conc_M'], 'a concentration needs a "solution"');
  if (out.volume > 0) out.parts.push({ solution: k.solution ?? 'water', concM: k.conc_M ?? null, volume: out.volume });
  return out;
}

function buildAction(
  a: ExperimentFileData['actions'] extends (infer T)[] | undefined ? T : never,
  kind: (typeof ACTION_KINDS)[number],
  p: PropertyKey[],
  issues: Issues,
  ref: (id: string, want: readonly RefKind[], path: PropertyKey[]) => void,
  defaultRod: string,
  shapes: ReadonlyMap<string, ContainerShape>,
  kindOf: (id: string) => RefKind | undefined,
): ActionBody | null {
  const G = ['container'] as const;
  const ANY = ['container', 'rod', 'dropper'] as const;
  switch (kind) {
    case 'pour': {
      const b = a.pour!;
      ref(b.from, G, [...p, 'from']);
      ref(b.into, G, [...p, 'into']);
      if (b.from === b.into) issues.add([...p, 'into'], 'a container cannot pour into itself');
      return { kind, from: b.from, into: b.into, tilt: b.tilt_deg * DEG, hold: b.for_s, azimuth: b.azimuth_deg !== undefined ? b.azimuth_deg * DEG : null };
    }
    case 'move': {
      const b = a.move!;
      ref(b.object, ANY, [...p, 'object']);
      return { kind, object: b.object, to: mm(b.to_mm), over: b.over_s, quaternion: orientation(b, p, issues) };
    }
    case 'tilt': {
      const b = a.tilt!;
      ref(b.container, G, [...p, 'container']);
      return { kind, container: b.container, tilt: b.tilt_deg * DEG, azimuth: b.azimuth_deg !== undefined ? b.azimuth_deg * DEG : null, over: b.over_s };
    }
    case 'wait':
      return { kind, for: a.wait!.for_s };
    case 'shake': {
      const b = a.shake!;
      ref(b.container, G, [...p, 'container']);
      const ax = b.axis ?? 'x';
      const axis = ax === 'x' ? new Vec3(1, 0, 0) : ax === 'y' ? new Vec3(0, 1, 0) : ax === 'z' ? new Vec3(0, 0, 1) : new Vec3(ax[0], ax[1], ax[2]);
      if (!(axis.length() > 1e-6)) issues.add([...p, 'axis'], 'expected a non-zero direction');
      return { kind, container: b.container, amplitude: b.amplitude_mm * MM, hz: b.hz, for: b.for_s, axis: axis.normalize() };
    }
    case 'keyframes': {
      const b = a.keyframes!;
      ref(b.object, ANY, [...p, 'object']);
      const frames: FrameSpec[] = [];
      b.frames.forEach((f, j) => {
        if (j > 0 && !(f.t_s > b.frames[j - 1].t_s)) issues.add([...p, 'frames', j, 't_s'], `expected a time after the previous frame's (${b.frames[j - 1].t_s} s)`);
        frames.push({ t: f.t_s, position: mm(f.position_mm), quaternion: orientation(f, [...p, 'frames', j], issues) });
      });
      return { kind, object: b.object, frames };
    }
    case 'stir': {
      const b = a.stir!;
      ref(b.in, G, [...p, 'in']);
      const rod = b.rod ?? defaultRod;
      ref(rod, ['rod'], [...p, 'rod']);
      return { kind, in: b.in, rod, turnsPerS: b.turns_per_s, direction: b.direction, radius: b.radius_mm * MM, for: b.for_s, depth: b.depth_mm !== undefined ? b.depth_mm * MM : null };
    }
    case 'drip': {
      const b = a.drip!;
      ref(b.from, ['dropper'], [...p, 'from']);
      ref(b.into, G, [...p, 'into']);
      return { kind, from: b.from, into: b.into, drops: b.drops, interval: b.interval_s ?? DRIP_INTERVAL_S };
    }
    case 'faucet': {
      const b = a.faucet!;
      return { kind, on: b.on, flow: b.flow_mL_s !== undefined ? b.flow_mL_s * ML : FAUCET_FLOW };
    }
    case 'pipette': {
      const b = a.pipette!;
      ref(b.from, G, [...p, 'from']);
      ref(b.into, G, [...p, 'into']);
      const wanted = b.volume_mL * ML;
      const isPipette = (s: ContainerShape | undefined) => s?.kind === 'pipette' && s.scale?.direction === 'mark';
      const all = [...shapes].filter(([, s]) => isPipette(s));
      let id = b.pipette;
      if (id !== undefined) {
        ref(id, G, [...p, 'pipette']);
        const s = shapes.get(id);
        if (s && !isPipette(s)) issues.add([...p, 'pipette'], `${quote(id)} is not a volumetric pipette`);
        else if (s && Math.abs(s.scale!.range - wanted) > 1e-12) issues.add([...p, 'volume_mL'], `${quote(id)} delivers ${fmt(s.scale!.range / ML)} mL only (a volumetric pipette has one mark)`);
      } else {
        const fit = all.filter(([, s]) => Math.abs(s.scale!.range - wanted) <= 1e-12);
        if (fit.length !== 1) {
          const have = all.map(([k, s]) => `${quote(k)} ${fmt(s.scale!.range / ML)} mL`).join(', ') || 'none';
          issues.add([...p, 'volume_mL'], fit.length === 0 ? `no volumetric pipette of ${fmt(b.volume_mL)} mL on the bench (have ${have})` : `more than one pipette of ${fmt(b.volume_mL)} mL: say which with "pipette"`);
        } else id = fit[0][0];
      }
      if (b.from === b.into) issues.add([...p, 'into'], 'a pipette delivers into another glass');
      const s = id !== undefined ? shapes.get(id) : undefined;
      return { kind, pipette: id ?? '', from: b.from, into: b.into, fill: s?.scale ? s.scale.zero / PIPETTE_DRAW_RATE + 0.5 : 0, deliver: s?.scale ? pipetteDeliveryTime(s) + PIPETTE_TOUCH_OFF_S : 0 };
    }
    case 'probe': {
      const b = a.probe!;
      ref(b.meter, ['ph-meter', 'thermometer'], [...p, 'meter']);
      ref(b.in, G, [...p, 'in']);
      const glass = shapes.get(b.in);
      const [x, h] = b.at_mm ?? [0, PROBE_DEFAULT_HEIGHT_MM];
      if (glass && h * MM > glass.profile.height) issues.add([...p, 'at_mm', 1], `expected a tip at most ${fmt(glass.profile.height / MM)} mm above the bottom of ${quote(b.in)}`);
      else if (glass && Math.abs(x * MM) > glass.profile.radiusAt(h * MM)) issues.add([...p, 'at_mm', 0], `expected an offset within the glass's radius there (${fmt(glass.profile.radiusAt(h * MM) / MM)} mm)`);
      if (b.calibrate_pH !== undefined && kindOf(b.meter) === 'thermometer') issues.add([...p, 'calibrate_pH'], `${quote(b.meter)} is a thermometer; only a pH meter is calibrated`);
      return { kind, meter: b.meter, in: b.in, for: b.for_s, x: x * MM, h: h * MM, calibrate: b.calibrate_pH ?? null };
    }
    case 'invert': {
      const b = a.invert!;
      ref(b.container, G, [...p, 'container']);
      const glass = shapes.get(b.container);
      if (glass && glass.kind !== 'volumetric-flask') issues.add([...p, 'container'], `${quote(b.container)} has no stopper to invert it with (a "vol-flask-100" or "vol-flask-250" has one)`);
      return { kind, container: b.container, times: b.times };
    }
    case 'gas_to': {
      const b = a.gas_to!;
      ref(b.from, G, [...p, 'from']);
      ref(b.into, G, [...p, 'into']);
      if (b.from === b.into) issues.add([...p, 'into'], 'a delivery tube leads the gas into another glass');
      return { kind, from: b.from, into: b.into, for: b.for_s ?? null };
    }
    case 'drop_solid': {
      const b = a.drop_solid!;
      ref(b.solid, ['solid'], [...p, 'solid']);
      ref(b.into, G, [...p, 'into']);
      return { kind, solid: b.solid, into: b.into };
    }
    case 'stirrer': {
      const b = a.stirrer!;
      ref(b.plate, ['hotplate'], [...p, 'plate']);
      return { kind, plate: b.plate, rpm: b.rpm, for: b.for_s };
    }
    case 'hotplate': {
      const b = a.hotplate!;
      ref(b.plate, ['hotplate'], [...p, 'plate']);
      if (b.set_C === 'off' && b.for_s !== undefined) issues.add([...p, 'for_s'], 'a plate switched off has no time to stay on (give for_s with a temperature)');
      return { kind, plate: b.plate, set: b.set_C === 'off' ? null : b.set_C, for: b.for_s ?? null };
    }
    case 'dip': {
      const b = a.dip!;
      ref(b.strip, ['ph-strips'], [...p, 'strip']);
      ref(b.in, G, [...p, 'in']);
      return { kind, strip: b.strip, in: b.in };
    }
    case 'stopcock': {
      const b = a.stopcock!;
      ref(b.burette, G, [...p, 'burette']);
      const glass = shapes.get(b.burette);
      if (glass && !glass.stopcock) issues.add([...p, 'burette'], `${quote(b.burette)} has no stopcock (a "burette-50" has one)`);
      return { kind, burette: b.burette, open: b.open, over: b.over_s };
    }
  }
}

/** The orientation a file gives, or null when it gives none. */
function orientation(o: OrientationData, p: PropertyKey[], issues: Issues): Quat | null {
  const euler = o.tilt_deg !== undefined || o.azimuth_deg !== undefined || o.yaw_deg !== undefined;
  if (o.quaternion) {
    if (euler) issues.add([...p, 'quaternion'], 'give a quaternion or tilt_deg/azimuth_deg/yaw_deg, not both');
    const [x, y, z, w] = o.quaternion;
    return new Quat(x, y, z, w).normalize();
  }
  if (!euler) return null;
  return tiltQuat((o.tilt_deg ?? 0) * DEG, (o.azimuth_deg ?? 0) * DEG, (o.yaw_deg ?? 0) * DEG);
}

function benchBox(d: ExperimentFileData) {
  let minX = 0;
  let maxX = 0;
  let minZ = 0;
  for (const c of d.containers) {
    minX = Math.min(minX, c.position_mm[0] * MM);
    maxX = Math.max(maxX, c.position_mm[0] * MM);
    minZ = Math.min(minZ, c.position_mm[2] * MM);
  }
  return { minX, maxX, minZ };
}

function mm(v: readonly [number, number, number]): Vec3 {
  return new Vec3(v[0] * MM, v[1] * MM, v[2] * MM);
}

/** '#abc' → '#aabbcc', lower case. */
export function hex6(c: string): string {
  const s = c.toLowerCase();
  return s.length === 4 ? `#${s[1]}${s[1]}${s[2]}${s[2]}${s[3]}${s[3]}` : s;
}

function fmt(x: number): string {
  return String(Math.round(x * 1000) / 1000);
}
