// A saved world (for autosave and reload): the conserved state — every container's pose,
// volume and tracer amounts, the particles in flight (and those waiting for room in the
// pool), the rods, the taps and the accounting of spills, drains and sources — as a plain,
// structured-clone-safe object, validated with zod on the way back in. Waves and the spatial
// detail of colour are not saved: a restored container starts calm and evenly mixed, with
// exactly the liquid and tracers it had.
// Units: SI, as in the world.

import { z } from 'zod';
import { Quat } from './math/quat';
import { Vec3 } from './math/vec3';
import { BODY_STATE_LENGTH, BODY_STATE_LENGTH_V1 } from './solids/body';
import type { LiquidWorld } from './world';
import { checkWet, restoreWet, snapshotWet, WetSnapshotSchema } from './films/wet-snapshot';

export const SNAPSHOT_VERSION = 1;

const finite = z.number().finite();
const nonNeg = finite.nonnegative();
const vec3 = z.tuple([finite, finite, finite]);
const quat = z.tuple([finite, finite, finite, finite]);
const pose = z.object({ position: vec3, orientation: quat }).strict();

export const WorldSnapshotSchema = z
  .object({
    version: z.literal(SNAPSHOT_VERSION),
    time: nonNeg,
    steps: z.number().int().nonnegative(),
    tracers: z.number().int().min(3).max(256),
    accounting: z
      .object({
        initial: nonNeg,
        sourced: nonNeg,
        spilled: nonNeg,
        drained: nonNeg,
        initialTracer: z.array(finite),
        sourcedTracer: z.array(finite),
        spilledTracer: z.array(finite),
        drainedTracer: z.array(finite),
      })
      .strict(),
    containers: z
      .array(
        z
          .object({
            id: z.string().max(64),
            pose,
            volume: nonNeg,
            tracer: z.array(finite),
            pending: nonNeg,
            pendingTracer: z.array(finite),
            /** cumulative outflow, inflow and spilled-from, m³ (absent in saves from before model version 2) */
            flows: z.tuple([nonNeg, nonNeg, nonNeg]).optional(),
          })
          .strict(),
      )
      .max(256),
    rods: z.array(z.object({ id: z.string().max(64), pose }).strict()).max(64),
    faucets: z.array(z.object({ id: z.string().max(64), on: z.boolean(), flow: nonNeg, pending: nonNeg }).strict()).max(16),
    particles: z
      .object({
        count: z.number().int().nonnegative(),
        /** x, y, z, vx, vy, vz, vol per particle */
        state: z.array(finite),
        tracer: z.array(finite),
        /** the container index each particle left (−1: none), absent in saves from before model version 2 */
        origin: z.array(z.number().int().min(-1)).optional(),
      })
      .strict(),
    /** particles a source released while the pool was full: 7 numbers and K concentrations each */
    queued: z.object({ count: z.number().int().nonnegative(), state: z.array(finite), conc: z.array(finite) }).strict().optional(),
    /** the wall films, the puddle, its run-off and the towels (films/wet-snapshot.ts); absent: a dry bench */
    wet: WetSnapshotSchema.optional(),
    /** the solid bodies (solids/body.ts: BODY_STATE_LENGTH numbers each); absent on a bench without them */
    solids: z.array(z.object({ id: z.string().max(64), state: z.array(finite) }).strict()).max(64).optional(),
  })
  .strict();

export type WorldSnapshot = z.infer<typeof WorldSnapshotSchema>;

export class SnapshotError extends Error {
  constructor(
    readonly path: string,
    message: string,
  ) {
    super(`${path}: ${message}`);
  }
}

const arr = (a: ArrayLike<number>) => Array.from(a);

export function snapshotWorld(w: LiquidWorld): WorldSnapshot {
  const P = w.particles;
  const K = w.tracers;
  const state: number[] = [];
  for (let i = 0; i < P.count; i++) state.push(P.px[i], P.py[i], P.pz[i], P.vx[i], P.vy[i], P.vz[i], P.vol[i]);
  return {
    version: SNAPSHOT_VERSION,
    time: w.time,
    steps: w.steps,
    tracers: K,
    accounting: {
      initial: w.initial,
      sourced: w.sourced,
      spilled: w.spilled,
      drained: w.drained,
      initialTracer: arr(w.initialTracer),
      sourcedTracer: arr(w.sourcedTracer),
      spilledTracer: arr(w.spilledTracer),
      drainedTracer: arr(w.drainedTracer),
    },
    containers: w.containers.map((c) => ({
      id: c.id,
      pose: poseOf(c.kin.position, c.kin.orientation),
      volume: c.volume,
      tracer: arr(c.tracer),
      pending: c.pending,
      pendingTracer: arr(c.pendingTracer),
      flows: [c.outflowTotal, c.inflowTotal, c.spilledFrom] as [number, number, number],
    })),
    rods: w.rods.map((r) => ({ id: r.id, pose: poseOf(r.kin.position, r.kin.orientation) })),
    faucets: w.faucetStates(),
    particles: { count: P.count, state, tracer: arr(P.tracer.subarray(0, P.count * K)), origin: arr(P.origin.subarray(0, P.count)) },
    queued: { count: w.queued.count, ...w.queued.toArrays() },
    wet: snapshotWet(w.wet),
    ...(w.solids.bodies.length ? { solids: w.solids.bodies.map((b) => ({ id: b.id, state: b.toArray() })) } : {}),
  };
}

function poseOf(p: Vec3, q: Quat): { position: [number, number, number]; orientation: [number, number, number, number] } {
  return { position: [p.x, p.y, p.z], orientation: [q.x, q.y, q.z, q.w] };
}

/**
 * Restores a snapshot into a world built the same way (same containers, rods and taps).
 * Validates first and throws SnapshotError naming the field; the world is untouched then.
 */
