// The lab model in a module worker, seen from the main thread. The main thread keeps a replica
// of the bench (the same LabModel, never stepped): the input layer applies its ops to it as
// before, so a held glass is drawn where the hand is at once, and each accepted op is copied
// into this frame's batch. advance() sends the batch with the frame's wall time; the worker
// applies it, advances and answers with the frame's view state, which is written into the
// replica (the poses of objects moved since are put back where the hand has them). The newest
// state is drawn: the liquid may be a frame behind. When the worker is more than two frames
// behind, the frames wait and merge into one batch. A worker that dies (an error, or no answer
// for WATCHDOG_MS: a tab restored after memory pressure) is restarted from the last snapshot it
// gave (one every SNAPSHOT_EVERY_MS) with every batch sent since, so no input is lost; the
// learner is told. Units: s, ms.

import type { DropListener, KindOp, LabModel, LabOp } from '../../lab/lab-model';
import type { LabSnapshot } from '../../lab/lab-snapshot';
import { ViewFrameReader } from '../../lab/mirror/view-frame';
import type { LabReport } from '../../lab/report';
import type { FailureListener, ModelHost } from './model-host';
import type { BenchName, DebugCapture, FromWorker, ToWorker } from './protocol';
import type { RecordingOptions } from '../../lab/checked-recording';
import { traceMark } from '../trace-marks';

/** What the host talks to: a Worker, or an in-process stand-in in the unit tests. */
export interface WorkerPort {
  postMessage(m: ToWorker, transfer?: Transferable[]): void;
  onmessage: ((e: { data: FromWorker }) => void) | null;
  onerror: ((e: { message?: string }) => void) | null;
  terminate(): void;
}

export interface WorkerHostOptions {
  bench: BenchName;
  /** drive the bench with its lesson's script (?replay) */
  drive: boolean;
  /** a report with every frame (the test harness) */
  reportEveryFrame: boolean;
  /** slow the model by this factor (the bench's throttled run), default 1 */
  slow?: number;
  /** mark each frame's edges on the browser's trace (?marks, the browser bench) */
  marks?: boolean;
  /** record and check the run (?fuzz, ?ea) */
  record?: RecordingOptions | null;
  /** samples every this many fixed steps (the lesson session's) */
  sampleEvery: number;
  /** told when a dead worker was restarted */
  onRestart?: (why: string) => void;
}

interface Batch {
  seq: number;
  dt: number;
  speed: number;
  ops: (LabOp | KindOp)[];
  /** someone waits for a report after it */
  report?: boolean;
}

/** frames in flight before the next ones wait and merge */
const MAX_IN_FLIGHT = 2;
/** a worker that has not answered a frame for this long is taken for dead, ms */
const WATCHDOG_MS = 8000;
/** a gap between two frames longer than this is the page standing still, not the worker, ms */
const PAUSED_MS = 1000;
/** how often the worker is asked for a snapshot to restart from, ms */
const SNAPSHOT_EVERY_MS = 3000;

export class WorkerHost implements ModelHost {
  readonly thread = 'worker';
  readonly mirror: ViewFrameReader;
  modelMs = 0;
  driving: boolean;
  private port: WorkerPort;
  private latest: LabReport;
  /** a reset or restore was applied here: the replica's own report is the fresh one until the worker's next frame */
  private localReport = false;
  /** a reset or restore is in this frame's ops, not yet in a batch */
  private resetPending = false;
  /** the batch that carried the latest reset or restore: answers to earlier ones are of the bench before it */
  private resetSeq = 0;
  private ops: (LabOp | KindOp)[] = [];
  private held: Batch | null = null;
  private seq = 0;
  /** the newest batch answered before a restart: its samples and drops were delivered */
  private delivered = 0;
  private sentAt = new Map<number, number>();
  private lastAdvance = performance.now();
  /** batches sent after the snapshot we would restart from */
  private log: Batch[] = [];
  private restartFrom: { seq: number; snapshot: LabSnapshot } | null = null;
  private snapshotAskedAt = 0;
  private snapshotId = 0;
  private readonly snapshots = new Map<number, { seq: number; resolve: (s: LabSnapshot) => void }>();
  private readonly debugs = new Map<number, (d: DebugCapture) => void>();
  /** requests made while the worker was (re)starting */
  private deferred: ToWorker[] = [];
  /** every request not yet answered, to ask a restarted worker again */
  private readonly asked = new Map<number, ToWorker>();
  private failed: FailureListener = () => undefined;
  /** waiting for the answer to a batch, with a report: by the batch */
  private readonly waiting: { seq: number; resolve: () => void }[] = [];
  private lastSteps = 0;
  private reuse: Float64Array | null = null;
  /** the newest frame received, shown at the start of the next advance */
  private shown: Extract<FromWorker, { type: 'frame' }> | null = null;
  private muted = false;
  /** ids posed by ops not yet answered, with the batch that carried them */
  private readonly posed = new Map<string, { seq: number; position: number[]; orientation: number[] }>();
  private readonly sampleListeners: ((r: LabReport) => void)[] = [];
  private readonly dropListeners: DropListener[] = [];
  restarts = 0;
  /** the main thread's time handling the worker's messages since the last takeMessageMs() */
  private messageMs = 0;
  private restarting = false;
  private readonly source = { report: () => this.report(), forward: (op: LabOp | KindOp) => this.queue(op) };

