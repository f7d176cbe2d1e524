// The film a falling liquid leaves on a glass's inner wall (docs/model.md, "The inner film"):
// the inner wall above the liquid after a pour or a slosh, draining back. A WallFilm on
// the inner profile (wall-film.ts, side 'inner'), stepped with the liquid's free-surface plane:
// - a cell the surface uncovers keeps a film of the Landau–Levich–Derjaguin thickness
//     h₀ = 0.94 ℓ_c Ca^(2/3),   Ca = μ U / σ,
//   U the speed at which the surface fell past it (a wall withdrawn from a bath at U coats it
//   with h₀; Landau & Levich 1942, Derjaguin 1943), capped at H0_MAX: that volume and its tracers
//   leave the liquid;
// - it drains down the wall as a Nusselt film (the same scheme as the outer wall's), and what
//   reaches a cell under the surface, the inside bottom, or an overhang's drip returns to the
//   liquid; what runs over the rim of a glass tipped past it falls as a drop;
// - a film thinner than H_PIN stays: a wet glass (a real one holds a few µm until it evaporates).
// Only plain glass has one: volumetric glassware (a printed scale or mark) is calibrated to
// deliver, its drainage included, so its reading stays the volume it delivered. Cavity-local
// coordinates; SI units (m, m³, s). Allocation-free per step.

import type { Container } from '../container';
import type { Vec3 } from '../math/vec3';
import * as pm from '../math/portable';
import { CAPILLARY_LENGTH, MU, SIGMA } from './constants';
import { isFunnel } from '../volumetric/funnel';
import { type FilmOutlet, WallFilm } from './wall-film';

/** the thickest film the receding surface leaves, m (thicker runs as a rivulet at once) */
export const H0_MAX = 1e-4;
/** a cell counts as uncovered once the surface is this far below its centre, m (a hysteresis: the contact line does not flicker) */
export const UNCOVER = 5e-4;

/** h₀ = 0.94 ℓ_c (μU/σ)^(2/3) for a wall leaving the liquid at U (m/s), m. */
export function lldThickness(U: number): number {
  if (!(U > 0)) return 0;
  return Math.min(H0_MAX, 0.94 * CAPILLARY_LENGTH * pm.pow((MU * U) / SIGMA, 2 / 3));
}

/** Whether a glass carries an inner film: plain glass, not volumetric glassware. */
export function hasInnerFilm(c: Container): boolean {
  return !c.shape.scale && !isFunnel(c.shape);
}

export class InnerFilm {
  readonly film: WallFilm;
  /** 1 where the cell's centre was under the liquid's surface at the last step */
  private readonly under: Uint8Array;
  /** per row, how many of its cells are marked under */
  private readonly rowUnder: Uint16Array;
  private readonly scratch: Float64Array;
  private lastUx = Number.NaN;
  private lastUy = Number.NaN;
  private lastUz = Number.NaN;
  private lastPlane = Number.NaN;
  private lastVolume = Number.NaN;
  /** volume the surface left on the wall in all, m³ (tests, the report) */
  deposited = 0;

  constructor(
    private readonly c: Container,
    tracers: number,
  ) {
    this.film = new WallFilm(c.shape, tracers, 'inner');
    const n = this.film.vol.length;
    this.under = new Uint8Array(n);
    this.rowUnder = new Uint16Array(this.film.ns);
    this.scratch = new Float64Array(tracers);
  }

  /** One step of dt: what the surface covered goes back, what it uncovered is coated, the film drains. */
  step(dt: number, g: number, outlet: FilmOutlet): void {
    const c = this.c;
    const up = c.up;
    const moved = up.x !== this.lastUx || up.y !== this.lastUy || up.z !== this.lastUz || c.planeOffset !== this.lastPlane || c.volume !== this.lastVolume;
    if (moved) this.track(up, dt);
    this.film.step(dt, up, g, outlet);
  }

  private track(up: Readonly<Vec3>, dt: number): void {
    const c = this.c;
    const f = this.film;
    const { na, ns } = f;
    const K = f.tracers;
    const s = this.scratch;
    const first = Number.isNaN(this.lastPlane);
    const empty = !(c.volume > 0);
    const plane = c.planeOffset;
    const tilt = Math.sqrt(up.x * up.x + up.z * up.z);
    let changed = false;
    for (let j = 0; j < ns; j++) {
      const r = f.rowR[j];
      const y = f.rowY[j];
      // the row's height over the surface is up.y·y − plane ± r·|up_xz| around the glass: a row wholly
      // above it with no cell marked under has nothing to do (most of a glass's rows, most steps)
      const mid = up.y * y - plane;
      if (empty || mid - r * tilt > UNCOVER) {
        if (this.rowUnder[j] === 0) continue;
      }
      let under = 0;
      for (let i = 0; i < na; i++) {
        const k = j * na + i;
        const x = r * f.cos[i];
        const z = r * f.sin[i];
        const d = empty ? Number.POSITIVE_INFINITY : up.x * x + up.z * z + mid;
        if (d < 0) {
          // under the surface: the film is liquid again
          if (f.vol[k] > 0 || this.hasTracer(k)) {
            c.absorb(f.vol[k], f.tracer, k * K, x, z, 0);
            f.vol[k] = 0;
            f.tracer.fill(0, k * K, k * K + K);
            changed = true;
          }
          this.under[k] = 1;
        } else if (this.under[k] === 1 && d > UNCOVER) {
          this.under[k] = 0;
          if (!first && dt > 0) {
            // the surface fell past this cell at U (its height over the surface now and a step ago): it leaves h₀(U) behind
            const before = this.lastUx * x + this.lastUy * y + this.lastUz * z - this.lastPlane;
            const U = Math.max(0, d - before) / dt;
            const want = lldThickness(U) * f.area[k];
            if (want > 0 && c.volume > want) {
              s.fill(0);
              const took = c.withdraw(want, s, x, z);
              if (took > 0) {
                f.add(j, i, took, s);
                this.deposited += took;
                changed = true;
              }
            }
          }
        }
        under += this.under[k];
      }
      this.rowUnder[j] = under;
    }
    if (changed) c.updatePlane();
    this.lastUx = up.x;
    this.lastUy = up.y;
    this.lastUz = up.z;
    this.lastPlane = c.planeOffset;
    this.lastVolume = c.volume;
  }

  private hasTracer(k: number): boolean {
    const K = this.film.tracers;
    for (let q = 0; q < K; q++) if (this.film.tracer[k * K + q] !== 0) return true;
    return false;
  }

  /** Forget the surface (after a restore or a reset): the next step takes it as it is, coating nothing. */
  forget(): void {
    this.lastPlane = Number.NaN;
    this.lastVolume = Number.NaN;
    this.under.fill(0);
    this.rowUnder.fill(0);
  }
}
