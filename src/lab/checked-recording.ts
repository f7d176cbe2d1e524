// A recorded, checked run (after PhET's ?fuzz&ea): the action recorder on a LabModel
// (action-log.ts), and, under ea, the world's invariants (assertions.ts) checked after every
// frame of fixed steps. It lives beside the model, on whichever thread the model runs: the page
// (?worker=off) or the model's worker, so every step is recorded and checked where it is taken.
// A broken invariant is kept once, with the frame it broke in, and told to `onFailure`.

import { type ActionLogData, ActionRecorder } from './action-log';
import { checkWorld } from './assertions';
import type { LabModel } from './lab-model';

export interface RecordingOptions {
  /** the fuzzer's seed (null: a learner's own session) */
  seed: number | null;
  mode: ActionLogData['mode'];
  /** keep the log (off for the soak, whose heap must not grow) */
  keep: boolean;
  /** check the invariants after every frame */
  ea: boolean;
}

export interface RecordingStatus {
  /** fixed steps taken */
  frames: number;
  checks: number;
  failure: ActionLogData['failure'] | null;
}

export class CheckedRecording {
  private readonly rec: ActionRecorder;
  private checks = 0;

  constructor(
    private readonly model: LabModel,
    o: RecordingOptions,
    onFailure: (failure: NonNullable<ActionLogData['failure']>, recording: CheckedRecording) => void,
  ) {
    this.rec = new ActionRecorder(
      model,
      o.seed,
      o.mode,
      (frame) => {
        if (!o.ea || this.rec.failure) return;
        this.checks++;
        const v = checkWorld(this.model.world);
        if (!v) return;
        this.rec.failure = { frame, invariant: v.invariant, message: v.message };
        onFailure(this.rec.failure, this);
      },
      o.keep,
    );
  }

  status(): RecordingStatus {
    return { frames: this.rec.frameCount, checks: this.checks, failure: this.rec.failure ?? null };
  }

  log(): ActionLogData {
    return this.rec.data();
  }
}
