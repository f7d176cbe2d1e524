// Stirring one container (MODEL.md §4): the rod's submerged length and its displaced volume,
// the stir detector (direction and ω from the rod's motion about the axis), the Rankine dip
// and the spiral waves added onto the surface, the rod's wake, and the swirl of colour on the
// surface lattice by the Rankine flow. Units: m, s, 1/s (ω is vorticity, Ω = ω/2).

import * as pm from './math/portable';
import type { RadiusProfile } from './geometry/profile';
import { Vec3 } from './math/vec3';
import type { Rod } from './rod';
import type { Heightfield } from './surface/heightfield';
import { diffusionBoost } from './vortex/diffusion-boost';
import { fillDipField, fillRankineFaceVelocity, maxOmegaForDepth } from './vortex/rankine';
import { applyRodWake, rodSubmergedVolume } from './vortex/rod-wake';
import { SpiralWaves } from './vortex/spiral-waves';
import { StirDetector } from './vortex/stir-detector';
import type { SurfaceLattice } from './colour/surface-lattice';

/** the dip may reach at most this fraction of the liquid depth */
export const DIP_DEPTH_FRACTION = 0.7;
/** spiral-wave seed per step while stirring, m per (1/s of ω) */
const SPIRAL_EXCITE = 2e-6;

const _tip = new Vec3();
const _axis = new Vec3();
const _w = new Vec3();

export interface RodInContainer {
  /** submerged length, m */
  submerged: number;
  /** where the rod crosses the free surface, local x and z, m */
  x: number;
  z: number;
  /** the rod's radius, m */
  radius: number;
}

export class ContainerStirring {
  readonly detector: StirDetector;
  readonly spiral: SpiralWaves;
  private readonly dip: Float64Array;
  private readonly spiralField: Float64Array;
  private readonly uFace: Float64Array;
  private readonly wFace: Float64Array;
  private readonly half: number;
  /** last dip: height at the wall minus at the centre, m */
  dipDepth = 0;
  private prevX = Number.NaN;
  private prevZ = Number.NaN;
  private active = false;
  private fieldA = Number.NaN;
  private fieldCells = -1;
  private fieldRadius = -1;
  /** a stir bar's drive this step (solids/): target ω (1/s) and core radius a (m); 0 none */
  private barOmega = 0;
  private barA = 0;

  constructor(private readonly grid: Heightfield) {
    const R = Math.max(grid.radius, 1e-3);
    this.detector = new StirDetector({ radius: R });
    this.spiral = new SpiralWaves({ radius: R });
    const n = grid.nx * grid.nz;
    this.dip = new Float64Array(n);
    this.spiralField = new Float64Array(n);
    this.uFace = new Float64Array(n);
    this.wFace = new Float64Array(n);
    this.half = (grid.nx * grid.cell) / 2;
  }

  /** The rod against this container's cavity (local frame given by the two converters). */
  static measure(rod: Rod, toLocal: (w: Readonly<Vec3>, out: Vec3) => Vec3, toLocalDir: (w: Readonly<Vec3>, out: Vec3) => Vec3, up: Readonly<Vec3>, planeOffset: number, profile: RadiusProfile, out: RodInContainer): RodInContainer {
    out.submerged = 0;
    out.radius = rod.radius;
    toLocal(rod.kin.position, _tip);
    _w.set(0, 1, 0);
    rod.kin.orientation.rotate(_w, _axis);
    toLocalDir(_axis, _w);
    const ax = _w;
    const rho = pm.hypot(_tip.x, _tip.z);
    if (!(_tip.y >= -0.002 && _tip.y < profile.height && rho < profile.radiusAt(Math.max(0, _tip.y)))) return out;
    const depthTip = planeOffset - (up.x * _tip.x + up.y * _tip.y + up.z * _tip.z);
    if (!(depthTip > 0)) return out;
    const along = up.x * ax.x + up.y * ax.y + up.z * ax.z;
    const t = along > 1e-6 ? Math.min(rod.length, depthTip / along) : rod.length;
    out.submerged = t;
    out.x = _tip.x + ax.x * t;
    out.z = _tip.z + ax.z * t;
    return out;
  }

