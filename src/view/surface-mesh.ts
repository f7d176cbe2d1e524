// The free surface of one container: a grid with one vertex per heightfield cell (plus a
// border ring reaching the wall), laid on the plane up·p = s in cavity-local coordinates and
// displaced in the VERTEX SHADER from a height texture uploaded each frame. Normals come from
// the texture's finite differences, so no computeVertexNormals per frame. The fragment shader
// clips the grid to the inside of the glass with the resampled radius profile. The grid climbs
// the wall in a meniscus (capillary rise, decaying over the capillary length), and its colour
// is Beer–Lambert along the eye's ray down through the liquid: a deep glass looks darker.
// Reduced motion (src/view/view-comfort.ts) scales the heights drawn, never the model's.

import {
  BufferAttribute,
  BufferGeometry,
  Color,
  DataTexture,
  FloatType,
  Matrix4,
  Mesh,
  NearestFilter,
  RGFormat,
  ShaderMaterial,
  Vector2,
  Vector3,
} from 'three';
import type { ContainerShape } from '../liquid/geometry/shape';
import { sampledRadii } from './glass-geometry';
import type { BackdropUniforms } from './backdrop';
import { ABSORB_GLSL, CAPILLARY_M, MENISCUS_M, noBackdrop, PATH_GLSL, RADIUS_GLSL, REFRACT_GLSL, trackModelMatrix } from './materials';
import type { SurfaceView } from './model-types';
import { viewComfort } from './view-comfort';

export const PROFILE_SAMPLES = 32;

const vert = /* glsl */ `
uniform sampler2D uHeights;
uniform vec3 uUp;
uniform float uPlane;
uniform float uWall;
uniform vec2 uGrid;      // nx, nz
uniform float uCell;
uniform sampler2D uColourTex;
uniform float uUseLattice;
uniform vec3 uColour;
uniform float uMeniscus;
uniform float uCapillary;
${RADIUS_GLSL(PROFILE_SAMPLES)}
attribute vec2 aCell;
varying vec3 vCam;
varying vec3 vCol;    // integer cell index, may be -1 or n on the border ring
varying vec3 vLocal;
varying vec3 vN;
varying vec3 vV;
float hAt(ivec2 c) {
  ivec2 cc = clamp(c, ivec2(0), ivec2(uGrid) - 1);
  vec2 t = texelFetch(uHeights, cc, 0).rg;
  return t.g > 0.5 ? t.r : 0.0;
}
void main() {
  ivec2 c = ivec2(aCell);
  vec2 xz = (aCell + 0.5 - 0.5 * uGrid) * uCell;
  float ny = max(abs(uUp.y), 0.15) * sign(uUp.y + 1e-6);
  float y0 = (uPlane - uUp.x * xz.x - uUp.z * xz.y) / ny;
  float h = hAt(c);
  float dx = (hAt(c + ivec2(1, 0)) - hAt(c - ivec2(1, 0))) / (2.0 * uCell);
  float dz = (hAt(c + ivec2(0, 1)) - hAt(c - ivec2(0, 1))) / (2.0 * uCell);
  ivec2 cc = clamp(c, ivec2(0), ivec2(uGrid) - 1);
  bool isActive = texelFetch(uHeights, cc, 0).g > 0.5;
  vCol = (uUseLattice > 0.5 && isActive) ? texelFetch(uColourTex, cc, 0).rgb : uColour;
  // the meniscus: the surface climbs the wall, decaying over the capillary length
  float toWall = radiusAt(y0) - length(xz);
  float rise = uMeniscus * exp(-max(toWall, 0.0) / uCapillary);
  vec3 local = vec3(xz.x, y0 + h, xz.y) + uUp * rise;
  vLocal = local;
  vCam = (inverse(modelMatrix) * vec4(cameraPosition, 1.0)).xyz - vec3(0.0, uWall, 0.0);
  vec3 nLocal = normalize(uUp - dx * vec3(1.0, 0.0, 0.0) - dz * vec3(0.0, 0.0, 1.0));
  vec4 wp = modelMatrix * vec4(local + vec3(0.0, uWall, 0.0), 1.0);
  vN = normalize(mat3(modelMatrix) * nLocal);
  vV = cameraPosition - wp.xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const frag = /* glsl */ `
