// Poured liquid as a continuous stream: each particle in flight sweeps a capsule back along its
// own ballistic path over the time since the particle before it left (a swept ribbon, facing
// the camera and shaded as a round cylinder), so consecutive particles overlap into one band.
// The radius follows the flow by continuity, r = √(Q / π|v|) — a thread at a trickle, a gush
// when the glass is tipped far, thinning as it speeds up — and below ~1–2 mL/s the capsules
// shrink to drops of the particle's own volume, so a trickle beads up and a dropper's drop is
// a drop. Colour is Beer–Lambert through the stream's own thickness. ONE instanced draw; the
// instance buffers are filled in place each frame (nothing allocated). Units: m, s, m³.

import { BufferAttribute, DoubleSide, InstancedBufferAttribute, InstancedBufferGeometry, Mesh, ShaderMaterial } from 'three';
import type { Landing } from './landing';
import type { ParticlesView } from './model-types';
import { particleOD } from './particle-colour';
import { GRAVITY, STEP_S, StreamFlow, streamWeight } from './stream-flow';

const vert = /* glsl */ `
attribute vec2 aCorner;   // x: 0 at the tail, 1 at the head; y: −1..1 across
attribute vec3 aHead;
attribute vec3 aTail;
attribute float aRad;
attribute vec3 aOD;
varying vec3 vOD;
varying vec3 vQ;          // along (m), across (m), on-screen length (m)
varying float vRad;
void main() {
  vec3 h = (modelViewMatrix * vec4(aHead, 1.0)).xyz;
  vec3 t = (modelViewMatrix * vec4(aTail, 1.0)).xyz;
  vec3 mid = 0.5 * (h + t);
  vec3 view = normalize(-mid);
  vec3 d = h - t;
  vec3 ds = d - dot(d, view) * view;           // the segment as seen, in the picture plane
  float L = length(ds);
  vec3 a = L > 1e-7 ? ds / L : normalize(cross(view, vec3(1.0, 0.0, 0.0)));
  vec3 side = normalize(cross(a, view));
  float r = aRad;
  float along = mix(-r, L + r, aCorner.x);
  float f = L > 1e-7 ? clamp(along / L, 0.0, 1.0) : 0.5;
  vec3 p = t + a * along + (d - ds) * f + side * (aCorner.y * r);
  vQ = vec3(along, aCorner.y * r, L);
  vRad = r;
  vOD = aOD;
  gl_Position = projectionMatrix * vec4(p, 1.0);
}`;

const frag = /* glsl */ `
varying vec3 vOD;
varying vec3 vQ;
varying float vRad;
void main() {
  float x = vQ.x - clamp(vQ.x, 0.0, vQ.z);
  float dist = length(vec2(x, vQ.y));
  if (dist > vRad) discard;
  float q = dist / vRad;
  float nz = sqrt(max(0.0, 1.0 - q * q));       // the cylinder's normal towards the eye
  vec3 T = exp(-max(vOD, vec3(0.0)) * (2.0 * vRad * nz / 0.02)); // Beer–Lambert through the stream
  float fres = 0.04 + 0.96 * pow(1.0 - nz, 5.0);
  float across = vQ.y / vRad;
  float streak = 0.55 * smoothstep(0.28, 0.0, abs(across + 0.42)) + 0.25 * smoothstep(0.2, 0.0, abs(across - 0.6));
  vec3 body = T * vec3(0.62, 0.7, 0.78);        // the room seen through it, darkened by refraction
  vec3 col = mix(body, vec3(0.92, 0.96, 1.0), fres * 0.7) + streak;
  float absorb = 1.0 - min(T.r, min(T.g, T.b));
  float alpha = clamp(0.5 + 0.45 * absorb + fres * 0.4 + streak * 0.4, 0.0, 0.97);
  gl_FragColor = vec4(pow(col, vec3(1.0 / 2.2)), alpha);
}`;

/** 3/(4π): a sphere's radius is ∛(this · volume) */
const SPHERE = 3 / (4 * Math.PI);
const MAX_R = 0.012;
const MIN_R = 0.0005;

function upload(a: InstancedBufferAttribute, count: number): void {
  a.clearUpdateRanges();
  a.addUpdateRange(0, count);
  a.needsUpdate = true;
}

export class StreamMesh {
  readonly mesh: Mesh<InstancedBufferGeometry, ShaderMaterial>;
  readonly flow: StreamFlow;
  private readonly head: InstancedBufferAttribute;
  private readonly tail: InstancedBufferAttribute;
  private readonly rad: InstancedBufferAttribute;
  private readonly od: InstancedBufferAttribute;
  private primaryOD: Float32Array | null = null;
  private primaryBase = 3;
  /** particles drawn last frame */
  drawn = 0;
  /** the JS time of the last 600 syncs, ms (a ring; `timed` counts them) */
  readonly ms = new Float32Array(600);
  timed = 0;

