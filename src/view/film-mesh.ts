// The liquid on the outside of a glass, drawn (docs/model.md, "Drawn"): a sleeve just outside
// the outer wall (or, for the inner film above the liquid, just inside the inner wall) on the film's own grid (src/liquid/films/wall-film.ts, columns around × rows
// along the profile) whose texture is the film's thickness — a wet sheen where it is thin,
// bright running streaks where rivulets run — and the hanging drops at the base edge (or at the
// rim of a glass tipped past horizontal), growing until they fall. Child of the glass's group
// (model coordinates, the group's origin at the outer bottom: cavity-local y + wall). One draw
// for the sleeve, one instanced draw for the drops; the texture is rewritten only when the film
// changed. Units: m, m³.

import { DataTexture, DoubleSide, Group, InstancedMesh, LinearFilter, Matrix4, Mesh, MeshStandardMaterial, BufferAttribute, BufferGeometry, RGBAFormat, ShaderMaterial, SphereGeometry, UnsignedByteType } from 'three';

/** The slice of a wall film the view reads (WallFilm satisfies it). */
export interface FilmView {
  readonly na: number;
  readonly ns: number;
  readonly vol: Float64Array;
  readonly area: Float64Array;
  readonly faceR: Float64Array;
  readonly faceY: Float64Array;
  readonly cos: Float64Array;
  readonly sin: Float64Array;
  readonly rimDrop: Float64Array;
  readonly baseDrop: Float64Array;
  readonly awake: boolean;
}

/** a film this thick shows at full strength, m */
const FULL_H = 6e-5;
/** a hanging drop smaller than this is not drawn, m³ */
const MIN_DROP = 2e-9;
const OUTSET = 0.0004;
/** the inner film's sheet, this far inside the inner wall, m */
const INSET = 0.0003;

const vert = /* glsl */ `
varying vec2 vUv;
varying vec3 vN;
varying vec3 vV;
void main() {
  vUv = uv;
  vec4 wp = modelMatrix * vec4(position, 1.0);
  vN = normalize(mat3(modelMatrix) * normal);
  vV = cameraPosition - wp.xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const frag = /* glsl */ `
