// Replays an action log (action-log.ts) headless on the bench it was recorded on: the same
// LabModel (benchModel(freeBench())), the same inputs in the same order, each log record read back
// as the op it stands for (recordToOp) and applied through the model's one door (apply), the same fixed steps — so the same bits. Checks the invariants (assertions.ts)
// after every entry, as ?ea does after every frame in the browser, and compares the final
// totals and the step count with the browser's. A log recorded with another version of the
// liquid model (src/liquid/version.ts; version-1 logs are model 1) still replays and is
// checked, but its totals are not compared: the physics changed since. DOM-free: runs in Node
// (`meniscus replay`).

import { z } from 'zod';
import { MODEL_VERSION } from '../liquid/version';
import type { ActionLogData } from './action-log';
import { checkWorld, type Violation } from './assertions';
import { benchModel, freeBench } from './bench-layout';
import type { LabModel } from './lab-model';
import type { KindOp, LabOp } from './apparatus/ops';

const Op = z.array(z.number().nullable()).min(1).max(64);
export const ActionLogSchema = z.strictObject({
  format: z.literal('meniscus-action-log'),
  version: z.union([z.literal(1), z.literal(2)]),
  bench: z.literal('lab-default'),
  model: z.number().int().min(1).optional(),
  seed: z.number().int().nullable(),
  mode: z.enum(['desktop', 'xr', 'manual']),
  objects: z.array(z.string().max(64)).max(256),
  frames: z.array(z.tuple([z.number().int().min(0).max(1e7)], Op)).max(2_000_000),
  snapshots: z.array(z.unknown()).max(64).optional(),
  final: z.record(z.string(), z.number()).optional(),
  steps: z.number().int().min(0).optional(),
  failure: z.strictObject({ frame: z.number().int(), invariant: z.string(), message: z.string() }).optional(),
});

export interface ReplayResult {
  frames: number;
  steps: number;
  model: LabModel;
  /** the first broken invariant and the frame it broke at */
  violation: (Violation & { frame: number }) | null;
  /** the log's liquid-model version equals this one's, so the totals were compared */
  compared: boolean;
  /** totals keys whose replayed value differs from the browser's by more than TOTALS_TOLERANCE × (initial + sourced); a step count that differs is listed as `steps` */
  mismatches: { key: string; browser: number; replay: number }[];
  /** every total equal to the browser's bit for bit */
  bitIdentical: boolean;
}

/**
 * How close the replayed totals must come to the browser's, relative to all the liquid there
 * was. As a rule they are bit-identical; this bounds what a differently rounded last bit in
 * another JavaScript engine could do.
 */
export const TOTALS_TOLERANCE = 1e-12;

export function parseActionLog(text: string): ActionLogData {
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new Error(`not JSON: ${(e as Error).message}`);
  }
  const r = ActionLogSchema.safeParse(raw);
  if (!r.success) {
    const i = r.error.issues[0];
    throw new Error(`${i.path.join('.') || '(root)'}: ${i.message}`);
  }
  return r.data as ActionLogData;
}

export function replay(log: ActionLogData, opts: { check?: boolean; model?: LabModel } = {}): ReplayResult {
  // the free bench, or a bench of the caller's (an experiment's, with its driver detached)
  const model = opts.model ?? benchModel(freeBench());
  const last = new Map<number, number[]>();
  const check = opts.check ?? true;
  let violation: ReplayResult['violation'] = null;
  log.frames.forEach((frame, f) => {
    const [steps, ...ops] = frame as [number, ...number[][]];
    for (const rec of ops) model.apply(recordToOp(model, log, last, rec, f));
    for (let i = 0; i < steps; i++) model.step();
    if (check && !violation) {
      const v = checkWorld(model.world);
      if (v) violation = { ...v, frame: f };
    }
  });
  const mismatches: ReplayResult['mismatches'] = [];
  const compared = (log.model ?? 1) === MODEL_VERSION;
  const t = model.world.totals() as Record<string, number>;
  const scale = Math.max(1e-12, t.initial + t.sourced);
  let bitIdentical = compared;
  if (compared) {
    for (const [key, browser] of Object.entries(log.final ?? {})) {
      if (Object.is(t[key], browser)) continue;
      bitIdentical = false;
      if (!(Math.abs(t[key] - browser) <= TOTALS_TOLERANCE * scale)) mismatches.push({ key, browser, replay: t[key] });
    }
    if (log.steps !== undefined && log.steps !== model.steps) {
      bitIdentical = false;
      mismatches.push({ key: 'steps', browser: log.steps, replay: model.steps });
    }
  }
  return { frames: log.frames.length, steps: model.steps, model, violation, compared, mismatches, bitIdentical };
}

/**
 * One compact log record as the op it stands for (action-log.ts): the core records here, each
 * kind's through its codec. `last` keeps each object's last pose for the records that repeat it.
 * Throws an Error naming the entry for a record that does not fit the log.
 */
export function recordToOp(model: LabModel, log: ActionLogData, last: Map<number, number[]>, rec: readonly (number | null)[], f: number): LabOp | KindOp {
  const name = (i: number) => {
    const id = log.objects[i];
    if (id === undefined) throw new Error(`object index ${i} is not in objects`);
    return id;
  };
  try {
    const code = rec[0] as number;
    switch (code) {
      case 0: {
        const i = rec[1] as number;
        const v = rec.length > 2 ? (rec.slice(2, 9) as number[]) : last.get(i);
        if (v?.length !== 7 || !v) throw new Error(`a pose of ${name(i)} repeats one never given`);
        last.set(i, v);
        return { op: 'pose', id: name(i), position: [v[0], v[1], v[2]], orientation: [v[3], v[4], v[5], v[6]] };
      }
      case 1: {
        const n = rec as number[];
        return { op: 'release', position: [n[1], n[2], n[3]], velocity: [n[4], n[5], n[6]], volume: n[7], conc: n.slice(8) };
      }
      case 5:
        return { op: 'reset' };
      case 6: {
        const snap = log.snapshots?.[rec[1] as number];
        if (snap === undefined) throw new Error(`snapshot ${rec[1]} is not in snapshots`);
        return { op: 'restore', snapshot: snap };
      }
      default: {
        const c = model.codec(code);
        if (!c) throw new Error(`unknown op ${code}`);
        return c.decode(rec.slice(1), name);
      }
    }
  } catch (e) {
    throw new Error(`frames.${f}: ${(e as Error).message}`);
  }
}
