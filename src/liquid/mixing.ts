// Where the colours are inside one container (MODEL.md §3): the surface lattice under the
// free surface and the interior plane through the axis, kept in step with the container's
// liquid. The two lattices share the liquid half and half: weights are in mL, so ΣP over
// both = the volume in mL, and colour masses are optical density·mL (dye.ts). The plane's
// coupling to the surface moves colour between them and conserves the sum. Inflow injects at
// the entry point; outflow extracts where the liquid leaves and reports the colour it
// carried, which is what the container's colour tracers lose — so the container's colour
// amounts equal ΣQ over both lattices (×1e-6 m³/mL) at all times.
// The lattices carry `channels` tracer channels: 0..2 the dye (dye.ts) and, when the world is
// built with more lattice channels, the rest of the container's tracers too (the lab layer uses
// them for mixing fractions of its primary solutions, docs/chemistry-in-the-liquid.md). What a
// cell looks like is up to a CellColourer (default: the dye's transmittance); the world stays
// chemistry-agnostic.

import { InteriorPlane } from './colour/interior-plane';
import { SurfaceLattice, VISUAL_DIFFUSIVITY } from './colour/surface-lattice';
import { dyeToLinear } from './dye';
import type { RadiusProfile } from './geometry/profile';
import type { Heightfield } from './surface/heightfield';

export const COLOUR_CHANNELS = 3;

/** Turns a cell's tracer concentrations (per m³, `channels` of them) into the colour shown. */
export interface CellColourer {
  /** linear RGB (0..1) of liquid with tracer concentrations c, into out[o], out[o+1], out[o+2] */
  cell(c: Float64Array, out: Float32Array | Float64Array, o: number): void;
  /** called once before a pass over the cells (surfaceColours, planeColours) */
  begin?(): void;
  /** a count that changes whenever a cell of the same tracers would look different (absent: never) */
  revision?(): number;
  /** the container's mean displayed colour (linear RGB) into out[0..2] */
  mean(out: Float32Array | Float64Array | number[]): void;
}
/** surface lattice layers (MODEL.md: "a few cells deep") */
export const SURFACE_LAYERS = 3;
/** how fast the interior plane's top row and the surface above it equalise, 1/s */
export const PLANE_COUPLING_RATE = 4;
const ML = 1e6;
/** how often a mixing container checks whether it has become even, steps */
const UNIFORM_CHECK_STEPS = 60;
/** mixedness above which the colour counts as even (the lattices then sleep) */
export const UNIFORM_MIXEDNESS = 0.99995;

export class ContainerMixing {
  readonly surface: SurfaceLattice;
  readonly plane: InteriorPlane;
  /** colour mass that entered or left through inject/extract, for the conservation check (optical density·mL) */
  readonly injected: Float64Array;
  readonly extracted: Float64Array;
  /** tracer channels on the lattices (≥ COLOUR_CHANNELS) */
  readonly channels: number;
  /** what a cell looks like; null: the dye's transmittance (set by the lab layer for chemistry) */
  colourer: CellColourer | null = null;
  injectedP = 0;
  extractedP = 0;
  private readonly grid: Heightfield;
  private readonly half: number;
  private readonly radiusAt: (h: number) => number;
  private readonly tmp: Float64Array;
  private readonly tmp2: Float64Array;
  private readonly cellC: Float64Array;
  private readonly meanC: Float64Array;
  private lastActive = -1;
  private lastRadius = -1;
  private lastLevel = -1;
  /** every cell holds the same mix (then diffusion and the swirl change nothing and are skipped) */
  private uniform = false;
  private readonly uniformC: Float64Array;
  private sinceCheck = 0;
  /** counts the changes to either lattice (see `revision`) */
  private rev = 0;
  /** mixedness() as of revision mixRev (a report reads it for every container, 4 times a second) */
  private mixCache = 1;
  private mixRev = -1;

  constructor(grid: Heightfield, profile: RadiusProfile, volume_m3: number, colour: ArrayLike<number>, level: number, channels = COLOUR_CHANNELS) {
    const K = Math.max(COLOUR_CHANNELS, channels | 0);
    this.channels = K;
    this.injected = new Float64Array(K);
    this.extracted = new Float64Array(K);
    this.tmp = new Float64Array(K);
    this.tmp2 = new Float64Array(K);
    this.cellC = new Float64Array(K);
    this.meanC = new Float64Array(K);
    this.uniformC = new Float64Array(K);
    this.grid = grid;
    this.half = (grid.nx * grid.cell) / 2;
    this.radiusAt = (h: number) => profile.radiusAt(h);
    this.surface = new SurfaceLattice({ nx: grid.nx, nz: grid.nz, cell: grid.cell, layers: SURFACE_LAYERS, channels: K, mask: grid.mask });
    this.plane = new InteriorPlane({
      radius: profile.maxRadius,
      columns: grid.nx,
      rowHeight: Math.max(grid.cell, profile.height / 64),
      maxHeight: profile.height,
      channels: K,
      level,
      radiusAt: this.radiusAt,
    });
    this.sync(level);
    const mL = volume_m3 * ML;
    this.fillUniform(mL, colour);
  }