  /** resolves once the worker is up (inputs given before it wait for it); never rejects */
  readonly ready: Promise<void>;

  /**
   * Starts the worker on the bench `model` (the replica) was built as. Until it is up, the
   * replica's own report (the bench as built) stands for the worker's and frames wait; a worker
   * that cannot start is replaced by `fallback` (the same runner in the page).
   */
  constructor(
    readonly model: LabModel,
    private spawn: () => WorkerPort,
    private readonly opts: WorkerHostOptions,
    fallback: () => WorkerPort,
  ) {
    this.latest = model.report();
    this.driving = opts.drive;
    this.mirror = new ViewFrameReader(model);
    model.replicaOf(this.source);
    this.restarting = true;
    this.port = null as unknown as WorkerPort;
    this.ready = WorkerHost.boot(spawn, opts, null)
      .catch((e) => {
        console.warn(`the model runs in the page's thread: ${e instanceof Error ? e.message : String(e)}`);
        this.spawn = fallback;
        return WorkerHost.boot(fallback, opts, null);
      })
      .then((r) => {
        this.port = r.port;
        this.listen(r.port);
        this.restarting = false;
        for (const m of this.deferred.splice(0)) this.port.postMessage(m);
        this.flush();
      });
  }

  private static boot(spawn: () => WorkerPort, opts: WorkerHostOptions, snapshot: LabSnapshot | null, drive = opts.drive): Promise<{ port: WorkerPort; report: LabReport }> {
    return new Promise((resolve, reject) => {
      const port = spawn();
      const timer = setTimeout(() => reject(new Error('model worker: no answer to init')), WATCHDOG_MS);
      port.onerror = (e) => {
        clearTimeout(timer);
        reject(new Error(`model worker: ${e.message ?? 'failed to start'}`));
      };
      port.onmessage = (e) => {
        if (e.data.type !== 'ready') return;
        clearTimeout(timer);
        resolve({ port, report: e.data.report });
      };
      port.postMessage({ type: 'init', bench: opts.bench, snapshot, drive, reportEveryFrame: opts.reportEveryFrame, sampleEvery: opts.sampleEvery, slow: opts.slow ?? 1, marks: opts.marks ?? false, record: opts.record ?? null });
    });
  }

  private listen(port: WorkerPort): void {
    port.onmessage = (e) => {
      traceMark('meniscus:message');
      const t0 = performance.now();
      this.receive(e.data); // reading e.data deserialises the message: counted too
      this.messageMs += performance.now() - t0;
      traceMark('meniscus:message-end');
    };
    port.onerror = (e) => void this.restart(e.message ?? 'error');
  }

  /** One op the replica accepted: into this frame's batch (copied: the caller reuses a pose op's arrays). */
  private queue(op: LabOp | KindOp): void {
    if (this.muted) return;
    if (op.op === 'pose') {
      const p = op as Extract<LabOp, { op: 'pose' }>;
      const copy = { op: 'pose' as const, id: p.id, position: p.position.slice(0, 3), orientation: p.orientation.slice(0, 4) };
      this.ops.push(copy);
      this.posed.set(p.id, { seq: this.seq + 1, position: copy.position, orientation: copy.orientation });
      return;
    }
    if (op.op === 'reset' || op.op === 'restore') {
      this.localReport = true;
      this.resetPending = true;
    }
    this.ops.push(structuredClone(op));
  }

  advance(dt: number, speed: number): number {
    this.show();
    const ops = this.ops;
    this.ops = [];
    if (this.held) {
      this.held.dt += dt;
      this.held.speed = speed;
      this.held.ops.push(...ops);
    } else this.held = { seq: ++this.seq, dt, speed, ops };
    this.markReset(this.held);
    this.watch();
    return this.lastSteps;
  }

  endFrame(): void {
    this.flush();
  }

