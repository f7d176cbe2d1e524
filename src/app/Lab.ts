// The running lab: builds the world, the view and the inputs, and runs the frame
//   input → poses → world.advance(dt) → view sync → render
// on renderer.setAnimationLoop (so it follows the headset's display rate in XR while the
// world steps at its own fixed dt through its accumulator).

import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import { worldReport } from '../liquid/report';
import type { LiquidWorld } from '../liquid/world';
import { DesktopInput, type Opening } from '../input/DesktopInput';
import { Grabbables } from '../input/Grabbables';
import { OrbitCamera } from '../input/OrbitCamera';
import { XRInput } from '../input/XRInput';
import { LabView } from '../view/LabView';
import { bench, dropperBottle, glassRod, testTubeRack, WASH_NOZZLE, washBottle } from '../view/props';
import { FrameStats } from './FrameStats';
import { Hud } from './hud';
import { createLabWorld, PARTICLE_CAPACITY, ROD_REST } from './labWorld';
import { BENCH, CONTAINERS, DROPPER_STRENGTH, DROPPERS, dyeOf, LAB_OFFSET, ROD, SINK, WASH_BOTTLE } from './layout';

/** One drop, m³ (0.05 mL) */
const DROP = 5e-8;
/** wash bottle squirt, m³/s */
const SQUIRT = 8e-6;

const _v = new Vec3();
const _w = new Vec3();
const _q = new Quat();

export class Lab {
  readonly world: LiquidWorld;
  readonly view: LabView;
  readonly grabbables: Grabbables;
  readonly desktop: DesktopInput;
  readonly xr: XRInput;
  readonly hud: Hud;
  readonly stats = new FrameStats();
  private faucetOn = false;
  private squirting: string | null = null;
  private last = 0;
  private readonly startedAt = performance.now();
  private readonly openingsList: Opening[] = [];
  private firstFrame!: () => void;
  readonly firstFrameDone = new Promise<void>((r) => (this.firstFrame = r));

  constructor(root: HTMLElement, opts: { particles?: 'points' | 'instanced' } = {}) {
    this.world = createLabWorld();
    this.view = new LabView({ canvasParent: root, labOffset: LAB_OFFSET, particleCapacity: PARTICLE_CAPACITY, particleRenderer: opts.particles });
    this.grabbables = new Grabbables(this.world);
    this.buildScene();
    const orbit = new OrbitCamera(this.view.camera, { x: LAB_OFFSET.x + 0.1, y: LAB_OFFSET.y + 0.05, z: LAB_OFFSET.z });
    const actions = {
      drop: (id: string) => this.drop(id),
      squeeze: (id: string, on: boolean) => this.squeeze(id, on),
      toggleFaucet: () => this.toggleFaucet(),
      reset: () => this.reset(),
      toggleHelp: () => this.hud.toggleHelp(),
      toggleFrameTime: () => this.hud.toggleFrameTime(),
    };
    this.hud = new Hud(root, actions);
    this.desktop = new DesktopInput(this.view, this.grabbables, orbit, actions, () => this.openings());
    this.xr = new XRInput(this.view.renderer.xr, this.grabbables, actions, LAB_OFFSET, this.view.scene);
    this.view.renderer.xr.addEventListener('sessionstart', () => {
      this.desktop.release();
      this.desktop.enabled = false;
    });
    this.view.renderer.xr.addEventListener('sessionend', () => {
      this.xr.releaseAll();
      this.desktop.enabled = true;
      this.view.resize();
    });
  }

  private buildScene(): void {
    const v = this.view;
    v.addStatic(bench(BENCH, SINK.min, SINK.max, SINK.faucet));
    v.addStatic(testTubeRack(0.16, -0.16, 3, 0.04));
    for (const c of this.world.containers) {
      v.addContainer(c);
      const spec = CONTAINERS.find((s) => s.id === c.id)!;
      this.grabbables.add({ id: c.id, name: spec.name, kind: 'container', position: c.position.clone(), orientation: c.orientation.clone(), grabHeight: c.shape.profile.height * 0.6 });
    }
    const rod = glassRod(ROD.length, ROD.radius, ROD.id);
    v.addProp(ROD.id, rod, true);
    this.grabbables.add({ id: ROD.id, name: ROD.name, kind: 'rod', position: new Vec3(...ROD.position), orientation: ROD_REST.clone(), grabHeight: ROD.length * 0.5 });
    for (const d of DROPPERS) {
      v.addProp(d.id, dropperBottle(d.id, d.name, d.colour), true);
      this.grabbables.add({ id: d.id, name: d.name, kind: 'dropper', position: new Vec3(...d.position), orientation: new Quat(), grabHeight: 0.06, colour: dyeOf(d.colour, DROPPER_STRENGTH) });
    }
    v.addProp(WASH_BOTTLE.id, washBottle(WASH_BOTTLE.id), true);
    this.grabbables.add({ id: WASH_BOTTLE.id, name: WASH_BOTTLE.name, kind: 'wash', position: new Vec3(...WASH_BOTTLE.position), orientation: new Quat(), grabHeight: 0.08, colour: dyeOf(WASH_BOTTLE.colour) });
    this.syncProps();
  }