  /**
   * Sets both lattices to a uniform mix of the given volume (m³) and per-channel colour
   * (restoring a saved lab: the container's totals are kept, its local detail is not).
   */
  reset(volume_m3: number, colour: ArrayLike<number>): void {
    this.fillUniform(volume_m3 * ML, colour);
    this.injected.fill(0);
    this.extracted.fill(0);
    this.injectedP = 0;
    this.extractedP = 0;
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
    this.uniform = true;
    for (let k = 0; k < this.channels; k++) this.uniformC[k] = colour[k] ?? 0;
    this.rev++;
  }

  /**
   * A count that changes whenever either lattice changes (liquid in or out, diffusion, the
   * swirl, a new level or cross-section, a blend): while it stays the same, every cell shows the
   * same colour it did, so a view need not re-read them and mixedness() need not be recomputed.
   */
  get revision(): number {
    return this.rev;
  }

  /** Whether every cell holds the same mix (a container at rest, filled once, sleeps). */
  get isUniform(): boolean {
    return this.uniform;
  }

  /** Follows the container's surface mask and level (remask / resize conserve ΣP and ΣQ). */
  sync(level: number): void {
    const g = this.grid;
    if (g.activeCount !== this.lastActive || g.radius !== this.lastRadius) {
      this.surface.remask(g.mask);
      this.lastActive = g.activeCount;
      this.lastRadius = g.radius;
      this.rev++;
    }
    if (Math.abs(level - this.lastLevel) > this.plane.rowHeight * 0.25) {
      this.plane.resize(level, this.radiusAt);
      this.lastLevel = level;
      this.rev++;
    }
  }

  private cellOf(x: number, z: number): [number, number] {
    const d = this.grid.cell;
    _ij[0] = Math.floor((x + this.half) / d);
    _ij[1] = Math.floor((z + this.half) / d);
    return _ij;
  }

  /** Liquid of tracer concentrations c (per m³: dye optical densities first, `channels` of them) and volume (m³) arriving at local (x, z) at the surface. */
  inject(x: number, z: number, level: number, volume_m3: number, c: ArrayLike<number>): void {
    const mL = (volume_m3 * ML) / 2;
    if (!(mL > 0)) return;
    if (this.uniform) {
      for (let k = 0; k < this.channels; k++) {
        const v = c[k] ?? 0;
        if (Math.abs(v - this.uniformC[k]) > 1e-12 * (1 + Math.abs(v))) {
          this.uniform = false;
          break;
        }
      }
    }
    this.rev++;
    const [ix, iz] = this.cellOf(x, z);
    const a = this.surface.inject(ix, iz, 0, mL, c);
    const b = this.plane.inject(x, Math.max(0, level - this.plane.rowHeight * 0.5), mL, c);
    this.injectedP += a + b;
    for (let k = 0; k < this.channels; k++) this.injected[k] += (a + b) * (c[k] ?? 0);
  }

  /**
   * Liquid leaving at local (x, z) (the lip): removes it from both lattices and writes the
   * tracer amounts it carried (concentration·m³, over both lattices, `channels` of them) into outAmount.
   */
  extract(x: number, z: number, level: number, volume_m3: number, outAmount: Float64Array): void {
    outAmount.fill(0);
    const mL = (volume_m3 * ML) / 2;
    if (!(mL > 0)) return;
    this.rev++;
    const [ix, iz] = this.cellOf(x, z);
    const a = this.surface.extract(ix, iz, mL, this.tmp);
    const b = this.plane.extract(x, level, mL, this.tmp2);
    this.extractedP += a + b;
    for (let k = 0; k < this.channels; k++) {
      const q = a * this.tmp[k] + b * this.tmp2[k];
      this.extracted[k] += q;
      outAmount[k] = q / ML;
    }
  }

