// The running lab in the browser: view, input, HUD and the loop around the lab model
// (src/lab/lab-model.ts), one frame being
//   input → model inputs (poses, drops, squeezes, the tap) → model.advance(dt) → poses read
//   back → view sync → the kinds of apparatus' parts (src/app/apparatus-parts.ts) → render
// on renderer.setAnimationLoop (so it follows the headset's display rate in XR while the
// model steps at its own fixed dt through its one clock). Nothing here writes the world.
// The composition root (src/app/lab-app.ts) builds it, hands it the preferences the view and the
// input follow, and attaches access through AccessPart; access sees the lab only as LabPorts
// (src/app/lab-ports.ts). What only tests read lives in the lazily loaded src/app/test-hook.ts.

import { hexToLinear, SOLIDS, SYSTEM } from '../chem/index';
import type { I18n } from '../i18n/index';
import { type BenchLayout, PARTICLE_CAPACITY, ROD_REST } from '../lab/bench-layout';
import { primaryDensities } from '../lab/lab-builder';
import type { LabModel } from '../lab/lab-model';
import { BENCH, type Label, LAB_OFFSET, ROD, SINK, TOWEL, WASH_BOTTLE } from '../lab/layout';
import { TOWEL_CAPACITY } from '../liquid/films/towel';
import { setTowelWetness, towelMesh } from '../view/towel-mesh';
import { MAX_FRAME_DT } from '../liquid/clock';
import { EMPTY_GLASS_M3 } from '../liquid/thresholds';
import { COLOUR_CHANNELS } from '../liquid/mixing';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { LiquidWorld } from '../liquid/world';
import type { BuretteViewPart } from '../view/apparatus/burette';
import { DesktopInput, type Opening } from '../input/desktop-input';
import { Grabbables } from '../input/grabbables';
import { OrbitCamera } from '../input/orbit-camera';
import { XRInput } from '../input/xr-input';
import { XRTools } from '../input/xr-tools';
import type { ComfortSource } from '../input/bench-height';
import { LabView, type QualitySource } from '../view/lab-view';
import { bench, dropperBottle, glassRod, relabel, testTubeRack, washBottle } from '../view/props';
import { ApparatusParts } from './apparatus-parts';
import { FrameStats } from './frame-stats';
import { Hud } from './hud';
import type { AccessPart, LabPorts } from './lab-ports';
import { ConfirmDialog } from './persist/confirm-dialog';
import type { ModelHost } from './model-host/model-host';
import { traceMark } from './trace-marks';

export class Lab implements LabPorts {
  readonly model: LabModel;
  /** primary densities (per linear-RGB channel) of every primary: the bottles' colour dots and the particles' colours */
  private readonly od: Float32Array;
  private readonly names = new Map<string, Label>();
  /** after the bench was reset (the autosave saves) */
  onReset: (() => void) | null = null;
  private dialog: ConfirmDialog | null = null;
  /** each kind of apparatus' view, input and description parts (src/{view,input,ui}/apparatus) */
  readonly apparatus: ApparatusParts;
  /** lab seconds per wall second (a scripted replay runs faster; fixed steps keep the physics the same) */
  timeScale = 1;
  /** frames advance by 1/frameClock_Hz s each, whatever the display's rate (?frameclock, the
   * bench); null: by the time between frames */
  frameClock_Hz: number | null = null;
  readonly view: LabView;
  readonly grabbables: Grabbables;
  readonly desktop: DesktopInput;
  readonly xr: XRInput;
  readonly hud: Hud;
  /** keyboard operation, the bench's parallel DOM, the live region, preferences, sound: attached by the composition root */
  private access: AccessPart | null = null;
  readonly stats = new FrameStats();
  private last = 0;
  private readonly startedAt = performance.now();
  private readonly openingsList: Opening[] = [];
  private firstFrame!: () => void;
  readonly firstFrameDone = new Promise<void>((r) => (this.firstFrame = r));

