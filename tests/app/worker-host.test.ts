// The model behind the thread boundary gives the same lab as the model in the calling thread:
// the same ops, frame by frame, through WorkerHost and ModelRunner (src/app/model-host) over an
// in-process port that structured-clones every message as postMessage does, against a LabModel
// driven directly. A drop, a pour and a burette delivery end in identical reports and snapshots;
// the lesson session's samples arrive at the same steps; a worker that dies is restarted from
// its last snapshot with every frame since played again, and nothing is lost; a restore that does
// not fit is refused on the page, naming the field, and reaches no worker; a worker that cannot
// start is replaced by the runner in the page.
import { describe, expect, it } from 'vitest';
import { drawUnknowns } from '../../src/lesson/unknowns';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import type { LabModel } from '../../src/lab/lab-model';
import type { LabReport } from '../../src/lab/report';
import { lessonLayout, sampleEvery } from '../../src/lesson/index';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { findLesson } from '../../src/app/lessons';
import { InPagePort } from '../../src/app/model-host/in-page-port';
import type { BenchName } from '../../src/app/model-host/protocol';
import { WorkerHost } from '../../src/app/model-host/worker-host';

const settle = () => new Promise((r) => setTimeout(r, 0));

/** Waits until the host has an answer to every frame it sent. */
async function drain(host: WorkerHost): Promise<void> {
  for (let i = 0; i < 200; i++) {
    await settle();
    if ((host as unknown as { sentAt: Map<number, number> }).sentAt.size === 0 && !(host as unknown as { held: unknown }).held) return;
  }
  throw new Error('the worker never answered');
}

type Inputs = (m: LabModel, frame: number) => void;

/** The same frames through the worker host and straight into a model of this thread. */
async function both(bench: BenchName, layout: () => LabModel, inputs: Inputs, frames: number, opts: { crashAt?: number } = {}) {
  const direct = layout();
  const replica = layout();
  const ports: InPagePort[] = [];
  const restarts: string[] = [];
  const spawn = () => {
    const p = new InPagePort();
    ports.push(p);
    return p;
  };
  const host = new WorkerHost(replica, spawn, { bench, drive: false, reportEveryFrame: true, sampleEvery: sampleEvery(direct.dt), onRestart: (why) => restarts.push(why) }, spawn);
  await host.ready;
  const viaHost: number[] = [];
  const inThread: number[] = [];
  host.onSample(sampleEvery(direct.dt), (r) => viaHost.push(r.time_s));
  direct.onSample(sampleEvery(direct.dt), (r) => inThread.push(r.time_s));
  for (let f = 0; f < frames; f++) {
    inputs(direct, f);
    direct.advance(1 / 60);
    inputs(replica, f);
    host.advance(1 / 60, 1);
    host.endFrame();
    if (f === opts.crashAt) host.crash();
    // now and then let the worker fall behind, so frames merge
    if (f % 7 !== 3) await drain(host);
  }
  await drain(host);
  return { direct, host, viaHost, inThread, restarts, ports };
}

/** The report less the step timings, the only fields that are the wall clock's, not the model's. */
function comparable(r: LabReport): unknown {
  const o = JSON.parse(JSON.stringify(r));
  delete o.diagnostics.step_ms_median;
  delete o.diagnostics.step_ms_p99;
  return o;
}

const q = new Quat();

