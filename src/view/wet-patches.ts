// The puddle on the bench, drawn (docs/model.md, "The puddle" and "Drawn"): the model's bench
// heightfield (src/liquid/films/puddle.ts) as one plane with an RGBA8 texture, a texel per puddle
// cell — darker, glossier bench where it is wet, in the colour of what lies there (the puddle
// cell's own chemistry, src/lab/puddle-chemistry.ts: its colour through its depth), fading out at
// the edge of the puddle. The texture is rewritten only when the puddle or a cell's colour
// changed; the chemistry re-solves a few changed cells per frame. What the model wipes, drains
// or resets is gone from the bench on the next frame. Model coordinates, m, m³.

import { DataTexture, LinearFilter, Mesh, PlaneGeometry, RGBAFormat, ShaderMaterial, UnsignedByteType } from 'three';

/** The slice of the puddle the view reads (Puddle satisfies it). */
export interface PuddleView {
  readonly minX: number;
  readonly minZ: number;
  readonly maxX: number;
  readonly maxZ: number;
  readonly cell: number;
  readonly nx: number;
  readonly nz: number;
  /** the equilibrium thickness, m */
  readonly hc: number;
  readonly vol: Float64Array;
  /** bumped whenever a cell changed */
  readonly version: number;
}

/** The colours of the puddle's cells (PuddleChemistry satisfies it). */
export interface PuddleColours {
  /** linear RGB per cell, as seen through its depth */
  readonly rgb: Float32Array;
  /** re-solves a few changed cells; returns how many */
  refresh(budget?: number): number;
}

const vert = /* glsl */ `
varying vec2 vUv;
varying vec3 vV;
void main() {
  vUv = uv;
  vec4 wp = modelMatrix * vec4(position, 1.0);
  vV = cameraPosition - wp.xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const frag = /* glsl */ `
uniform sampler2D uWet;
varying vec2 vUv;
varying vec3 vV;
void main() {
  vec4 w = texture2D(uWet, vUv);
  if (w.a < 0.02) discard;
  vec3 v = normalize(vV);
  float fres = 0.05 + 0.95 * pow(1.0 - abs(v.y), 5.0);
  vec3 sheen = vec3(0.85, 0.9, 0.95) * (0.25 + 0.75 * fres);
  vec3 col = w.rgb * 0.45 + sheen * 0.3;
  gl_FragColor = vec4(pow(col, vec3(1.0 / 2.2)), w.a * 0.72);
}`;

export class WetPatches {
  readonly mesh: Mesh<PlaneGeometry, ShaderMaterial>;
  private tex: DataTexture;
  private puddle: PuddleView | null = null;
  private colours: PuddleColours | null = null;
  private version = -1;

  constructor(
    readonly minX: number,
    readonly maxX: number,
    readonly minZ: number,
    readonly maxZ: number,
  ) {
    this.tex = new DataTexture(new Uint8Array(4), 1, 1, RGBAFormat, UnsignedByteType);
    const geo = new PlaneGeometry(maxX - minX, maxZ - minZ);
    geo.rotateX(-Math.PI / 2); // uv v = 0 at +z after the turn: texel row iz counts from maxZ
    const mat = new ShaderMaterial({ uniforms: { uWet: { value: this.tex } }, vertexShader: vert, fragmentShader: frag, transparent: true, depthWrite: false });
    this.mesh = new Mesh(geo, mat);
    this.mesh.position.set((minX + maxX) / 2, 0.0008, (minZ + maxZ) / 2);
    this.mesh.renderOrder = 0;
    this.mesh.name = 'wet-patches';
    this.mesh.visible = false;
  }

  /** Draws this puddle (its extent replaces the plane's) in these colours. */
  attach(puddle: PuddleView, colours: PuddleColours | null): void {
    this.puddle = puddle;
    this.colours = colours;
    const geo = new PlaneGeometry(puddle.maxX - puddle.minX, puddle.maxZ - puddle.minZ);
    geo.rotateX(-Math.PI / 2);
    this.mesh.geometry.dispose();
    this.mesh.geometry = geo;
    this.mesh.position.set((puddle.minX + puddle.maxX) / 2, 0.0008, (puddle.minZ + puddle.maxZ) / 2);
    this.tex.dispose();
    const tex = new DataTexture(new Uint8Array(puddle.nx * puddle.nz * 4), puddle.nx, puddle.nz, RGBAFormat, UnsignedByteType);
    tex.magFilter = LinearFilter;
    tex.minFilter = LinearFilter;
    tex.needsUpdate = true;
    this.tex = tex;
    this.mesh.material.uniforms.uWet.value = tex;
    this.version = -1;
  }

  /** m³ on the bench now (the test hook's wet_mL) */
  get deposited(): number {
    const p = this.puddle;
    if (!p) return 0;
    let s = 0;
    for (let c = 0; c < p.vol.length; c++) s += p.vol[c];
    return s;
  }

  /** the wetness 0..1 of the texel under (x, z) (tests) */
  wetnessAt(x: number, z: number): number {
    const p = this.puddle;
    if (!p) return 0;
    const ix = Math.floor((x - p.minX) / p.cell);
    const iz = Math.floor((z - p.minZ) / p.cell);
    if (ix < 0 || iz < 0 || ix >= p.nx || iz >= p.nz) return 0;
    return Math.min(1, p.vol[iz * p.nx + ix] / (p.cell * p.cell * p.hc));
  }

  /** Per frame: re-solve a few cells' colours, rewrite the texture when anything changed. */
  update(_dt: number): void {
    const p = this.puddle;
    if (!p) return;
    const solved = this.colours ? this.colours.refresh() : 0;
    if (p.version === this.version && solved === 0) return;
    this.version = p.version;
    const { nx, nz, vol, hc, cell } = p;
    const rgb = this.colours?.rgb;
    const px = this.tex.image.data as Uint8Array;
    const full = hc * cell * cell;
    let any = false;
    for (let iz = 0; iz < nz; iz++) {
      // texture row 0 is at +z (the plane's uv after its turn)
      const row = nz - 1 - iz;
      for (let ix = 0; ix < nx; ix++) {
        const c = iz * nx + ix;
        const k = 4 * (row * nx + ix);
        const wet = Math.min(1, vol[c] / full);
        if (wet > 0.005) any = true;
        for (let ch = 0; ch < 3; ch++) px[k + ch] = Math.round(255 * Math.max(0, Math.min(1, rgb ? rgb[3 * c + ch] : 1)));
        // a wet spot shows at once; a puddle at its full thickness at full strength
        px[k + 3] = vol[c] > 0 ? Math.round(255 * Math.min(1, 0.25 + 0.75 * Math.sqrt(wet))) : 0;
      }
    }
    this.tex.needsUpdate = true;
    this.mesh.visible = any;
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
    this.tex.dispose();
  }
}
