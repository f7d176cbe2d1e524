// The action log: every input the lab model took, in order, and every fixed
// step, so a browser session (fuzzed or not) replays headless bit for bit (`meniscus replay
// LOG.json`). The recorder is the model's own API (LabModel.record): nothing is patched, and
// whichever layer wrote an input — hands, keys, the fuzzer, a script — it is logged once.
// An entry is the inputs given since the previous step, then how many fixed steps followed.
// Numbers are kept at full precision (JSON round-trips doubles exactly). Compact form:
// frames: [steps, op, op, …]; ops (version 2; version 1 logs, which have only 0–2, still replay):
//   [0, obj, x, y, z, qx, qy, qz, qw]   setPose (obj indexes `objects`)
//   [0, obj]                            setPose with the same values as this object's last one
//   [1, x, y, z, vx, vy, vz, volume, c0, c1, …]  release (version 1: the world's emit)
//   [2, tap, on, flow | null]           setTap (tap indexes `objects`)
//   [3, dropper]                        drop
//   [4, bottle, on]                     setSqueezing
//   [5]                                 reset
//   [6, k]                              restore snapshots[k]
//   [7, burette, open]                  setStopcock (logs without it replay as before)
//   [8, pipette, mode]                  setSuction, mode indexing SUCTION_MODES
//   [9, probe, glass | -1, x, h]        setProbe: a meter's or thermometer's probe into glass (or its holder, −1) at (x, h) m
//   [10, meter, buffer]                 calibrateMeter: calibrated against a buffer of that pH
//   [11, strips, glass]                 dip: a pH strip dipped into glass
//   [12, flask]                         invert: a stoppered volumetric flask inverted once
//   [20, solid, glass]                  dropSolid: a solid body dropped into a glass
//   [21, solid]                         releaseSolid: a held solid let go (holding it is setPose, op 0)
//   [22, plate, rpm]                    setStirrer: a hot plate's magnetic stirrer
//   [13, from, into | -1]               setGasTube: the gas from's liquid releases led into into's (or the tube out, −1)
//   [14, plate, set_C | null]           setHotplate: a hot plate's heater set to set_C °C, or off (null)

import { MODEL_VERSION } from '../liquid/version';
import type { KindOp, LabOp, PoseOp, ReleaseOp, RestoreOp } from './apparatus/ops';
import type { LabModel, LabRecorder } from './lab-model';
import type { LabSnapshot } from './lab-snapshot';

export type Op = (number | null)[];
export type LogFrame = [steps: number, ...ops: Op[]];

export interface ActionLogData {
  format: 'meniscus-action-log';
  version: 1 | 2;
  /** the bench the log was recorded on: 'lab-default' is the free bench (bench-layout.ts) */
  bench: 'lab-default';
  /** the liquid model's version (src/liquid/version.ts) the log was recorded with; absent in version 1 (model 1) */
  model?: number;
  seed: number | null;
  mode: 'desktop' | 'xr' | 'manual';
  objects: string[];
  frames: LogFrame[];
  /** the snapshots restored during the session (op 6) */
  snapshots?: LabSnapshot[];
  /** the browser's world totals (m³) after the last frame, for the replay to compare */
  final?: Record<string, number>;
  /** fixed steps the browser took, for the replay to compare */
  steps?: number;
  /** the first broken invariant, when the log ends with one */
  failure?: { frame: number; invariant: string; message: string };
}

export class ActionRecorder implements LabRecorder {
  readonly objects: string[] = [];
  readonly frames: LogFrame[] = [];
  private readonly snapshots: LabSnapshot[] = [];
  private pending: Op[] = [];
  private readonly lastPose = new Map<number, number[]>();
  private scheduled = false;
  failure: ActionLogData['failure'];
  /** fixed steps taken (also when not keeping the log) */
  frameCount = 0;

  constructor(
    private readonly model: LabModel,
    readonly seed: number | null,
    readonly mode: ActionLogData['mode'],
    /** called once after the steps of a frame (on a microtask), with the steps so far */
    private readonly afterFrame: (step: number) => void = () => undefined,
    /** keep the log (off for the soak, whose heap must not grow) */
    private readonly keep = true,
  ) {
    model.record(this);
  }

  /** One applied op, in the log's compact form (the model's core ops here, each kind's through its codec). */
  input(op: LabOp | KindOp): void {
    if (!this.keep) return;
    switch (op.op) {
      case 'pose': {
        const o = op as PoseOp;
        const i = this.index(o.id);
        const v = [...o.position.slice(0, 3), ...o.orientation.slice(0, 4)];
        const last = this.lastPose.get(i);
        if (last?.every((x, k) => Object.is(x, v[k]))) this.pending.push([0, i]);
        else {
          this.lastPose.set(i, v);
          this.pending.push([0, i, ...v]);
        }
        return;
      }
      case 'release': {
        const o = op as ReleaseOp;
        this.pending.push([1, ...o.position.slice(0, 3), ...o.velocity.slice(0, 3), o.volume, ...o.conc]);
        return;
      }
      case 'reset':
        this.pending.push([5]);
        return;
      case 'restore':
        this.pending.push([6, this.snapshots.length]);
        this.snapshots.push(structuredClone((op as RestoreOp).snapshot));
        return;
      default: {
        const c = this.model.codec(op.op);
        if (!c) throw new Error(`the action log has no record for op ${op.op}`);
        this.pending.push([c.code, ...c.encode(op as KindOp, (id) => this.index(id))]);
      }
    }
  }

  step(): void {
    this.frameCount++;
    if (this.keep) {
      const last = this.frames[this.frames.length - 1];
      if (this.pending.length || !last) this.frames.push([1, ...this.pending]);
      else last[0]++;
      this.pending = [];
    }
    if (!this.scheduled) {
      this.scheduled = true;
      queueMicrotask(() => {
        this.scheduled = false;
        this.afterFrame(this.frameCount);
      });
    }
  }

  private index(id: string): number {
    let i = this.objects.indexOf(id);
    if (i < 0) i = this.objects.push(id) - 1;
    return i;
  }

  /** The log so far; inputs given since the last step form a last entry of 0 steps. */
  data(): ActionLogData {
    const t = this.model.world.totals();
    const frames = this.pending.length ? [...this.frames, [0, ...this.pending] as LogFrame] : this.frames.slice();
    return {
      format: 'meniscus-action-log',
      version: 2,
      bench: 'lab-default',
      model: MODEL_VERSION,
      seed: this.seed,
      mode: this.mode,
      objects: this.objects.slice(),
      frames,
      ...(this.snapshots.length ? { snapshots: this.snapshots.slice() } : {}),
      final: { ...t },
      steps: this.model.steps,
      ...(this.failure ? { failure: this.failure } : {}),
    };
  }
}
