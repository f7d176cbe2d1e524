// The one script driver: a compiled experiment's pose tracks and timed events,
// written into a LabModel through its inputs before each fixed step — the same path the
// learner's hands take. It serves `meniscus run`, the lessons' headless play-through and the
// browser's ?replay, so a script drips, pours and runs the tap the same way in all three.
// Time is counted in whole steps from when the driver was attached (no accumulated sums): an
// event at t fires before the step that starts at t (step round(t/dt)), and the poses of a
// step are the tracks' at that step's end. Units: SI (s, m).

import type { CompiledExperiment } from '../experiment/index';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { LabDriver, LabModel } from './lab-model';

const _p = new Vec3();
const _q = new Quat();

export class ScriptDriver implements LabDriver {
  private next = 0;
  /** steps taken since the script started */
  private n = 0;
  private readonly lastStep: number;
  /** event i fires before step fireAt[i] */
  private readonly fireAt: Int32Array;
  finished = false;

  constructor(
    readonly compiled: CompiledExperiment,
    readonly dt: number,
  ) {
    this.lastStep = Math.round(compiled.untilS / dt);
    this.fireAt = Int32Array.from(compiled.events, (e) => Math.max(0, Math.round(e.t / dt)));
  }

  /** The script's own time, s: steps since it started × dt. */
  get time(): number {
    return this.n * this.dt;
  }

  beforeStep(model: LabModel): void {
    const n = this.n++;
    const tEnd = (n + 1) * this.dt;
    for (const [id, track] of this.compiled.tracks) {
      track.sample(tEnd, _p, _q);
      model.setPose(id, _p, _q);
    }
    const ev = this.compiled.events;
    while (this.next < ev.length && this.fireAt[this.next] <= n) {
      const e = ev[this.next++];
      if (e.kind === 'drop') model.drop(e.dropper);
      else if (e.kind === 'stopcock') model.setStopcock(e.burette, e.open);
      else if (e.kind === 'suction') model.setSuction(e.pipette, e.mode);
      else if (e.kind === 'probe') model.setProbe(e.meter, e.in, e.x, e.h);
      else if (e.kind === 'calibrate') model.calibrateMeter(e.meter, e.buffer);
      else if (e.kind === 'dip') model.dip(e.strip, e.in);
      else if (e.kind === 'invert') model.invert(e.container);
      else if (e.kind === 'drop-solid') model.dropSolid(e.solid, e.into);
      else if (e.kind === 'stirrer') model.setStirrer(e.plate, e.rpm);
      else if (e.kind === 'hotplate') model.setHotplate(e.plate, e.set);
      else if (e.kind === 'gas-tube') model.setGasTube(e.from, e.into);
      else model.setTap(e.on, e.flow);
    }
    if (n + 1 >= this.lastStep && this.next >= ev.length) this.finished = true;
  }
}
