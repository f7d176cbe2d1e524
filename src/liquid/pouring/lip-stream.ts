// The stream leaving a pouring container (MODEL.md §1): the outflow waiting at the rim becomes
// whole particles of the world's particle volume, each leaving from a point of the wetted rim
// drawn in proportion to the weir flow there (rim-weir.ts: a thin stream at the spout, or an
// overflow all round the brim), at the local weir exit speed C_d·√(2g·h) along the stream
// direction plus the velocity of that rim point. The world releases whole particles' worth (and
// the remainder, as one smaller particle, when the flow stops).
// Units: m, m/s, m³.

import type { Container } from '../container';
import { pointVelocity } from '../kinematics';
import type { Rng } from '../math/rng';
import { Vec3 } from '../math/vec3';
import type { ParticlePool } from '../particles/pool';
import { weirExitSpeed } from './weir';
import { cos as pcos, sin as psin } from '../math/portable';

const _p = new Vec3();
const _l = new Vec3();
const _o = new Vec3();
const _t = new Vec3();
const _up = new Vec3();
const _v = new Vec3();

/** Emits container c's (index `origin`) pending outflow as particles; `scratch` holds K tracer concentrations. */
export function emitLipStream(c: Container, origin: number, particles: ParticlePool, rng: Rng, particleVolume: number, gravity: number, scratch: Float64Array): void {
  const pv = particleVolume;
  if (!(c.pending > 0)) return;
  const flowing = c.outflowRate > 0;
  const K = particles.tracers;
  const shape = c.shape;
  const rim = c.rim;
  const r = rim.radius;
  const conc = scratch;
  const inv = 1 / c.pending;
  for (let k = 0; k < K; k++) conc[k] = c.pendingTracer[k] * inv;
  const reach = r + shape.wall + 0.0015;
  // the mouth's axis in the world, and how upright it is
  _l.set(0, 1, 0);
  c.orientation.rotate(_l, _up);
  const upright = Math.max(0, _up.y);
  const haveProfile = flowing && rim.cum[rim.count - 1] > 0;
  while (c.pending > 0 && !particles.full) {
    // whole particles, and what is left of the released volume as one smaller one
    const last = c.pending < pv * (1 + 1e-9);
    const v0 = last ? c.pending : pv;
    // the rim sample it leaves from: by the flow along the rim, or the lowest point
    let i = -1;
    let phi = c.lip.phi;
    let lipY = shape.profile.height;
    let head = c.head;
    if (haveProfile) {
      i = rim.pick(rng.next());
      phi = rim.phi[i] + rng.signed() * 0.5 * rim.dPhi[i];
      lipY = rim.lipY[i];
      head = Math.max(0, c.overflow.sMid - rim.e[i]);
    }
    const cos = pcos(phi);
    const sin = psin(phi);
    // Direction: outward over the rim while nearly upright, turning to the way the mouth faces
    // (downward past 90°) as the tilt grows. Magnitude at most 1.
    _l.set(cos, 0, sin);
    c.orientation.rotate(_l, _o);
    _o.set(_up.x + _o.x * upright, Math.min(0, _up.y) + _o.y * upright, _up.z + _o.z * upright);
    const dl = _o.length();
    if (dl > 1) _o.scale(1 / dl);
    _l.set(-sin, 0, cos);
    c.orientation.rotate(_l, _t);
    _l.set(cos * reach, lipY, sin * reach);
    c.toWorld(_l, _p);
    _p.y += Math.min(head, 0.01) * 0.5 * rng.next();
    const sp = weirExitSpeed(head, gravity) * (0.85 + 0.3 * rng.next());
    // the rim point's own velocity (a glass tipped about its lip barely moves the lip)
    const v = pointVelocity(c.kin, _p, _v);
    const j = particles.spawn(_p.x, _p.y, _p.z, _o.x * sp + v.x + _t.x * rng.signed() * 0.02, _o.y * sp + v.y, _o.z * sp + v.z + _t.z * rng.signed() * 0.02, v0, conc);
    if (j >= 0) particles.origin[j] = origin;
    c.pending -= v0;
    for (let k = 0; k < K; k++) c.pendingTracer[k] -= conc[k] * v0;
    if (last) {
      c.pending = 0;
      break;
    }
  }
  if (c.pending < 1e-18) c.pending = 0;
}