  /** The batch that takes a reset or restore asks for a report with its answer, and is remembered. */
  private markReset(b: Batch): void {
    if (!this.resetPending) return;
    this.resetPending = false;
    b.report = true;
    this.resetSeq = b.seq;
  }

  private flush(): void {
    const b = this.held;
    if (!b || this.restarting || this.sentAt.size >= MAX_IN_FLIGHT) return;
    this.held = null;
    for (const p of this.posed.values()) if (p.seq > b.seq) p.seq = b.seq; // merged batches carry them
    this.send(b);
    const now = performance.now();
    if (now - this.snapshotAskedAt > SNAPSHOT_EVERY_MS) {
      this.snapshotAskedAt = now;
      void this.snapshotAt().then((s) => this.keepForRestart(s.seq, s.snapshot));
    }
  }

  private send(b: Batch): void {
    this.log.push(b);
    this.sentAt.set(b.seq, performance.now());
    const reuse = this.reuse;
    this.reuse = null;
    this.port.postMessage({ type: 'frame', seq: b.seq, dt: b.dt, speed: b.speed, ops: b.ops, reuse, report: b.report }, reuse ? [reuse.buffer as ArrayBuffer] : []);
  }

  private watch(): void {
    const now = performance.now();
    // the page itself stood still (a hidden or frozen tab: its worker stood still with it): the wait starts again now
    if (now - this.lastAdvance > PAUSED_MS) for (const seq of this.sentAt.keys()) this.sentAt.set(seq, now);
    this.lastAdvance = now;
    for (const at of this.sentAt.values()) {
      if (now - at <= WATCHDOG_MS) continue;
      void this.restart('no answer');
      return;
    }
  }

  private receive(m: FromWorker): void {
    if (m.type === 'snapshot' || m.type === 'debug') this.asked.delete(m.id);
    if (m.type === 'snapshot') {
      const s = this.snapshots.get(m.id);
      this.snapshots.delete(m.id);
      s?.resolve(m.snapshot);
      return;
    }
    if (m.type === 'debug') {
      this.debugs.get(m.id)?.(m.debug);
      this.debugs.delete(m.id);
      return;
    }
    if (m.type === 'failure') {
      this.failed(m.failure, m.log);
      return;
    }
    if (m.type === 'refused') {
      console.warn(`model worker refused an input: ${m.message}`);
      return;
    }
    if (m.type !== 'frame') return;
    this.sentAt.delete(m.seq);
    this.lastSteps = m.steps;
    this.modelMs = m.model_ms;
    this.driving = m.driving;
    // an answer to a batch from before the bench was reset or restored here: that bench is gone
    const stale = m.seq < this.resetSeq;
    if (stale) this.reuse = m.frame.fields;
    else {
      // the newest frame is shown at the start of the next one, so a frame's view and its readers see one state
      if (this.shown) {
        // a newer frame before the view drew this one: its colour cells are kept, its state dropped
        this.mirror.skip(this.shown.frame, m.frame);
        this.reuse = this.shown.frame.fields;
      }
      this.shown = m;
    }
    if (m.report && !stale) {
      this.latest = m.report;
      this.localReport = false;
    }
    for (let i = this.waiting.length - 1; i >= 0; i--) {
      if (this.waiting[i].seq > m.seq) continue;
      this.waiting[i].resolve();
      this.waiting.splice(i, 1);
    }
    if (m.seq > this.delivered) {
      this.delivered = m.seq;
      // a stale answer's drops and samples are of the bench before the reset: not told
      if (!stale) {
        for (const d of m.drops) for (const l of this.dropListeners) l(d[0], d[1], d[2]);
        for (const r of m.samples) for (const l of this.sampleListeners) l(r);
      }
    }
    this.flush();
  }

  /** Writes the newest view frame into the replica; the poses the hands gave since its batch stay where the hands have them. */
  private show(): void {
    const m = this.shown;
    if (!m) return;
    this.shown = null;
    this.muted = true;
    try {
      this.mirror.apply(m.frame);
      for (const [id, p] of this.posed) {
        if (p.seq <= m.seq) this.posed.delete(id);
        else this.model.apply({ op: 'pose', id, position: p.position, orientation: p.orientation });
      }
    } finally {
      this.muted = false;
    }
    this.reuse = m.frame.fields;
  }

  takeMessageMs(): number {
    const ms = this.messageMs;
    this.messageMs = 0;
    return ms;
  }

  get dt(): number {
    return this.model.dt;
  }

  report(): LabReport {
    if (this.localReport) {
      // the replica was just reset or restored here, and its chemistry solved: its own report is current
      this.model.replicaOf(null);
      try {
        return this.model.report();
      } finally {
        this.model.replicaOf(this.source);
      }
    }
    return this.latest;
  }

