// A stoppered volumetric flask drawn inverting (docs/model.md "Volumetric glassware"):
// the model's invert (LabModel.invert, the `invert` action: one inversion mixes at once, 2 s of
// script time each) has no pose of its own, so the view turns the drawn flask over and back
// about its mid-height each time the model counts one more inversion: the angle goes
// 0 → π → 0 over INVERT_VIEW_S as π·(1 − cos 2πs)/2, s the fraction of the way. Inversions
// that come faster than that are drawn one after the other. View only: the model's pose and
// liquid are untouched. Metres, radians, seconds.

import { type Object3D, Quaternion, Vector3 } from 'three';

/** how long one drawn inversion takes, s (the script's inversion takes 2 s) */
export const INVERT_VIEW_S = 1.6;

/** The turn at fraction `s` (0..1) of one drawn inversion, rad: 0 at both ends, π half way. */
export function inversionAngle(s: number): number {
  const x = Math.max(0, Math.min(1, s));
  return (Math.PI * (1 - Math.cos(2 * Math.PI * x))) / 2;
}

interface Turning {
  /** inversions counted by the model so far */
  seen: number;
  /** inversions still to draw */
  pending: number;
  /** time into the one being drawn, s */
  t: number;
}

const _axis = new Vector3(1, 0, 0);
const _q = new Quaternion();
const _pivot = new Vector3();
const _off = new Vector3();

export class InversionView {
  private readonly state = new Map<string, Turning>();

  constructor(
    /** the flasks: each one's drawn group and its height (m) */
    private readonly flasks: ReadonlyMap<string, { readonly group: Object3D; readonly height: number }>,
    /** inversions the model has counted for a flask */
    private readonly count: (id: string) => number,
  ) {
    for (const id of flasks.keys()) this.state.set(id, { seen: count(id), pending: 0, t: 0 });
  }

  /** Is a flask being drawn turning now? */
  turning(id: string): boolean {
    return (this.state.get(id)?.pending ?? 0) > 0;
  }

  /** After the view's sync (which posed each group as the model has it): turn the inverting flasks; `dt` lab seconds. */
  sync(dt: number): void {
    for (const [id, f] of this.flasks) {
      const s = this.state.get(id)!;
      const n = this.count(id);
      if (n < s.seen) {
        // the bench was reset or restored
        s.seen = n;
        s.pending = 0;
        s.t = 0;
      }
      s.pending += n - s.seen;
      s.seen = n;
      if (s.pending <= 0) continue;
      s.t += dt;
      while (s.pending > 0 && s.t >= INVERT_VIEW_S) {
        s.t -= INVERT_VIEW_S;
        s.pending--;
      }
      if (s.pending <= 0) {
        s.t = 0;
        continue;
      }
      const a = inversionAngle(s.t / INVERT_VIEW_S);
      const g = f.group;
      // about the flask's own x axis through its mid-height
      _q.setFromAxisAngle(_axis, a);
      _off.set(0, f.height / 2, 0).applyQuaternion(g.quaternion);
      _pivot.copy(g.position).add(_off);
      g.quaternion.multiply(_q);
      _off.set(0, -f.height / 2, 0).applyQuaternion(g.quaternion);
      g.position.copy(_pivot).add(_off);
    }
  }
}