varying vec3 vCol;
uniform vec3 uUp;
uniform float uPlane;
uniform float uRef;
uniform float uTurbid;
${RADIUS_GLSL(PROFILE_SAMPLES)}
uniform mat4 uModelM;
${PATH_GLSL}
${ABSORB_GLSL}
${REFRACT_GLSL}
varying vec3 vLocal;
varying vec3 vCam;
varying vec3 vN;
varying vec3 vV;
void main() {
  if (vLocal.y < 0.0 || vLocal.y > uH) discard;
  if (length(vLocal.xz) > radiusAt(vLocal.y)) discard;
  vec3 n = normalize(vN);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(vV);
  float c = max(dot(n, v), 0.0);
  float fres = 0.04 + 0.96 * pow(1.0 - c, 5.0);
  vec3 r = reflect(-v, n);
  float spec = pow(max(0.0, dot(r, normalize(vec3(0.3, 0.9, 0.3)))), 60.0);
  float diffuse = 0.85 + 0.15 * max(0.0, dot(n, normalize(vec3(0.3, 0.9, 0.3))));
  // Beer–Lambert down through the liquid to where the eye's ray leaves it: deep is dark
  vec3 d = normalize(vLocal - vCam);
  float L = d.y < 0.0 ? pathInside(vLocal - uUp * 0.0002, d) : pathInside(vLocal, -d);
  if (uBackdropOn > 0.5 && gl_FrontFacing && d.y < 0.0) {
    // the glass's floor and what is under it, bent by the surface's waves and absorbed on the way down
    vec3 nIn = normalize(transpose(mat3(uModelM)) * n);
    float Lr;
    vec3 behind = seenThrough(vLocal - uUp * 0.0002, d, nIn, Lr);
    vec3 seen = displayed(mix(behind * transmittance(vCol, Lr), vCol * 0.92 + 0.06, uTurbid) * diffuse);
    vec3 room = pow(absorbAlong(vCol, L, uTurbid).rgb * diffuse, vec3(1.0 / 2.2));
    float sky = smoothstep(-0.2, 0.8, r.y);
    vec3 env = mix(vec3(0.35, 0.36, 0.38), vec3(0.92, 0.95, 1.0), sky);
    vec3 col = mix(mix(seen, room, ROOM_SHARE), pow(env, vec3(1.0 / 2.2)), fres * 0.85) + spec * 0.8;
    gl_FragColor = vec4(col, 1.0);
    return;
  }
  vec4 a = absorbAlong(vCol, L, uTurbid);
  // the reflection of the room (a sky over a darker floor) on top
  float sky = smoothstep(-0.2, 0.8, r.y);
  vec3 env = mix(vec3(0.35, 0.36, 0.38), vec3(0.92, 0.95, 1.0), sky);
  vec3 col = pow(a.rgb * diffuse, vec3(1.0 / 2.2));
  col = mix(col, pow(env, vec3(1.0 / 2.2)), fres * 0.85) + spec * 0.8;
  gl_FragColor = vec4(col, clamp(a.a + fres * 0.5 + spec, 0.0, 0.97));
}`;

export class SurfaceMesh {
  readonly mesh: Mesh<BufferGeometry, ShaderMaterial>;
  private readonly texture: DataTexture;
  private readonly data: Float32Array;
  private readonly nx: number;
  private readonly nz: number;

  constructor(shape: ContainerShape, surface: SurfaceView, backdrop: BackdropUniforms = noBackdrop()) {
    this.nx = surface.nx;
    this.nz = surface.nz;
    this.data = new Float32Array(this.nx * this.nz * 2);
    this.texture = new DataTexture(this.data, this.nx, this.nz, RGFormat, FloatType);
    this.texture.minFilter = NearestFilter;
    this.texture.magFilter = NearestFilter;
    this.texture.needsUpdate = true;
    const material = new ShaderMaterial({
      uniforms: {
        ...backdrop,
        uModelM: { value: new Matrix4() },
        uHeights: { value: this.texture },
        uUp: { value: new Vector3(0, 1, 0) },
        uPlane: { value: 0 },
        uWall: { value: shape.wall },
        uGrid: { value: new Vector2(this.nx, this.nz) },
        uCell: { value: surface.cell },
        uColour: { value: new Color(0.2, 0.4, 0.9) },
        uRef: { value: 0.05 },
        uTurbid: { value: 0 },
        uMeniscus: { value: MENISCUS_M },
        uCapillary: { value: CAPILLARY_M },
        uColourTex: { value: null },
        uUseLattice: { value: 0 },
        uR: { value: Array.from(sampledRadii(shape, PROFILE_SAMPLES)) },
        uH: { value: shape.profile.height },
      },
      vertexShader: vert,
      fragmentShader: frag,
      transparent: true,
    });
    material.side = 2; // DoubleSide: seen from below through the glass when held high
    this.mesh = new Mesh(gridGeometry(this.nx, this.nz), material);
    this.mesh.frustumCulled = false;
    this.mesh.renderOrder = 2;
    trackModelMatrix(this.mesh);
  }

  /** Upload this frame's heights and mask (one texture upload, no geometry work). */
  sync(surface: SurfaceView, up: Readonly<Vector3>, planeOffset: number): void {
    const { heights, mask } = surface;
    const d = this.data;
    const n = this.nx * this.nz;
    const k = viewComfort.waveScale; // reduced motion: calmer drawn waves, the model unchanged
    // uploaded only when a texel changed: a glass at rest costs no texture upload a frame
    let changed = false;
    for (let i = 0; i < n; i++) {
      const h = heights[i];
      const v = Math.fround(Number.isFinite(h) ? h * k : 0);
      if (d[2 * i] === v && d[2 * i + 1] === mask[i]) continue;
      d[2 * i] = v;
      d[2 * i + 1] = mask[i];
      changed = true;
    }
    if (changed) this.texture.needsUpdate = true;
    const u = this.mesh.material.uniforms;
    (u.uUp.value as Vector3).copy(up);
    u.uPlane.value = planeOffset;
  }

  /** the liquid's colour (transmittance through `ref` m), its turbidity 0..1 */
  setColour(c: Readonly<Color>, ref: number, turbid: number): void {
    const u = this.mesh.material.uniforms;
    (u.uColour.value as Color).copy(c);
    u.uRef.value = ref;
    u.uTurbid.value = turbid;
  }

  /** Colour the surface from the surface lattice's texture (one texel per cell). */
  useLattice(tex: DataTexture | null): void {
    const u = this.mesh.material.uniforms;
    u.uColourTex.value = tex;
    u.uUseLattice.value = tex ? 1 : 0;
  }

  dispose(): void {
    this.texture.dispose();
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}

/** (nx+2)×(nz+2) vertices: cells −1..n, so the border ring reaches past the wall to be clipped. */
function gridGeometry(nx: number, nz: number): BufferGeometry {
  const W = nx + 2;
  const D = nz + 2;
  const cells = new Float32Array(W * D * 2);
  for (let j = 0; j < D; j++) {
    for (let i = 0; i < W; i++) {
      const k = i + W * j;
      cells[2 * k] = i - 1;
      cells[2 * k + 1] = j - 1;
    }
  }
  const index: number[] = [];
  for (let j = 0; j < D - 1; j++) {
    for (let i = 0; i < W - 1; i++) {
      const a = i + W * j;
      index.push(a, a + W, a + 1, a + 1, a + W, a + W + 1);
    }
  }
  const geo = new BufferGeometry();
  geo.setAttribute('aCell', new BufferAttribute(cells, 2));
  // three needs a position attribute for the draw count; the shader ignores it.
  geo.setAttribute('position', new BufferAttribute(new Float32Array(W * D * 3), 3));
  geo.setIndex(index);
  return geo;
}