export function restoreWorld(w: LiquidWorld, raw: unknown): void {
  const r = WorldSnapshotSchema.safeParse(raw);
  if (!r.success) {
    const issue = r.error.issues[0];
    throw new SnapshotError(issue.path.map(String).join('.') || '(root)', issue.message);
  }
  const s = r.data;
  const K = w.tracers;
  if (s.tracers !== K) throw new SnapshotError('tracers', `expected ${K}, got ${s.tracers}`);
  const lengthIs = (path: string, a: unknown[], n: number) => {
    if (a.length !== n) throw new SnapshotError(path, `expected ${n} numbers, got ${a.length}`);
  };
  for (const [k, v] of Object.entries({ initialTracer: s.accounting.initialTracer, sourcedTracer: s.accounting.sourcedTracer, spilledTracer: s.accounting.spilledTracer, drainedTracer: s.accounting.drainedTracer })) lengthIs(`accounting.${k}`, v, K);
  s.containers.forEach((c, i) => {
    if (!w.hasContainer(c.id)) throw new SnapshotError(`containers.${i}.id`, `no container ${JSON.stringify(c.id)} on this bench`);
    lengthIs(`containers.${i}.tracer`, c.tracer, K);
    lengthIs(`containers.${i}.pendingTracer`, c.pendingTracer, K);
    if (c.volume > w.container(c.id).shape.profile.totalVolume * (1 + 1e-9)) throw new SnapshotError(`containers.${i}.volume`, 'more than the container holds');
  });
  s.rods.forEach((r, i) => {
    if (!w.hasObject(r.id)) throw new SnapshotError(`rods.${i}.id`, `no rod ${JSON.stringify(r.id)} on this bench`);
  });
  lengthIs('particles.state', s.particles.state, s.particles.count * 7);
  lengthIs('particles.tracer', s.particles.tracer, s.particles.count * K);
  if (s.particles.count > w.particles.capacity) throw new SnapshotError('particles.count', `more than the pool's ${w.particles.capacity}`);
  if (s.queued) {
    lengthIs('queued.state', s.queued.state, s.queued.count * 7);
    lengthIs('queued.conc', s.queued.conc, s.queued.count * K);
  }
  const bodies = w.solids.bodies;
  if (bodies.length && !s.solids) throw new SnapshotError('solids', `expected the ${bodies.length} solid bodies of this bench`);
  s.solids?.forEach((b, i) => {
    if (!w.solids.body(b.id)) throw new SnapshotError(`solids.${i}.id`, `no solid ${JSON.stringify(b.id)} on this bench`);
    if (b.state?.length !== BODY_STATE_LENGTH_V1) lengthIs(`solids.${i}.state`, b.state, BODY_STATE_LENGTH);
  });

  if (s.wet) {
    const bad = checkWet(w.wet, s.wet);
    if (bad) throw new SnapshotError(bad[0], bad[1]);
  }

  // Valid: apply.
  w.setClock(s.time, s.steps);
  w.initial = s.accounting.initial;
  w.sourced = s.accounting.sourced;
  w.spilled = s.accounting.spilled;
  w.drained = s.accounting.drained;
  w.initialTracer.set(s.accounting.initialTracer);
  w.sourcedTracer.set(s.accounting.sourcedTracer);
  w.spilledTracer.set(s.accounting.spilledTracer);
  w.drainedTracer.set(s.accounting.drainedTracer);
  const p = new Vec3();
  const q = new Quat();
  const conc = new Float64Array(K);
  for (const c of s.containers) {
    const box = w.container(c.id);
    p.set(...c.pose.position);
    q.set(...c.pose.orientation);
    box.kin.setPose(p, q);
    box.kin.update(w.dt);
    box.volume = c.volume;
    box.tracer.set(c.tracer);
    box.pending = c.pending;
    box.due = 0; // the weir's not-yet-whole particle is part of the volume; a restored glass starts afresh
    box.pendingTracer.set(c.pendingTracer);
    [box.outflowTotal, box.inflowTotal, box.spilledFrom] = c.flows ?? [0, 0, 0];
    box.updatePlane();
    box.surface.calm();
    for (let k = 0; k < K; k++) conc[k] = c.volume > 0 ? c.tracer[k] / c.volume : 0;
    box.mixing.reset(c.volume, conc);
  }
  for (const r of s.rods) {
    p.set(...r.pose.position);
    q.set(...r.pose.orientation);
    w.setPose(r.id, p, q);
  }
  for (const f of s.faucets) w.setFaucetState(f.id, f.on, f.flow, f.pending);
  const P = w.particles;
  P.clear();
  const st = s.particles.state;
  for (let i = 0; i < s.particles.count; i++) {
    const o = i * 7;
    const j = P.spawn(st[o], st[o + 1], st[o + 2], st[o + 3], st[o + 4], st[o + 5], st[o + 6], conc.fill(0));
    for (let k = 0; k < K; k++) P.tracer[j * K + k] = s.particles.tracer[i * K + k];
    const from = s.particles.origin?.[i] ?? -1;
    P.origin[j] = from < w.containers.length ? from : -1;
  }
  if (s.solids) w.solids.restore(s.solids);
  restoreWet(w.wet, s.wet);
  w.queued.clear();
  const qs = s.queued;
  // A restored world starts awake; its glasses fall asleep again as they would have.
  w.wakeAll();
  if (qs) for (let i = 0; i < qs.count; i++) w.queued.push(qs.state[i * 7], qs.state[i * 7 + 1], qs.state[i * 7 + 2], qs.state[i * 7 + 3], qs.state[i * 7 + 4], qs.state[i * 7 + 5], qs.state[i * 7 + 6], qs.conc.slice(i * K, i * K + K));
}
