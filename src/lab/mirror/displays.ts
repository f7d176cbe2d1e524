// What the view shows of each glass's chemistry and colour cells, as plain numbers: the bulk
// colour and turbidity, the mean displayed colour, the precipitate suspended and settled, the
// bubbles' rate and the delivery tube, and the colour cells (linear RGB, 3 floats per cell) of
// the surface lattice and the interior plane (MODEL.md §3). The model's thread fills them from
// the chemistry and the lattices (fill, ColourPump); the main thread's replica is drawn from
// them, so its own chemistry, which never steps, is never read. The view's interfaces
// (ChemistryView, MixingView, PuddleColours in src/view) are met structurally. Units: mol, mol/s.

import type { LabModel } from '../lab-model';

/** One glass's chemistry as the view draws it. */
export class ContainerDisplay {
  readonly rgb = new Float64Array(3);
  turbidity = 0;
  readonly mean = new Float64Array(3);
  readonly sediment: { readonly suspended_mol: Float64Array; readonly settled_mol: Float64Array };
  /** the gas the liquid releases as bubbles, and the share of it from a delivery tube's outlet, mol/s; the froth's lift, m */
  bubbleRate_mol_s = 0;
  tubeBubbleRate_mol_s = 0;
  surfaceLift_m = 0;
  /** the liquid can release a gas at all */
  gassy = false;
  /** the index of the glass its delivery tube goes into, −1: none */
  tubeInto = -1;
  /** the interior plane's rows holding liquid */
  rows = 1;

  constructor(solids: number) {
    this.sediment = { suspended_mol: new Float64Array(solids), settled_mol: new Float64Array(solids) };
  }

  /** the displayed bulk colour (linear RGB) into out; returns the turbidity 0..1 */
  bulkColour(out: number[] | Float32Array | Float64Array): number {
    out[0] = this.rgb[0];
    out[1] = this.rgb[1];
    out[2] = this.rgb[2];
    return this.turbidity;
  }
}

/** One glass's colour cells as last computed on the model's thread. */
export interface ColourCells {
  /** the glass's index in the world */
  glass: number;
  /** surface cells, 3 floats each; plane cells, 3 floats each (all maxRows rows) */
  surface: Float32Array;
  plane: Float32Array;
}

/** The colour lattices of one glass as the view reads them (MixingView), from the cells last received. */
export class MirroredMixing {
  /** counts the cells received: the view re-reads the glass when it changes */
  revision = 0;
  readonly colourer = null;
  private surfaceRgb: Float32Array | null = null;
  private planeRgb: Float32Array | null = null;
  readonly plane: { readonly columns: number; readonly maxRows: number; readonly rows: number; readonly radius: number; readonly rowHeight: number; columnOffset(c: number): number };

  constructor(
    readonly surface: { readonly nx: number; readonly nz: number; readonly mask: Uint8Array; colourAt(ix: number, iz: number, out: number[], layer?: number): void },
    plane: { readonly columns: number; readonly maxRows: number; readonly radius: number; readonly rowHeight: number; columnOffset(c: number): number },
    private readonly display: ContainerDisplay,
  ) {
    const d = display;
    this.plane = {
      columns: plane.columns,
      maxRows: plane.maxRows,
      get rows() {
        return d.rows;
      },
      radius: plane.radius,
      rowHeight: plane.rowHeight,
      columnOffset: (c) => plane.columnOffset(c),
    };
  }

  receive(cells: ColourCells): void {
    this.surfaceRgb = cells.surface;
    this.planeRgb = cells.plane;
    this.revision++;
  }

  surfaceColours(out: Float32Array, from = 0, to = this.surface.nx * this.surface.nz): void {
    const s = this.surfaceRgb;
    if (s) out.set(s.subarray(3 * from, 3 * to), 3 * from);
  }

  planeColours(out: Float32Array, fromRow = 0, toRow = this.plane.maxRows): void {
    const p = this.planeRgb;
    const row = 3 * this.plane.columns;
    if (p) out.set(p.subarray(fromRow * row, toRow * row), fromRow * row);
  }

  meanDisplayColour(out: number[] | Float32Array | Float64Array): void {
    const m = this.display.mean;
    out[0] = m[0];
    out[1] = m[1];
    out[2] = m[2];
  }
}

/** The puddle's cell colours as the view reads them (PuddleColours), from the last received. */
export class MirroredPuddleColours {
  readonly rgb: Float32Array;
  private fresh = false;
  constructor(cells: number) {
    this.rgb = new Float32Array(3 * cells);
  }
  receive(rgb: Float32Array): void {
    this.rgb.set(rgb.subarray(0, this.rgb.length));
    this.fresh = true;
  }
  /** 1 when new colours arrived since the last call (the view then uploads them), else 0 */
  refresh(): number {
    const f = this.fresh;
    this.fresh = false;
    return f ? 1 : 0;
  }
}

/** Every glass's display, in the world's container order. */
export class LabDisplays {
  readonly containers: ContainerDisplay[];

  private readonly index: ReadonlyMap<string, number>;

  constructor(private readonly model: LabModel) {
    const S = model.chemistry.containers[0]?.sediment.settled_mol.length ?? 0;
    this.containers = model.world.containers.map(() => new ContainerDisplay(S));
    this.index = new Map(model.world.containers.map((c, i) => [c.id, i]));
  }

  /** glass i's bubbles (the view's GasView), null where its liquid releases no gas */
  kinetics(i: number): ContainerDisplay | null {
    const d = this.containers[i];
    return d?.gassy ? d : null;
  }

  /** the glass a delivery tube from glass `from` goes into, or null */
  tubeOf(from: string): string | null {
    const cs = this.model.world.containers;
    const i = cs.findIndex((c) => c.id === from);
    const into = i < 0 ? -1 : this.containers[i].tubeInto;
    return into >= 0 ? cs[into].id : null;
  }

  /** From the model's chemistry and lattices now (the model's thread, before packing a frame). */
  fill(): void {
    const m = this.model;
    const index = this.index;
    m.chemistry.containers.forEach((cc, i) => {
      const d = this.containers[i];
      d.turbidity = cc.bulkColour(d.rgb);
      const c = m.world.containers[i];
      c.mixing.meanDisplayColour(d.mean);
      d.sediment.suspended_mol.set(cc.sediment.suspended_mol);
      d.sediment.settled_mol.set(cc.sediment.settled_mol);
      const k = cc.kinetics;
      d.gassy = k !== null;
      d.bubbleRate_mol_s = k?.bubbleRate_mol_s ?? 0;
      d.tubeBubbleRate_mol_s = k?.tubeBubbleRate_mol_s ?? 0;
      d.surfaceLift_m = k?.surfaceLift_m ?? 0;
      const into = m.chemistry.tubeOf(c.id);
      d.tubeInto = into === null ? -1 : (index.get(into) ?? -1);
      d.rows = c.mixing.plane.rows;
    });
  }
}
