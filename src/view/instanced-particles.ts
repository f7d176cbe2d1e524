// The alternative particle renderer, kept for measurement only (?particles=instanced): an
// InstancedMesh of camera-facing quads. docs/browser.md compared it with the old ParticleCloud (one
// Points draw, replaced by the swept stream of stream-mesh.ts).

import { InstancedBufferAttribute, InstancedMesh, PlaneGeometry, ShaderMaterial } from 'three';
import type { ParticlesView } from './model-types';

const vert = /* glsl */ `
uniform float uSize;
attribute vec3 aOffset;
attribute vec3 aColour;
varying vec3 vColour;
varying vec2 vUv;
void main() {
  vColour = exp(-max(aColour, vec3(0.0)));
  vUv = uv;
  vec4 mv = modelViewMatrix * vec4(aOffset, 1.0);
  mv.xy += position.xy * uSize;
  gl_Position = projectionMatrix * mv;
}`;

const frag = /* glsl */ `
varying vec3 vColour;
varying vec2 vUv;
void main() {
  vec2 d = vUv - 0.5;
  if (dot(d, d) > 0.25) discard;
  gl_FragColor = vec4(pow(vColour, vec3(1.0 / 2.2)), 0.9);
}`;

export class InstancedParticles {
  readonly mesh: InstancedMesh;
  private readonly off: InstancedBufferAttribute;
  private readonly col: InstancedBufferAttribute;

  constructor(readonly capacity: number, sizeMetres = 0.0035) {
    const geo = new PlaneGeometry(1, 1);
    this.off = new InstancedBufferAttribute(new Float32Array(capacity * 3), 3);
    this.col = new InstancedBufferAttribute(new Float32Array(capacity * 3), 3);
    geo.setAttribute('aOffset', this.off);
    geo.setAttribute('aColour', this.col);
    const mat = new ShaderMaterial({ uniforms: { uSize: { value: sizeMetres } }, vertexShader: vert, fragmentShader: frag, transparent: true, depthWrite: false });
    this.mesh = new InstancedMesh(geo, mat, capacity);
    this.mesh.count = 0;
    this.mesh.frustumCulled = false;
    this.mesh.renderOrder = 4;
  }

  sync(p: ParticlesView): void {
    const n = Math.min(p.count, this.capacity);
    const P = this.off.array as Float32Array;
    const C = this.col.array as Float32Array;
    const K = p.tracers;
    for (let i = 0; i < n; i++) {
      P[3 * i] = p.px[i];
      P[3 * i + 1] = p.py[i];
      P[3 * i + 2] = p.pz[i];
      const inv = p.vol[i] > 0 ? 1 / p.vol[i] : 0;
      C[3 * i] = p.tracer[i * K] * inv;
      C[3 * i + 1] = p.tracer[i * K + 1] * inv;
      C[3 * i + 2] = p.tracer[i * K + 2] * inv;
    }
    this.off.needsUpdate = true;
    this.col.needsUpdate = true;
    this.mesh.count = n;
  }
}
