// The lab model's inputs as data: every input is one op record { op, ...args }, the one thing
// LabModel.apply takes, the recorder logs (action-log.ts), the replay plays (replay.ts) and a
// thread boundary can send. Ops are plain, structured-clone-safe data: strings, numbers,
// booleans, null and number arrays, never a Vec3 or a Quat. Each kind of apparatus declares the
// ops it accepts (src/lab/apparatus/<kind>/); the core ops — a pose, a raw release, reset and
// restore — belong to the model itself. Units: SI (m, m³, m³/s, s), the plate in °C, rpm.

import type { LabSnapshot } from '../lab-snapshot';
import type { SuctionMode } from './pipette/pipette';

export type Vec3Tuple = [x: number, y: number, z: number];
export type QuatTuple = [x: number, y: number, z: number, w: number];

/** Poses a container, rod, towel, dropper, wash bottle or a held solid (model coordinates). */
export interface PoseOp {
  op: 'pose';
  id: string;
  position: Vec3Tuple;
  orientation: QuatTuple;
}
/** Releases liquid at a point (the raw input of version-1 action logs). */
export interface ReleaseOp {
  op: 'release';
  position: Vec3Tuple;
  velocity: Vec3Tuple;
  /** m³ */
  volume: number;
  /** tracer concentrations, per m³ */
  conc: number[];
}
export interface ResetOp {
  op: 'reset';
}
export interface RestoreOp {
  op: 'restore';
  snapshot: LabSnapshot;
}
export interface DropOp {
  op: 'drop';
  dropper: string;
}
export interface SqueezeOp {
  op: 'squeeze';
  id: string;
  on: boolean;
}
export interface TapOp {
  op: 'tap';
  on: boolean;
  /** m³/s; null or absent keeps the tap's rate */
  flow?: number | null;
}
export interface StopcockOp {
  op: 'stopcock';
  burette: string;
  /** 0 closed … 1 fully open */
  open: number;
}
export interface SuctionOp {
  op: 'suction';
  pipette: string;
  mode: SuctionMode;
}
export interface ProbeOp {
  op: 'probe';
  instrument: string;
  /** null: back in its holder */
  container: string | null;
  /** the tip's offset from the axis and height above the inside bottom, m */
  x: number;
  h: number;
}
export interface CalibrateOp {
  op: 'calibrate';
  meter: string;
  /** the buffer's pH */
  buffer: number;
}
export interface DipOp {
  op: 'dip';
  strips: string;
  container: string;
}
export interface InvertOp {
  op: 'invert';
  container: string;
}
export interface GasTubeOp {
  op: 'gas-tube';
  from: string;
  /** null: the tube taken out */
  into: string | null;
}
export interface HotplateOp {
  op: 'hotplate';
  plate: string;
  /** °C; null: off */
  set_C: number | null;
}
export interface StirrerOp {
  op: 'stirrer';
  plate: string;
  rpm: number;
}
export interface DropSolidOp {
  op: 'drop-solid';
  solid: string;
  into: string;
}
export interface ReleaseSolidOp {
  op: 'release-solid';
  solid: string;
}

/** The model's own ops. */
export type CoreOp = PoseOp | ReleaseOp | ResetOp | RestoreOp;

/** Every input the default apparatus kinds accept. */
export type LabOp = CoreOp | DropOp | SqueezeOp | TapOp | StopcockOp | SuctionOp | ProbeOp | CalibrateOp | DipOp | InvertOp | GasTubeOp | HotplateOp | StirrerOp | DropSolidOp | ReleaseSolidOp;

/** An op of a kind added at construction (LabModel's `kinds` option): any name, plain-data arguments. */
export interface KindOp {
  readonly op: string;
  readonly [arg: string]: unknown;
}

/** Whether `v` is an array of at least n numbers (finite or not: the handler decides). */
export function isNumbers(v: unknown, n: number): v is number[] {
  if (!Array.isArray(v) || v.length < n) return false;
  for (let i = 0; i < n; i++) if (typeof v[i] !== 'number') return false;
  return true;
}