  /** The openings of upright containers, for the rod and the hanging droppers. */
  openings(): readonly Opening[] {
    const list = this.openingsList;
    list.length = 0;
    for (const c of this.world.containers) {
      if (c.tilt() > 0.3) continue;
      const s = c.shape;
      list.push({ id: c.id, x: c.position.x, z: c.position.z, floorY: c.position.y + s.wall, rimY: c.position.y + s.wall + s.profile.height, innerRadius: s.profile.radiusAt(s.profile.height) });
    }
    return list;
  }

  private drop(id: string): void {
    const g = this.grabbables.get(id);
    if (!g?.colour) return;
    g.orientation.rotate(_w.set(0, -0.004, 0), _v).add(g.position);
    this.world.emit(_v, _w.set(0, -0.3, 0), DROP, g.colour);
  }

  private squeeze(id: string, on: boolean): void {
    if (on) this.squirting = id;
    else if (this.squirting === id) this.squirting = null;
  }

  /** Runs the faucet at `perSecond` particles/s into the sink (the particle-rendering bench). */
  stressFaucet(perSecond: number): void {
    this.faucetOn = perSecond > 0;
    this.world.setFaucet('faucet', this.faucetOn, perSecond * this.world.particleVolume);
  }

  toggleFaucet(): void {
    this.faucetOn = !this.faucetOn;
    this.world.setFaucet('faucet', this.faucetOn);
  }

  reset(): void {
    this.desktop.release();
    this.xr.releaseAll();
    this.grabbables.reset();
  }

  private syncProps(): void {
    for (const g of this.grabbables.all()) {
      if (g.kind === 'container') continue;
      const o = this.view.props.get(g.id);
      if (!o) continue;
      o.position.set(g.position.x, g.position.y, g.position.z);
      o.quaternion.set(g.orientation.x, g.orientation.y, g.orientation.z, g.orientation.w);
    }
  }

  start(): void {
    this.last = performance.now();
    this.view.renderer.setAnimationLoop((t) => this.frame(t));
  }

  private frame(now: number): void {
    const dt = Math.min(0.1, Math.max(0, (now - this.last) / 1000));
    this.stats.frame.push(now - this.last);
    this.last = now;
    const t0 = performance.now();
    if (this.view.renderer.xr.isPresenting) this.xr.update();
    else this.desktop.update(dt);
    this.squirt(dt);
    const a0 = performance.now();
    this.stats.steps.push(this.world.advance(dt));
    const a1 = performance.now();
    this.syncProps();
    this.view.sync(this.world.particles);
    this.updateHud();
    const js = performance.now() - t0;
    this.stats.js.push(js);
    this.stats.view.push(js - (a1 - a0));
    this.view.render();
    this.stats.frames++;
    if (this.stats.frames === 1) {
      this.stats.firstFrameAt = performance.now() - this.startedAt;
      this.firstFrame();
    }
  }

  private squirt(dt: number): void {
    const g = this.squirting ? this.grabbables.get(this.squirting) : undefined;
    if (!g?.colour || !(dt > 0)) return;
    g.orientation.rotate(_w.set(WASH_NOZZLE.x, WASH_NOZZLE.y, WASH_NOZZLE.z), _v).add(g.position);
    g.orientation.rotate(_w.set(0.6, -0.4, 0), _w);
    this.world.emit(_v, _w, SQUIRT * dt, g.colour);
  }

  private updateHud(): void {
    const id = this.desktop.held?.id ?? this.xr.hands.find((h) => h.held)?.held?.id ?? this.desktop.hovered;
    const g = id ? this.grabbables.get(id) : undefined;
    if (!g) this.hud.setInfo('');
    else if (g.kind === 'container') this.hud.setInfo(`${g.name} — ${(this.world.container(g.id).volume * 1e6).toFixed(1)} mL`);
    else this.hud.setInfo(g.name);
    if (this.hud.frameTimeVisible && this.stats.frames % 15 === 0) {
      const s = this.stats.summary();
      this.hud.setFrameTime(`sim+JS ${s.js_ms_median.toFixed(2)} ms (p95 ${s.js_ms_p95.toFixed(2)})\nframe ${s.frame_ms_median.toFixed(1)} ms  ${(1000 / Math.max(1, s.frame_ms_median)).toFixed(0)} fps\nparticles ${this.world.particles.count}`);
    }
  }

  report() {
    return worldReport(this.world);
  }

  /** Grab-point pose helpers for tests and HUD anchors: a model point to client pixels. */
  clientPoint(id: string, dy = 0): { x: number; y: number } | null {
    const g = this.grabbables.get(id);
    if (!g) return null;
    g.orientation.rotate(_w.set(0, dy, 0), _v).add(g.position);
    return this.view.toClient(_v.x, _v.y, _v.z);
  }

  worldPoint(id: string, dy = 0): { x: number; y: number; z: number } | null {
    const g = this.grabbables.get(id);
    if (!g) return null;
    _q.copy(g.orientation).rotate(_w.set(0, dy, 0), _v).add(g.position);
    return { x: _v.x + LAB_OFFSET.x, y: _v.y + LAB_OFFSET.y, z: _v.z + LAB_OFFSET.z };
  }
}
