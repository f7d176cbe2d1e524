// A falling particle against one piece of glassware (MODEL.md §1: particles feel the solid
// surfaces). Inside the cavity it is absorbed where it meets the liquid, the bottom or the
// inner wall (also when it crossed the glass within one step); in the glass it is pushed out
// through the nearer face and its velocity, relative to the moving glass, is reflected with
// a little restitution and sliding friction. Units: m, m/s, s.

import * as pm from '../math/portable';
import type { Container } from '../container';
import { Vec3 } from '../math/vec3';
import type { ParticlePool } from './pool';
import { hypot } from '../math/portable';

/** glass restitution and tangential friction for particles hitting the outside of glassware */
export const RESTITUTION = 0.15;
export const FRICTION = 0.6;

/** where an absorbed particle entered the liquid, container-local x and z, m */
export interface GlassHit {
  x: number;
  z: number;
}

const _w = new Vec3();
const _l = new Vec3();
const _p = new Vec3();
const _o = new Vec3();

/**
 * Returns true when particle i is absorbed by container c (entry point in `hit`); otherwise it may
 * have been pushed off the glass. `prev` is where the particle was at the start of the step (world).
 */
export function collideWithGlass(c: Container, P: ParticlePool, i: number, dt: number, hit: GlassHit, prev?: Readonly<Vec3>): boolean {
  const bc = c.boundCentre;
  const dx = P.px[i] - bc.x;
  const dy = P.py[i] - bc.y;
  const dz = P.pz[i] - bc.z;
  const br = c.boundRadius;
  if (dx * dx + dy * dy + dz * dz > br * br) {
    // Outside the bound now; a fast particle may still have passed through the glass within the
    // step (straight through an empty glass's bottom): test the step's segment.
    if (!prev) return false;
    const sx = P.px[i] - prev.x;
    const sy = P.py[i] - prev.y;
    const sz = P.pz[i] - prev.z;
    const s2 = sx * sx + sy * sy + sz * sz;
    const t = s2 > 0 ? Math.max(0, Math.min(1, -(dx * sx + dy * sy + dz * sz) / s2 + 1)) : 1;
    // closest point of the segment prev → now to the centre: prev + t·s
    const qx = prev.x + t * sx - bc.x;
    const qy = prev.y + t * sy - bc.y;
    const qz = prev.z + t * sz - bc.z;
    if (qx * qx + qy * qy + qz * qz > br * br) return false;
  }
  _w.set(P.px[i], P.py[i], P.pz[i]);
  c.toLocal(_w, _l);
  const prof = c.shape.profile;
  const H = prof.height;
  const wall = c.shape.wall;
  const rho = pm.hypot(_l.x, _l.z);
  const rIn = prof.radiusAt(Math.max(0, Math.min(H, _l.y)));
  const n = c.up;
  if (_l.y >= 0 && _l.y <= H && rho < rIn) {
    // Inside the cavity: absorbed where it meets the liquid, the bottom or the inner wall.
    const below = n.x * _l.x + n.y * _l.y + n.z * _l.z <= c.planeOffset;
    if (below || _l.y < 0.001 || rho > rIn - 0.0005) {
      hit.x = _l.x;
      hit.z = _l.z;
      return true;
    }
    return false;
  }
  // A fast particle can cross the glass within one step. If it was inside the cavity a step
  // ago and has not left over the top, it met the wall or the bottom: absorbed there.
  if (prev) _w.copy(prev);
  else _w.set(P.px[i] - P.vx[i] * dt, P.py[i] - P.vy[i] * dt, P.pz[i] - P.vz[i] * dt);
  c.toLocal(_w, _p);
  // It came down through the mouth within the step (above the rim then, below it now): it
  // entered the cavity where its path crossed the rim's plane, whatever the step.
  if (_p.y > H && _l.y <= H) {
    const t = (_p.y - H) / (_p.y - _l.y);
    const cx = _p.x + t * (_l.x - _p.x);
    const cz = _p.z + t * (_l.z - _p.z);
    if (hypot(cx, cz) < prof.radiusAt(H)) {
      hit.x = cx;
      hit.z = cz;
      return true;
    }
  }
  const rhoPrev = pm.hypot(_p.x, _p.z);
  if (_p.y >= 0 && _p.y <= H && rhoPrev < prof.radiusAt(_p.y) && _l.y <= H) {
    hit.x = _p.x;
    hit.z = _p.z;
    return true;
  }
  if (_l.y > H || _l.y < -wall) return false;
  if (rho < rIn + wall) {
    // In the glass: push out through the nearer face (outside, or over the rim into the cavity).
    const toOuter = rIn + wall - rho;
    const toInner = rho - rIn;
    const ux = rho > 1e-9 ? _l.x / rho : 1;
    const uz = rho > 1e-9 ? _l.z / rho : 0;
    let target: number;
    if (_l.y > H - 0.003 && toInner < toOuter) target = rIn - 0.0008;
    else target = rIn + wall + 0.0005;
    _l.x = ux * target;
    _l.z = uz * target;
    c.toWorld(_l, _p);
    P.px[i] = _p.x;
    P.py[i] = _p.y;
    P.pz[i] = _p.z;
    // Reflect the velocity relative to the glass across the wall's normal (world).
    _l.set(ux, 0, uz);
    c.orientation.rotate(_l, _o);
    const v = c.kin.velocity;
    const rvx = P.vx[i] - v.x;
    const rvy = P.vy[i] - v.y;
    const rvz = P.vz[i] - v.z;
    const sign = target > rIn ? 1 : -1;
    const vn = (rvx * _o.x + rvy * _o.y + rvz * _o.z) * sign;
    if (vn < 0) {
      const tx = rvx - vn * sign * _o.x;
      const ty = rvy - vn * sign * _o.y;
      const tz = rvz - vn * sign * _o.z;
      const nx = -RESTITUTION * vn * sign;
      P.vx[i] = v.x + tx * (1 - FRICTION * 0.1) + nx * _o.x;
      P.vy[i] = v.y + ty * (1 - FRICTION * 0.1) + nx * _o.y;
      P.vz[i] = v.z + tz * (1 - FRICTION * 0.1) + nx * _o.z;
    }
  }
  return false;
}
