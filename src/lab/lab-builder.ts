// Builds a chemistry-carrying LiquidWorld from a plain bench description, shared by the headless
// ExperimentRun and the browser app (src/app): every liquid is a mix of primary solutions
// (primaries.ts) — each container's initial contents, each dropper's solution and the water of
// the faucet (and wash bottle) — carried as tracers 3 + j; LabChemistry makes each container's
// colours follow its chemistry; the slow processes whose reactants the primaries hold get one
// extent channel each after the primaries (rate-channels.ts), and the liquid's heat is
// the last channel (heat.ts). LabModel (lab-model.ts) wraps what this builds. Units: SI, mol, J.

import * as pm from '../liquid/math/portable';
import { speciationColourInto, Speciator } from '../chem/index';
import type { ContainerShape } from '../liquid/geometry/shape';
import type { Quat } from '../liquid/math/quat';
import type { Vec3 } from '../liquid/math/vec3';
import { hexToDye } from '../liquid/dye';
import { LiquidWorld } from '../liquid/world';
import { TAP_ID, TAP_WATER } from './dispensers';
import { LabChemistry } from './lab-chemistry';
import { type PrimaryPart, PrimaryTable } from './primaries';
import type { PuddleSpec } from '../liquid/films/puddle';
import { BENCH } from './layout';
import { RateChannels } from './rate-channels';
import { HeatChannel } from './heat';

export interface BenchContainer {
  id: string;
  shape: ContainerShape;
  position: Vec3;
  orientation: Quat;
  volume_m3: number;
  /** the initial contents as primary parts (empty: water-free, no chemistry until something arrives) */
  parts: readonly PrimaryPart[];
  /** a dye colour '#rrggbb' on top of the chemistry, or null */
  color: string | null;
  /** the colour clear liquid arriving here is drawn with (the file's `inflow_color`), or null */
  inflowColor?: string | null;
  /** a bung with a delivery tube into this other glass: the gas this liquid releases dissolves there, or null */
  gasTo?: string | null;
  gridN?: number;
}

export interface BenchDropper {
  id: string;
  solution: string;
  concM: number | null;
  color: string | null;
  /** one drop, m³ (default DEFAULT_DROP_VOLUME) */
  dropVolume?: number;
  /** where it rests; the position is its tip */
  position?: Vec3;
  orientation?: Quat;
}

export interface BenchSpec {
  containers: readonly BenchContainer[];
  droppers: readonly BenchDropper[];
  rods: readonly { id: string; position: Vec3; orientation: Quat; radius: number; length: number }[];
  /** the tap; its water is a primary when `water` is true */
  faucet: { position: Vec3; flow: number };
  /** register tap water as a primary (the faucet and the wash bottle pour it) */
  water: boolean;
  /** the solids on the bench: the surface reactions of their kinds get channels */
  solids?: readonly { kind: string }[];
  sinks?: readonly { id: string; min: Vec3; max: Vec3 }[];
  dt?: number;
  particleCapacity: number;
  gridN?: number;
  /** the bench top the puddle lies on (default: the free bench's, layout.ts) */
  benchTop?: PuddleSpec;
  /** paper towels (liquid/films/towel.ts) */
  towels?: readonly { id: string; position: Vec3; orientation: Quat }[];
}

/** The free bench's top as the puddle's extent (layout.ts BENCH). */
export const BENCH_TOP: PuddleSpec = { minX: BENCH.minX, maxX: BENCH.maxX, minZ: BENCH.minZ, maxZ: BENCH.maxZ };

export interface LabBench {
  readonly world: LiquidWorld;
  readonly primaries: PrimaryTable;
  readonly chemistry: LabChemistry;
  /** the slow processes the run carries (extent channels after the primaries) */
  readonly rates: RateChannels;
  /** the heat channel (the last tracer; heat.ts) */
  readonly heat: HeatChannel;
  /** primary index per container id, dropper id and 'water' (−1: none) */
  readonly primaryOf: ReadonlyMap<string, number>;
  /** per dropper id and 'water': tracer concentrations (per m³) of what it releases */
  readonly concOf: ReadonlyMap<string, Float64Array>;
}

