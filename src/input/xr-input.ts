// WebXR controllers and hands → poses. Squeeze (grip) or a hand's pinch grabs the nearest
// object in reach; it then follows the controller's pose rigidly, so turning the wrist tilts
// and pours. The trigger (select) squeezes a dropper or the wash bottle. Handedness comes
// from each controller's `connected` event (getController(0) is not always the left one).
// Presence: the controller and hand models load when a session starts
// (view/XRModels), each controller casts a ray with a reticle (view/XRRay), grabs, set-downs
// and drops pulse the controller (haptics.ts), and XRComfort turns, recentres and fits the
// bench height (seated mode) from the preferences the app hands in (ComfortSource). A and X, B
// and Y go to the app (onButton: self-voicing's "what is this?" and "stop, again").

import { type Group, type Intersection, Matrix4, type Object3D, Quaternion, Raycaster, Vector3, type WebXRManager, type XRHandSpace } from 'three';
import { XRModels } from '../view/xr-models';
import { XRRay } from '../view/xr-ray';
import { pulse } from './haptics';
import type { ComfortSource } from './bench-height';
import { XRComfort } from './xr-comfort';
import type { XRTools } from './xr-tools';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { DesktopActions } from './desktop-input';
import type { Grabbable, Grabbables } from './grabbables';

/** How far from the hand an object can be grabbed, m. */
export const REACH = 0.14;

interface Hand {
  index: number;
  handedness: 'left' | 'right' | 'none';
  isHand: boolean;
  /** the space whose pose we follow: the grip for a controller, the wrist joint for a hand */
  space: Object3D;
  readonly grip: Group;
  readonly hand: XRHandSpace;
  held: Grabbable | null;
  /** the input source behind it now (null: none connected) */
  source: XRInputSource | null;
  /** object pose in the hand's frame at the moment of the grab */
  readonly offset: Matrix4;
}

const _m = new Matrix4();
const _m2 = new Matrix4();
const _pos = new Vector3();
const _pos2 = new Vector3();
const _quat = new Quaternion();
const _scale = new Vector3();
const _p = new Vec3();
const _q = new Quat();
const _dir = new Vector3();
const _hit = new Vector3();
const _nrm = new Vector3();

export class XRInput {
  readonly hands: Hand[] = [];
  /** each hand's target-ray space (pointing at in-scene panels) */
  private readonly rays: Object3D[] = [];
  /**
   * A trigger with nothing held points: called with the controller's ray in scene coordinates;
   * returns true when it hit something (the lesson board). Set by the app.
   */
  pointer: ((origin: Vector3, dir: Vector3) => boolean) | null = null;
  /**
   * A controller's A or X (`primary`) or B or Y (`secondary`) button pressed, with what its ray
   * points at and what it holds (set by the app: self-voicing asks and stops with them).
   */
  onButton: ((button: 'primary' | 'secondary', pointed: string | null, held: string | null) => void) | null = null;
  /** each controller's A/X and B/Y as last seen (a press is the change to down) */
  private readonly buttonsDown: boolean[][] = [
    [false, false],
    [false, false],
  ];
  readonly models: XRModels;
  readonly comfort: XRComfort;
  private readonly pointers: XRRay[] = [];
  private readonly raycaster = new Raycaster();
  private readonly hits: Intersection[] = [];
  private targets: Object3D[] = [];
  /** the grabbable each controller's ray points at now (its pickId), for the seated distance grab */
  private readonly pointed: (string | null)[] = [null, null];
  /** the burettes' stopcocks and the pipettes' fillers by controller and hand (set by the app) */
  tools: XRTools | null = null;
  private lastUpdate = 0;
  /** pulses requested, by kind (for tests) */
  readonly pulses = { grab: 0, setDown: 0, drop: 0 };

  constructor(
    private readonly xr: WebXRManager,
    private readonly grabbables: Grabbables,
    private readonly actions: Pick<DesktopActions, 'drop' | 'squeeze'>,
    /** the lab group's world offset (model = world − offset) */
    private readonly labOffset: { x: number; y: number; z: number },
    private readonly scene: Object3D,
    /** the learner's seated mode and bench height, followed live */
    prefs: ComfortSource,
  ) {
    // the rig (LabView's 'xr-rig', holding the camera) carries the XR spaces too
    const rig = scene.getObjectByName('xr-rig') ?? scene;
    for (let i = 0; i < 2; i++) {
      const grip = xr.getControllerGrip(i);
      const ray = xr.getController(i);
      const hand = xr.getHand(i);
      rig.add(grip);
      rig.add(ray);
      rig.add(hand);
      const h: Hand = { index: i, handedness: 'none', isHand: false, space: grip, grip, hand, held: null, source: null, offset: new Matrix4() };
      this.hands.push(h);
      this.rays.push(ray);
      this.pointers.push(new XRRay(ray, scene));
      const onConnected = (e: { data?: XRInputSource }) => {
        if (!e.data) return;
        h.handedness = e.data.handedness;
        h.isHand = !!e.data.hand;
        h.space = grip;
        h.source = e.data;
      };
      grip.addEventListener('connected', onConnected as never);
      ray.addEventListener('connected', onConnected as never);
      ray.addEventListener('disconnected', () => {
        this.release(h);
        h.source = null;
        this.pointers[h.index].hide();
      });
      ray.addEventListener('squeezestart', () => this.grab(h));
      ray.addEventListener('squeezeend', () => this.release(h));
      ray.addEventListener('selectstart', () => this.trigger(h, true));
      ray.addEventListener('selectend', () => this.trigger(h, false));
      hand.addEventListener('pinchstart', () => this.grab(h));
      hand.addEventListener('pinchend', () => this.release(h));
    }
    this.models = new XRModels(
      this.hands.map((h) => h.grip),
      this.hands.map((h) => h.hand),
      (i) => this.hands[i].source,
    );
    this.comfort = new XRComfort(xr, rig, prefs.get());
    prefs.subscribe((p) => this.comfort.setPreferences(p));
    xr.addEventListener('sessionstart', () => {
      void this.models.load();
      this.comfort.start();
      this.collectTargets();
    });
    xr.addEventListener('sessionend', () => {
      this.comfort.end();
      for (const p of this.pointers) p.hide();
    });
  }

