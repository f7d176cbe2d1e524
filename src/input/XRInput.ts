// WebXR controllers and hands → poses. Squeeze (grip) or a hand's pinch grabs the nearest
// object in reach; it then follows the controller's pose rigidly, so turning the wrist tilts
// and pours. The trigger (select) squeezes a dropper or the wash bottle. Handedness comes
// from each controller's `connected` event (getController(0) is not always the left one).

import { type Group, Matrix4, type Object3D, Quaternion, Vector3, type WebXRManager, type XRHandSpace } from 'three';
import { Quat } from '../liquid/math/quat';
import { Vec3 } from '../liquid/math/vec3';
import type { DesktopActions } from './DesktopInput';
import type { Grabbable, Grabbables } from './Grabbables';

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

export class XRInput {
  readonly hands: Hand[] = [];
  /** each hand's target-ray space (pointing at in-scene panels) */
  private readonly rays: Object3D[] = [];
  /**
   * A trigger with nothing held points: called with the controller's ray in scene coordinates;
   * returns true when it hit something (the lesson board). Set by the app.
   */
  pointer: ((origin: Vector3, dir: Vector3) => boolean) | null = null;

  constructor(
    xr: WebXRManager,
    private readonly grabbables: Grabbables,
    private readonly actions: Pick<DesktopActions, 'drop' | 'squeeze'>,
    /** the lab group's world offset (model = world − offset) */
    private readonly labOffset: { x: number; y: number; z: number },
    scene: { add(o: Group): void },
  ) {
    for (let i = 0; i < 2; i++) {
      const grip = xr.getControllerGrip(i);
      const ray = xr.getController(i);
      const hand = xr.getHand(i);
      scene.add(grip);
      scene.add(ray);
      scene.add(hand);
      const h: Hand = { index: i, handedness: 'none', isHand: false, space: grip, grip, hand, held: null, offset: new Matrix4() };
      this.hands.push(h);
      this.rays.push(ray);
      const onConnected = (e: { data?: XRInputSource }) => {
        if (!e.data) return;
        h.handedness = e.data.handedness;
        h.isHand = !!e.data.hand;
        h.space = grip;
      };
      grip.addEventListener('connected', onConnected as never);
      ray.addEventListener('connected', onConnected as never);
      ray.addEventListener('disconnected', () => this.release(h));
      ray.addEventListener('squeezestart', () => this.grab(h));
      ray.addEventListener('squeezeend', () => this.release(h));
      ray.addEventListener('selectstart', () => this.trigger(h, true));
      ray.addEventListener('selectend', () => this.trigger(h, false));
      hand.addEventListener('pinchstart', () => this.grab(h));
      hand.addEventListener('pinchend', () => this.release(h));
    }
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

  private handPoint(h: Hand, out: Vec3): Vec3 {
    this.reachPoint(h, _pos);
    return out.set(_pos.x - this.labOffset.x, _pos.y - this.labOffset.y, _pos.z - this.labOffset.z);
  }

  private grab(h: Hand): void {
    if (h.held) return;
    const g = this.grabbables.nearest(this.handPoint(h, _p), REACH);
    if (!g) return;
    h.held = g;
    g.held = true;
    g.hovering = false;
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
    const g = h.held;
    if (!g) return;
    h.held = null;
    g.held = false;
    this.actions.squeeze(g.id, false);
    // Set it down upright below where it was let go (on the bench, or back in its place).
    _p.set(g.position.x, 0, g.position.z);
    if (Math.hypot(_p.x - g.restPosition.x, _p.z - g.restPosition.z) < 0.04) _p.copy(g.restPosition);
    this.grabbables.setPose(g.id, _p, g.kind === 'rod' ? g.restOrientation : _q.set(0, 0, 0, 1));
  }

  private trigger(h: Hand, on: boolean): void {
    const g = h.held;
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
    if (g.kind === 'dropper' && on) this.actions.drop(g.id);
    else if (g.kind === 'wash') this.actions.squeeze(g.id, on);
  }

  /** Per XR frame: held objects follow their hands. */
  update(): void {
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

  releaseAll(): void {
    for (const h of this.hands) this.release(h);
  }
}
