// Colours arrive as dye optical densities (liquid/dye.ts) and become transmittance in the shader.
// The particle liquid as ONE Points draw: positions and colours copied into fixed buffers
// each frame and a draw range of `count`. Round, camera-facing sprites sized in metres.
// (On SwiftShader an InstancedMesh costs per instance; points are several times cheaper:
// see docs/browser.md.)

import { BufferAttribute, BufferGeometry, Points, ShaderMaterial } from 'three';
import type { ParticlesView } from './modelTypes';

const vert = /* glsl */ `
uniform float uSize;
uniform float uViewportH;
attribute vec3 colour;
varying vec3 vColour;
void main() {
  vColour = exp(-max(colour, vec3(0.0))); // dye optical density → transmittance
  vec4 mv = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * mv;
  gl_PointSize = clamp(uSize * projectionMatrix[1][1] * 0.5 * uViewportH / max(-mv.z, 0.01), 1.5, 64.0);
}`;

const frag = /* glsl */ `
varying vec3 vColour;
void main() {
  vec2 d = gl_PointCoord - 0.5;
  float r2 = dot(d, d);
  if (r2 > 0.25) discard;
  float shade = 0.75 + 0.25 * (1.0 - 4.0 * r2) - 0.3 * d.y;
  gl_FragColor = vec4(pow(vColour, vec3(1.0 / 2.2)) * shade, 0.9);
}`;

export class ParticleCloud {
  readonly points: Points<BufferGeometry, ShaderMaterial>;
  private readonly pos: BufferAttribute;
  private readonly col: BufferAttribute;
  readonly capacity: number;
  /** per primary solution, its optical density per RGB channel (3 floats), and the tracer index of primary 0 */
  private primaryOD: Float32Array | null = null;
  private primaryBase = 3;

  constructor(capacity: number, sizeMetres = 0.0035) {
    this.capacity = capacity;
    const geo = new BufferGeometry();
    this.pos = new BufferAttribute(new Float32Array(capacity * 3), 3);
    this.col = new BufferAttribute(new Float32Array(capacity * 3), 3);
    this.pos.setUsage(35048); // DynamicDrawUsage
    this.col.setUsage(35048);
    geo.setAttribute('position', this.pos);
    geo.setAttribute('colour', this.col);
    geo.setDrawRange(0, 0);
    const mat = new ShaderMaterial({
      uniforms: { uSize: { value: sizeMetres }, uViewportH: { value: 720 } },
      vertexShader: vert,
      fragmentShader: frag,
      transparent: true,
      depthWrite: false,
    });
    this.points = new Points(geo, mat);
    this.points.frustumCulled = false;
    this.points.renderOrder = 4;
  }

  /**
   * Colour particles by what they carry: dye density plus Σ_j f_j · od_j over the primary
   * solutions (tracer base + j is the volume of primary j), from a table rebuilt when the
   * primaries change — no per-particle solve.
   */
  setPrimaryDensities(od: Float32Array | null, base = 3): void {
    this.primaryOD = od;
    this.primaryBase = base;
  }

  sync(p: ParticlesView, tracers: number, viewportH: number): void {
    const n = Math.min(p.count, this.capacity);
    const P = this.pos.array as Float32Array;
    const C = this.col.array as Float32Array;
    for (let i = 0; i < n; i++) {
      P[3 * i] = p.px[i];
      P[3 * i + 1] = p.py[i];
      P[3 * i + 2] = p.pz[i];
      const v = p.vol[i];
      const inv = v > 0 ? 1 / v : 0;
      const o = i * tracers;
      C[3 * i] = tracers > 0 ? p.tracer[o] * inv : 0;
      C[3 * i + 1] = tracers > 1 ? p.tracer[o + 1] * inv : 0;
      C[3 * i + 2] = tracers > 2 ? p.tracer[o + 2] * inv : 0;
      const od = this.primaryOD;
      if (od) {
        const nP = Math.min(od.length / 3, tracers - this.primaryBase);
        for (let j = 0; j < nP; j++) {
          const f = p.tracer[o + this.primaryBase + j] * inv;
          if (f === 0) continue;
          C[3 * i] += f * od[3 * j];
          C[3 * i + 1] += f * od[3 * j + 1];
          C[3 * i + 2] += f * od[3 * j + 2];
        }
      }
    }
    if (n > 0) {
      this.pos.clearUpdateRanges();
      this.pos.addUpdateRange(0, n * 3);
      this.col.clearUpdateRanges();
      this.col.addUpdateRange(0, n * 3);
      this.pos.needsUpdate = true;
      this.col.needsUpdate = true;
    }
    this.points.geometry.setDrawRange(0, n);
    this.points.material.uniforms.uViewportH.value = viewportH;
  }

  dispose(): void {
    this.points.geometry.dispose();
    this.points.material.dispose();
  }
}