  byHandedness(which: 'left' | 'right'): Hand | undefined {
    return this.hands.find((h) => h.handedness === which);
  }

  /** A hand follows its wrist joint (three creates joints on the first tracked frame). */
  private follow(h: Hand): Object3D {
    if (h.isHand) h.space = h.hand.joints['wrist'] ?? h.hand;
    return h.space;
  }

  /** Where a hand reaches from: between thumb and index tips for a hand, the grip otherwise. */
  private reachPoint(h: Hand, out: Vector3): Vector3 {
    const tip = h.isHand ? h.hand.joints['index-finger-tip'] : undefined;
    const thumb = h.isHand ? h.hand.joints['thumb-tip'] : undefined;
    if (tip && thumb) return tip.getWorldPosition(out).add(thumb.getWorldPosition(_pos2)).multiplyScalar(0.5);
    return this.follow(h).getWorldPosition(out);
  }

  /** The frame whose z the wrist twists about: a hand's wrist joint (its z along the forearm), a controller's target ray. */
  private twistFrame(h: Hand, out: Quaternion): Quaternion {
    return (h.isHand ? this.follow(h) : this.rays[h.index]).getWorldQuaternion(out);
  }

  /** Hand `index`'s reach point in scene coordinates (m): where it grabs from. */
  reachOf(index: number, out: Vector3): Vector3 {
    return this.reachPoint(this.hands[index], out);
  }

  private handPoint(h: Hand, out: Vec3): Vec3 {
    this.reachPoint(h, _pos);
    return out.set(_pos.x - this.labOffset.x, _pos.y - this.labOffset.y, _pos.z - this.labOffset.z);
  }

  private grab(h: Hand): void {
    if (h.held) return;
    // at a burette's stopcock the hand takes its handle, not the burette
    if (this.tools && this.tools.turningId(h.index) === null) {
      this.reachPoint(h, _pos);
      if (this.tools.grab(h, _pos, this.twistFrame(h, _quat))) {
        if (pulse(h.source, 'grab')) this.pulses.grab++;
        return;
      }
    }
    // in reach of the hand, or (seated: the learner cannot step closer) what the ray points at
    let g = this.grabbables.nearest(this.handPoint(h, _p), REACH);
    if (!g && this.comfort.seated && !h.isHand) {
      const id = this.pointed[h.index];
      g = (id && this.grabbables.get(id)) || null;
      if (g?.held) g = null;
    }
    if (!g) return;
    h.held = g;
    g.held = true;
    g.hovering = false;
    if (pulse(h.source, 'grab')) this.pulses.grab++;
    // offset = hand⁻¹ · object (both in world)
    this.follow(h).updateWorldMatrix(true, false);
    this.objectWorld(g, _m2);
    h.offset.copy(_m.copy(h.space.matrixWorld).invert()).multiply(_m2);
  }

  private objectWorld(g: Grabbable, out: Matrix4): Matrix4 {
    _pos.set(g.position.x + this.labOffset.x, g.position.y + this.labOffset.y, g.position.z + this.labOffset.z);
    _quat.set(g.orientation.x, g.orientation.y, g.orientation.z, g.orientation.w);
    return out.compose(_pos, _quat, _scale.set(1, 1, 1));
  }

  release(h: Hand): void {
    if (this.tools?.release(h)) {
      if (pulse(h.source, 'setDown')) this.pulses.setDown++;
      return;
    }
    const g = h.held;
    if (!g) return;
    h.held = null;
    g.held = false;
    this.actions.squeeze(g.id, false);
    if (pulse(h.source, 'setDown')) this.pulses.setDown++;
    // Set it down upright below where it was let go (on the bench, or back in its place).
    _p.set(g.position.x, 0, g.position.z);
    if (Math.hypot(_p.x - g.restPosition.x, _p.z - g.restPosition.z) < 0.04) _p.copy(g.restPosition);
    this.grabbables.setPose(g.id, _p, g.kind === 'rod' ? g.restOrientation : _q.set(0, 0, 0, 1));
  }