/** the key of tap water in primaryOf/concOf (a space: no experiment id can take it) */
export const WATER_PRIMARY = ' water';

export function buildLabBench(spec: BenchSpec): LabBench {
  const table = new PrimaryTable();
  const primaryOf = new Map<string, number>();
  for (const c of spec.containers) primaryOf.set(c.id, table.add(c.id, c.parts, c.color));
  for (const d of spec.droppers) primaryOf.set(d.id, table.add(d.id, [{ solution: d.solution, concM: d.concM, volume: 1e-6 }], d.color));
  primaryOf.set(WATER_PRIMARY, spec.water ? table.add(TAP_ID, TAP_WATER, null) : -1);
  const rates = RateChannels.register(table, undefined, new Set((spec.solids ?? []).map((s) => s.kind)));
  const heat = new HeatChannel(table, undefined, (name) => rates.processes[rates.channel.indexOf(table.channel(name))] ?? null);
  const K = table.tracers;
  const world = new LiquidWorld({ dt: spec.dt, particleCapacity: spec.particleCapacity, gridN: spec.gridN, tracers: K, latticeChannels: table.latticeChannels, bench: spec.benchTop ?? BENCH_TOP });
  for (const c of spec.containers) {
    world.addContainer({
      id: c.id,
      shape: c.shape,
      position: c.position,
      orientation: c.orientation,
      volume_m3: c.volume_m3,
      tracer: heat.fill(table.tracerConc(primaryOf.get(c.id) ?? -1), primaryOf.get(c.id) ?? -1),
      ...(c.gridN ? { gridN: c.gridN } : {}),
    });
    if (c.inflowColor) world.container(c.id).inflowDye = Float64Array.from(hexToDye(c.inflowColor));
  }
  for (const r of spec.rods) world.addRod({ id: r.id, position: r.position, orientation: r.orientation, radius: r.radius, length: r.length });
  const concOf = new Map<string, Float64Array>();
  for (const d of spec.droppers) concOf.set(d.id, heat.fill(table.tracerConc(primaryOf.get(d.id) ?? -1), primaryOf.get(d.id) ?? -1));
  const water = heat.fill(table.tracerConc(primaryOf.get(WATER_PRIMARY) ?? -1), primaryOf.get(WATER_PRIMARY) ?? -1);
  concOf.set(WATER_PRIMARY, water);
  world.addFaucet({ id: TAP_ID, position: spec.faucet.position, flow: spec.faucet.flow, tracer: water, on: false });
  for (const s of spec.sinks ?? []) world.addSink(s);
  for (const t of spec.towels ?? []) world.addTowel(t);
  const chemistry = new LabChemistry(world, table, rates, heat);
  return { world, primaries: table, chemistry, rates, heat, primaryOf, concOf };
}

/**
 * Each primary's optical density per linear-RGB channel through `path_m` of it alone
 * (−ln of its transmitted colour, solids suspended), 3 floats per primary: a drop or a stream's
 * colour is Σ_j f_j · od_j of the primaries it carries — Beer–Lambert, no per-particle solve.
 */
export function primaryDensities(table: PrimaryTable, path_m = 0.02): Float32Array {
  const out = new Float32Array(table.size * 3);
  const sp = new Speciator();
  const rgb = new Float64Array(3);
  for (const p of table.list) {
    const s = sp.solve(p.perLitre);
    const solids = s.solids_mol;
    speciationColourInto(s, path_m, rgb, solids);
    for (let k = 0; k < 3; k++) out[3 * p.index + k] = -pm.log(Math.max(1e-4, Math.min(1, rgb[k]))) + p.dye[k];
  }
  return out;
}