  /** A magnetic stir bar drives the vortex this step toward ω (1/s, signed) with core radius a (m); ω = 0: none. */
  setBar(omega: number, a: number): void {
    this.barOmega = Number.isFinite(omega) ? omega : 0;
    this.barA = Number.isFinite(a) ? a : 0;
  }

  /** No vortex, no spiral waves, no rod and no bar: a step would change nothing here (sleep.ts). */
  get still(): boolean {
    return !this.active && this.detector.omega === 0 && this.barOmega === 0 && Number.isNaN(this.prevX);
  }

  /** The volume the rods displace, m³. */
  static displaced(radius: number, submerged: number): number {
    return rodSubmergedVolume(radius, submerged);
  }

  /**
   * One step: detector, dip and spiral waves into grid.extra, the rod's wake, and the colour
   * swirl. `rod` is null when no rod is in the liquid. Returns the diffusion boost factor.
   */
  step(dt: number, level: number, rod: RodInContainer | null, lattice: SurfaceLattice | null): number {
    const g = this.grid;
    const R = Math.max(g.radius, 1e-3);
    const det = this.detector;
    det.setRadius(R);
    const inLiquid = rod !== null && rod.submerged > 0;
    if (!inLiquid && this.barOmega !== 0) det.drive(dt, this.barOmega, this.barA);
    else det.update(dt, inLiquid ? rod.x : 0, inLiquid ? rod.z : 0, inLiquid);
    det.setOmegaCap(maxOmegaForDepth(det.a, R, DIP_DEPTH_FRACTION * Math.max(level, 0)));
    if (inLiquid) {
      if (Number.isFinite(this.prevX)) {
        const vx = (rod.x - this.prevX) / dt;
        const vz = (rod.z - this.prevZ) / dt;
        applyRodWake(g.w, g.mask, g.nx, g.nz, g.cell, rod.x + this.half, rod.z + this.half, vx, vz, rod.radius, dt);
        g.wake();
      }
      this.prevX = rod.x;
      this.prevZ = rod.z;
    } else {
      this.prevX = Number.NaN;
      this.prevZ = Number.NaN;
    }
    const omega = det.omega;
    const a = det.a;
    const spinning = Math.abs(omega) > 1e-3;
    if (!spinning && !this.active) return 1;
    this.spiral.setRadius(R);
    this.spiral.step(dt, omega, a);
    if (inLiquid && det.stirring) this.spiral.excite(rod.x, rod.z, SPIRAL_EXCITE * Math.abs(omega), 2 * rod.radius + g.cell);
    this.dipDepth = fillDipField(g.mask, g.nx, g.nz, g.cell, this.half, this.half, omega, a, R, this.dip);
    this.spiralField.fill(0);
    this.spiral.resampleOnto(g.mask, g.nx, g.nz, g.cell, this.half, this.half, this.spiralField);
    const extra = g.extra;
    for (let i = 0; i < extra.length; i++) extra[i] = this.dip[i] + this.spiralField[i];
    if (lattice) {
      // The face field is linear in Ω: build it for Ω = 1 when a or the mask changes, then scale.
      if (a !== this.fieldA || g.activeCount !== this.fieldCells || g.radius !== this.fieldRadius) {
        fillRankineFaceVelocity(g.mask, g.nx, g.nz, g.cell, this.half, this.half, 1, a, this.uFace, this.wFace);
        this.fieldA = a;
        this.fieldCells = g.activeCount;
        this.fieldRadius = g.radius;
      }
      lattice.advectFaces(this.uFace, this.wFace, dt, 0.5 * omega);
    }
    g.wake();
    this.active = spinning;
    if (!spinning) {
      extra.fill(0);
      this.dipDepth = 0;
    }
    return diffusionBoost(omega);
  }

  /** The report's vortex object, in mm. */
  report(): { direction: 'cw' | 'ccw' | null; omega: number; a_mm: number; dip_mm: number } {
    const d = this.detector;
    return { direction: d.direction, omega: Math.abs(d.omega), a_mm: d.a * 1e3, dip_mm: this.dipDepth * 1e3 };
  }
}