  private trigger(h: Hand, on: boolean): void {
    const g = h.held;
    if (g && this.tools?.trigger(h, on)) return;
    if (!g) {
      if (on && this.pointer) {
        const ray = this.rays[h.index];
        ray.updateWorldMatrix(true, false);
        ray.getWorldPosition(_pos);
        _pos2.set(0, 0, -1).transformDirection(ray.matrixWorld);
        this.pointer(_pos, _pos2);
      }
      return;
    }
    if (g.kind === 'dropper' && on) {
      this.actions.drop(g.id);
      if (pulse(h.source, 'drop')) this.pulses.drop++;
    }
    else if (g.kind === 'wash') this.actions.squeeze(g.id, on);
  }

  /** What the ray can land on: glassware and props (pickId) and marked panels (the lesson board). */
  private collectTargets(): void {
    const t: Object3D[] = [];
    this.scene.traverse((o) => {
      if (o.userData.pickId || o.userData.rayTarget) t.push(o);
    });
    this.targets = t;
  }

  /** Each controller's ray, to the nearest target or the bench top; hidden for hands and while holding. */
  private updateRays(): void {
    for (const h of this.hands) {
      const ray = this.pointers[h.index];
      this.pointed[h.index] = null;
      if (!h.source || h.isHand || h.held) {
        ray.hide();
        continue;
      }
      const space = this.rays[h.index];
      space.updateWorldMatrix(true, false);
      space.getWorldPosition(_pos);
      _dir.set(0, 0, -1).transformDirection(space.matrixWorld);
      this.raycaster.set(_pos, _dir);
      this.raycaster.far = 3;
      let dist: number | null = null;
      for (const o of this.targets) {
        if (!o.visible) continue;
        this.hits.length = 0;
        const hit = this.raycaster.intersectObject(o, false, this.hits)[0];
        if (hit && (dist === null || hit.distance < dist)) {
          dist = hit.distance;
          this.pointed[h.index] = (o.userData.pickId as string | undefined) ?? null;
          _hit.copy(hit.point);
          if (hit.face) _nrm.copy(hit.face.normal).transformDirection(o.matrixWorld);
          else _nrm.set(0, 1, 0);
        }
      }
      // the bench top
      const top = this.labOffset.y;
      if (_dir.y < -1e-3) {
        const t = (top - _pos.y) / _dir.y;
        if (t > 0 && (dist === null || t < dist)) {
          dist = t;
          this.pointed[h.index] = null;
          _hit.copy(_pos).addScaledVector(_dir, t);
          _nrm.set(0, 1, 0);
        }
      }
      ray.show(dist, dist === null ? null : _hit, dist === null ? null : _nrm);
    }
  }

  /** Per XR frame: comfort (turn, recentre), the rays, and held objects follow their hands. */
  update(): void {
    const session = this.xr.getSession();
    if (session) this.comfort.update(session.inputSources);
    this.updateRays();
    this.updateButtons();
    const now = performance.now();
    const dt = this.lastUpdate > 0 ? Math.min(0.25, Math.max(0, (now - this.lastUpdate) / 1000)) : 0;
    this.lastUpdate = now;
    if (this.tools) {
      for (const h of this.hands) {
        if (!h.source) continue;
        this.reachPoint(h, _pos);
        this.twistFrame(h, _quat);
        const ray = this.rays[h.index];
        ray.getWorldPosition(_pos2);
        _dir.set(0, 0, -1).transformDirection(ray.matrixWorld);
        this.tools.update(h, dt, _pos, _quat, h.isHand ? null : _pos2, h.isHand ? null : _dir);
      }
    }
    for (const h of this.hands) {
      const g = h.held;
      if (!g) continue;
      this.follow(h).updateWorldMatrix(true, false);
      _m.multiplyMatrices(h.space.matrixWorld, h.offset).decompose(_pos, _quat, _scale);
      _p.set(_pos.x - this.labOffset.x, _pos.y - this.labOffset.y, _pos.z - this.labOffset.z);
      _q.set(_quat.x, _quat.y, _quat.z, _quat.w);
      this.grabbables.setPose(g.id, _p, _q);
    }
  }

  /** The xr-standard gamepad's buttons 4 (A, X) and 5 (B, Y) of each controller: presses go to onButton. */
  private updateButtons(): void {
    for (const h of this.hands) {
      const pad = h.isHand ? null : h.source?.gamepad;
      const down = this.buttonsDown[h.index];
      for (let b = 0; b < 2; b++) {
        const on = !!pad?.buttons[4 + b]?.pressed;
        if (on && !down[b]) this.onButton?.(b === 0 ? 'primary' : 'secondary', this.pointed[h.index], h.held?.id ?? null);
        down[b] = on;
      }
    }
  }

  releaseAll(): void {
    this.tools?.releaseAll();
    for (const h of this.hands) this.release(h);
  }
}
