// Where liquid goes outside the glass (docs/model.md, "Beyond the paper: films, dribbling and
// puddles"): each container's outer wall film (wall-film.ts), the dribbling at its lip
// (dribble.ts) and the glass rod that stops it, the drips, the puddle on the bench (puddle.ts)
// and its run-off to the floor and the sink, and the paper towels (towel.ts). The LiquidWorld owns
// one and calls it at fixed points of its step; the conserved accounts are here: on the glass
// (films and hanging drops), and the split of the spilled liquid into the bench (puddle and
// towels), the floor and the sink. Units: SI (m, m³, s).

import type { Container } from '../container';
import { pointVelocity } from '../kinematics';
import type { Quat } from '../math/quat';
import type { Rng } from '../math/rng';
import { Vec3 } from '../math/vec3';
import type { ParticlePool } from '../particles/pool';
import type { Rod } from '../rod';
import { atan2 as atan2Of, cos as cosOf, sin as sinOf } from '../math/portable';
import { SPOUT_LIP_RADIUS } from './constants';
import { dribbleShare } from './dribble';
import { Puddle, type PuddleSpec, type SinkRect } from './puddle';
import { Towel, type TowelSpec } from './towel';
import { type FilmOutlet, WallFilm } from './wall-film';
import { hasInnerFilm, InnerFilm } from './inner-film';

/** the free bench's top when a world is given none (the lab passes its own), m */
export const DEFAULT_BENCH: PuddleSpec = { minX: -1, maxX: 1, minZ: -1, maxZ: 1 };
/** a rod counts as held against the lip within its radius plus this, m */
export const ROD_TOUCH = 0.004;
/** the speed of the liquid leaving a rod's lower end, m/s */
export const ROD_STREAM_SPEED = 0.15;
/** a glass whose base edge is this close to the bench top stands on it, m */
export const ON_BENCH = 0.002;

const _l = new Vec3();
const _w = new Vec3();
const _v = new Vec3();
const _a = new Vec3();
const _up = new Vec3();

export interface DripSink {
  /** spawns a falling drop (whole particles), returns false when the pool has no room */
  spawnDrop(x: number, y: number, z: number, vx: number, vy: number, vz: number, vol: number, amounts: Float64Array, o: number, origin: number): boolean;
  /** counts liquid that reached the bench without flying (the base edge of glass `origin` on the bench) as spilled */
  spilledDirect(vol: number, amounts: Float64Array, o: number, origin: number): void;
}

export class WetSurfaces {
  readonly films: WallFilm[] = [];
  /** each container's inner-wall film above its liquid (inner-film.ts), or null for volumetric glass */
  readonly innerFilms: (InnerFilm | null)[] = [];
  readonly puddle: Puddle;
  readonly towels: Towel[] = [];
  readonly sinks: SinkRect[] = [];
  readonly tracers: number;
  /** the last step's dribbling per container: share of the outflow (0..1), and whether a rod guided it */
  readonly dribbled: number[] = [];
  readonly rodGuided: boolean[] = [];
  private readonly outlet: FilmOutlet & { c: Container | null; ci: number; sink: DripSink | null };
  /** where the inner film's liquid goes: back into the glass's liquid, or over the rim onto the outer film */
  private readonly innerOutlet: FilmOutlet & { c: Container | null; ci: number };

  constructor(bench: PuddleSpec, tracers: number) {
    this.tracers = tracers;
    this.puddle = new Puddle(bench, tracers);
    const self = this;
    this.outlet = {
      c: null,
      ci: -1,
      sink: null,
      onBench: false,
      drip(x, y, z, vol, amounts, o) {
        return self.drip(x, y, z, vol, amounts, o);
      },
    };
    this.innerOutlet = {
      c: null,
      ci: -1,
      // its base-end drops (the inside bottom) go back at once
      onBench: true,
      drip(x, y, z, vol, amounts, o) {
        return self.innerDrip(x, y, z, vol, amounts, o);
      },
    };
  }

  addContainer(c: Container): void {
    this.films.push(new WallFilm(c.shape, this.tracers));
    this.innerFilms.push(hasInnerFilm(c) ? new InnerFilm(c, this.tracers) : null);
    this.dribbled.push(0);
    this.rodGuided.push(false);
  }

  addSink(s: SinkRect): void {
    this.sinks.push({ ...s });
    this.puddle.addSink(s);
  }

  addTowel(spec: TowelSpec): Towel {
    const t = new Towel(spec, this.tracers);
    this.towels.push(t);
    return t;
  }

  towel(id: string): Towel | undefined {
    return this.towels.find((t) => t.id === id);
  }