  constructor(
    root: HTMLElement,
    readonly layout: BenchLayout,
    readonly i18n: I18n,
    /** the learner's preferences the view (quality) and the VR rig (seated mode, bench height) follow */
    prefs: QualitySource & ComfortSource,
    /** where the model runs: here, or on a worker with a replica here (src/app/model-host) */
    readonly host: ModelHost,
    opts: { particles?: 'points' | 'instanced' } = {},
  ) {
    this.model = host.model;
    this.od = primaryDensities(this.model.primaries);
    this.view = new LabView({ canvasParent: root, labOffset: LAB_OFFSET, particleCapacity: PARTICLE_CAPACITY, particleRenderer: opts.particles, quality: prefs });
    this.view.particles.setPrimaryDensities(this.od, COLOUR_CHANNELS);
    this.grabbables = new Grabbables(this.model);
    this.buildScene();
    this.buildProps();
    // the kinds' parts, after the props (a kind's grabbables come after theirs) and before the
    // desktop input (a kind's canvas control sees a pointer first)
    const v = this.view;
    const world = this.world;
    this.apparatus = new ApparatusParts(
      this.model,
      v,
      {
        model: this.model,
        dom: v.domElement,
        camera: v.camera,
        glassAt: (x, y) => {
          const r = v.domElement.getBoundingClientRect();
          const id = v.pick(((x - r.left) / Math.max(1, r.width)) * 2 - 1, 1 - ((y - r.top) / Math.max(1, r.height)) * 2);
          return id !== null && world.hasContainer(id) ? id : null;
        },
        bufferOf: (glass) => this.bufferOf(glass),
        addGrabbable: (g, label) => {
          this.names.set(g.id, label);
          this.grabbables.add({ ...g, name: this.text(label) });
        },
        addButton: (key, id, onClick) => this.hud.addButton(key, id, onClick),
        t: i18n.t,
      },
      { model: this.model, t: i18n.t, nameOf: (id) => this.nameOf(id) },
      undefined,
      host.mirror?.displays ?? null,
    );
    this.syncProps();
    // a bench with a burette is looked at higher up, so its scale is in view; with a
    // funnel to fill it through, higher still and from further back, so the funnel is in view too
    const funnel = this.model.funnels.length > 0 && this.model.burettes.size > 0;
    const orbit = new OrbitCamera(this.view.camera, { x: LAB_OFFSET.x + 0.1, y: LAB_OFFSET.y + (funnel ? 0.45 : this.model.burettes.size ? 0.32 : 0.05), z: LAB_OFFSET.z }, funnel ? 1.35 : 1.05);
    const actions = {
      drop: (id: string) => this.model.drop(id),
      squeeze: (id: string, on: boolean) => void this.model.setSqueezing(id, on),
      toggleFaucet: () => this.toggleFaucet(),
      reset: () => this.reset(),
      toggleHelp: () => this.hud.toggleHelp(),
      toggleFrameTime: () => this.hud.toggleFrameTime(),
    };
    this.hud = new Hud(root, actions, i18n);
    i18n.onChange(() => this.relabel());
    this.desktop = new DesktopInput(this.view, this.grabbables, orbit, actions, () => this.openings());
    this.xr = new XRInput(this.view.renderer.xr, this.grabbables, actions, LAB_OFFSET, this.view.scene, prefs);
    this.xr.tools = new XRTools(this.apparatus.xrTools());
    this.view.renderer.xr.addEventListener('sessionstart', () => {
      this.access?.setDown();
      this.desktop.release();
      this.desktop.enabled = false;
      // the headset's system menu or a blur: whatever the hands hold is set down upright, the lab kept
      const s = this.view.renderer.xr.getSession();
      s?.addEventListener('visibilitychange', () => {
        if (s.visibilityState !== 'visible') this.xr.releaseAll();
      });
    });
    // the page hidden (another tab, the screen off): what is held is set down, so nothing pours on unseen;
    // the model stops with the frames and goes on where it was (one frame advances it MAX_FRAME_DT at most)
    document.addEventListener('visibilitychange', () => {
      if (document.visibilityState !== 'hidden') return;
      this.access?.setDown();
      this.desktop.release();
      this.xr.releaseAll();
    });
    this.view.renderer.xr.addEventListener('sessionend', () => {
      this.xr.releaseAll();
      this.desktop.enabled = true;
      this.view.resize();
    });
  }

