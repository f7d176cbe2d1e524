// One frame of a running lab as its replica on another thread reads it: the world's fields and
// the chemistry's displays packed into one Float64Array (world-fields.ts), the colour cells of
// the glasses whose colours changed (within a budget of cells a frame, each glass at most 15
// times a second), the puddle's colours when they changed, and each kind of apparatus' share of
// the snapshot (a kind restores its own share onto the replica). The model's thread writes it
// (ViewFrameWriter), the main thread applies it to a replica built from the same spec
// (applyViewFrame); its buffers are transferred, not copied. Units: the model's (SI).

import type { KindState, LabModel } from '../lab-model';
import { type ColourCells, LabDisplays, MirroredMixing, MirroredPuddleColours } from './displays';
import { FieldCounter, FieldPacker, FieldUnpacker, visitLab } from './world-fields';

export interface ViewFrame {
  /** the world's fields and the displays, in visitLab's order */
  fields: Float64Array;
  colours: ColourCells[];
  /** the puddle's cell colours, when they changed since the last frame */
  puddle: Float32Array | null;
  /** the kinds' shares of a snapshot (the dispensers' poses, the stopcocks, the instruments, …) and what hands hold; null: as in the last frame that carried them */
  kinds: KindState | null;
}

/** colour cells computed per second of frame time, and the most and fewest in one frame */
const COLOUR_CELLS_PER_S = 36_000;
const COLOUR_CELLS_MIN = 300;
const COLOUR_CELLS_MAX = 4_000;
/** the shortest time between two passes over one glass's colour cells, s */
const COLOUR_REFRESH_S = 0.066;

/** The model's side: packs a frame of `model` (its buffers are the caller's to transfer). */
export class ViewFrameWriter {
  private readonly displays: LabDisplays;
  private readonly seen: { lattice: number; colourer: number; at: number }[];
  private turn = 0;
  private clock = 0;
  private puddleVersion = Number.NaN;
  /** the kinds' state last sent, as JSON */
  private kindsSent = '';
  private readonly counter = new FieldCounter();

  constructor(private readonly model: LabModel) {
    this.displays = new LabDisplays(model);
    this.seen = model.world.containers.map(() => ({ lattice: Number.NaN, colourer: Number.NaN, at: Number.NEGATIVE_INFINITY }));
  }

  /** A frame now; `dt`: the frame's wall time, s (the colour cells' budget). `reuse`: a buffer the replica gave back. */
  write(dt: number, reuse: Float64Array | null = null): ViewFrame {
    const m = this.model;
    this.displays.fill();
    this.counter.n = 0;
    visitLab(m.world, this.displays, this.counter);
    const fields = reuse && reuse.length === this.counter.n ? reuse : new Float64Array(this.counter.n);
    visitLab(m.world, this.displays, new FieldPacker(fields));
    this.clock += dt;
    const puddleColours = m.chemistry.puddle;
    puddleColours.refresh();
    const pd = m.world.wet.puddle;
    const puddle = pd.version !== this.puddleVersion ? puddleColours.rgb.slice() : null;
    this.puddleVersion = pd.version;
    const kinds = m.kindState();
    const json = JSON.stringify(kinds);
    const changed = json !== this.kindsSent;
    this.kindsSent = json;
    return { fields, colours: this.colours(dt), puddle, kinds: changed ? kinds : null };
  }

  /** The glasses' colour cells that changed, round-robin within this frame's budget of cells. */
  private colours(dt: number): ColourCells[] {
    const out: ColourCells[] = [];
    const cs = this.model.world.containers;
    const n = cs.length;
    let budget = Math.min(COLOUR_CELLS_MAX, Math.max(COLOUR_CELLS_MIN, COLOUR_CELLS_PER_S * dt));
    for (let k = 0; k < n && budget > 0; k++) {
      const i = (this.turn + 1 + k) % n;
      const mx = cs[i].mixing;
      const s = this.seen[i];
      const lattice = mx.revision;
      const colourer = mx.colourer?.revision?.() ?? 0;
      if ((lattice === s.lattice && colourer === s.colourer) || this.clock - s.at < COLOUR_REFRESH_S || !(cs[i].volume > 0)) continue;
      const surface = new Float32Array(3 * mx.surface.nx * mx.surface.nz).fill(1);
      const plane = new Float32Array(3 * mx.plane.columns * mx.plane.maxRows).fill(1);
      mx.surfaceColours(surface);
      mx.planeColours(plane);
      out.push({ glass: i, surface, plane });
      s.lattice = lattice;
      s.colourer = colourer;
      s.at = this.clock;
      budget -= surface.length / 3 + plane.length / 3;
      this.turn = i;
    }
    return out;
  }
}

/** The transferable buffers of a frame. */
export function frameBuffers(f: ViewFrame): ArrayBuffer[] {
  const b: ArrayBuffer[] = [f.fields.buffer as ArrayBuffer];
  for (const c of f.colours) b.push(c.surface.buffer as ArrayBuffer, c.plane.buffer as ArrayBuffer);
  if (f.puddle) b.push(f.puddle.buffer as ArrayBuffer);
  return b;
}

/** The replica's side: the displays the view reads in place of the replica's own chemistry and lattices. */
export class ViewFrameReader {
  readonly displays: LabDisplays;
  readonly mixing: MirroredMixing[];
  readonly puddle: MirroredPuddleColours;

  constructor(private readonly replica: LabModel) {
    this.displays = new LabDisplays(replica);
    this.mixing = replica.world.containers.map((c, i) => new MirroredMixing(c.mixing.surface, c.mixing.plane, this.displays.containers[i]));
    const pd = replica.world.wet.puddle;
    this.puddle = new MirroredPuddleColours(pd.nx * pd.nz);
  }

  /** Writes a frame into the replica (throws when it does not fit this bench: a frame of another). */
  apply(f: ViewFrame): void {
    const r = this.replica;
    const u = new FieldUnpacker(f.fields);
    const after = visitLab(r.world, this.displays, u);
    if (u.i !== f.fields.length) throw new Error(`view frame: ${f.fields.length} numbers, this bench reads ${u.i}`);
    after();
    this.cells(f);
    if (f.kinds) r.showKindState(f.kinds);
  }

  /**
   * What must not be lost of a frame that is not shown (a newer one, `next`, came before the view
   * drew): its colour cells and puddle colours, and its kinds' state when `next` carries none.
   */
  skip(f: ViewFrame, next: ViewFrame): void {
    this.cells(f);
    next.kinds ??= f.kinds;
  }

  private cells(f: ViewFrame): void {
    for (const c of f.colours) this.mixing[c.glass]?.receive(c);
    if (f.puddle) this.puddle.receive(f.puddle);
  }
}
