// Drawing the gas bubbles (docs/kinetics.md §Bubbles): every glass whose liquid
// releases a gas (ContainerKinetics.bubbleRate_mol_s, a model quantity) shows bubbles rising
// from its bottom — or from a delivery tube's end near the bottom of the glass it dips into —
// at BUBBLE_RISE_M_S to the surface, where they burst; one InstancedMesh of small spheres for
// all glasses (one draw call). The surface lifted by the gas hold-up (surfaceLift_m) is drawn
// as a thin froth disc that much above the liquid's level; the delivery tubes themselves are
// drawn as bent glass tubes from one glass's mouth into the other. Read-only: the view never
// writes the model; its own randomness (where a bubble starts, its size) is the view's and
// changes nothing in the model. Units: model metres (this group lives in LabView.lab).

import { CatmullRomCurve3, CylinderGeometry, Group, InstancedMesh, Matrix4, Mesh, MeshBasicMaterial, MeshPhysicalMaterial, SphereGeometry, TubeGeometry, Vector3 } from 'three';
import { BUBBLE_RISE_M_S } from '../lab/container-kinetics';
import type { LabModel } from '../lab/lab-model';

/** What the bubbles are drawn from, per glass (by its index in the world). */
export interface GasView {
  /** glass i's gas release; null where its liquid releases none */
  kinetics(i: number): { readonly bubbleRate_mol_s: number; readonly tubeBubbleRate_mol_s: number; readonly surfaceLift_m: number } | null;
  /** the glass a delivery tube from `from` goes into, or null */
  tubeOf(from: string): string | null;
}
import { P_ATM, R_GAS } from '../chem/kinetics/gases';
import { Vec3 } from '../liquid/math/vec3';

/** bubbles drawn at once, all glasses */
export const BUBBLE_CAPACITY = 600;
/** the most bubbles a glass starts per second (a fast fizz is drawn as this many, larger) */
const MAX_SPAWN_PER_S = 300;
/** a drawn bubble's radius range, m */
const R_MIN = 0.0008;
const R_MAX = 0.0022;

export class BubblesView {
  readonly group = new Group();
  private readonly mesh: InstancedMesh;
  /** per bubble: glass index, local x, y, z (m), radius (m) */
  private readonly glass = new Int32Array(BUBBLE_CAPACITY);
  private readonly pos = new Float32Array(BUBBLE_CAPACITY * 3);
  private readonly rad = new Float32Array(BUBBLE_CAPACITY);
  private n = 0;
  private readonly owed: Float64Array;
  private readonly froth: Mesh[] = [];
  private readonly tubes = new Map<string, Mesh>();
  private seed = 0x2545f491;
  private readonly m = new Matrix4();
  private readonly l = new Vec3();
  private readonly w = new Vec3();
  private readonly p0 = new Vec3();
  private readonly p1 = new Vec3();
  private readonly q0 = new Vec3();
  private readonly q1 = new Vec3();

