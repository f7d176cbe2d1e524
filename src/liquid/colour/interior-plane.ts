// The interior colour plane, MODEL.md §3 "Interior": one vertical lattice plane through the
// container's axis, columns across the diameter (offset −R..R from the axis, cell width 2R/n),
// rows of height dy from the bottom up to the liquid level. It carries the same conservative
// P/Q diffusion as the surface lattice, in 2-D (2·(λx + λy) ≤ 0.8, i.e. λ ≤ 0.2 for square
// cells), with mirrored walls; cells outside the glass (|offset| > r(h)) are walls. Its colour,
// mapped by height and horizontal offset, is what every side face shows.
// A level change adds or removes rows conservatively (a new cell shares with the nearest old
// one; a closing cell hands its P, Q to the nearest open one). couple() exchanges equal weights
// of liquid between the plane's top row and the surface lattice's deepest layer along the line
// above it, so the two agree where they meet; it conserves ΣQ over both together.
// Storage: a one-layer SurfaceLattice with ix = column, iz = row. Units: m, s, m²/s, 1/s.

import * as pm from '../math/portable';
import { SurfaceLattice } from './surface-lattice';

export interface InteriorPlaneOptions {
  /** the largest inner radius, m: the plane spans −R..R */
  radius: number;
  /** columns across the diameter */
  columns: number;
  /** row height, m */
  rowHeight: number;
  /** the container's inner height, m (sets the most rows) */
  maxHeight: number;
  channels: number;
  /** initial liquid level, m */
  level: number;
  /** the inner radius at height h (m); a cylinder of radius R if omitted */
  radiusAt?: (h: number) => number;
}

export class InteriorPlane {
  readonly lattice: SurfaceLattice;
  readonly columns: number;
  readonly maxRows: number;
  readonly radius: number;
  readonly rowHeight: number;
  readonly cellWidth: number;
  readonly channels: number;
  /** rows currently holding liquid */
  rows = 0;
  private readonly nextMask: Uint8Array;
  private readonly scratch: Float64Array;

  constructor(o: InteriorPlaneOptions) {
    if (!(o.radius > 0) || !(o.rowHeight > 0) || !(o.maxHeight > 0) || !(o.columns >= 1)) throw new Error('interior plane needs radius, rowHeight, maxHeight > 0 and columns ≥ 1');
    this.radius = o.radius;
    this.columns = o.columns | 0;
    this.rowHeight = o.rowHeight;
    this.cellWidth = (2 * o.radius) / this.columns;
    this.channels = o.channels | 0;
    this.maxRows = Math.max(1, Math.ceil(o.maxHeight / o.rowHeight - 1e-9));
    this.nextMask = new Uint8Array(this.columns * this.maxRows);
    this.scratch = new Float64Array(this.channels);
    this.buildMask(o.level, o.radiusAt);
    this.lattice = new SurfaceLattice({
      nx: this.columns,
      nz: this.maxRows,
      cell: this.cellWidth,
      cellZ: this.rowHeight,
      layers: 1,
      channels: this.channels,
      mask: this.nextMask,
    });
  }

  /** the horizontal offset of column c's centre from the axis, m */
  columnOffset(c: number): number {
    return -this.radius + (c + 0.5) * this.cellWidth;
  }

  /** the liquid level changed to level_m (and the glass may flare: radiusAt) */
  resize(level_m: number, radiusAt?: (h: number) => number): void {
    this.buildMask(level_m, radiusAt);
    this.lattice.remask(this.nextMask);
  }

  private buildMask(level: number, radiusAt?: (h: number) => number): void {
    const lv = Number.isFinite(level) && level > 0 ? level : 0;
    this.rows = Math.min(this.maxRows, Math.max(1, Math.ceil(lv / this.rowHeight - 1e-9)));
    const m = this.nextMask;
    m.fill(0);
    const mid = (this.columns - 1) / 2;
    for (let r = 0; r < this.rows; r++) {
      const rr = radiusAt ? radiusAt((r + 0.5) * this.rowHeight) : this.radius;
      const half = Number.isFinite(rr) && rr > 0 ? rr : 0;
      for (let c = 0; c < this.columns; c++) {
        // a column is open if its centre lies inside the glass; the middle one(s) always are
        const inside = Math.abs(this.columnOffset(c)) <= half || Math.abs(c - mid) < 1;
        m[c + this.columns * r] = inside ? 1 : 0;
      }
    }
  }

  /** the column under a horizontal offset from the axis (m), clamped */
  columnAt(offset_m: number): number {
    const c = Math.floor((finite0(offset_m) + this.radius) / this.cellWidth);
    return Math.min(this.columns - 1, Math.max(0, c));
  }

  /** the row under a height above the bottom (m), clamped to the liquid */
  rowAt(height_m: number): number {
    const r = Math.floor(finite0(height_m) / this.rowHeight);
    return Math.min(this.rows - 1, Math.max(0, r));
  }

  step(dt: number, D: number): void {
    this.lattice.step(dt, D);
  }

  fill(pPerCell: number, c: ArrayLike<number>): void {
    this.lattice.fill(pPerCell, c);
  }

  /** weight dP of colour c enters at (offset from the axis, height above the bottom), m */
  inject(offset_m: number, height_m: number, dP: number, c: ArrayLike<number>): number {
    return this.lattice.inject(this.columnAt(offset_m), this.rowAt(height_m), 0, dP, c);
  }

