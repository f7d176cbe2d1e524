// What a kind of apparatus is to the lab model: a module (src/lab/apparatus/<kind>/) that builds
// its part of a bench and owns it — the ops it accepts, its share of each fixed step, its share
// of the snapshot, its section of the report and how its ops are written to the action log.
// LabModel is only the orchestrator over a registry of these (registry.ts). Units: SI.

import type { Quat } from '../../liquid/math/quat';
import type { Vec3 } from '../../liquid/math/vec3';
import type { LiquidWorld } from '../../liquid/world';
import type { LabBench } from '../lab-builder';
import type { LabChemistry } from '../lab-chemistry';
import type { LabSnapshot } from '../lab-snapshot';
import type { LabModelSpec } from '../lab-model';
import type { KindOp } from './ops';

/** Where in a fixed step a kind's step runs: before the world's step, after it, or after the chemistry's. */
export type StepPhase = 'before-world' | 'after-world' | 'after-chemistry';
export const STEP_PHASES: readonly StepPhase[] = ['before-world', 'after-world', 'after-chemistry'];

/**
 * An op handler: true applied (and logged), false rejected (an unknown id, a bad argument),
 * null accepted but nothing changed (not logged: a wash bottle squeezed that was squeezed).
 */
// biome-ignore lint/suspicious/noExplicitAny: each handler takes its own op type; the model looks it up by name
export type OpHandler = (op: any) => boolean | null;

/** One log record of a kind's op in the action log's compact form: [code, ...args]. */
export interface OpCodec {
  /** the record's first number; 0–19 and 20–29 are taken by the default kinds */
  readonly code: number;
  /** the op it encodes */
  readonly op: string;
  /** the arguments after the code; ids as indexes into the log's objects */
  encode(op: KindOp, index: (id: string) => number): (number | null)[];
  /** the op from the arguments after the code; `name` turns an index into an id (and throws for a bad one) */
  decode(args: readonly (number | null)[], name: (i: number) => string): KindOp;
}

/** What a kind's module is given to build its part of a bench. */
export interface ApparatusContext {
  readonly spec: LabModelSpec;
  readonly bench: LabBench;
  readonly world: LiquidWorld;
  readonly chemistry: LabChemistry;
  /** tracer concentrations of tap water, per m³ */
  readonly tapWater: Float64Array;
  /** tells the model's drop listeners of a drop (mL) */
  dropped(dropper: string, volume_mL: number): void;
}

/** A kind's part of one bench. */
export interface Apparatus {
  /** the ops it accepts, by op name */
  readonly ops?: { readonly [op: string]: OpHandler };
  /** its work in a fixed step, by phase; the registry line says which phases run, in what order */
  readonly steps?: Partial<Record<StepPhase, () => void>>;
  /** poses one of its objects (setPose); false: not one of its ids */
  pose?(id: string, position: Readonly<Vec3>, orientation: Readonly<Quat>): boolean;
  /** the pose of one of its objects; false: not one of its ids */
  poseOf?(id: string, position: Vec3, orientation: Quat): boolean;
  /** writes its share into a snapshot (its own keys; none on a bench where it has nothing) */
  snapshot?(into: LabSnapshot): void;
  /** reads its share back; a missing or malformed share is its built state (or, where it says so, left as it is) */
  restore?(from: LabSnapshot): void;
  /** its sections of the report, by key */
  report?(): Record<string, unknown>;
  /** what hands hold on it that a save leaves out (a squeezed bottle, a pipette's filler): a replica of the bench on another thread shows it (src/lab/mirror) */
  held?(): unknown;
  /** shows what held() gave, on a replica, after its share was restored */
  hold?(held: unknown): void;
}

export interface ApparatusKind<A extends Apparatus = Apparatus> {
  /** the kind's name: the key of LabModel.apparatus() (the folder may be singular: burette/ holds `burettes`) */
  readonly name: string;
  /** how its ops are written to the action log */
  readonly codecs?: readonly OpCodec[];
  create(ctx: ApparatusContext): A;
}

/** A registry line: a kind and the phases of a step it runs in. */
export type KindLine = readonly [kind: ApparatusKind, steps?: readonly StepPhase[]];

/** A kind's share of a snapshot that LabSnapshot does not name (a kind's own key). */
export function shareOf(snap: LabSnapshot, key: string): unknown {
  return (snap as unknown as Record<string, unknown>)[key];
}

/** Writes a kind's own share into a snapshot. */
export function setShare(snap: LabSnapshot, key: string, value: unknown): void {
  (snap as unknown as Record<string, unknown>)[key] = value;
}