  /**
   * Before container c's (index ci) pending outflow becomes a stream: the share that dribbles
   * moves onto its outer wall at the lip, unless a rod is held against the lip. Returns the rod
   * that guides the stream, or null.
   */
  dribble(c: Container, ci: number, dt: number, rods: readonly Rod[], g: number): Rod | null {
    this.dribbled[ci] = 0;
    this.rodGuided[ci] = false;
    if (!(c.pending > 0)) return null;
    const rod = this.rodAtLip(c, rods);
    if (rod) {
      this.rodGuided[ci] = true;
      return rod;
    }
    // the weir's flow (what is released is whole particles, lumpier than the flow); when it has stopped, the last remainder
    const flow = c.outflowRate > 0 ? c.outflowRate : c.pending / dt;
    const spout = c.shape.spout;
    const film = this.films[ci];
    const col = film.columnAt(c.lip.phi);
    const onSpout = spout !== null && Math.abs(angleBetween(c.lip.phi, spout.azimuth)) < spout.halfWidth;
    const lipRadius = onSpout ? SPOUT_LIP_RADIUS : 0.5 * c.shape.wall;
    const width = wettedWidth(c);
    // the outer wall below the lip, against straight down: its direction in the world
    c.orientation.rotate(_l.set(0, -1, 0), _a);
    const d = dribbleShare({ flow, head: c.head, width, lipRadius, cosBeta: -_a.y, gravity: g });
    const share = d.share;
    this.dribbled[ci] = share;
    if (!(share > 1e-6)) return null;
    const v = c.pending * share;
    const K = this.tracers;
    const t = this.scratchAmounts();
    for (let k = 0; k < K; k++) {
      t[k] = c.pendingTracer[k] * share;
      c.pendingTracer[k] -= t[k];
    }
    c.pending -= v;
    if (c.pending < 1e-18) {
      // all of it dribbled: any rounding residue of the tracers goes with it
      for (let k = 0; k < K; k++) {
        t[k] += c.pendingTracer[k];
        c.pendingTracer[k] = 0;
      }
      c.pending = 0;
    }
    film.add(0, col, v, t);
    return null;
  }

  private amounts: Float64Array | null = null;
  private scratchAmounts(): Float64Array {
    if (!this.amounts) this.amounts = new Float64Array(this.tracers);
    return this.amounts;
  }

  /** A rod whose axis passes within its radius + ROD_TOUCH of c's lip point and reaches below it. */
  private rodAtLip(c: Container, rods: readonly Rod[]): Rod | null {
    if (!rods.length) return null;
    const r = c.rim.radius + c.shape.wall * 0.5;
    const lipY = c.shape.profile.height;
    c.toWorld(_l.set(r * cosOf(c.lip.phi), lipY, r * sinOf(c.lip.phi)), _w);
    for (const rod of rods) {
      const p = rod.kin.position;
      rod.kin.orientation.rotate(_l.set(0, 1, 0), _a);
      const t = Math.max(0, Math.min(rod.length, (_w.x - p.x) * _a.x + (_w.y - p.y) * _a.y + (_w.z - p.z) * _a.z));
      const dx = p.x + _a.x * t - _w.x;
      const dy = p.y + _a.y * t - _w.y;
      const dz = p.z + _a.z * t - _w.z;
      if (dx * dx + dy * dy + dz * dz > (rod.radius + ROD_TOUCH) ** 2) continue;
      if (p.y < _w.y - 0.005) return rod;
    }
    return null;
  }

  /** The particles [from, P.count) just emitted at c's lip run down the rod instead: they leave from its lower end. */
  guideDownRod(P: ParticlePool, from: number, rod: Rod, rng: Rng): void {
    const p = rod.kin.position;
    rod.kin.orientation.rotate(_l.set(0, 1, 0), _a);
    // down the rod: from its upper part toward its tip
    const s = _a.y > 0 ? -1 : 1;
    for (let i = from; i < P.count; i++) {
      P.px[i] = p.x + (s < 0 ? 0 : _a.x * rod.length) + rng.signed() * 0.0005;
      P.py[i] = p.y + (s < 0 ? 0 : _a.y * rod.length) - 0.002;
      P.pz[i] = p.z + (s < 0 ? 0 : _a.z * rod.length) + rng.signed() * 0.0005;
      const vs = ROD_STREAM_SPEED * s;
      P.vx[i] = _a.x * vs + rod.kin.velocity.x;
      P.vy[i] = Math.min(_a.y * vs, -0.05) + rod.kin.velocity.y;
      P.vz[i] = _a.z * vs + rod.kin.velocity.z;
      P.origin[i] = -1;
    }
  }

  /** One step of the films (drips through `sink`), the puddle and the towels; a sleeping glass's films are at rest and skipped. Returns the sub-steps taken. */
  step(dt: number, g: number, containers: readonly Container[], sink: DripSink): number {
    const o = this.outlet;
    o.sink = sink;
    let subs = 0;
    for (let ci = 0; ci < containers.length; ci++) {
      const c = containers[ci];
      if (c.asleep) continue;
      const f = this.films[ci];
      o.c = c;
      o.ci = ci;
      // the base edge stands on the bench: its lowest point (cavity-local y = −wall at the rim of the base) within ON_BENCH
      c.toWorld(_l.set(0, -c.shape.wall, 0), _w);
      c.orientation.rotate(_l.set(0, 1, 0), _up);
      o.onBench = _up.y > 0.999 && _w.y < ON_BENCH && this.puddle.cellAt(_w.x, _w.z) >= 0;
      f.step(dt, c.up, g, o);
      subs += f.lastSubsteps;
      const inner = this.innerFilms[ci];
      if (inner) {
        this.innerOutlet.c = c;
        this.innerOutlet.ci = ci;
        inner.step(dt, g, this.innerOutlet);
        subs += inner.film.lastSubsteps;
      }
    }
    o.c = null;
    this.innerOutlet.c = null;
    this.puddle.step(dt, g);
    subs += this.puddle.lastSubsteps;
    for (const t of this.towels) t.step(dt, this.puddle, this.sinks);
    return subs;
  }

