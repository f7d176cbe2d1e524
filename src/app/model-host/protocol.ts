// The messages between the main thread and the model's worker. The main thread sends, each
// frame, the inputs of that frame (op records, in the order they were applied) with the frame's
// wall time and speed; the worker applies them, advances the model by that frame and answers
// with the frame's view state (src/lab/mirror/view-frame.ts: transferable buffers), the reports
// sampled in it and the drops that fell. A bench is named, not sent: the worker builds the same
// bench from the same lesson and unknowns. Units: s; reports in mL, mm, degrees.

import type { KindOp, LabOp } from '../../lab/lab-model';
import type { LabReport } from '../../lab/report';
import type { LabSnapshot } from '../../lab/lab-snapshot';
import type { ViewFrame } from '../../lab/mirror/view-frame';

/** Which bench: a shipped lesson's with the learner's unknowns, or the free bench (lesson null). */
export interface BenchName {
  lesson: string | null;
  unknowns: Readonly<Record<string, number>>;
}

export type ToWorker =
  | {
      type: 'init';
      bench: BenchName;
      /** the snapshot to start from (a restarted worker), and the frames since it to play again */
      snapshot: LabSnapshot | null;
      /** drive the bench with its lesson's own script (?replay) */
      drive: boolean;
      /** a report with every frame (the test harness), not only at the samples */
      reportEveryFrame: boolean;
      /** sample a report every this many fixed steps (the lesson session's samples; 0: none) */
      sampleEvery: number;
    }
  | { type: 'frame'; seq: number; dt: number; speed: number; ops: (LabOp | KindOp)[]; reuse: Float64Array | null }
  | { type: 'snapshot'; id: number }
  /** testing only: the worker throws at its next message, as a crashed one would */
  | { type: 'crash' };

export type FromWorker =
  | { type: 'ready'; report: LabReport; steps: number }
  | {
      type: 'frame';
      /** the input batch this frame answers */
      seq: number;
      /** fixed steps taken */
      steps: number;
      frame: ViewFrame;
      /** the report at the end of the frame (every frame for the test harness; else only with a sample) */
      report: LabReport | null;
      /** the reports sampled at the fixed steps that were multiples of sampleEvery, in order */
      samples: LabReport[];
      /** drops that fell: lab time s, dropper id, mL */
      drops: [number, string, number][];
      /** a script still drives the model */
      driving: boolean;
      /** the worker's time for this frame, ms */
      model_ms: number;
    }
  | { type: 'snapshot'; id: number; snapshot: LabSnapshot }
  /** an input the model refused with an error (a restore that does not fit: the message names the field) */
  | { type: 'refused'; seq: number; message: string };