uniform sampler2D uFilm;
uniform float uColumns;
varying vec2 vUv;
varying vec3 vN;
varying vec3 vV;
void main() {
  float t = texture2D(uFilm, vUv).r;
  if (t < 0.01) discard;
  // a rivulet runs down the middle of its column: thicker film, wider and brighter streak
  float across = abs(fract(vUv.x * uColumns) - 0.5) * 2.0;
  float streak = 1.0 - smoothstep(0.15 + 0.6 * t, 0.35 + 0.65 * t, across);
  vec3 v = normalize(vV);
  vec3 n = normalize(vN);
  float fres = 0.08 + 0.92 * pow(1.0 - abs(dot(v, n)), 4.0);
  vec3 l = normalize(vec3(0.4, 1.0, 0.5));
  float spec = pow(max(0.0, dot(reflect(-l, n), v)), 24.0);
  float a = clamp(0.18 * sqrt(t) + 0.62 * t * streak + 0.5 * spec * t + 0.25 * fres * t, 0.0, 0.85);
  vec3 col = mix(vec3(0.82, 0.9, 1.0), vec3(1.0), spec);
  gl_FragColor = vec4(col, a);
}`;

const _m = new Matrix4();

export class FilmMesh {
  readonly group = new Group();
  readonly sleeve: Mesh<BufferGeometry, ShaderMaterial>;
  readonly drops: InstancedMesh;
  private readonly tex: DataTexture;
  private lastTotal = -1;
  /** drops drawn and the film's strongest texel (0..1) at the last update (tests) */
  dropsDrawn = 0;
  peak = 0;
  /** hidden by a pixel check's reference frame (the test hook) */
  hidden = false;

  constructor(
    private readonly film: FilmView,
    wall: number,
    /** 'inner': the film on the inner wall above the liquid (inner-film.ts), drawn just inside it */
    side: 'outer' | 'inner' = 'outer',
  ) {
    const { na, ns } = film;
    const offset = side === 'inner' ? -INSET : OUTSET;
    const facing = side === 'inner' ? -1 : 1;
    this.offset = offset;
    const pos = new Float32Array((na + 1) * (ns + 1) * 3);
    const nrm = new Float32Array((na + 1) * (ns + 1) * 3);
    const uv = new Float32Array((na + 1) * (ns + 1) * 2);
    for (let j = 0; j <= ns; j++) {
      const r = film.faceR[j] + offset;
      const y = film.faceY[j] + wall;
      // the profile's slope at this face, for the normal (outward, tilted by dr/dy)
      const j0 = Math.max(0, j - 1);
      const j1 = Math.min(ns, j + 1);
      const dr = film.faceR[j1] - film.faceR[j0];
      const dy = film.faceY[j0] - film.faceY[j1];
      const len = Math.hypot(dr, dy) || 1;
      for (let i = 0; i <= na; i++) {
        const a = (i / na) * 2 * Math.PI;
        const c = Math.cos(a);
        const s = Math.sin(a);
        const k = j * (na + 1) + i;
        pos.set([r * c, y, r * s], 3 * k);
        nrm.set([(facing * dy * c) / len, (facing * dr) / len, (facing * dy * s) / len], 3 * k);
        uv.set([i / na, (j + 0.5) / (ns + 1)], 2 * k);
      }
    }
    const idx: number[] = [];
    for (let j = 0; j < ns; j++) {
      for (let i = 0; i < na; i++) {
        const a = j * (na + 1) + i;
        const b = a + na + 1;
        idx.push(a, b, a + 1, a + 1, b, b + 1);
      }
    }
    const geo = new BufferGeometry();
    geo.setAttribute('position', new BufferAttribute(pos, 3));
    geo.setAttribute('normal', new BufferAttribute(nrm, 3));
    geo.setAttribute('uv', new BufferAttribute(uv, 2));
    geo.setIndex(idx);
    // texels: one per cell (columns × rows), the rows' centres at v = (j + ½)/(ns + 1) of the faces' range
    this.tex = new DataTexture(new Uint8Array(na * (ns + 1) * 4), na, ns + 1, RGBAFormat, UnsignedByteType);
    this.tex.magFilter = LinearFilter;
    this.tex.minFilter = LinearFilter;
    this.tex.needsUpdate = true;
    const mat = new ShaderMaterial({ uniforms: { uFilm: { value: this.tex }, uColumns: { value: na } }, vertexShader: vert, fragmentShader: frag, transparent: true, depthWrite: false, side: DoubleSide });
    this.sleeve = new Mesh(geo, mat);
    this.sleeve.renderOrder = 3;
    this.sleeve.name = 'film';
    this.sleeve.visible = false;
    // glossy and see-through by blending, not three's transmission (which would draw the whole
    // scene a second time every frame a drop hangs, the cost the glass and liquid avoid)
    const dropMat = new MeshStandardMaterial({ color: 0xe8f2ff, roughness: 0.05, metalness: 0, transparent: true, opacity: 0.55, depthWrite: false });
    this.drops = new InstancedMesh(new SphereGeometry(1, 10, 8), dropMat, 2 * na);
    this.drops.count = 0;
    this.drops.name = 'film-drops';
    this.drops.visible = false;
    this.group.add(this.sleeve, this.drops);
    this.wall = wall;
  }

  private readonly wall: number;
  private readonly offset: number;

  /** Reads the film: the texture when it changed, the hanging drops. */
  update(): void {
    const f = this.film;
    this.sleeve.visible &&= !this.hidden;
    let total = 0;
    for (let c = 0; c < f.vol.length; c++) total += f.vol[c];
    for (let i = 0; i < f.na; i++) total += f.rimDrop[i] + f.baseDrop[i];
    if (total === this.lastTotal) return;
    this.lastTotal = total;
    const { na, ns } = f;
    const px = this.tex.image.data as Uint8Array;
    let peak = 0;
    for (let j = 0; j <= ns; j++) {
      for (let i = 0; i < na; i++) {
        // texel row j: cell row j (the last texel row repeats the base row)
        const c = Math.min(j, ns - 1) * na + i;
        const t = Math.min(1, f.vol[c] / f.area[c] / FULL_H);
        if (t > peak) peak = t;
        const k = 4 * (j * na + i);
        px[k] = Math.round(255 * t);
        px[k + 1] = px[k];
        px[k + 2] = px[k];
        px[k + 3] = 255;
      }
    }
    this.peak = peak;
    this.tex.needsUpdate = true;
    this.sleeve.visible = total > 0 && !this.hidden;
    let n = 0;
    for (let end = 0; end < 2; end++) {
      const vols = end === 0 ? f.baseDrop : f.rimDrop;
      const j = end === 0 ? ns : 0;
      for (let i = 0; i < na; i++) {
        const v = vols[i];
        if (!(v > MIN_DROP)) continue;
        const r = Math.cbrt((3 * v) / (4 * Math.PI));
        const rr = f.faceR[j] + this.offset;
        _m.makeScale(r, r * 1.25, r);
        _m.setPosition(rr * f.cos[i], f.faceY[j] + this.wall - r * 1.1, rr * f.sin[i]);
        this.drops.setMatrixAt(n++, _m);
      }
    }
    this.drops.count = n;
    this.drops.instanceMatrix.needsUpdate = true;
    this.drops.visible = n > 0;
    this.dropsDrawn = n;
  }

  dispose(): void {
    this.sleeve.geometry.dispose();
    this.sleeve.material.dispose();
    this.tex.dispose();
    this.drops.geometry.dispose();
    (this.drops.material as MeshStandardMaterial).dispose();
  }
}