  private drip(x: number, y: number, z: number, vol: number, amounts: Float64Array, o: number): boolean {
    const out = this.outlet;
    const c = out.c!;
    c.toWorld(_l.set(x, y, z), _w);
    if (out.onBench && y < c.shape.wall * -0.5) {
      // the base edge on the bench: into the puddle beside the glass
      out.sink!.spilledDirect(vol, amounts, o, out.ci);
      this.puddle.deposit(_w.x, _w.z, vol, amounts, o);
      return true;
    }
    const v = pointVelocity(c.kin, _w, _v);
    return out.sink!.spawnDrop(_w.x, _w.y - 0.0015, _w.z, v.x, Math.min(v.y, 0) - 0.05, v.z, vol, amounts, o, out.ci);
  }

  /** The inner film's liquid leaving the wall at cavity-local (x, y, z): over the rim onto the outer wall's top row, else back into the liquid. */
  private innerDrip(x: number, y: number, z: number, vol: number, amounts: Float64Array, o: number): boolean {
    const out = this.innerOutlet;
    const c = out.c!;
    if (y >= c.shape.profile.height - 1e-9) {
      const f = this.films[out.ci];
      f.add(0, f.columnAt(atan2Of(z, x)), vol, amounts, o);
    } else c.absorb(vol, amounts, o, x, z, 0);
    return true;
  }

  /** Liquid that fell onto the bench top (or past it) at (x, z). */
  land(x: number, z: number, vol: number, amounts: Float64Array, o: number): void {
    this.puddle.deposit(x, z, vol, amounts, o);
  }

  /** Liquid that went astray (non-finite motion): the floor. */
  lost(vol: number, amounts: Float64Array, o: number): void {
    this.puddle.toFloor(vol, amounts, o);
  }

  /** m³ in the wall films (outer and inner) and their hanging drops */
  onGlass(): number {
    let s = 0;
    for (const f of this.films) s += f.totalVolume();
    for (const f of this.innerFilms) if (f) s += f.film.totalVolume();
    return s;
  }

  /** m³ in the puddle and the towels */
  onBench(): number {
    let s = this.puddle.totalVolume();
    for (const t of this.towels) s += t.volume;
    return s;
  }

  inTowels(): number {
    let s = 0;
    for (const t of this.towels) s += t.volume;
    return s;
  }

  /** Adds the films' tracer totals into out. */
  addGlassTracers(out: Float64Array): void {
    for (const f of this.films) f.addTracerTotals(out);
    for (const f of this.innerFilms) f?.film.addTracerTotals(out);
  }

  /** Adds the tracers of everything spilled (puddle, towels, floor, sink) into out. */
  addSpilledTracers(out: Float64Array): void {
    this.puddle.addTracerTotals(out);
    for (const t of this.towels) for (let k = 0; k < this.tracers; k++) out[k] += t.tracer[k];
    for (let k = 0; k < this.tracers; k++) out[k] += this.puddle.floorTracer[k] + this.puddle.sinkTracer[k];
  }

  /** Films, puddle and towels cleared (a restored or reset world starts dry; a snapshot then puts back what it saved). */
  clear(): void {
    for (const f of this.films) f.clear();
    for (const f of this.innerFilms) {
      f?.film.clear();
      f?.forget();
    }
    this.puddle.clear();
    for (const t of this.towels) t.clear();
  }

  nanCount(): number {
    let n = 0;
    const bad = (v: number) => (Number.isFinite(v) ? 0 : 1);
    for (const f of this.films) n += bad(f.totalVolume());
    for (const f of this.innerFilms) if (f) n += bad(f.film.totalVolume());
    n += bad(this.puddle.totalVolume()) + bad(this.puddle.floor) + bad(this.puddle.sink);
    for (const t of this.towels) n += bad(t.volume);
    return n;
  }

  /** Poses a towel; false for an unknown id. */
  setTowelPose(id: string, p: Readonly<Vec3>, q: Readonly<Quat>): boolean {
    const t = this.towel(id);
    if (!t) return false;
    t.kin.setPose(p, q);
    return true;
  }
}

function angleBetween(a: number, b: number): number {
  let d = (a - b) % (2 * Math.PI);
  if (d > Math.PI) d -= 2 * Math.PI;
  if (d < -Math.PI) d += 2 * Math.PI;
  return d;
}

/** The horizontal length of the rim the overflow wets (the weir's samples under the free surface), m; at least 2 mm. */
function wettedWidth(c: Container): number {
  const rim = c.rim;
  const s = c.overflow.sMid;
  let w = 0;
  for (let i = 0; i < rim.count; i++) if (s > rim.e[i]) w += rim.len[i];
  return Math.max(0.002, w);
}