describe('the model on a worker', () => {
  it('a drop and a pour give the same report and snapshot as in the calling thread', async () => {
    const inputs: Inputs = (m, f) => {
      if (f === 0) m.setPose('dropper-naoh', new Vec3(m.world.container('beaker-100').position.x, 0.18, m.world.container('beaker-100').position.z), q);
      if (f > 0 && f < 60 && f % 10 === 0) m.drop('dropper-naoh');
      if (f >= 60 && f < 200) {
        const c = m.world.container('beaker-250');
        m.setPose('beaker-250', new Vec3(c.position.x, 0.14, c.position.z), new Quat().setAxisAngle(new Vec3(0, 0, 1), Math.min(1.6, (f - 60) * 0.02)));
      }
    };
    const { direct, host, viaHost, inThread, restarts } = await both({ lesson: null, unknowns: {} }, () => benchModel(freeBench()), inputs, 260);
    expect(restarts).toEqual([]);
    const r = host.report();
    expect(r.totals.sourced_mL).toBeGreaterThan(0.2);
    expect(r.totals.spilled_mL + r.containers['beaker-250'].volume_mL).toBeLessThan(direct.report().containers['beaker-250'].volume_mL + 1000);
    expect(comparable(r)).toEqual(comparable(direct.report()));
    expect((await host.snapshot()).world).toEqual(direct.snapshot().world);
    // the session's samples: the same lab times, in order
    expect(viaHost).toEqual(inThread);
    expect(viaHost.length).toBeGreaterThan(10);
  });

  it('a burette delivery gives the same report as in the calling thread', async () => {
    const lesson = findLesson('acid-base-titration')!;
    const unknowns = drawUnknowns(lesson.unknowns ?? [], 'guest', lesson.id);
    const layout = () => benchModel(lessonLayout(lesson, unknowns));
    const inputs: Inputs = (m, f) => {
      if (f === 10) m.setStopcock('burette', 1);
      if (f === 200) m.setStopcock('burette', 0.15);
      if (f === 320) m.setStopcock('burette', 0);
    };
    const { direct, host } = await both({ lesson: lesson.id, unknowns }, layout, inputs, 400);
    const r = host.report();
    expect(comparable(r)).toEqual(comparable(direct.report()));
    const delivered = direct.report().containers.burette.volume_mL;
    expect(delivered).toBeLessThan(layout().report().containers.burette.volume_mL - 1);
  });

  it('a worker that dies is restarted from its last snapshot, and no input is lost', async () => {
    const inputs: Inputs = (m, f) => {
      if (f === 0) m.setPose('dropper-naoh', new Vec3(m.world.container('beaker-100').position.x, 0.18, m.world.container('beaker-100').position.z), q);
      if (f > 0 && f % 15 === 0) m.drop('dropper-naoh');
    };
    const { direct, host, restarts, ports } = await both({ lesson: null, unknowns: {} }, () => benchModel(freeBench()), inputs, 240, { crashAt: 150 });
    expect(restarts.length).toBe(1);
    expect(ports.length).toBe(2);
    expect(ports[0].dead).toBe(true);
    const r = host.report();
    const d = direct.report();
    // every drop reached the restarted model: the same liquid, drop for drop
    expect(r.totals.sourced_mL).toBeCloseTo(d.totals.sourced_mL, 9);
    expect(r.containers['beaker-100'].volume_mL).toBeCloseTo(d.containers['beaker-100'].volume_mL, 6);
    expect(r.time_s).toBe(d.time_s);
  });

  it('a save asked for right after a reset is of the reset bench', async () => {
    const replica = benchModel(freeBench());
    const host = new WorkerHost(replica, () => new InPagePort(), { bench: { lesson: null, unknowns: {} }, drive: false, reportEveryFrame: true, sampleEvery: 0 }, () => new InPagePort());
    await host.ready;
    const built = replica.snapshot(new Date(0)).world;
    replica.setTap(true);
    for (let i = 0; i < 30; i++) {
      host.advance(1 / 60, 1);
      host.endFrame();
      await drain(host);
    }
    expect((await host.snapshot()).world.accounting.sourced).toBeGreaterThan(0);
    // the reset bench is saved at once (Reset, then the autosave): the reset reaches the worker first
    replica.reset();
    const saved = await host.snapshot();
    expect(saved.world.accounting).toEqual(built.accounting);
    expect(saved.world.containers).toEqual(built.containers);
  });

  it('every report after a restore is of one bench: the restored one, its liquid balanced at every frame', async () => {
    const replica = benchModel(freeBench());
    // no report with every frame (a page without the test hook): reports come with samples and resets
    const host = new WorkerHost(replica, () => new InPagePort(), { bench: { lesson: null, unknowns: {} }, drive: false, reportEveryFrame: false, sampleEvery: 0 }, () => new InPagePort());
    await host.ready;
    replica.setTap(true, 40e-6); // the tap runs: liquid is sourced every step, so the accounts move
    const frame = async (wait: boolean) => {
      host.advance(1 / 60, 1);
      host.endFrame();
      if (wait) await drain(host);
      else await settle();
      return host.report();
    };
    for (let i = 0; i < 20; i++) await frame(true);
    const snap = await host.snapshot();
    for (let i = 0; i < 40; i++) await frame(true);
    replica.restore(snap);
    const seen: { drift: number; t: number }[] = [];
    // frames in flight across the restore, read at every frame as the HUD and the words read it
    for (let i = 0; i < 40; i++) {
      const r = await frame(i % 3 === 0);
      seen.push({ drift: r.totals.drift_mL, t: r.time_s });
    }
    expect(Math.max(...seen.map((x) => Math.abs(x.drift)))).toBeLessThan(1e-6);
    // never a report of the bench as it was before the restore (later than the save plus the frames since)
    expect(Math.max(...seen.map((x) => x.t))).toBeLessThanOrEqual(snap.world.time + 41 / 60 + 1e-9);
  });

  it('an input that waits to be settled reaches the model in the batch it waits on, even when an answer comes first', async () => {
    const replica = benchModel(freeBench());
    const host = new WorkerHost(replica, () => new InPagePort(), { bench: { lesson: null, unknowns: {} }, drive: false, reportEveryFrame: false, sampleEvery: 0 }, () => new InPagePort());
    await host.ready;
    for (let i = 0; i < 3; i++) {
      host.advance(1 / 60, 1);
      host.endFrame();
      await drain(host);
    }
    const c = replica.world.containers[0];
    // a frame in flight, then a key moves a glass and asks to hear what it did (the instruments' keys do):
    // the frame's answer arrives before the next frame, and sends the batch the key waits on
    host.advance(1 / 60, 1);
    host.endFrame();
    const x = c.position.x + 0.05;
    replica.setPose(c.id, new Vec3(x, c.position.y, c.position.z), new Quat());
    await host.settled();
    expect(host.report().containers[c.id].position_mm[0]).toBeCloseTo(x * 1000, 6);
  });

  it('a worker that cannot start is replaced by the runner in the page', async () => {
    const replica = benchModel(freeBench());
    const broken = () => ({ postMessage: () => undefined, terminate: () => undefined, onmessage: null, set onerror(f: ((e: { message?: string }) => void) | null) { setTimeout(() => f?.({ message: 'blocked by CSP' }), 0); } });
    const host = new WorkerHost(replica, broken, { bench: { lesson: null, unknowns: {} }, drive: false, reportEveryFrame: true, sampleEvery: 0 }, () => new InPagePort());
    await host.ready;
    replica.setTap(true);
    for (let i = 0; i < 30; i++) {
      host.advance(1 / 60, 1);
      host.endFrame();
      await drain(host);
    }
    expect(host.report().totals.sourced_mL).toBeGreaterThan(5);
  });

  it('a restore that does not fit is refused on the page, naming the field', async () => {
    const replica = benchModel(freeBench());
    const host = new WorkerHost(replica, () => new InPagePort(), { bench: { lesson: null, unknowns: {} }, drive: false, reportEveryFrame: true, sampleEvery: 0 }, () => new InPagePort());
    await host.ready;
    const snap = replica.snapshot() as unknown as { world: { containers: { volume: number }[] } };
    snap.world.containers[0].volume = -1;
    expect(() => replica.restore(snap)).toThrow(/world\.containers\.0\.volume/);
    host.advance(1 / 60, 1);
    host.endFrame();
    await drain(host);
    expect(host.report().containers[replica.world.containers[0].id].volume_mL).toBeGreaterThan(0);
  });
});
