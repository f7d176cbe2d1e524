// Keyboard operation of the bench (WCAG 2.1.1): the keys a focused bench object's
// button (src/ui/bench-list.ts) passes here. Enter or Space picks the object up and sets it
// down; the arrow keys move the held object between places — its own place, over each other
// upright glass ("over Beaker 100 mL"), over the sink — and Shift+arrows nudge it 1 cm; Q and
// E tilt it to pour (about the point that puts its lip over the glass it is over); D adds a
// drop from a held dropper; S starts and stops stirring with the held rod in the glass it is
// over (the rod is driven round a circle through its poses, as a script would); W squirts the
// held wash bottle while held down; Escape puts it back. On a burette (its stopcock):
// O opens the stopcock a step further (drops, faster drops, a stream, fully open), C closes
// it, D lets exactly one drop fall (opened to a slow drip until the burette counts one more).
// A held volumetric pipette (with its filler) stands with its tip in the glass it is over; F
// fills it to the mark from that glass, V lets it deliver, X closes the filler. Every pose goes through
// Grabbables.setPose, so the lab model takes it like any other input. What happened is said
// through `say` (the app's live region).

import { Quat, tiltQuat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { Opening } from './desktop-input';
import type { Grabbable, Grabbables } from './grabbables';

/** The held object's lift above the bench, m (as the mouse lifts it). */
const LIFT = 0.12;
const TILT_STEP = (7.5 * Math.PI) / 180;
const MAX_TILT = 2.1;
const TILT_RATE = 1.6;
const NUDGE = 0.01;
/** stirring: turns per second */
const STIR_HZ = 1.4;

export interface KeyboardActions {
  drop(dropperId: string): void;
  squeeze(id: string, on: boolean): void;
  /** says something in the live region; a message with a `key` replaces an unsaid one with the same key */
  say(text: string, key?: string): void;
  t(key: string, values?: Record<string, string | number>): string;
  nameOf(id: string): string;
  /** a burette's stopcock (0 closed … 1 open) and the drops it has let fall; null: not a burette */
  stopcockOf?(id: string): { open: number; drops: number } | null;
  setStopcock?(id: string, open: number): void;
  /** a volumetric pipette's filler mode; null: not a volumetric pipette */
  pipetteOf?(id: string): { mode: string } | null;
  setSuction?(id: string, mode: PipetteMode): void;
}

export type PipetteMode = 'hold' | 'draw' | 'to-mark' | 'release';
/** the pipette's keys: F fill to the mark, V deliver, X close the filler */
const PIPETTE_KEYS: Record<string, PipetteMode> = { f: 'to-mark', v: 'release', x: 'hold' };

/** the stopcock's steps for O: a slow drip (≈1 drop/s), a fast drip, a thin stream, fully open */
export const STOPCOCK_STEPS = [0.05, 0.15, 0.4, 1] as const;
/** D on a burette gives up waiting for its drop after this long, s */
const ONE_DROP_TIMEOUT_S = 8;

export interface Place {
  kind: 'home' | 'over' | 'sink' | 'free';
  /** the glass it is over */
  target?: Opening;
}

const _p = new Vec3();
const _g = new Vec3();
const _q = new Quat();
const _l = new Vec3();
const IDENTITY = new Quat();

export class KeyboardInput {
  held: Grabbable | null = null;
  private readonly homePos = new Vec3();
  private readonly homeQ = new Quat();
  private homeHovering = false;
  private places: Place[] = [];
  private index = 0;
  /** free position (after a nudge), model x/z */
  private free: { x: number; z: number } | null = null;
  tilt = 0;
  tiltTarget = 0;
  private azimuth = 0;
  private stirPhase = 0;
  stirring = false;
  private squeezing = false;
  /** D on a burette: the drop count to pass, and how long it has waited */
  private oneDrop: { id: string; drops: number; waited: number } | null = null;
  /** the held glass's own rim: radius and height above its base, m */
  private readonly rim = { r: 0, h: 0 };

  constructor(
    private readonly grabbables: Grabbables,
    private readonly openings: () => readonly Opening[],
    private readonly sink: { x: number; z: number } | null,
    private readonly actions: KeyboardActions,
  ) {}

  /** A key on the focused object's button; true when it was handled (the caller prevents the default). */
  key(id: string, e: Pick<KeyboardEvent, 'key' | 'shiftKey' | 'ctrlKey' | 'altKey' | 'metaKey' | 'repeat'>, down = true): boolean {
    if (e.ctrlKey || e.altKey || e.metaKey) return false;
    const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (!down) {
      if (k === 'w' && this.squeezing && this.held) {
        this.squeezing = false;
        this.actions.squeeze(this.held.id, false);
        return true;
      }
      return false;
    }
    const held = this.held;
    if (k === 'Enter' || k === ' ') {
      if (e.repeat) return true;
      if (held) this.setDown();
      else {
        const g = this.grabbables.get(id);
        if (g) this.pickUp(g);
      }
      return true;
    }
    const sc = this.actions.stopcockOf?.(id) ?? null;
    if (sc && (k === 'o' || k === 'c' || k === 'd') && (!held || held.id === id)) {
      if (!e.repeat || k !== 'd') this.stopcockKey(id, k, sc);
      return true;
    }
    if (!held) return false;
    if (PIPETTE_KEYS[k] && this.actions.pipetteOf?.(held.id)) {
      if (!e.repeat) this.pipetteKey(held, PIPETTE_KEYS[k]);
      return true;
    }
    switch (k) {
      case 'ArrowRight':
      case 'ArrowDown':
      case 'ArrowLeft':
      case 'ArrowUp': {
        const dir = k === 'ArrowRight' || k === 'ArrowDown' ? 1 : -1;
        if (e.shiftKey) this.nudge(k === 'ArrowRight' ? NUDGE : k === 'ArrowLeft' ? -NUDGE : 0, k === 'ArrowDown' ? NUDGE : k === 'ArrowUp' ? -NUDGE : 0);
        else this.step(dir);
        return true;
      }
      case 'q':
      case 'e':
        this.tiltBy(k === 'e' ? TILT_STEP : -TILT_STEP);
        return true;
      case 'd':
        if (held.kind === 'dropper') this.actions.drop(held.id);
        else this.actions.say(this.actions.t('a11y.notDropper'), 'hint');
        return true;
      case 's':
        if (e.repeat) return true;
        this.toggleStir();
        return true;
      case 'w':
        if (held.kind === 'wash' && !this.squeezing) {
          this.squeezing = true;
          this.actions.squeeze(held.id, true);
        }
        return true;
      case 'Escape':
        this.index = this.homeIndex();
        this.free = null;
        this.setDown();
        return true;
      default:
        return false;
    }
  }

  pickUp(g: Grabbable): void {
    if (g.held) return;
    this.held = g;
    g.held = true;
    this.homePos.copy(g.position);
    this.homeQ.copy(g.orientation);
    this.homeHovering = g.hovering;
    g.hovering = false;
    this.tilt = this.tiltTarget = 0;
    this.stirring = false;
    this.free = null;
    const own = this.openings().find((o) => o.id === g.id);
    this.rim.r = own ? own.innerRadius + 0.002 : 0;
    this.rim.h = own ? own.rimY - g.position.y : (g.grabHeight * 5) / 3;
    this.places = this.placesFor(g);
    this.index = this.homeIndex();
    this.azimuth = 0;
    this.pose();
    this.actions.say(this.actions.t('a11y.pickedUp', { name: g.name }));
  }

  /** Sets the held object down: a glass in its own place (or a free spot it was nudged to), a dropper or the wash bottle hanging over the glass it is over, the rod standing in it. */
  setDown(): void {
    const g = this.held;
    if (!g) return;
    const place = this.place();
    if (this.squeezing) this.actions.squeeze(g.id, false);
    this.squeezing = false;
    this.stirring = false;
    g.held = false;
    this.held = null;
    this.tilt = this.tiltTarget = 0;
    const t = this.actions.t;
    if (place.kind === 'over' && place.target && g.kind !== 'container') {
      // droppers and the wash bottle hang over it; the rod stands in it; a solid falls in
      g.hovering = g.kind !== 'rod' && g.kind !== 'solid';
      this.poseAt(g, place, 0);
      this.actions.say(t('a11y.setDownOver', { name: g.name, target: this.actions.nameOf(place.target.id) }), 'move');
      return;
    }
    if (place.kind === 'over' && place.target && this.grabbables.seatFor(g.id, place.target.x, place.target.z, _p)) {
      // a funnel stands in the burette's top
      this.grabbables.setPose(g.id, _p, IDENTITY);
      this.actions.say(t('a11y.setDownIn', { name: g.name, target: this.actions.nameOf(place.target.id) }), 'move');
      return;
    }
    if (place.kind === 'free' && this.free && g.kind === 'container' && this.clearAt(g, this.free.x, this.free.z)) {
      this.grabbables.setPose(g.id, _p.set(this.free.x, 0, this.free.z), IDENTITY);
      this.actions.say(t('a11y.setDownHere', { name: g.name }), 'move');
      return;
    }
    g.hovering = this.homeHovering;
    this.grabbables.setPose(g.id, this.homePos, this.homeQ);
    this.actions.say(t('a11y.setDownHome', { name: g.name }), 'move');
  }

  /** Puts whatever is held back without a word (a reset, VR starting). */
  release(): void {
    const g = this.held;
    if (!g) return;
    if (this.squeezing) this.actions.squeeze(g.id, false);
    this.squeezing = false;
    this.stirring = false;
    g.held = false;
    this.held = null;
  }

  /** Where the held object is, in words ("over Beaker 100 mL"). */
  whereWords(): string {
    const p = this.place();
    const t = this.actions.t;
    if (p.kind === 'over' && p.target) return t('a11y.over', { target: this.actions.nameOf(p.target.id) });
    if (p.kind === 'sink') return t('a11y.overSink');
    if (p.kind === 'free') return t('a11y.free');
    return t('a11y.atHome');
  }

  /** The place the held object is at, or would go to. */
  place(): Place {
    if (this.free) return { kind: 'free' };
    return this.places[this.index] ?? { kind: 'home' };
  }

  private homeIndex(): number {
    return Math.max(0, this.places.findIndex((p) => p.kind === 'home'));
  }

  private placesFor(g: Grabbable): Place[] {
    const list: Place[] = [{ kind: 'home' }];
    const overs = this.openings()
      .filter((o) => o.id !== g.id)
      .map((o): Place => ({ kind: 'over', target: { ...o } }));
    if (g.kind === 'container' && this.sink) overs.push({ kind: 'sink' });
    const x = (p: Place) => (p.kind === 'sink' ? (this.sink?.x ?? 0) : (p.target?.x ?? 0));
    const z = (p: Place) => (p.kind === 'sink' ? (this.sink?.z ?? 0) : (p.target?.z ?? 0));
    overs.sort((a, b) => x(a) - x(b) || z(a) - z(b));
    // the object's own place sits among the others in bench order (left to right)
    const at = overs.findIndex((p) => x(p) > this.homePos.x);
    if (at < 0) return [...list, ...overs];
    return [...overs.slice(0, at), ...list, ...overs.slice(at)];
  }

  private step(dir: number): void {
    if (this.free) {
      this.free = null;
    } else {
      const n = this.places.length;
      this.index = (this.index + dir + n) % n;
    }
    this.stirring = false;
    this.pose();
    this.actions.say(this.whereWords(), 'move');
  }

  private nudge(dx: number, dz: number): void {
    const g = this.held;
    if (!g) return;
    const at = this.free ?? this.anchorXZ();
    this.free = { x: clamp(at.x + dx, -0.8, 1.0), z: clamp(at.z + dz, -0.35, 0.45) };
    this.stirring = false;
    this.pose();
    const o = this.openingUnder(this.free.x, this.free.z, g.id);
    this.actions.say(o ? this.actions.t('a11y.over', { target: this.actions.nameOf(o.id) }) : this.actions.t('a11y.free'), 'move');
  }

  private anchorXZ(): { x: number; z: number } {
    const p = this.place();
    if (p.kind === 'over' && p.target) return { x: p.target.x, z: p.target.z };
    if (p.kind === 'sink' && this.sink) return { ...this.sink };
    return { x: this.homePos.x, z: this.homePos.z };
  }

  private tiltBy(d: number): void {
    const g = this.held;
    if (!g) return;
    if (g.kind !== 'container') {
      this.actions.say(this.actions.t('a11y.cannotTilt'), 'hint');
      return;
    }
    this.tiltTarget = clamp(this.tiltTarget + d, 0, MAX_TILT);
    this.actions.say(this.actions.t('a11y.tilted', { deg: Math.round((this.tiltTarget * 180) / Math.PI) }), 'tilt');
  }

  private toggleStir(): void {
    const g = this.held;
    const t = this.actions.t;
    const p = this.place();
    if (g?.kind !== 'rod') {
      this.actions.say(t('a11y.notRod'), 'hint');
      return;
    }
    if (p.kind !== 'over' || !p.target) {
      this.actions.say(t('a11y.rodNotInGlass'), 'hint');
      return;
    }
    this.stirring = !this.stirring;
    this.actions.say(t(this.stirring ? 'a11y.stirring' : 'a11y.stirStopped', { target: this.actions.nameOf(p.target.id) }), 'stir');
    if (!this.stirring) this.pose();
  }

  private stopcockKey(id: string, k: 'o' | 'c' | 'd', sc: { open: number; drops: number }): void {
    const t = this.actions.t;
    const set = (open: number) => this.actions.setStopcock?.(id, open);
    if (k === 'c') {
      this.oneDrop = null;
      set(0);
      this.actions.say(t('a11y.stopcockClosed'), 'stopcock');
    } else if (k === 'o') {
      this.oneDrop = null;
      const next = STOPCOCK_STEPS.find((x) => x > sc.open + 1e-6) ?? 1;
      set(next);
      this.actions.say(t('a11y.stopcockOpen', { pct: Math.round(next * 100) }), 'stopcock');
    } else if (!this.oneDrop) {
      this.oneDrop = { id, drops: sc.drops, waited: 0 };
      set(STOPCOCK_STEPS[0]);
    }
  }

  /** F, V or X on a held volumetric pipette: its filler, with the tip in the glass it is over. */
  private pipetteKey(g: Grabbable, mode: PipetteMode): void {
    const t = this.actions.t;
    const p = this.place();
    if (mode !== 'hold' && (p.kind !== 'over' || !p.target)) {
      this.actions.say(t('a11y.pipetteNotInGlass'), 'hint');
      return;
    }
    this.actions.setSuction?.(g.id, mode);
    const target = p.target ? this.actions.nameOf(p.target.id) : '';
    const said = mode === 'to-mark' ? 'a11y.pipetteFill' : mode === 'release' ? 'a11y.pipetteDeliver' : 'a11y.pipetteHold';
    this.actions.say(t(said, { name: g.name, target }), 'pipette');
  }

  /** D on a burette: closes the stopcock again once its drop has fallen. */
  private watchOneDrop(dt: number): void {
    const d = this.oneDrop;
    if (!d) return;
    const sc = this.actions.stopcockOf?.(d.id);
    d.waited += dt;
    if (!sc || sc.drops > d.drops || d.waited > ONE_DROP_TIMEOUT_S) {
      this.actions.setStopcock?.(d.id, 0);
      this.oneDrop = null;
      if (sc && sc.drops > d.drops) this.actions.say(this.actions.t('a11y.buretteDrop', { name: this.actions.nameOf(d.id) }), 'stopcock');
    }
  }

  /** Per frame: a burette's one drop, ease the tilt, go round while stirring, and write the pose. */
  update(dt: number): void {
    this.watchOneDrop(dt);
    const g = this.held;
    if (!g) return;
    if (!g.held) {
      // someone else (a reset, the mouse) took it
      this.release();
      return;
    }
    const maxStep = TILT_RATE * dt;
    this.tilt += clamp(this.tiltTarget - this.tilt, -maxStep, maxStep);
    if (this.stirring) this.stirPhase = (this.stirPhase + 2 * Math.PI * STIR_HZ * dt) % (2 * Math.PI);
    this.pose();
  }

  private pose(): void {
    const g = this.held;
    if (g) this.poseAt(g, this.place(), this.tilt);
  }

  private poseAt(g: Grabbable, place: Place, tilt: number): void {
    const over = place.kind === 'over' ? place.target : undefined;
    const free = place.kind === 'free' ? this.free : null;
    const sink = place.kind === 'sink' ? this.sink : null;
    const x = over?.x ?? free?.x ?? sink?.x ?? this.homePos.x;
    const z = over?.z ?? free?.z ?? sink?.z ?? this.homePos.z;
    // the glass a rod dips into or a solid falls into: the one it is over, or under it where it was nudged
    const under = g.kind === 'rod' || g.kind === 'solid' ? (over ?? (free ? this.openingUnder(free.x, free.z, g.id) : null)) : null;
    if (g.kind === 'rod') {
      if (under) {
        const r = this.stirring ? Math.max(0, Math.min(0.6 * under.innerRadius, under.innerRadius - 0.006)) : 0;
        _p.set(under.x + r * Math.cos(this.stirPhase), under.floorY + 0.008, under.z + r * Math.sin(this.stirPhase));
      } else _p.set(x, LIFT, z);
      this.grabbables.setPose(g.id, _p, IDENTITY);
      return;
    }
    if (g.kind === 'dropper' || g.kind === 'wash') {
      // the pose origin is the tip: just over the glass's rim
      const y = over ? Math.max(LIFT, over.rimY + 0.02) : Math.max(LIFT, this.homePos.y + 0.05);
      if (g.kind === 'wash') _p.set(x - (over ? 0.03 : 0), y, z);
      else _p.set(x, y, z);
      this.grabbables.setPose(g.id, _p, IDENTITY);
      return;
    }
    if (g.kind === 'solid' && (over || free)) {
      // a solid is carried over the glass's middle, 3 cm above its rim, so that let go it falls in
      if (under) _p.set(under.x, Math.max(LIFT, under.rimY + 0.03), under.z);
      else _p.set(x, LIFT, z);
      this.grabbables.setPose(g.id, _p, IDENTITY);
      return;
    }
    if (over && g.kind === 'container' && this.actions.pipetteOf?.(g.id)) {
      // a volumetric pipette stands upright with its tip 1 cm above the glass's floor, in the liquid
      this.grabbables.setPose(g.id, _p.set(over.x, over.floorY + 0.01, over.z), IDENTITY);
      return;
    }
    // a glass: lifted, and over another glass turned so that its lip stays, at every tilt, just
    // outside that glass's near rim (the stream leaves the lip moving forward and lands inside:
    // headless, a pour one tilt step past its start spills under 3%)
    const gh = g.grabHeight;
    let px = x;
    let pz = z;
    let py = LIFT + gh;
    if (over || sink) {
      const tx = over ? over.x : (sink?.x ?? x);
      const tz = over ? over.z : (sink?.z ?? z);
      const dx = tx - this.homePos.x;
      const dz = tz - this.homePos.z;
      this.azimuth = over && Math.hypot(dx, dz) > 1e-6 ? Math.atan2(dz, dx) : 0;
      const a = this.azimuth;
      tiltQuat(tilt, a, -a, _q);
      _q.rotate(_g.set(this.rim.r, this.rim.h - gh, 0), _l); // the lip from the grab point
      const short = over ? 1.1 * over.innerRadius : 0;
      px = tx - Math.cos(a) * short - _l.x;
      pz = tz - Math.sin(a) * short - _l.z;
      if (over) py = Math.max(py, over.rimY + 0.075);
    }
    const a = this.azimuth;
    tiltQuat(tilt, a, -a, _q);
    _q.rotate(_g.set(0, gh, 0), _p);
    _p.set(px - _p.x, py - _p.y, pz - _p.z);
    this.grabbables.setPose(g.id, _p, _q);
  }

  private openingUnder(x: number, z: number, except: string): Opening | null {
    for (const o of this.openings()) if (o.id !== except && Math.hypot(x - o.x, z - o.z) < o.innerRadius + 0.01) return o;
    return null;
  }

  /** No other glass stands where `g` would be set down. */
  private clearAt(g: Grabbable, x: number, z: number): boolean {
    for (const o of this.openings()) if (o.id !== g.id && Math.hypot(x - o.x, z - o.z) < o.innerRadius + 0.05) return false;
    return true;
  }
}

function clamp(v: number, lo: number, hi: number): number {
  return Math.max(lo, Math.min(hi, v));
}