  constructor(
    readonly capacity: number,
    origins: number,
    private readonly landing: Landing | null = null,
  ) {
    this.flow = new StreamFlow(origins + 1);
    const geo = new InstancedBufferGeometry();
    geo.setAttribute('aCorner', new BufferAttribute(new Float32Array([0, -1, 1, -1, 1, 1, 0, 1]), 2));
    geo.setIndex([0, 1, 2, 0, 2, 3]);
    const inst = (size: number) => {
      const a = new InstancedBufferAttribute(new Float32Array(capacity * size), size);
      a.setUsage(35048); // DynamicDrawUsage
      return a;
    };
    this.head = inst(3);
    this.tail = inst(3);
    this.rad = inst(1);
    this.od = inst(3);
    geo.setAttribute('aHead', this.head);
    geo.setAttribute('aTail', this.tail);
    geo.setAttribute('aRad', this.rad);
    geo.setAttribute('aOD', this.od);
    geo.instanceCount = 0;
    const mat = new ShaderMaterial({ vertexShader: vert, fragmentShader: frag, transparent: true, depthWrite: true, side: DoubleSide });
    this.mesh = new Mesh(geo, mat);
    this.mesh.frustumCulled = false;
    this.mesh.renderOrder = 4;
    this.mesh.name = 'stream';
  }

  /** The optical density table of the primary solutions (see particle-colour.ts). */
  setPrimaryDensities(od: Float32Array | null, base = 3): void {
    this.primaryOD = od;
    this.primaryBase = base;
  }

  /** Copies the particles in; `dt` (s) is the frame time, used to see which land before the next frame. */
  sync(p: ParticlesView, dt: number): void {
    const t0 = performance.now();
    this.fill(p, dt);
    this.ms[this.timed++ % this.ms.length] = performance.now() - t0;
  }

  private fill(p: ParticlesView, dt: number): void {
    const n = Math.min(p.count, this.capacity);
    const flow = this.flow;
    flow.begin();
    for (let i = 0; i < n; i++) flow.add(flow.slot(p.origin[i]), p.vy[i], p.vol[i]);
    flow.end();
    const H = this.head.array as Float32Array;
    const T = this.tail.array as Float32Array;
    const R = this.rad.array as Float32Array;
    const C = this.od.array as Float32Array;
    const land = this.landing;
    land?.begin(dt);
    for (let i = 0; i < n; i++) {
      const s = flow.slot(p.origin[i]);
      const q = flow.q[s];
      const w = streamWeight(q);
      const x = p.px[i];
      const y = p.py[i];
      const z = p.pz[i];
      const vx = p.vx[i];
      const vy = p.vy[i];
      const vz = p.vz[i];
      const vol = p.vol[i];
      const speed = Math.sqrt(vx * vx + vy * vy + vz * vz);
      const rDrop = Math.cbrt(SPHERE * vol);
      let r = rDrop;
      let tau = (0.9 * rDrop) / Math.max(speed, 0.05);
      if (w > 0) {
        const rStream = Math.min(MAX_R, Math.sqrt(q / (Math.PI * Math.max(speed, 0.25))));
        const tauStream = 1.35 * Math.max(STEP_S, vol / q);
        r = w * rStream + (1 - w) * rDrop;
        tau = w * tauStream + (1 - w) * tau;
      }
      // never reach back past the lip: a particle is (newest vy − vy)/g old
      const age = (flow.vyNewest[s] - vy) / GRAVITY;
      if (tau > age + 0.5 * STEP_S) tau = age + 0.5 * STEP_S;
      const o = 3 * i;
      H[o] = x;
      H[o + 1] = y;
      H[o + 2] = z;
      T[o] = x - vx * tau;
      T[o + 1] = y - vy * tau - 0.5 * GRAVITY * tau * tau;
      T[o + 2] = z - vz * tau;
      R[i] = Math.max(r, MIN_R);
      particleOD(p, i, this.primaryOD, this.primaryBase, C, o);
      if (land && vy < 0) land.consider(p, i, C, o, speed);
    }
    land?.end();
    if (n > 0) {
      upload(this.head, n * 3);
      upload(this.tail, n * 3);
      upload(this.od, n * 3);
      upload(this.rad, n);
    }
    this.mesh.geometry.instanceCount = n;
    this.drawn = n;
  }

  /** median and 95th percentile of the recorded sync times, ms */
  timing(): { median: number; p95: number } {
    const n = Math.min(this.timed, this.ms.length);
    if (n === 0) return { median: 0, p95: 0 };
    const a = Array.from(this.ms.subarray(0, n)).sort((x, y) => x - y);
    return { median: a[n >> 1], p95: a[Math.min(n - 1, Math.floor(n * 0.95))] };
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}
