// The colour lattices (MODEL.md §3) as textures: the surface lattice's top layer (one texel
// per surface cell, fetched per vertex) and the interior plane (columns × rows, sampled by
// the liquid body's fragment shader at each side-face point's height and horizontal offset).
// The model carries dye optical densities; texels hold their transmittance (linear RGB, 8 bit).
// Colours change slowly: a glass is read only when its lattices or colourer changed since its
// last read, and a read may be spread over frames (read(budget)), its textures uploaded whole.

import { DataTexture, LinearFilter, NearestFilter, RGBAFormat, UnsignedByteType } from 'three';
import { dyeToLinear } from '../liquid/dye';

export interface SurfaceLatticeView {
  readonly nx: number;
  readonly nz: number;
  readonly mask: Uint8Array;
  colourAt(ix: number, iz: number, out: number[], layer?: number): void;
}

export interface InteriorPlaneView {
  readonly columns: number;
  readonly maxRows: number;
  readonly rows: number;
  readonly radius: number;
  readonly rowHeight: number;
  columnOffset(c: number): number;
  colourAt(offset_m: number, height_m: number, out: number[]): void;
}

export interface MixingView {
  readonly surface: SurfaceLatticeView;
  readonly plane: InteriorPlaneView;
  /** displayed linear RGB per surface cell / plane cell, 3 floats each (the model's colourer: dye or chemistry) */
  surfaceColours?(out: Float32Array, from?: number, to?: number): void;
  planeColours?(out: Float32Array, fromRow?: number, toRow?: number): void;
  meanDisplayColour?(out: number[]): void;
  /** changes whenever a lattice changes (absent: re-read every time) */
  readonly revision?: number;
  readonly colourer?: { revision?(): number } | null;
}

const _c = [0, 0, 0, 0, 0, 0, 0, 0];
const byte = (a: number) => Math.round(dyeToLinear(a) * 255);

function toBytes(rgb: Float32Array, rgba: Uint8Array): void {
  const n = rgb.length / 3;
  for (let i = 0; i < n; i++) {
    rgba[4 * i] = Math.round(Math.min(1, Math.max(0, rgb[3 * i])) * 255);
    rgba[4 * i + 1] = Math.round(Math.min(1, Math.max(0, rgb[3 * i + 1])) * 255);
    rgba[4 * i + 2] = Math.round(Math.min(1, Math.max(0, rgb[3 * i + 2])) * 255);
  }
}

export class LiquidColours {
  readonly surfaceTex: DataTexture;
  readonly planeTex: DataTexture;
  private readonly s: Uint8Array;
  private readonly p: Uint8Array;
  private readonly sf: Float32Array;
  private readonly pf: Float32Array;
  /** the lattices' and the colourer's revisions when the textures were last filled */
  private seenLattice = Number.NaN;
  private seenColourer = Number.NaN;
  /** where the pass under way has got to: surface cells, then plane cells row by row; −1: none */
  private cursor = -1;

  constructor(readonly mixing: MixingView) {
    const { nx, nz } = mixing.surface;
    this.s = new Uint8Array(nx * nz * 4).fill(255);
    this.surfaceTex = new DataTexture(this.s, nx, nz, RGBAFormat, UnsignedByteType);
    this.surfaceTex.minFilter = this.surfaceTex.magFilter = NearestFilter;
    const { columns, maxRows } = mixing.plane;
    this.p = new Uint8Array(columns * maxRows * 4).fill(255);
    this.planeTex = new DataTexture(this.p, columns, maxRows, RGBAFormat, UnsignedByteType);
    this.planeTex.minFilter = this.planeTex.magFilter = LinearFilter;
    this.sf = new Float32Array(nx * nz * 3).fill(1);
    this.pf = new Float32Array(columns * maxRows * 3).fill(1);
    this.update();
  }

  /** Re-reads every cell into the textures (finishing a pass under way); false (and nothing
   * done) when neither the lattices nor the colourer changed since the last read. */
  update(): boolean {
    return this.read(Number.POSITIVE_INFINITY) > 0;
  }

  /** Whether a pass begun by read() is still under way. */
  get reading(): boolean {
    return this.cursor >= 0;
  }

  /**
   * Reads up to `budget` cells (at least one plane row) into the textures: goes on with the pass
   * under way, or begins one when the lattices or the colourer changed since the last. A pass's
   * textures are uploaded when it completes, so a glass never shows half an old colour. Returns
   * the cells read (0: nothing to do, a still, even glass costs nothing).
   */
  read(budget: number): number {
    const m = this.mixing;
    if (this.cursor < 0) {
      const lattice = m.revision ?? Number.NaN;
      const colourer = m.colourer?.revision?.() ?? 0;
      if (lattice === this.seenLattice && colourer === this.seenColourer) return 0;
      this.seenLattice = lattice;
      this.seenColourer = colourer;
      this.cursor = 0;
    }
    if (!(m.surfaceColours && m.planeColours)) {
      this.cursor = -1;
      return this.readAll();
    }
    // the model's own display colours (its colourer: the dye, or chemistry when present)
    const nS = m.surface.nx * m.surface.nz;
    const { columns, maxRows } = m.plane;
    let done = 0;
    if (this.cursor < nS) {
      const to = Math.min(nS, this.cursor + budget);
      m.surfaceColours(this.sf, this.cursor, to);
      done += to - this.cursor;
      this.cursor = to;
    }
    if (this.cursor >= nS && done < budget) {
      const row = (this.cursor - nS) / columns;
      const to = Math.min(maxRows, row + Math.max(1, Math.ceil((budget - done) / columns)));
      m.planeColours(this.pf, row, to);
      done += (to - row) * columns;
      this.cursor = nS + to * columns;
    }
    if (this.cursor >= nS + maxRows * columns) {
      this.cursor = -1;
      toBytes(this.sf, this.s);
      toBytes(this.pf, this.p);
      this.surfaceTex.needsUpdate = true;
      this.planeTex.needsUpdate = true;
    }
    return Math.max(1, done);
  }

  /** A lattice view without the model's display passes: the dye's colours, all at once. */
  private readAll(): number {
    const sl = this.mixing.surface;
    const s = this.s;
    for (let iz = 0; iz < sl.nz; iz++) {
      for (let ix = 0; ix < sl.nx; ix++) {
        const i = ix + sl.nx * iz;
        if (!sl.mask[i]) continue; // keep the last colour: the shader only reads active cells' neighbours
        sl.colourAt(ix, iz, _c, 0);
        s[4 * i] = byte(_c[0]);
        s[4 * i + 1] = byte(_c[1]);
        s[4 * i + 2] = byte(_c[2]);
      }
    }
    this.surfaceTex.needsUpdate = true;
    const pl = this.mixing.plane;
    const p = this.p;
    const rows = Math.max(1, pl.rows);
    for (let r = 0; r < pl.maxRows; r++) {
      const h = (Math.min(r, rows - 1) + 0.5) * pl.rowHeight;
      for (let c = 0; c < pl.columns; c++) {
        pl.colourAt(pl.columnOffset(c), h, _c);
        const o = 4 * (c + pl.columns * r);
        p[o] = byte(_c[0]);
        p[o + 1] = byte(_c[1]);
        p[o + 2] = byte(_c[2]);
      }
    }
    this.planeTex.needsUpdate = true;
    return sl.nx * sl.nz + pl.columns * pl.maxRows;
  }

  dispose(): void {
    this.surfaceTex.dispose();
    this.planeTex.dispose();
  }
}
