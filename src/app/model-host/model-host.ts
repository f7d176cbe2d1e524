// What the running lab asks of the model it draws, whichever thread the model runs on: this
// frame's inputs applied and the model advanced, the latest report, the lesson session's samples
// and drops, and a snapshot for the autosave. InThreadHost runs the LabModel here (?worker=off,
// and wherever no worker can start); WorkerHost (worker-host.ts) runs it in a module worker and
// keeps a replica here that the view, the input and the words read.

import type { DropListener, LabModel } from '../../lab/lab-model';
import type { LabSnapshot } from '../../lab/lab-snapshot';
import type { ViewFrameReader } from '../../lab/mirror/view-frame';
import type { LabReport } from '../../lab/report';
import type { ActionLogData } from '../../lab/action-log';
import { CheckedRecording, type RecordingOptions } from '../../lab/checked-recording';
import type { DebugCapture } from './protocol';

export type FailureListener = (failure: NonNullable<ActionLogData['failure']>, log: ActionLogData) => void;

export interface ModelHost {
  /** the model the view, the input and the words read: the model itself, or the worker's replica */
  readonly model: LabModel;
  /** the chemistry's displays and colour cells the view draws from a replica (null: the model's own) */
  readonly mirror: ViewFrameReader | null;
  /** this frame's inputs (already applied to `model`) go to the model, which advances by the frame; returns the fixed steps the newest state took */
  advance(dt: number, speed: number): number;
  /** the page's work on this frame is done: the frame's batch goes to the model now, so the model's thread works while the page's waits for the next frame */
  endFrame(): void;
  /** the latest report */
  report(): LabReport;
  /** calls `l` with the report at every fixed step that is a multiple of `every` */
  onSample(every: number, l: (r: LabReport) => void): () => void;
  onDrop(l: DropListener): () => void;
  snapshot(): Promise<LabSnapshot>;
  /** a script (the lesson's replay) still drives the model */
  readonly driving: boolean;
  /** the model's time for the newest frame, ms */
  readonly modelMs: number;
  /** where the model runs */
  readonly thread: 'main' | 'worker';
  /** the model's fixed step, s */
  readonly dt: number;
  /** the recorded run's status (?fuzz, ?ea), its log when asked and the report, all of one step */
  debug(withLog: boolean): Promise<DebugCapture>;
  /** the main thread's time spent on the model's messages since the last call, ms (counted in the frame's JS) */
  takeMessageMs(): number;
  /** resolves once the model's thread is up */
  readonly ready: Promise<void>;
  /** resolves once the model has taken the inputs given so far and a report after them is here */
  settled(): Promise<void>;
  /** told once when the recorded run breaks an invariant */
  onFailure(l: FailureListener): void;
}

/** The model on the main thread. */
export class InThreadHost implements ModelHost {
  readonly mirror = null;
  readonly thread = 'main';
  modelMs = 0;
  private readonly recording: CheckedRecording | null;
  private failed: FailureListener = () => undefined;

  constructor(
    readonly model: LabModel,
    record: RecordingOptions | null = null,
  ) {
    this.recording = record ? new CheckedRecording(model, record, (f, r) => this.failed(f, r.log())) : null;
  }

  debug(withLog: boolean): Promise<DebugCapture> {
    const r = this.recording;
    return Promise.resolve({ status: r?.status() ?? { frames: this.model.steps, checks: 0, failure: null }, log: withLog && r ? r.log() : null, report: this.model.report() });
  }

  onFailure(l: FailureListener): void {
    this.failed = l;
  }

  settled(): Promise<void> {
    return Promise.resolve();
  }

  readonly ready = Promise.resolve();

  takeMessageMs(): number {
    return 0;
  }

  get dt(): number {
    return this.model.dt;
  }

  advance(dt: number, speed: number): number {
    const t0 = performance.now();
    const n = this.model.advance(dt, speed);
    this.modelMs = performance.now() - t0;
    return n;
  }

  endFrame(): void {}

  report(): LabReport {
    return this.model.report();
  }

  onSample(every: number, l: (r: LabReport) => void): () => void {
    return this.model.onSample(every, l);
  }

  onDrop(l: DropListener): () => void {
    return this.model.onDrop(l);
  }

  snapshot(): Promise<LabSnapshot> {
    return Promise.resolve(this.model.snapshot());
  }

  get driving(): boolean {
    return this.model.driving;
  }
}
