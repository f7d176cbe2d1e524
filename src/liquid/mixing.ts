// Where the colours are inside one container (MODEL.md §3): the surface lattice under the
// free surface and the interior plane through the axis, kept in step with the container's
// liquid. The two lattices share the liquid half and half: weights are in mL, so ΣP over
// both = the volume in mL, and colour masses are optical density·mL (dye.ts). The plane's
// coupling to the surface moves colour between them and conserves the sum. Inflow injects at
// the entry point; outflow extracts where the liquid leaves and reports the colour it
// carried, which is what the container's colour tracers lose — so the container's colour
// amounts equal ΣQ over both lattices (×1e-6 m³/mL) at all times.

import { InteriorPlane } from './colour/interior-plane';
import { SurfaceLattice, VISUAL_DIFFUSIVITY } from './colour/surface-lattice';
import type { RadiusProfile } from './geometry/profile';
import type { Heightfield } from './surface/heightfield';

export const COLOUR_CHANNELS = 3;
/** surface lattice layers (MODEL.md: "a few cells deep") */
export const SURFACE_LAYERS = 3;
/** how fast the interior plane's top row and the surface above it equalise, 1/s */
export const PLANE_COUPLING_RATE = 4;
const ML = 1e6;

export class ContainerMixing {
  readonly surface: SurfaceLattice;
  readonly plane: InteriorPlane;
  /** colour mass that entered or left through inject/extract, for the conservation check (optical density·mL) */
  readonly injected = new Float64Array(COLOUR_CHANNELS);
  readonly extracted = new Float64Array(COLOUR_CHANNELS);
  injectedP = 0;
  extractedP = 0;
  private readonly grid: Heightfield;
  private readonly profile: RadiusProfile;
  private readonly half: number;
  private readonly radiusAt: (h: number) => number;
  private readonly tmp = new Float64Array(COLOUR_CHANNELS);
  private lastActive = -1;
  private lastRadius = -1;
  private lastLevel = -1;

  constructor(grid: Heightfield, profile: RadiusProfile, volume_m3: number, colour: ArrayLike<number>, level: number) {
    this.grid = grid;
    this.profile = profile;
    this.half = (grid.nx * grid.cell) / 2;
    this.radiusAt = (h: number) => profile.radiusAt(h);
    this.surface = new SurfaceLattice({ nx: grid.nx, nz: grid.nz, cell: grid.cell, layers: SURFACE_LAYERS, channels: COLOUR_CHANNELS, mask: grid.mask });
    this.plane = new InteriorPlane({
      radius: profile.maxRadius,
      columns: grid.nx,
      rowHeight: Math.max(grid.cell, profile.height / 64),
      maxHeight: profile.height,
      channels: COLOUR_CHANNELS,
      level,
      radiusAt: this.radiusAt,
    });
    this.sync(level);
    const mL = volume_m3 * ML;
    this.fillUniform(mL, colour);
  }

  private fillUniform(total_mL: number, colour: ArrayLike<number>): void {
    const mL = total_mL / 2;
    const s = this.surface;
    s.fill(s.activeCount > 0 ? mL / (s.activeCount * s.layers) : 0, colour);
    if (s.activeCount === 0 && mL > 0) s.scaleTo(mL);
    const pl = this.plane.lattice;
    pl.fill(pl.activeCount > 0 ? mL / pl.activeCount : 0, colour);
    if (mL > 0) this.plane.scaleTo(mL);
    if (mL > 0) this.surface.scaleTo(mL);
  }

  /** Follows the container's surface mask and level (remask / resize conserve ΣP and ΣQ). */
  sync(level: number): void {
    const g = this.grid;
    if (g.activeCount !== this.lastActive || g.radius !== this.lastRadius) {
      this.surface.remask(g.mask);
      this.lastActive = g.activeCount;
      this.lastRadius = g.radius;
    }
    if (Math.abs(level - this.lastLevel) > this.plane.rowHeight * 0.25) {
      this.plane.resize(level, this.radiusAt);
      this.lastLevel = level;
    }
  }

  private cellOf(x: number, z: number): [number, number] {
    const d = this.grid.cell;
    _ij[0] = Math.floor((x + this.half) / d);
    _ij[1] = Math.floor((z + this.half) / d);
    return _ij;
  }

  /** Liquid of colour c (dye optical densities) and volume (m³) arriving at local (x, z) at the surface. */
  inject(x: number, z: number, level: number, volume_m3: number, c: ArrayLike<number>): void {
    const mL = (volume_m3 * ML) / 2;
    if (!(mL > 0)) return;
    const [ix, iz] = this.cellOf(x, z);
    const a = this.surface.inject(ix, iz, 0, mL, c);
    const b = this.plane.inject(x, Math.max(0, level - this.plane.rowHeight * 0.5), mL, c);
    this.injectedP += a + b;
    for (let k = 0; k < COLOUR_CHANNELS; k++) this.injected[k] += (a + b) * c[k];
  }

  /**
   * Liquid leaving at local (x, z) (the lip): removes it from both lattices and writes the
   * colour mass it carried (optical density·m³, over both lattices) into outAmount.
   */
  extract(x: number, z: number, level: number, volume_m3: number, outAmount: Float64Array): void {
    outAmount.fill(0);
    const mL = (volume_m3 * ML) / 2;
    if (!(mL > 0)) return;
    const [ix, iz] = this.cellOf(x, z);
    const a = this.surface.extract(ix, iz, mL, this.tmp);
    const b = this.plane.extract(x, level, mL, _scratch);
    this.extractedP += a + b;
    for (let k = 0; k < COLOUR_CHANNELS; k++) {
      const q = a * this.tmp[k] + b * _scratch[k];
      this.extracted[k] += q;
      outAmount[k] = q / ML;
    }
  }

  /** Diffusion (faster while stirring), surface–plane coupling. */
  step(dt: number, boost: number): void {
    const D = VISUAL_DIFFUSIVITY * boost;
    this.surface.step(dt, D);
    this.plane.step(dt, D);
    this.plane.couple(this.surface, this.half, this.half, PLANE_COUPLING_RATE * boost, dt);
  }

  /** ΣP over both lattices, mL (= the volume) */
  totalP(): number {
    return this.surface.totalP() + this.plane.totalP();
  }

  /** ΣQ_k over both lattices, optical density·mL */
  totalQ(k: number): number {
    return this.surface.totalQ(k) + this.plane.totalQ(k);
  }

  /** Mean colour of the liquid (optical densities) over both lattices. */
  meanColour(out: Float64Array | number[]): void {
    const p = this.totalP();
    for (let k = 0; k < COLOUR_CHANNELS; k++) out[k] = p > 0 ? this.totalQ(k) / p : 0;
  }

  /** 0..1: how evenly mixed the colour is, over the surface lattice and the interior plane. */
  mixedness(): number {
    return Math.min(this.surface.mixedness(), this.plane.mixedness());
  }

  get profileHeight(): number {
    return this.profile.height;
  }
}

const _ij: [number, number] = [0, 0];
const _scratch = new Float64Array(COLOUR_CHANNELS);
