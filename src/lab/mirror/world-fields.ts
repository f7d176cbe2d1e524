// The state of a lab that the view, the input and the words read, walked in one fixed order, so
// the model's thread can pack it into one Float64Array a frame and the main thread's replica of
// the same bench can unpack it (view-frame.ts). Both sides build the bench from the same spec, so
// the walk visits the same fields in the same order; what varies in length (the particles) is
// preceded by its count. Nothing here is the model's conserved state: a replica filled this way
// is drawn and read, never stepped. Units: as the model's (SI: m, m³, s).

import type { LiquidWorld } from '../../liquid/world';
import type { LabDisplays } from './displays';

type Writable = { [i: number]: number; length: number } | Float64Array | Float32Array | Int32Array | Uint8Array;

const isTyped = (a: Writable): a is Float64Array | Float32Array | Int32Array | Uint8Array => ArrayBuffer.isView(a);

/** What the walk is given: an array's first n entries, and one number read or written. */
interface FieldVisitor {
  array(a: Writable, n?: number): void;
  /** the number obj[key] (read on the packing side, written on the unpacking side) */
  num<T extends object>(obj: T, key: keyof T & string): void;
  /** the boolean obj[key], as 0 or 1 */
  flag<T extends object>(obj: T, key: keyof T & string): void;
}

/**
 * Visits every field the replica needs of the world, then of the chemistry's displays. Returns
 * what writes back the fields the world keeps behind setters (its clock, the taps, the solid
 * bodies): the unpacking side calls it after the walk.
 */
export function visitLab(w: LiquidWorld, d: LabDisplays, v: FieldVisitor): () => void {
  const clock = { time: w.time, steps: w.steps };
  v.num(clock, 'time');
  v.num(clock, 'steps');
  for (const c of w.containers) {
    pose(v, c.kin.position, c.kin.orientation);
    v.num(c, 'volume');
    v.array(c.tracer);
    v.num(c.up, 'x');
    v.num(c.up, 'y');
    v.num(c.up, 'z');
    v.num(c, 'planeOffset');
    v.num(c, 'level');
    v.num(c, 'outflowRate');
    v.num(c, 'head');
    v.num(c, 'pending');
    v.array(c.surface.heights);
    v.array(c.surface.mask);
  }
  for (const r of w.rods) pose(v, r.kin.position, r.kin.orientation);
  for (const t of w.wet.towels) {
    pose(v, t.kin.position, t.kin.orientation);
    v.num(t, 'volume');
  }
  const taps = w.faucetStates();
  for (const f of taps) {
    v.num(f, 'flow');
    v.num(f, 'pending');
    v.flag(f, 'on');
  }
  const P = w.particles;
  v.num(P, 'count');
  const n = P.count;
  v.array(P.px, n);
  v.array(P.py, n);
  v.array(P.pz, n);
  v.array(P.vx, n);
  v.array(P.vy, n);
  v.array(P.vz, n);
  v.array(P.vol, n);
  v.array(P.origin, n);
  v.array(P.tracer, n * P.tracers);
  for (const f of w.wet.films) film(v, f);
  for (const f of w.wet.innerFilms) if (f) film(v, f.film);
  const pd = w.wet.puddle;
  v.array(pd.vol);
  v.num(pd, 'version');
  const bodies = w.solids.bodies.map((b) => b.toArray());
  for (const b of bodies) v.array(b);
  for (const c of d.containers) {
    v.array(c.rgb);
    v.num(c, 'turbidity');
    v.array(c.mean);
    v.array(c.sediment.suspended_mol);
    v.array(c.sediment.settled_mol);
    v.num(c, 'bubbleRate_mol_s');
    v.num(c, 'tubeBubbleRate_mol_s');
    v.num(c, 'surfaceLift_m');
    v.flag(c, 'gassy');
    v.num(c, 'tubeInto');
    v.num(c, 'rows');
  }
  return () => {
    w.setClock(clock.time, clock.steps);
    for (const f of taps) w.setFaucetState(f.id, f.on, f.flow, f.pending);
    w.solids.bodies.forEach((b, i) => {
      const a = bodies[i];
      b.fromArray(a, w.containers.length);
      b.orientation.set(a[5], a[6], a[7], a[8]); // as sent: fromArray normalises a saved one
    });
  };
}

function pose(v: FieldVisitor, p: { x: number; y: number; z: number }, q: { x: number; y: number; z: number; w: number }): void {
  v.num(p, 'x');
  v.num(p, 'y');
  v.num(p, 'z');
  v.num(q, 'x');
  v.num(q, 'y');
  v.num(q, 'z');
  v.num(q, 'w');
}

function film(v: FieldVisitor, f: { vol: Float64Array; rimDrop: Float64Array; baseDrop: Float64Array; awake: boolean }): void {
  v.array(f.vol);
  v.array(f.rimDrop);
  v.array(f.baseDrop);
  v.flag(f, 'awake');
}

/** Counts the numbers a walk visits (the packing side sizes its buffer with it). */
export class FieldCounter implements FieldVisitor {
  n = 0;
  array(a: Writable, n = a.length): void {
    this.n += n;
  }
  num(): void {
    this.n++;
  }
  flag(): void {
    this.n++;
  }
}

/** Packs the visited fields into `out`, in order. */
export class FieldPacker implements FieldVisitor {
  i = 0;
  constructor(private readonly out: Float64Array) {}
  array(a: Writable, n = a.length): void {
    const o = this.out;
    if (isTyped(a)) o.set(n === a.length ? a : a.subarray(0, n), this.i);
    else for (let k = 0; k < n; k++) o[this.i + k] = a[k];
    this.i += n;
  }
  num<T extends object>(obj: T, key: keyof T & string): void {
    this.out[this.i++] = (obj as Record<string, number>)[key];
  }
  flag<T extends object>(obj: T, key: keyof T & string): void {
    this.out[this.i++] = (obj as Record<string, unknown>)[key] ? 1 : 0;
  }
}

/** Writes the visited fields back from `src`, in order; throws when the buffer does not fit this bench. */
export class FieldUnpacker implements FieldVisitor {
  i = 0;
  constructor(private readonly src: Float64Array) {}
  array(a: Writable, n = a.length): void {
    const s = this.src;
    if (n > a.length || this.i + n > s.length) throw new Error(`view frame: ${s.length} numbers do not fit this bench`);
    if (isTyped(a)) a.set(s.subarray(this.i, this.i + n));
    else for (let k = 0; k < n; k++) a[k] = s[this.i + k];
    this.i += n;
  }
  num<T extends object>(obj: T, key: keyof T & string): void {
    if (this.i >= this.src.length) throw new Error(`view frame: ${this.src.length} numbers do not fit this bench`);
    (obj as Record<string, unknown>)[key] = this.src[this.i++];
  }
  flag<T extends object>(obj: T, key: keyof T & string): void {
    if (this.i >= this.src.length) throw new Error(`view frame: ${this.src.length} numbers do not fit this bench`);
    (obj as Record<string, unknown>)[key] = this.src[this.i++] !== 0;
  }
}