  /** weight dP leaves at (offset, height); its colour goes to out. Returns the weight removed. */
  extract(offset_m: number, height_m: number, dP: number, out: Float64Array | number[]): number {
    return this.lattice.extract(this.columnAt(offset_m), this.rowAt(height_m), dP, out);
  }

  /** What the side face shows at horizontal offset offset_m from the axis and height height_m:
   * the colour bilinear between cell centres, over open cells only. */
  colourAt(offset_m: number, height_m: number, out: Float64Array | number[], mean: ArrayLike<number> | null = null): void {
    const K = this.channels;
    const fx = Math.min(this.columns - 1, Math.max(0, (finite0(offset_m) + this.radius) / this.cellWidth - 0.5));
    const fy = Math.min(this.rows - 1, Math.max(0, finite0(height_m) / this.rowHeight - 0.5));
    const x0 = Math.floor(fx);
    const y0 = Math.floor(fy);
    const x1 = Math.min(this.columns - 1, x0 + 1);
    const y1 = Math.min(this.rows - 1, y0 + 1);
    const tx = fx - x0;
    const ty = fy - y0;
    for (let k = 0; k < K; k++) out[k] = 0;
    const wsum =
      this.addCell(x0, y0, (1 - tx) * (1 - ty), out, mean) +
      this.addCell(x1, y0, tx * (1 - ty), out, mean) +
      this.addCell(x0, y1, (1 - tx) * ty, out, mean) +
      this.addCell(x1, y1, tx * ty, out, mean);
    if (wsum > 0) {
      for (let k = 0; k < K; k++) out[k] /= wsum;
      return;
    }
    // off the glass: the nearest open cell
    this.lattice.colourAt(Math.round(fx), Math.round(fy), out, 0, mean);
  }

  /** adds w·(colour of open cell (ix, iy)) to out; returns the weight used */
  private addCell(ix: number, iy: number, w: number, out: Float64Array | number[], mean: ArrayLike<number> | null): number {
    if (!(w > 0) || !this.lattice.mask[ix + this.columns * iy]) return 0;
    const tmp = this.scratch;
    this.lattice.colourAt(ix, iy, tmp, 0, mean);
    for (let k = 0; k < this.channels; k++) out[k] += w * tmp[k];
    return w;
  }

  /** Makes the plane's top row and the surface lattice's line above it agree: each open top
   * cell swaps an equal weight ΔP = κ·P_s·P_p/(P_s + P_p) of liquid with the surface cell over
   * it (deepest layer), κ = 1 − exp(−rate·dt) ∈ [0, 1), so colour differences shrink by (1 − κ)
   * without overshoot. Neither ΣP changes; ΣQ of plane + surface is conserved. (cx, cz) is the
   * axis in the surface grid's frame (cell centres at ((ix + ½)d, (iz + ½)d)); the plane lies
   * along the surface grid's x axis through it. rate in 1/s. */
  couple(surface: SurfaceLattice, cx: number, cz: number, rate: number, dt: number): void {
    if (!(rate > 0) || !(dt > 0) || !Number.isFinite(cx) || !Number.isFinite(cz)) return;
    const kappa = Number.isFinite(rate * dt) ? 1 - pm.exp(-rate * dt) : 1;
    const K = this.channels;
    const Ks = Math.min(K, surface.channels);
    const d = surface.cell;
    const iz = Math.floor(cz / d);
    if (iz < 0 || iz >= surface.nz) return;
    this.lattice.sharePaletteWith(surface);
    const row = this.rows - 1;
    const pp = this.lattice.weights;
    const qp = this.lattice.masses;
    const ps = surface.weights;
    const qs = surface.masses;
    const np = this.lattice.n3;
    const ns = surface.n3;
    const layer = surface.layers - 1;
    for (let c = 0; c < this.columns; c++) {
      const jp = c + this.columns * row;
      if (!this.lattice.mask[jp]) continue;
      const ix = Math.floor((cx + this.columnOffset(c)) / d);
      if (ix < 0 || ix >= surface.nx || !surface.mask[ix + surface.nx * iz]) continue;
      const js = surface.index(ix, iz, layer);
      const a = pp[jp];
      const b = ps[js];
      if (!(a > 0) || !(b > 0)) continue;
      const dP = (kappa * a * b) / (a + b);
      for (let k = 0; k < Ks; k++) {
        const dq = dP * (qs[k * ns + js] / b - qp[k * np + jp] / a);
        qs[k * ns + js] -= dq;
        qp[k * np + jp] += dq;
      }
    }
  }

  totalP(): number {
    return this.lattice.totalP();
  }

  totalQ(k: number): number {
    return this.lattice.totalQ(k);
  }

  meanColour(out: Float64Array | number[]): void {
    this.lattice.meanColour(out);
  }

  mixedness(): number {
    return this.lattice.mixedness();
  }

  scaleTo(totalP: number): boolean {
    return this.lattice.scaleTo(totalP);
  }

  /** the colour of the plane's top row at column c, into out (for tests and the view) */
  topColour(c: number, out: Float64Array | number[]): void {
    this.lattice.colourAt(c, this.rows - 1, out);
  }
}

function finite0(v: number): number {
  return Number.isFinite(v) ? v : 0;
}
