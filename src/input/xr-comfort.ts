// Comfort and fit in VR, all through one rig: the group that carries the camera and the
// controllers' and hands' spaces is placed in the scene (the lab itself never moves, so model =
// scene − LAB_OFFSET stays true for every pose). This is the inverse of an offset reference
// space; IWER 2.5's getOffsetReferenceSpace takes no XRRigidTransform, so the rig works in both.
// - bench height: the learner's preference benchHeight_m (0.6–1.2 m; the scene's bench top is
//   at 0.9 m), so the view is raised or lowered by 0.9 − height;
// - seated mode: the bench comes a further SEATED_DROP_M closer to a seated learner's lap
//   (never below 0.6 m);
// - snap turn: the right thumbstick pushed past ±0.7 turns the learner 30° about where they stand;
// - recentring: a thumbstick click (either) puts the learner back at the bench's front, facing it;
// - seated, the ray also grabs what it points at (XRInput), since the learner cannot step closer.
// The preferences are handed in by the app (ComfortPrefs, src/input/bench-height.ts) and followed
// live. Metres, radians.

import { type Object3D, Quaternion, Vector3 } from 'three';
import type { WebXRManager } from 'three';
import { BENCH_HEIGHT, type ComfortPrefs } from './bench-height';

/** the scene's own bench-top height, m (LAB_OFFSET.y) */
export const SCENE_BENCH_M = 0.9;
export const SEATED_DROP_M = 0.22;
export const SNAP_RAD = Math.PI / 6;

/** The bench top's height above the learner's floor for these preferences, m. */
export function benchHeightFor(p: ComfortPrefs): number {
  const h = Math.min(BENCH_HEIGHT.max, Math.max(BENCH_HEIGHT.min, p.benchHeight_m));
  return p.seatedVR ? Math.max(BENCH_HEIGHT.min, h - SEATED_DROP_M) : h;
}

const _v = new Vector3();
const _q = new Quaternion();
const _y = new Vector3(0, 1, 0);

export class XRComfort {
  private base: XRReferenceSpace | null = null;
  /** the offset's yaw (rad) and horizontal origin (m, base space) */
  private yaw = 0;
  private ox = 0;
  private oz = 0;
  private lift = 0;
  private stickWasOut = false;
  private clickWas = false;
  /** turns made and recentrings since the session started (for tests) */
  turns = 0;
  recentres = 0;

  constructor(
    private readonly xr: WebXRManager,
    /** the group holding the camera and the XR spaces */
    private readonly rig: Object3D,
    private prefs: ComfortPrefs,
  ) {}

  get seated(): boolean {
    return this.prefs.seatedVR;
  }

  /** the bench top's height above the learner's floor now, m */
  get benchHeight(): number {
    return benchHeightFor(this.prefs);
  }

  /** At session start: the base space is the one three set up. */
  start(): void {
    this.base = this.xr.getReferenceSpace();
    this.yaw = 0;
    this.ox = 0;
    this.oz = 0;
    this.turns = 0;
    this.recentres = 0;
    this.apply();
  }

  end(): void {
    this.base = null;
    this.rig.position.set(0, 0, 0);
    this.rig.quaternion.identity();
    this.rig.updateMatrixWorld(true);
  }

  setPreferences(p: ComfortPrefs): void {
    this.prefs = { seatedVR: p.seatedVR, benchHeight_m: p.benchHeight_m };
    this.apply();
  }

  /** Per XR frame: the thumbsticks of the controllers (not hands). */
  update(sources: Iterable<XRInputSource>): void {
    let stickX = 0;
    let click = false;
    for (const s of sources) {
      const g = s.gamepad;
      if (!g || s.hand) continue;
      if (s.handedness === 'right' && g.axes.length >= 4) stickX = g.axes[2];
      if (g.buttons[3]?.pressed) click = true;
    }
    const out = Math.abs(stickX) > 0.7;
    if (out && !this.stickWasOut) this.turn(stickX > 0 ? -SNAP_RAD : SNAP_RAD, this.viewer());
    this.stickWasOut = Math.abs(stickX) > 0.4 && (out || this.stickWasOut);
    if (click && !this.clickWas) this.recentre(this.viewer());
    this.clickWas = click;
  }

  /** Turns the learner by `rad` (positive: to the left) about their own position. */
  turn(rad: number, viewer: { x: number; z: number } | null): void {
    // rotate the offset's origin about the viewer (base space)
    const vx = viewer?.x ?? this.ox;
    const vz = viewer?.z ?? this.oz;
    const c = Math.cos(rad);
    const s = Math.sin(rad);
    const dx = this.ox - vx;
    const dz = this.oz - vz;
    this.ox = vx + c * dx + s * dz;
    this.oz = vz - s * dx + c * dz;
    this.yaw += rad;
    this.turns++;
    this.apply();
  }

  /** Puts the learner at the scene's standing spot (the origin), facing the bench (−z). */
  recentre(viewer: { x: number; z: number; yaw: number } | null): void {
    if (!viewer) return;
    this.ox = viewer.x;
    this.oz = viewer.z;
    this.yaw = viewer.yaw;
    this.recentres++;
    this.apply();
  }

  /** the viewer's position and yaw in the base space, from this XR frame */
  viewer(): { x: number; z: number; yaw: number } | null {
    const f = this.xr.getFrame();
    const pose = this.base && f ? f.getViewerPose(this.base) : null;
    if (!pose) return null;
    const p = pose.transform.position;
    const o = pose.transform.orientation;
    _q.set(o.x, o.y, o.z, o.w);
    _v.set(0, 0, -1).applyQuaternion(_q);
    return { x: p.x, z: p.z, yaw: Math.atan2(-_v.x, -_v.z) };
  }

  private apply(): void {
    if (!this.base) return;
    this.lift = SCENE_BENCH_M - this.benchHeight;
    // T, the learner's frame origin in the tracking space: at (ox, −lift, oz), turned by yaw;
    // the rig is T⁻¹ = R(−yaw)·(−origin), so the learner appears `lift` higher in the scene and
    // the bench is that much lower for them
    _q.setFromAxisAngle(_y, -this.yaw);
    _v.set(-this.ox, this.lift, -this.oz).applyQuaternion(_q);
    this.rig.position.copy(_v);
    this.rig.quaternion.copy(_q);
    this.rig.updateMatrixWorld(true);
  }
}
