// The stream leaving a pouring container (MODEL.md §1): the outflow waiting at the lip
// becomes whole particles of the world's particle volume (the fractional remainder stays
// pending, so nothing is lost), spread across the weir width, leaving at the weir's exit
// speed along the stream direction plus the glass's own velocity. Units: m, m/s, m³.

import type { Container } from '../container';
import { lipHeight } from '../geometry/shape';
import type { Rng } from '../math/rng';
import { Vec3 } from '../math/vec3';
import type { ParticlePool } from '../particles/pool';
import { weirExitSpeed } from './weir';

const _p = new Vec3();
const _l = new Vec3();
const _o = new Vec3();
const _t = new Vec3();

/** Emits container c's pending outflow as particles; `scratch` holds K tracer concentrations. */
export function emitLipStream(c: Container, particles: ParticlePool, rng: Rng, particleVolume: number, gravity: number, scratch: Float64Array): void {
  const pv = particleVolume;
  if (c.pending < pv) return;
  const K = particles.tracers;
  const phi = c.lip.phi;
  const shape = c.shape;
  const r = shape.profile.radiusAt(shape.profile.height);
  const cos = Math.cos(phi);
  const sin = Math.sin(phi);
  const speed = weirExitSpeed(c.head, gravity);
  // Direction of the stream: outward over the lip while nearly upright, turning to the
  // way the mouth faces (downward past 90°) as the tilt grows. Magnitude at most 1.
  _l.set(cos, 0, sin);
  c.orientation.rotate(_l, _o);
  _l.set(0, 1, 0);
  c.orientation.rotate(_l, _t);
  const upright = Math.max(0, _t.y);
  _o.set(_t.x + _o.x * upright, Math.min(0, _t.y) + _o.y * upright, _t.z + _o.z * upright);
  const dl = _o.length();
  if (dl > 1) _o.scale(1 / dl);
  _l.set(-sin, 0, cos);
  c.orientation.rotate(_l, _t);
  const width = shape.weirWidth;
  const conc = scratch;
  const inv = 1 / c.pending;
  for (let k = 0; k < K; k++) conc[k] = c.pendingTracer[k] * inv;
  const lipY = lipHeight(shape, phi);
  const reach = r + shape.wall + 0.0015;
  while (c.pending >= pv && !particles.full) {
    const j = rng.signed() * 0.5 * width;
    _l.set(cos * reach - sin * j * 0.3, lipY, sin * reach + cos * j * 0.3);
    c.toWorld(_l, _p);
    _p.y += Math.min(c.head, 0.01) * 0.5 * rng.next();
    const sp = speed * (0.85 + 0.3 * rng.next());
    const v = c.kin.velocity;
    particles.spawn(_p.x, _p.y, _p.z, _o.x * sp + v.x + _t.x * rng.signed() * 0.02, _o.y * sp + v.y, _o.z * sp + v.z + _t.z * rng.signed() * 0.02, pv, conc);
    c.pending -= pv;
    for (let k = 0; k < K; k++) c.pendingTracer[k] -= conc[k] * pv;
  }
  if (c.pending < 1e-18) {
    c.pending = 0;
  }
}