  get world(): LiquidWorld {
    return this.model.world;
  }

  /** the burettes' stopcock handles (the mouse's, the controllers' and the hands') */
  get stopcocks(): BuretteViewPart['stopcocks'] {
    return this.apparatus.drawnOf<BuretteViewPart>('burettes')?.stopcocks ?? [];
  }

  /** Access joins the frame (its keyboard pose, focus ring and live region) and the releases. */
  attach(access: AccessPart): void {
    this.access = access;
  }

  private buildScene(): void {
    const v = this.view;
    v.addStatic(bench(BENCH, SINK.min, SINK.max, SINK.faucet));
    v.addStatic(testTubeRack(0.16, -0.16, 3, 0.04));
    const solidRGB = new Float32Array(SYSTEM.solidIds.length * 3).fill(0.8);
    SYSTEM.solidIds.forEach((id, i) => {
      const s = SOLIDS.find((x) => x.id === id);
      if (s) solidRGB.set(hexToLinear(s.colour), 3 * i);
    });
    // a replica's glasses are drawn from the displays and colour cells the worker sends
    const mirror = this.host.mirror;
    this.world.containers.forEach((c, i) => {
      if (mirror) v.addContainer(Object.create(c, { mixing: { value: mirror.mixing[i] } }), mirror.displays.containers[i], solidRGB);
      else v.addContainer(c, this.model.chemistry.container(c.id), solidRGB);
      const spec = this.layout.containers.find((s) => s.id === c.id)!;
      this.names.set(c.id, spec.name);
      this.grabbables.add({ id: c.id, name: this.text(spec.name), kind: 'container', position: c.position.clone(), orientation: c.orientation.clone(), grabHeight: c.shape.profile.height * 0.6 });
    });
    // the liquid on the outside of the glass and on the bench
    this.world.containers.forEach((c, i) => {
      v.addFilm(c.id, this.world.wet.films[i]);
      const inner = this.world.wet.innerFilms[i];
      if (inner) v.addFilm(c.id, inner.film, 'inner');
    });
    v.attachPuddle(this.world.wet.puddle, mirror?.puddle ?? this.model.chemistry.puddle);
  }

  /** The props on every bench: the rod, the dropper bottles, the wash bottle, the towel. */
  private buildProps(): void {
    const v = this.view;
    const t = this.i18n.t;
    const rodId = this.layout.rodId;
    v.addProp(rodId, glassRod(ROD.length, ROD.radius, rodId), true);
    this.names.set(rodId, ROD.name);
    this.grabbables.add({ id: rodId, name: this.text(ROD.name), kind: 'rod', position: new Vec3(...ROD.position), orientation: ROD_REST.clone(), grabHeight: ROD.length * 0.5 });
    for (const d of this.layout.droppers) {
      const j = this.model.primaryOf.get(d.id) ?? -1;
      const rgb = j < 0 ? [1, 1, 1] : [0, 1, 2].map((k) => Math.exp(-this.od[3 * j + k]));
      const [name, sub] = this.dropperLabel(d.id);
      v.addProp(d.id, dropperBottle(d.id, name, sub, rgb), true);
      this.grabbables.add({ id: d.id, name: sub ? `${name} ${sub}` : name, kind: 'dropper', position: d.position.clone(), orientation: new Quat(), grabHeight: 0.06 });
    }
    this.names.set(WASH_BOTTLE.id, WASH_BOTTLE.name);
    v.addProp(WASH_BOTTLE.id, washBottle(WASH_BOTTLE.id, t('reagent.water'), t('glass.washBottleShort')), true);
    this.grabbables.add({ id: WASH_BOTTLE.id, name: this.text(WASH_BOTTLE.name), kind: 'wash', position: new Vec3(...WASH_BOTTLE.position), orientation: new Quat(), grabHeight: 0.08 });
    // the paper towel: set down on a puddle it soaks it up; set down in the sink it is wrung out
    if (this.world.wet.towel(TOWEL.id)) {
      this.names.set(TOWEL.id, TOWEL.name);
      v.addProp(TOWEL.id, towelMesh(TOWEL.id), true);
      this.grabbables.add({ id: TOWEL.id, name: this.text(TOWEL.name), kind: 'towel', position: new Vec3(...TOWEL.position), orientation: new Quat(), grabHeight: 0.01 });
    }
  }

