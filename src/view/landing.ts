// Where the particles in flight will land before the next frame, seen from the view: into an
// upright glass's liquid (a splash), onto the bench (a splash; the puddle it leaves is the
// model's, drawn by WetPatches), or into the sink (a splash). The model decides what really happens; this only predicts it from
// positions and velocities, for the eye. Model coordinates, m; at most MAX_EVENTS per frame.

import type { ContainerView, ParticlesView } from './model-types';
import type { Splashes } from './splashes';
import { GRAVITY } from './stream-flow';

const MAX_EVENTS = 24;

export interface SinkRect {
  minX: number;
  maxX: number;
  minZ: number;
  maxZ: number;
  /** where the model drains it, m (the top of its box) */
  top: number;
}

export class Landing {
  private dt = 1 / 60;
  private events = 0;
  /** the highest point a particle can land on, m (rims of the upright glasses) */
  private top = 0;

  constructor(
    private readonly containers: readonly ContainerView[],
    private readonly splashes: Splashes,
    private readonly sink: SinkRect | null,
  ) {}

  begin(dt: number): void {
    this.dt = Math.min(0.1, Math.max(1 / 240, dt));
    this.events = 0;
    let top = 0;
    for (const c of this.containers) {
      const rim = c.position.y + c.shape.wall + c.shape.profile.height;
      if (rim > top) top = rim;
    }
    this.top = top;
  }

  /** Particle i (falling, `speed` m/s, optical density in od[o..o+2]): does it land this frame? */
  consider(p: ParticlesView, i: number, od: Float32Array, o: number, speed: number): void {
    if (this.events >= MAX_EVENTS) return;
    const dt = this.dt;
    const yNext = p.py[i] + p.vy[i] * dt - 0.5 * GRAVITY * dt * dt;
    if (yNext > this.top) return;
    const x = p.px[i];
    const z = p.pz[i];
    let ground = 0;
    let bench = true;
    const origin = p.origin[i];
    for (let ci = 0; ci < this.containers.length; ci++) {
      const c = this.containers[ci];
      if (ci === origin) continue;
      const q = c.orientation;
      // only upright glasses catch: their axis within ~25° of vertical
      const upY = 1 - 2 * (q.x * q.x + q.z * q.z);
      if (upY < 0.9) continue;
      const dx = x - c.position.x;
      const dz = z - c.position.z;
      const rr = dx * dx + dz * dz;
      const rOut = c.shape.profile.radiusAt(c.shape.profile.height) + c.shape.wall;
      if (rr > rOut * rOut) continue;
      const level = c.position.y + c.shape.wall + (c.up.y > 0.5 ? c.planeOffset / c.up.y : 0);
      ground = level;
      bench = false;
      break;
    }
    const s = this.sink;
    if (bench && s && x >= s.minX && x <= s.maxX && z >= s.minZ && z <= s.maxZ) ground = s.top;
    if (yNext > ground) return;
    this.events++;
    this.splashes.spawn(x, ground, z, speed, p.vol[i], od, o);
  }

  end(): void {}
}