  onSample(_every: number, l: (r: LabReport) => void): () => void {
    this.sampleListeners.push(l);
    return () => this.sampleListeners.splice(this.sampleListeners.indexOf(l) >>> 0, 1);
  }

  onDrop(l: DropListener): () => void {
    this.dropListeners.push(l);
    return () => this.dropListeners.splice(this.dropListeners.indexOf(l) >>> 0, 1);
  }

  async snapshot(): Promise<LabSnapshot> {
    return (await this.snapshotAt()).snapshot;
  }

  /** A snapshot after every batch sent so far (this frame's ops not yet sent are not in it). */
  private snapshotAt(): Promise<{ seq: number; snapshot: LabSnapshot }> {
    // the inputs given so far go first (a reset then a save saves the reset bench): as a batch
    // of no time of its own, which changes no step (the clock takes whole steps of the frames' time)
    if (this.ops.length) {
      this.held ??= { seq: ++this.seq, dt: 0, speed: 1, ops: [] };
      this.held.ops.push(...this.ops);
      this.ops = [];
      this.markReset(this.held);
    }
    if (this.held && !this.restarting) {
      const b = this.held;
      this.held = null;
      this.send(b);
    }
    const id = ++this.snapshotId;
    const seq = this.seq - (this.held ? 1 : 0);
    return new Promise((resolve) => {
      this.snapshots.set(id, { seq, resolve: (snapshot) => resolve({ seq, snapshot }) });
      this.request({ type: 'snapshot', id });
    });
  }

  /** A request to the worker; while it (re)starts, sent once it is up, after the batches it plays again. */
  private request(m: ToWorker): void {
    if (m.type === 'snapshot' || m.type === 'debug') this.asked.set(m.id, m);
    if (this.restarting) this.deferred.push(m);
    else this.port.postMessage(m);
  }

  private keepForRestart(seq: number, snapshot: LabSnapshot): void {
    if (this.restartFrom && this.restartFrom.seq >= seq) return;
    this.restartFrom = { seq, snapshot };
    this.log = this.log.filter((b) => b.seq > seq);
  }

  settled(): Promise<void> {
    // the inputs given so far go into the batch waiting to be sent (or a new one of no time):
    // left for the next frame to add, an answer arriving first would send that batch without them
    this.held ??= { seq: ++this.seq, dt: 0, speed: 1, ops: [] };
    this.held.ops.push(...this.ops);
    this.ops = [];
    this.markReset(this.held);
    this.held.report = true;
    const seq = this.held.seq;
    return new Promise((resolve) => this.waiting.push({ seq, resolve }));
  }

  debug(withLog: boolean): Promise<DebugCapture> {
    const id = ++this.snapshotId;
    return new Promise((resolve) => {
      this.debugs.set(id, resolve);
      this.request({ type: 'debug', id, log: withLog });
    });
  }

  onFailure(l: FailureListener): void {
    this.failed = l;
  }

  /** From now on a report with every frame, not only at the samples (the test hook: a test reads reports as it pleases). */
  reportEveryFrame(): void {
    if (this.opts.reportEveryFrame) return;
    this.opts.reportEveryFrame = true;
    this.request({ type: 'reports', everyFrame: true });
  }

  /** testing only: stops the worker, as a browser ends one (in the unit tests' stand-in: throws, as a crashed one would) */
  crash(): void {
    this.port.postMessage({ type: 'crash' });
  }


  /** A new worker from the last snapshot, with every batch sent since played again. */
  private async restart(why: string): Promise<void> {
    if (this.restarting) return;
    this.restarting = true;
    try {
      this.port.onmessage = null;
      this.port.onerror = null;
      this.port.terminate();
      this.restarts++;
      const from = this.restartFrom;
      const replay = this.log.slice();
      this.sentAt.clear();
      this.reuse = null;
      // a script driving from the start would drive again from the start: a restarted replay is the learner's
      const ready = await WorkerHost.boot(this.spawn, this.opts, from?.snapshot ?? null, this.opts.drive && !from);
      this.port = ready.port;
      this.listen(this.port);
      this.log = [];
      for (const b of replay) this.send(b);
      if (this.held) {
        const b = this.held;
        this.held = null;
        this.send(b);
      }
      // what was asked and not answered is asked again, after the batches played again
      this.deferred = [];
      for (const m of this.asked.values()) this.port.postMessage(m);
      this.opts.onRestart?.(why);
    } finally {
      this.restarting = false;
    }
  }
}
