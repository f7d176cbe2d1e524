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
import type { ActionLogData } from '../../lab/action-log';
import type { RecordingOptions, RecordingStatus } from '../../lab/checked-recording';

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
      /** record every input and step, and check the invariants (?fuzz, ?ea); null: not recorded */
      record: RecordingOptions | null;
      /** slow the model by this factor (the browser bench's throttled run: CDP's CPU throttle does not reach a worker) */
      slow: number;
      /** mark each frame's edges on the browser's trace (the browser bench reads the worker's CPU time between them) */
      marks: boolean;
      /** sample a report every this many fixed steps (the lesson session's samples; 0: none) */
      sampleEvery: number;
    }
  /** `report`: answer with a report after this frame (someone waits to read what its inputs did) */
  | { type: 'frame'; seq: number; dt: number; speed: number; ops: (LabOp | KindOp)[]; reuse: Float64Array | null; report?: boolean }
  | { type: 'snapshot'; id: number }
  /** the recording's status, its log (when asked) and the report, all of one step */
  | { type: 'debug'; id: number; log: boolean }
  /** from now on a report with every frame (the test harness reads reports as it pleases) */
  | { type: 'reports'; everyFrame: boolean }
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
  | { type: 'debug'; id: number; debug: DebugCapture }
  /** an invariant broke (the recording's first failure), with the log up to it */
  | { type: 'failure'; failure: NonNullable<ActionLogData['failure']>; log: ActionLogData }
  /** an input the model refused with an error (a restore that does not fit: the message names the field) */
  | { type: 'refused'; seq: number; message: string };

/** A recorded run's status, log and report, taken at one step. */
export interface DebugCapture {
  status: RecordingStatus;
  log: ActionLogData | null;
  report: LabReport;
}