  /** Diffusion (faster while stirring), surface–plane coupling. */
  step(dt: number, boost: number): void {
    if (this.uniform) return;
    // the swirl advected the surface lattice just before this (the world passes it only while not
    // uniform), and diffusion changes it below: count the change before the check reads mixedness
    this.rev++;
    // Now and then, see whether the mix has become even; if so, sleep until something arrives.
    if (++this.sinceCheck >= UNIFORM_CHECK_STEPS) {
      this.sinceCheck = 0;
      if (this.mixedness() >= UNIFORM_MIXEDNESS) {
        const p = this.totalP();
        for (let k = 0; k < this.channels; k++) this.uniformC[k] = p > 0 ? this.totalQ(k) / p : 0;
        this.uniform = true;
        return;
      }
    }
    const D = VISUAL_DIFFUSIVITY * boost;
    this.surface.step(dt, D);
    this.plane.step(dt, D);
    this.plane.couple(this.surface, this.half, this.half, PLANE_COUPLING_RATE * boost, dt);
  }

  /**
   * One inversion of a stoppered glass: every cell of both lattices moves a fraction
   * f of the way to the mix of the whole (ΣQ/ΣP over both), which keeps ΣQ over both; f = 1
   * leaves it uniform. Allocates nothing.
   */
  blend(f: number): void {
    const p = this.totalP();
    if (!(p > 0) || !(f > 0)) return;
    const m = this.tmp;
    for (let k = 0; k < this.channels; k++) m[k] = this.totalQ(k) / p;
    const ff = Math.min(1, f);
    this.rev++;
    this.surface.relaxToward(m, ff);
    this.plane.lattice.relaxToward(m, ff);
    if (ff === 1) {
      this.uniform = true;
      for (let k = 0; k < this.channels; k++) this.uniformC[k] = m[k];
    }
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
    if (this.mixRev !== this.rev) {
      this.mixCache = Math.min(this.surface.mixedness(), this.plane.mixedness());
      this.mixRev = this.rev;
    }
    return this.mixCache;
  }

  /**
   * The colour shown by the surface lattice's top layer, linear RGB, 3 floats per cell
   * (out[3·i + k], i = ix + nx·iz, length ≥ 3·nx·nz): the colourer's colour of each active cell
   * i in [from, to) (all of them by default; a view may read a pass in parts over several
   * frames); inactive cells are left as they are. Allocates nothing.
   */
  surfaceColours(out: Float32Array, from = 0, to = this.surface.nx * this.surface.nz): void {
    const s = this.surface;
    const c = this.cellC;
    const mean = this.meanC;
    const nx = s.nx;
    this.colourer?.begin?.();
    s.meanColour(mean); // what a cell without weight shows, worked out once for the call
    for (let i = Math.max(0, from), e = Math.min(to, nx * s.nz); i < e; i++) {
      if (!s.mask[i]) continue;
      s.colourAt(i % nx, (i / nx) | 0, c, 0, mean);
      this.colourOf(c, out, 3 * i);
    }
  }

  /**
   * The colour shown by the interior plane, linear RGB, 3 floats per cell (out[3·(col + columns·row) + k],
   * length ≥ 3·columns·maxRows), for rows in [from, to) (all by default; a view may read a pass
   * in parts, in order); rows above the liquid repeat the top row, cells outside the glass show
   * their nearest open cell. Allocates nothing.
   */
  planeColours(out: Float32Array, from = 0, to = this.plane.maxRows): void {
    const pl = this.plane;
    const c = this.cellC;
    const rows = Math.max(1, Math.min(pl.rows, pl.maxRows));
    const mean = this.meanC;
    const end = Math.min(to, pl.maxRows);
    this.colourer?.begin?.();
    pl.meanColour(mean); // what a cell without weight shows, worked out once for the call
    for (let r = Math.max(0, from); r < Math.min(rows, end); r++) {
      const h = (r + 0.5) * pl.rowHeight;
      for (let col = 0; col < pl.columns; col++) {
        pl.colourAt(pl.columnOffset(col), h, c, mean);
        this.colourOf(c, out, 3 * (col + pl.columns * r));
      }
    }
    // the rows above the liquid repeat the top row
    const row = 3 * pl.columns;
    for (let r = Math.max(rows, from); r < end; r++) out.copyWithin(r * row, (rows - 1) * row, rows * row);
  }

  /** The container's mean displayed colour (linear RGB) into out[0..2]. */
  meanDisplayColour(out: Float32Array | Float64Array | number[]): void {
    if (this.colourer) {
      this.colourer.mean(out);
      return;
    }
    this.meanColour(this.cellC);
    for (let k = 0; k < COLOUR_CHANNELS; k++) out[k] = dyeToLinear(this.cellC[k]);
  }

  private colourOf(c: Float64Array, out: Float32Array, o: number): void {
    if (this.colourer) this.colourer.cell(c, out, o);
    else for (let k = 0; k < COLOUR_CHANNELS; k++) out[o + k] = dyeToLinear(c[k]);
  }
}

const _ij: [number, number] = [0, 0];
