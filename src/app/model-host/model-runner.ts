// The model's side of the thread boundary: builds the named bench, applies each frame's inputs,
// advances the LabModel by the frame and writes the frame's view state, the sampled reports and
// the drops (protocol.ts). It runs in the module worker (model-worker.ts) and, in-process, in the
// unit tests. Everything the model does — its clock, its inputs, the lesson's script driver, the
// chemistry's solves, the samples — happens here, on the model's own schedule.

import { benchModel, freeBench } from '../../lab/bench-layout';
import type { LabModel } from '../../lab/lab-model';
import { ViewFrameWriter, frameBuffers } from '../../lab/mirror/view-frame';
import type { LabReport } from '../../lab/report';
import { CheckedRecording } from '../../lab/checked-recording';
import { lessonLayout, lessonScript } from '../../lesson/index';
import { findLesson } from '../lessons';
import type { BenchName, FromWorker, ToWorker } from './protocol';
import { traceMark, traceMarks } from '../trace-marks';

/** The bench a name stands for (a lesson that is not shipped is refused). */
function benchOf(name: BenchName): LabModel {
  if (name.lesson === null) return benchModel(freeBench());
  const lesson = findLesson(name.lesson);
  if (!lesson) throw new Error(`no shipped lesson ${JSON.stringify(name.lesson)}`);
  return benchModel(lessonLayout(lesson, name.unknowns));
}

export class ModelRunner {
  private model: LabModel | null = null;
  private writer: ViewFrameWriter | null = null;
  private everyFrame = false;
  private slow = 1;
  private recording: CheckedRecording | null = null;
  private readonly samples: LabReport[] = [];
  private readonly drops: [number, string, number][] = [];

  constructor(private readonly post: (m: FromWorker, transfer: Transferable[]) => void) {}

  handle(msg: ToWorker): void {
    if (msg.type === 'init') {
      this.init(msg);
      return;
    }
    if (msg.type === 'crash') throw new Error('model worker: crashed on request');
    const m = this.model;
    if (!m) throw new Error('model worker: a message before init');
    if (msg.type === 'snapshot') {
      this.post({ type: 'snapshot', id: msg.id, snapshot: m.snapshot() }, []);
      return;
    }
    if (msg.type === 'debug') {
      const r = this.recording;
      const debug = { status: r?.status() ?? { frames: m.steps, checks: 0, failure: null }, log: msg.log && r ? r.log() : null, report: m.report() };
      this.post({ type: 'debug', id: msg.id, debug }, []);
      return;
    }
    if (msg.type === 'reports') {
      this.everyFrame = msg.everyFrame;
      return;
    }
    traceMark('meniscus:model');
    const t0 = performance.now();
    for (const op of msg.ops) {
      try {
        m.apply(op);
      } catch (e) {
        this.post({ type: 'refused', seq: msg.seq, message: e instanceof Error ? e.message : String(e) }, []);
      }
    }
    const steps = m.advance(msg.dt, msg.speed);
    const frame = this.writer!.write(msg.dt, msg.reuse);
    const report = this.everyFrame || msg.report || this.samples.length ? m.report() : null;
    // a slower CPU's worker: the frame's work takes `slow` times as long (a busy wait, as a slow core would be busy)
    const took = performance.now() - t0;
    if (this.slow > 1) for (const until = t0 + took * this.slow; performance.now() < until; );
    const out: FromWorker = { type: 'frame', seq: msg.seq, steps, frame, report, samples: this.samples.splice(0), drops: this.drops.splice(0), driving: m.driving, model_ms: performance.now() - t0 };
    this.post(out, frameBuffers(frame));
    traceMark('meniscus:model-end');
  }

  private init(msg: Extract<ToWorker, { type: 'init' }>): void {
    const m = benchOf(msg.bench);
    if (msg.snapshot) m.restore(msg.snapshot);
    if (msg.drive && msg.bench.lesson) m.drive(lessonScript(findLesson(msg.bench.lesson)!, msg.bench.unknowns, m.dt));
    this.model = m;
    this.writer = new ViewFrameWriter(m);
    if (msg.record) this.recording = new CheckedRecording(m, msg.record, (failure, rec) => this.post({ type: 'failure', failure, log: rec.log() }, []));
    this.everyFrame = msg.reportEveryFrame;
    traceMarks(msg.marks);
    this.slow = Number.isFinite(msg.slow) ? Math.max(1, Math.min(10, msg.slow)) : 1;
    m.onDrop((t, id, mL) => this.drops.push([t, id, mL]));
    const every = msg.sampleEvery;
    if (every > 0) m.onSample(every, (r) => this.samples.push(r));
    this.post({ type: 'ready', report: m.report(), steps: m.steps }, []);
  }
}
