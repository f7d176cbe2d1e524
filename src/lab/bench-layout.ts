// The bench as the app shows it, as a LabModel: a BenchLayout — the free-exploration bench of
// layout.ts, or a lesson's apparatus (experimentLayout) — with the rod, the wash bottle, the
// sink (a drain) and its tap (tap water). The browser, the headless action-log replay and the
// tests all build the bench here, so they simulate the same bench. DOM-free. Units: SI (m, m³).

import type { InstrumentSpec } from './instruments/instruments';
import type { Experiment } from '../experiment/index';
import { PRESETS } from '../liquid/geometry/shape';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { BenchContainer } from './lab-builder';
import { LabModel } from './lab-model';
import { CONTAINERS, DROPPERS, dropperRow, FREE_SOLIDS, HOTPLATE, type Label, PRESET_LABEL, ROD, SINK, TOWEL, WASH_BOTTLE } from './layout';
import type { BenchPlate, BenchSolid } from './solids-lab';
import { TAP_FLOW } from './dispensers';

export const PARTICLE_CAPACITY = 12000;
/** the rod lies on the bench along +x (its axis, local +y, turned −90° about z) */
export const ROD_REST = new Quat().setAxisAngle(new Vec3(0, 0, 1), -Math.PI / 2);

/** A container on the app's bench: the shared builder's container plus its display name. */
export interface BenchContainerLayout extends BenchContainer {
  name: Label;
}

export interface BenchDropperLayout {
  id: string;
  solution: string;
  concM: number | null;
  /** m³ */
  dropVolume: number;
  color: string | null;
  position: Vec3;
}

export interface BenchLayout {
  /** names the bench in saves and logs: 'explore' or the lesson's id */
  bench: string;
  containers: readonly BenchContainerLayout[];
  droppers: readonly BenchDropperLayout[];
  rodId: string;
  /** pH meters, thermometers, pH strips */
  instruments?: readonly InstrumentSpec[];
  /** ice, marble chips, zinc granules, stir bars */
  solids?: readonly BenchSolid[];
  /** hot plates with a stirrer */
  plates?: readonly BenchPlate[];
}

/** The free bench's instruments: a pH meter, a probe thermometer, a pad of pH strips. */
export const FREE_INSTRUMENTS: readonly InstrumentSpec[] = [
  { id: 'ph-meter', kind: 'ph-meter' },
  { id: 'thermometer', kind: 'thermometer' },
  { id: 'ph-strips', kind: 'ph-strips' },
];

/** The free-exploration bench (layout.ts). */
export function freeBench(): BenchLayout {
  return {
    bench: 'explore',
    containers: CONTAINERS.map((c) => ({
      id: c.id,
      name: c.name,
      shape: PRESETS[c.preset](),
      position: new Vec3(...c.position),
      orientation: new Quat(),
      volume_m3: c.volume_mL * 1e-6,
      parts: c.contents.map((p) => ({ solution: p.solution, concM: p.concM, volume: p.volume_mL * 1e-6 })),
      color: null,
      gridN: c.gridN,
    })),
    droppers: DROPPERS.map((d) => ({ id: d.id, solution: d.solution, concM: d.concM, dropVolume: d.drop_mL * 1e-6, color: null, position: new Vec3(...d.position) })),
    rodId: ROD.id,
    instruments: FREE_INSTRUMENTS,
    solids: FREE_SOLIDS.map((s) => ({ id: s.id, kind: s.kind, size: s.size, position: new Vec3(...s.position) })),
    plates: [{ id: HOTPLATE.id, position: new Vec3(...HOTPLATE.position) }],
  };
}

/**
 * A lesson's apparatus (its experiment without the script) as the app's bench: its glassware
 * where the file puts it (the lesson's origin is the bench's), its dropper bottles in the back
 * row, and the waste beaker beside them.
 */
export function experimentLayout(bench: string, exp: Experiment): BenchLayout {
  const containers: BenchContainerLayout[] = exp.containers.map((c) => ({
    id: c.id,
    name: { key: 'glass.named', values: { kind: c.preset ? (PRESET_LABEL[c.preset] ?? 'glass.container') : 'glass.container', id: c.id } },
    shape: c.shape,
    position: c.pose.position.clone(),
    orientation: c.pose.quaternion.clone(),
    volume_m3: c.contents.volume,
    parts: c.contents.parts,
    color: c.contents.color,
    ...(c.shape.kind === 'test-tube' ? { gridN: 10 } : {}),
    gasTo: c.gasTo,
  }));
  const waste = CONTAINERS.find((c) => c.id === 'waste')!;
  if (!containers.some((c) => c.id === waste.id)) {
    containers.push({ id: waste.id, name: waste.name, shape: PRESETS[waste.preset](), position: new Vec3(...waste.position), orientation: new Quat(), volume_m3: 0, parts: [], color: null });
  }
  const droppers = exp.droppers.map((d, i) => ({ id: d.id, solution: d.solution, concM: d.concM, dropVolume: d.dropVolume, color: d.color, position: new Vec3(...dropperRow(i)) }));
  const solids = exp.solids.map((s) => ({ id: s.id, kind: s.kind, size: s.size, position: s.position.clone() }));
  const plates = exp.hotplates.map((h) => ({ id: h.id, position: h.position.clone() }));
  return { bench, containers, droppers, rodId: exp.rods[0]?.id ?? ROD.id, instruments: exp.instruments, solids, plates };
}

/** The app's bench as a LabModel. */
export function benchModel(layout: BenchLayout): LabModel {
  return new LabModel({
    bench: layout.bench,
    containers: layout.containers,
    droppers: layout.droppers,
    rods: [{ id: layout.rodId, position: new Vec3(...ROD.position), orientation: ROD_REST, radius: ROD.radius, length: ROD.length }],
    faucet: { position: new Vec3(...SINK.faucet), flow: TAP_FLOW },
    water: true,
    sinks: [{ id: 'sink', min: new Vec3(...SINK.min), max: new Vec3(...SINK.max) }],
    washBottles: [{ id: WASH_BOTTLE.id, position: new Vec3(...WASH_BOTTLE.position) }],
    towels: [{ id: TOWEL.id, position: new Vec3(...TOWEL.position), orientation: new Quat() }],
    particleCapacity: PARTICLE_CAPACITY,
    instruments: layout.instruments,
    solids: layout.solids,
    plates: layout.plates,
  });
}
