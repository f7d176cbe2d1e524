// Brief splashes where drops and streams land: a few droplets thrown up and out that fall
// back within a quarter of a second, from a fixed ring of slots drawn as ONE Points draw
// (sprites sized in metres per eye). Positions are integrated here each frame, in place.
// Model coordinates, m, s.

import { BufferAttribute, BufferGeometry, Points, ShaderMaterial } from 'three';
import { GRAVITY } from './stream-flow';

const vert = /* glsl */ `
uniform float uViewportH;
attribute float aSize;
attribute vec3 aOD;
varying vec3 vT;
void main() {
  vT = exp(-max(aOD, vec3(0.0)) * 0.1);
  vec4 mv = modelViewMatrix * vec4(position, 1.0);
  // a spent droplet is moved out of the clip volume (a point of size 0 may still draw a pixel)
  gl_Position = aSize <= 0.0 ? vec4(2.0, 2.0, 2.0, 1.0) : projectionMatrix * mv;
  gl_PointSize = aSize <= 0.0 ? 1.0 : clamp(aSize * projectionMatrix[1][1] * 0.5 * uViewportH / max(-mv.z, 0.01), 1.0, 24.0);
}`;

const frag = /* glsl */ `
varying vec3 vT;
void main() {
  vec2 d = gl_PointCoord - 0.5;
  float r2 = dot(d, d);
  if (r2 > 0.25) discard;
  float hi = smoothstep(0.08, 0.0, dot(d + vec2(0.12, 0.12), d + vec2(0.12, 0.12)));
  gl_FragColor = vec4(pow(vT * vec3(0.7, 0.76, 0.82) + hi * 0.6, vec3(1.0 / 2.2)), 0.85);
}`;

const LIFE_S = 0.25;
const PER_SPLASH = 5;

export class Splashes {
  readonly points: Points<BufferGeometry, ShaderMaterial>;
  private readonly pos: BufferAttribute;
  private readonly size: BufferAttribute;
  private readonly od: BufferAttribute;
  private readonly vel: Float32Array;
  private readonly life: Float32Array;
  private next = 0;
  private seed = 12345;
  /** splashes started since construction (for tests and the bench) */
  started = 0;

  constructor(readonly slots = 384) {
    const geo = new BufferGeometry();
    this.pos = new BufferAttribute(new Float32Array(slots * 3), 3);
    this.size = new BufferAttribute(new Float32Array(slots), 1);
    this.od = new BufferAttribute(new Float32Array(slots * 3), 3);
    for (const a of [this.pos, this.size, this.od]) a.setUsage(35048);
    geo.setAttribute('position', this.pos);
    geo.setAttribute('aSize', this.size);
    geo.setAttribute('aOD', this.od);
    this.vel = new Float32Array(slots * 3);
    this.life = new Float32Array(slots);
    const mat = new ShaderMaterial({ uniforms: { uViewportH: { value: 720 } }, vertexShader: vert, fragmentShader: frag, transparent: true, depthWrite: false });
    this.points = new Points(geo, mat);
    this.points.frustumCulled = false;
    this.points.renderOrder = 5;
    this.points.name = 'splashes';
  }

  private rand(): number {
    this.seed = (this.seed * 1664525 + 1013904223) >>> 0;
    return this.seed / 4294967296;
  }

  /** A landing at (x, y, z) at `speed` m/s of `vol` m³ carrying optical density od[o..o+2]. */
  spawn(x: number, y: number, z: number, speed: number, vol: number, od: Float32Array, o: number): void {
    this.started++;
    const up = Math.min(1.2, 0.25 * Math.sqrt(speed) + 0.2);
    const r = Math.cbrt(vol) * 0.35;
    for (let k = 0; k < PER_SPLASH; k++) {
      const j = this.next;
      this.next = (this.next + 1) % this.slots;
      const a = this.rand() * 2 * Math.PI;
      const h = (0.25 + 0.5 * this.rand()) * up;
      this.pos.array[3 * j] = x;
      this.pos.array[3 * j + 1] = y + 0.001;
      this.pos.array[3 * j + 2] = z;
      this.vel[3 * j] = Math.cos(a) * h * 0.7;
      this.vel[3 * j + 1] = h * (0.8 + 0.6 * this.rand());
      this.vel[3 * j + 2] = Math.sin(a) * h * 0.7;
      this.life[j] = LIFE_S * (0.6 + 0.4 * this.rand());
      this.size.array[j] = r * (0.5 + 0.7 * this.rand());
      this.od.array[3 * j] = od[o];
      this.od.array[3 * j + 1] = od[o + 1];
      this.od.array[3 * j + 2] = od[o + 2];
    }
  }

  /** Moves the droplets on by dt seconds; `viewportH` is the drawing buffer's height, px. */
  update(dt: number, viewportH: number): void {
    const P = this.pos.array as Float32Array;
    const S = this.size.array as Float32Array;
    const V = this.vel;
    let live = 0;
    for (let j = 0; j < this.slots; j++) {
      if (this.life[j] <= 0) continue;
      this.life[j] -= dt;
      if (this.life[j] <= 0) {
        S[j] = 0;
        live++;
        continue;
      }
      live++;
      P[3 * j] += V[3 * j] * dt;
      P[3 * j + 1] += V[3 * j + 1] * dt;
      P[3 * j + 2] += V[3 * j + 2] * dt;
      V[3 * j + 1] -= GRAVITY * dt;
    }
    if (live > 0) {
      this.pos.needsUpdate = true;
      this.size.needsUpdate = true;
      this.od.needsUpdate = true;
    }
    this.points.material.uniforms.uViewportH.value = viewportH;
  }

  dispose(): void {
    this.points.geometry.dispose();
    this.points.material.dispose();
  }
}