  constructor(
    private readonly model: LabModel,
    /** the bubbles' rates and the tubes: the model's chemistry, or the displays of a model on another thread */
    private readonly gas: GasView,
  ) {
    const mat = new MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.55, depthWrite: false });
    this.mesh = new InstancedMesh(new SphereGeometry(1, 8, 6), mat, BUBBLE_CAPACITY);
    this.mesh.count = 0;
    this.mesh.frustumCulled = false;
    this.mesh.renderOrder = 5;
    this.group.add(this.mesh);
    const cs = model.world.containers;
    this.owed = new Float64Array(cs.length);
    const frothMat = new MeshBasicMaterial({ color: 0xf4f7f8, transparent: true, opacity: 0, depthWrite: false });
    for (let i = 0; i < cs.length; i++) {
      const f = new Mesh(new CylinderGeometry(1, 1, 1, 32, 1, true), frothMat.clone());
      f.visible = false;
      f.renderOrder = 5;
      this.froth.push(f);
      this.group.add(f);
    }
  }

  private rand(): number {
    this.seed = (Math.imul(this.seed, 1103515245) + 12345) | 0;
    return ((this.seed >>> 8) & 0xffffff) / 0x1000000;
  }

  /** Each frame: start, move and burst the bubbles, lift the froth, draw the tubes. */
  sync(dt: number): void {
    const cs = this.model.world.containers;
    const gas = this.gas;
    const d = Math.max(0, Math.min(dt, 0.1));
    // start new bubbles where gas is rising
    for (let i = 0; i < cs.length; i++) {
      const k = gas.kinetics(i);
      const c = cs[i];
      if (!k || !(k.bubbleRate_mol_s > 0) || !(c.volume > 0)) {
        this.owed[i] = 0;
        continue;
      }
      const mL_s = ((k.bubbleRate_mol_s * R_GAS * 298.15) / P_ATM) * 1e6;
      // a 1 mm bubble holds 4 µL: a gentle fizz is a few per second, a strong one the cap
      const perS = Math.min(MAX_SPAWN_PER_S, mL_s / 0.004);
      this.owed[i] += perS * d;
      const fromTube = k.tubeBubbleRate_mol_s / k.bubbleRate_mol_s;
      const big = Math.min(1, mL_s / 20);
      while (this.owed[i] >= 1 && this.n < BUBBLE_CAPACITY) {
        this.owed[i] -= 1;
        const j = this.n++;
        const tube = this.rand() < fromTube;
        const y0 = tube ? Math.min(0.01, 0.4 * c.level) : 0.001;
        const rr = tube ? 0.003 : 0.85 * c.shape.profile.radiusAt(y0);
        const a = 2 * Math.PI * this.rand();
        const r = rr * Math.sqrt(this.rand());
        this.glass[j] = i;
        this.pos[3 * j] = r * Math.cos(a);
        this.pos[3 * j + 1] = y0;
        this.pos[3 * j + 2] = r * Math.sin(a);
        this.rad[j] = R_MIN + (R_MAX - R_MIN) * (0.3 * this.rand() + 0.7 * big * this.rand());
      }
      if (this.owed[i] > 1) this.owed[i] = 1;
    }
    // rise and burst at the surface
    let out = 0;
    for (let j = 0; j < this.n; j++) {
      const c = cs[this.glass[j]];
      const y = this.pos[3 * j + 1] + BUBBLE_RISE_M_S * d * (0.8 + 0.4 * (this.rad[j] / R_MAX));
      if (y >= c.level || !(c.volume > 0)) continue;
      this.glass[out] = this.glass[j];
      this.pos[3 * out] = this.pos[3 * j] + (this.rand() - 0.5) * 0.0004;
      this.pos[3 * out + 1] = y;
      this.pos[3 * out + 2] = this.pos[3 * j + 2] + (this.rand() - 0.5) * 0.0004;
      this.rad[out] = this.rad[j];
      out++;
    }
    this.n = out;
    for (let j = 0; j < this.n; j++) {
      const c = cs[this.glass[j]];
      c.toWorld(this.l.set(this.pos[3 * j], this.pos[3 * j + 1], this.pos[3 * j + 2]), this.w);
      const s = this.rad[j];
      this.m.makeScale(s, s, s).setPosition(this.w.x, this.w.y, this.w.z);
      this.mesh.setMatrixAt(j, this.m);
    }
    this.mesh.count = this.n;
    this.mesh.instanceMatrix.needsUpdate = true;
    // the froth: the surface lifted by the hold-up
    for (let i = 0; i < cs.length; i++) {
      const k = gas.kinetics(i);
      const c = cs[i];
      const f = this.froth[i];
      const lift = k ? k.surfaceLift_m : 0;
      f.visible = lift > 1e-5 && c.volume > 0 && c.up.y > 0.9;
      if (!f.visible) continue;
      const rs = c.shape.profile.radiusAt(c.level);
      const h = Math.max(0.0004, lift);
      c.toWorld(this.l.set(0, c.level + h / 2, 0), this.w);
      f.position.set(this.w.x, this.w.y, this.w.z);
      f.quaternion.set(c.orientation.x, c.orientation.y, c.orientation.z, c.orientation.w);
      f.scale.set(rs * 0.995, h, rs * 0.995);
      (f.material as MeshBasicMaterial).opacity = Math.min(0.6, 0.15 + lift * 400);
    }
    this.syncTubes();
  }

  /** The delivery tubes: a bent glass tube from the mouth of `from` down into `into`'s liquid. */
  private syncTubes(): void {
    for (const from of this.model.world.containers) {
      const into = this.gas.tubeOf(from.id);
      let mesh = this.tubes.get(from.id);
      if (!into) {
        if (mesh) mesh.visible = false;
        continue;
      }
      const b = this.model.world.container(into);
      const top = from.shape.profile.height;
      const p0 = from.toWorld(this.l.set(0, top - 0.01, 0), this.p0);
      const p1 = from.toWorld(this.l.set(0, top + 0.03, 0), this.p1);
      const q1 = b.toWorld(this.l.set(0, b.shape.profile.height + 0.03, 0), this.q1);
      const q0 = b.toWorld(this.l.set(0, Math.min(0.01, b.shape.profile.height * 0.2), 0), this.q0);
      // rebuilt only when either end moved by a millimetre or more
      const key = mesh?.userData.ends as number[] | undefined;
      const ends = [p0.x, p0.y, p0.z, q0.x, q0.y, q0.z];
      if (mesh && key && ends.every((v, i) => Math.abs(v - key[i]) < 0.001)) {
        mesh.visible = true;
        continue;
      }
      const curve = new CatmullRomCurve3([p0, p1, q1, q0].map((v) => new Vector3(v.x, v.y, v.z)), false, 'centripetal');
      const geo = new TubeGeometry(curve, 48, 0.0025, 8, false);
      if (mesh) {
        mesh.geometry.dispose();
        mesh.geometry = geo;
      } else {
        mesh = new Mesh(geo, new MeshPhysicalMaterial({ color: 0xeef6f8, transparent: true, opacity: 0.45, roughness: 0.05, depthWrite: false }));
        mesh.renderOrder = 6;
        this.tubes.set(from.id, mesh);
        this.group.add(mesh);
      }
      mesh.userData.ends = ends;
      mesh.visible = true;
    }
  }

  /** bubbles drawn now (tests) */
  get count(): number {
    return this.n;
  }
}