  /** A dropper bottle's label: the reagent's name and its concentration. */
  private dropperLabel(id: string): [string, string] {
    const d = this.layout.droppers.find((x) => x.id === id)!;
    const name = this.i18n.t(`reagent.${d.solution}`, { defaultValue: d.solution });
    return [name, d.concM !== null ? this.i18n.t('reagent.conc', { c: d.concM }) : ''];
  }

  /** A label in the current language (a `kind` value is itself a locale key). */
  private text(l: Label): string {
    const v = l.values ? Object.fromEntries(Object.entries(l.values).map(([k, x]) => [k, k === 'kind' ? this.i18n.t(String(x)) : x])) : undefined;
    return this.i18n.t(l.key, v);
  }

  /** The display name of an object in the current language. */
  nameOf(id: string): string {
    return this.grabbables.get(id)?.name ?? id;
  }

  /** After a language switch: names, bottle labels and the HUD in the new language. */
  private relabel(): void {
    const t = this.i18n.t;
    for (const g of this.grabbables.all()) {
      const n = this.names.get(g.id);
      if (g.kind === 'dropper') {
        const [name, sub] = this.dropperLabel(g.id);
        g.name = sub ? `${name} ${sub}` : name;
        relabel(this.view.props.get(g.id)!, name, sub);
      } else if (n) g.name = this.text(n);
    }
    relabel(this.view.props.get(WASH_BOTTLE.id)!, t('reagent.water'), t('glass.washBottleShort'));
    this.hud.relabel();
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

  /** The pH of the standard buffer a glass holds alone (its only part is `buffer-N.NN`), or null. */
  bufferOf(glass: string | null): number | null {
    const parts = this.layout.containers.find((c) => c.id === glass)?.parts ?? [];
    const std = parts.length === 1 ? /^buffer-(\d+\.\d+)$/.exec(parts[0].solution) : null;
    return std ? Number(std[1]) : null;
  }

  /** The object the mouse or a VR hand holds, or null. */
  heldId(): string | null {
    return this.desktop.held?.id ?? this.xr.hands.find((h) => h.held)?.held?.id ?? null;
  }

  /** Turns the tap on or off, reading its state from the model (so a restored lab toggles right). */
  toggleFaucet(): void {
    this.model.setTap(!this.model.tapOn);
  }

  /** Reset (the button, Backspace): asks in the page first, then puts the whole bench back to its start. */
  reset(): void {
    this.dialog ??= new ConfirmDialog(this.view.renderer.domElement.parentElement ?? document.body);
    const t = this.i18n.t;
    void this.dialog.ask(t('hud.resetConfirm'), t('faults.confirm'), t('faults.cancel')).then((ok) => {
      if (ok) this.resetNow();
    });
  }

  /** Puts the whole bench back to its start now (the caller asked first: Reset, or the lesson's "Start again"). */
  resetNow(): void {
    this.releaseInputs();
    this.model.reset();
    this.grabbables.releaseAll();
    this.onReset?.();
  }

  /** Restores a saved lab (throws naming the field when it does not fit), then sets the glassware back on the bench upright. */
  restore(snapshot: unknown): void {
    this.model.restore(snapshot);
    this.releaseInputs();
    this.grabbables.putBack();
  }

  private releaseInputs(): void {
    this.access?.release();
    this.desktop.release();
    this.xr.releaseAll();
  }

  private syncProps(): void {
    for (const g of this.grabbables.all()) {
      if (g.kind === 'container') continue;
      const o = this.view.props.get(g.id);
      if (!o) continue;
      o.position.set(g.position.x, g.position.y, g.position.z);
      o.quaternion.set(g.orientation.x, g.orientation.y, g.orientation.z, g.orientation.w);
    }
    const towel = this.world.wet.towel(TOWEL.id);
    const prop = this.view.props.get(TOWEL.id);
    if (towel && prop) setTowelWetness(prop as Parameters<typeof setTowelWetness>[0], towel.volume / TOWEL_CAPACITY, null);
  }

  start(): void {
    this.last = performance.now();
    this.view.renderer.setAnimationLoop((t) => this.frame(t));
  }

  private frame(now: number): void {
    const dt = this.frameClock_Hz ? 1 / this.frameClock_Hz : Math.max(0, (now - this.last) / 1000);
    this.stats.frame.push(now - this.last);
    this.last = now;
    traceMark('meniscus:frame');
    const t0 = performance.now();
    if (this.view.renderer.xr.isPresenting) this.xr.update();
    else this.desktop.update(Math.min(dt, MAX_FRAME_DT));
    this.access?.frame(Math.min(dt, MAX_FRAME_DT), dt);
    const a0 = performance.now();
    this.stats.steps.push(this.host.advance(dt, this.timeScale));
    if (this.host.thread === 'worker') this.stats.model.push(this.host.modelMs);
    this.grabbables.syncFrom();
    const a1 = performance.now();
    this.syncProps();
    this.view.sync(this.world.particles, Math.min(dt, MAX_FRAME_DT));
    this.apparatus.sync({ labDt: Math.min(dt, MAX_FRAME_DT) * this.timeScale, time: this.model.time });
    this.updateHud();
    this.host.endFrame();
    traceMark('meniscus:frame-end');
    // the worker's messages handled since the last frame are this frame's main-thread work too
    const msg = this.host.takeMessageMs();
    const js = performance.now() - t0 + msg;
    this.stats.js.push(js);
    this.stats.view.push(js - (a1 - a0));
    this.view.render();
    this.stats.frames++;
    if (this.stats.frames === 1) {
      this.stats.firstFrameAt = performance.now() - this.startedAt;
      this.stats.firstFrameSinceNavigation = performance.now();
      this.firstFrame();
    }
  }

  private updateHud(): void {
    const id = this.heldId() ?? this.access?.focusedId ?? this.desktop.hovered;
    const g = id ? this.grabbables.get(id) : undefined;
    const t = this.i18n.t;
    if (!g) this.hud.setInfo('');
    else if (g.kind === 'container') {
      const c = this.world.container(g.id);
      const volume = (c.volume * 1e6).toFixed(1);
      let pHValue: number | null;
      let T: number | undefined;
      if (this.host.mirror) {
        // the model is on its worker: its latest report (the replica's chemistry never steps)
        const r = this.host.report().containers[g.id];
        pHValue = r?.pH ?? null;
        T = r?.temperature_C ?? undefined;
      } else {
        const cc = this.model.chemistry.container(g.id);
        pHValue = cc.speciation.converged ? cc.speciation.pH : null;
        T = cc.heat?.temperature_C; // the liquid's temperature beside its pH (src/lab/heat.ts)
      }
      const pH = c.volume > EMPTY_GLASS_M3 && pHValue !== null && Number.isFinite(pHValue) ? pHValue.toFixed(2) : null;
      this.hud.setInfo(pH ? (T !== undefined ? t('app.volumePHT', { name: g.name, volume, pH, T: T.toFixed(1) }) : t('app.volumePH', { name: g.name, volume, pH })) : t('app.volume', { name: g.name, volume }));
    } else this.hud.setInfo(g.name);
    if (this.hud.frameTimeVisible && this.stats.frames % 15 === 0) {
      const s = this.stats.summary();
      this.hud.setFrameTime(
        t('app.frameTime', { js: s.js_ms_median.toFixed(2), p95: s.js_ms_p95.toFixed(2), frame: s.frame_ms_median.toFixed(1), fps: (1000 / Math.max(1, s.frame_ms_median)).toFixed(0), particles: this.world.particles.count }),
      );
    }
  }
}
