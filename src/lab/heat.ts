// Heat and temperature of the liquid (docs/chemistry-in-the-liquid.md "Heat"). The
// liquid carries one more conserved tracer, its enthalpy H (J) counted relative to pure water
// and the free components at 25 °C:
//
//   H = H_chem + C·(T − 25 °C),   C = ρc_p·V,   H_chem = Σ n_i ΔH_r,i (src/chem/thermo.ts)
//
// Particles, pours and the lattices' withdrawals move it like any well-mixed channel, so mixing
// two liquids adds their H exactly; a neutralisation's heat appears when the new speciation's
// H_chem is smaller. The temperature is the fixed point T = 25 + (H_eff − H_chem(T))/C, where
// H_chem(T) is the speciation solved at T (van 't Hoff): ContainerHeat.solve iterates it.
// A slow process's extent ξ_r (kinetics' channels) counts as ξ_r·q_r more heat (q_r: what one
// mol of it does to H, thermo.extentHeat), so a gas leaving takes its enthalpy with it without
// the kinetics writing this channel (ice's melt water: the water primary at 0 °C less the latent
// heat, set by LabModel). Exchange with the outside — Newton cooling to the room
// from the wetted glass and the free surface, a hot plate under the glass — is added to the
// channel and counted as sourced (world.sourcedTracer), so the world's tracer drift stays 0.
// Units: J, K, °C, W, m², s.

import { Speciation, Speciator, SYSTEM } from '../chem/index';
import { extentHeat } from '../chem/thermo';
import type { RateProcess } from '../chem/kinetics/index';
import type { Container } from '../liquid/container';
import { EMPTY_GLASS_M3 } from '../liquid/thresholds';
import type { PrimaryTable } from './primaries';

/** the room's temperature, °C (the lab is kept at the data's 25 °C) */
export const ROOM_TEMPERATURE_C = 25;
/**
 * volumetric heat capacity of every liquid, J m⁻³ K⁻¹: water's 4.18 J g⁻¹ K⁻¹ at 1.00 g/mL, the
 * value school calorimetry uses for dilute solutions (1 M NaCl is 3.9 J g⁻¹ K⁻¹ at 1.04 g/mL: 3 % less)
 */
export const RHO_CP = 4.18e6;
/**
 * heat-transfer coefficient from the liquid through the glass to the room, W m⁻² K⁻¹: natural
 * convection of air at a small beaker, h ≈ 1.42 (ΔT/L)^¼ ≈ 5 W m⁻² K⁻¹ at ΔT 10 K, L 5 cm
 * (Incropera & DeWitt, laminar vertical surface), plus radiation 4εσT³ ≈ 5.4 (ε 0.9, 298 K):
 * about 10. 50 mL in a 100 mL beaker (≈ 80 cm² wetted and open) then cools with
 * τ = ρc_p V/(h A) ≈ 40 min, a 250 mL beaker's 200 mL with τ ≈ 60 min — the tens of minutes a
 * warm beaker takes on a bench. The glass's own heat capacity is left out (a coffee-cup
 * calorimeter's assumption; a 100 mL borosilicate beaker's ≈ 45 J/K would take 1/6 of the heat).
 */
export const ROOM_H_W_M2K = 10;
/** contact conductance from a hot plate's top through a glass bottom into the liquid, W m⁻² K⁻¹ (2 mm borosilicate, k 1.1 W m⁻¹ K⁻¹, in imperfect contact: ≈ 300) */
export const PLATE_H_W_M2K = 300;
/** the liquid does not heat past this, °C (it boils: the plate's heat goes into steam, the water lost is not modelled) */
export const BOILING_C = 100;
/** re-solve the equilibrium when the temperature moved this far since the last solve, K */
export const RESOLVE_DT_K = 0.1;
/** the grid the equilibrium is solved on, K: the fixed point is done when an iteration stays in its cell */
const SOLVE_GRID_K = 0.01;

/** The temperature an equilibrium is solved at for a liquid at t °C: t on the SOLVE_GRID_K grid. */
export function solveTemperature(t: number): number {
  return Math.round(t / SOLVE_GRID_K) / Math.round(1 / SOLVE_GRID_K);
}
/** the name of the heat channel on the PrimaryTable */
export const HEAT_CHANNEL = 'heat';

/**
 * The heat channel of a run: its tracer index, each primary's enthalpy per m³ (solved at its
 * temperature), and q_r of every extent channel. Register it on the table after the primaries
 * and the kinetics' channels (lab-builder.ts).
 */
export class HeatChannel {
  readonly index: number;
  /** H of each primary, J/m³ (at 25 °C unless given) */
  readonly perPrimary: Float64Array;
  /** extent channels and their heat per mol of extent, J/mol */
  readonly extentIndex: Int32Array;
  readonly extentQ: Float64Array;

  constructor(
    readonly table: PrimaryTable,
    /** each primary's temperature, °C (default the room's) */
    temperatureOf: (j: number) => number = () => ROOM_TEMPERATURE_C,
    /** the slow process writing each named channel, if any: the gas it releases and the phases outside the liquid it makes or takes */
    processOf: (channelName: string) => Pick<RateProcess, 'gas' | 'gasPerExtent' | 'outside'> | null = () => null,
  ) {
    this.index = table.addChannel(HEAT_CHANNEL);
    const P = table.size;
    this.perPrimary = new Float64Array(P);
    const sp = new Speciation();
    const solver = new Speciator();
    for (let j = 0; j < P; j++) {
      const t = temperatureOf(j);
      solver.solve(table.list[j].perLitre, sp, { temperature_C: t });
      this.perPrimary[j] = (sp.enthalpy_J + RHO_CP * 1e-3 * (t - ROOM_TEMPERATURE_C)) * 1e3;
    }
    const idx: number[] = [];
    const q: number[] = [];
    for (const ch of table.channels) {
      if (!ch.nu) continue;
      const stoich: Record<string, number> = {};
      ch.nu.forEach((v, i) => {
        if (v !== 0) stoich[SYSTEM.componentIds[i]] = v;
      });
      const p = processOf(ch.name);
      const h = extentHeat(stoich, p?.gas ?? null, p?.gasPerExtent ?? 1, p?.outside ?? []);
      idx.push(ch.index);
      q.push(Number.isFinite(h) ? h : 0);
    }
    this.extentIndex = Int32Array.from(idx);
    this.extentQ = Float64Array.from(q);
  }

  /** Writes primary j's enthalpy per m³ into a tracer-concentration vector (table.tracerConc's). */
  fill(conc: Float64Array, j: number): Float64Array {
    conc[this.index] = j >= 0 ? this.perPrimary[j] : 0;
    return conc;
  }

  /** H_eff of tracer amounts t: the heat channel plus the extents' heat, J. */
  effective(t: ArrayLike<number>): number {
    let h = t[this.index];
    for (let r = 0; r < this.extentIndex.length; r++) h += t[this.extentIndex[r]] * this.extentQ[r];
    return h;
  }
}

/** The wetted glass plus the open surface of an upright liquid `level` m deep in `c`, m², and its bottom's area. */
export function heatAreas(c: Container, level: number): { total: number; bottom: number } {
  const prof = c.shape.profile;
  const r0 = prof.radiusAt(0);
  const bottom = Math.PI * r0 * r0;
  const n = 12;
  let side = 0;
  let rPrev = r0;
  for (let i = 1; i <= n; i++) {
    const y = (level * i) / n;
    const r = prof.radiusAt(y);
    const dy = level / n;
    side += Math.PI * (r + rPrev) * Math.sqrt(dy * dy + (r - rPrev) * (r - rPrev));
    rPrev = r;
  }
  return { total: bottom + side + Math.PI * rPrev * rPrev, bottom };
}

/**
 * One container's temperature: solved with its equilibrium (ContainerChemistry calls
 * `solve`), stepped between solves by the heat exchanged (`step`). Allocation-free per step.
 */
export class ContainerHeat {
  /** the liquid's temperature now, °C */
  temperature_C = ROOM_TEMPERATURE_C;
  /** the temperature of the last equilibrium solve, °C */
  solvedAt_C = ROOM_TEMPERATURE_C;
  /** heat exchanged with the room (negative: lost) and taken from hot plates since the start, J */
  roomExchange_J = 0;
  plateExchange_J = 0;
  /** the hot plate's top temperature under this glass, °C, or null (set by the lab before each step) */
  plate_C: number | null = null;
  private areaLevel = Number.NaN;
  private area = 0;
  private bottom = 0;

  constructor(
    readonly container: Container,
    readonly channel: HeatChannel,
    /** the world's sourced tracer accounts: exchange with the outside is counted there */
    private readonly sourced: Float64Array,
  ) {}

  /** C of the liquid now, J/K */
  get capacity(): number {
    return RHO_CP * this.container.volume;
  }

  /** the temperature of liquid whose equilibrium holds `chem_J` of chemical enthalpy, °C */
  temperatureFor(chem_J: number): number {
    const C = this.capacity;
    if (!(this.container.volume > EMPTY_GLASS_M3) || !(C > 0)) return this.temperature_C;
    const t = ROOM_TEMPERATURE_C + (this.channel.effective(this.container.tracer) - chem_J) / C;
    return Number.isFinite(t) ? Math.max(-30, Math.min(150, t)) : ROOM_TEMPERATURE_C;
  }

  /**
   * The temperature fixed point with the equilibrium: `solveAt(T)` solves the speciation at T and
   * returns its chemical enthalpy; iterated (at most 4 solves, nearly always 1) until T stays on
   * the same 0.01 K grid point. Returns the solves made.
   */
  solve(solveAt: (t_C: number) => number): number {
    let t = this.temperature_C;
    let n = 0;
    for (; n < 4; ) {
      // solved on a 0.01 K grid: the same tracers give the same solve whatever the guess was (a
      // restored lab re-solves to the bits it was saved with)
      const at = solveTemperature(t);
      const h = solveAt(at);
      n++;
      this.solvedAt_C = at;
      t = this.temperatureFor(h);
      if (solveTemperature(t) === at) break;
    }
    this.temperature_C = t;
    return n;
  }

  /**
   * After a restore, before its solve: the wetted area is worked out afresh (its cache was of the
   * level before the restore), and the temperature's fixed point starts from the room's, so the
   * restored temperature depends on the restored tracers alone and not on the run before.
   */
  restart(): void {
    this.areaLevel = Number.NaN;
    this.temperature_C = ROOM_TEMPERATURE_C;
    this.solvedAt_C = ROOM_TEMPERATURE_C;
  }

  /** Adds `q` J of heat to the liquid from outside (counted as sourced); its temperature follows at once. */
  addHeat(q: number): void {
    if (!Number.isFinite(q) || q === 0) return;
    const k = this.channel.index;
    this.container.tracer[k] += q;
    this.sourced[k] += q;
    const C = this.capacity;
    if (C > 0 && this.container.volume > EMPTY_GLASS_M3) this.temperature_C += q / C;
  }

  /**
   * One step of dt s of exchange: Newton cooling to the room, heating from a plate under the
   * glass (implicit in T, so any dt is stable: the liquid never overshoots the plate or the room).
   * Returns true when the temperature moved more than RESOLVE_DT_K since the last solve.
   */
  step(dt: number): boolean {
    const c = this.container;
    if (!(c.volume > EMPTY_GLASS_M3) || !(dt > 0)) return false;
    if (!(Math.abs(c.level - this.areaLevel) < 5e-4)) {
      const a = heatAreas(c, c.level);
      this.area = a.total;
      this.bottom = a.bottom;
      this.areaLevel = c.level;
    }
    const C = this.capacity;
    const T = this.temperature_C;
    const gRoom = ROOM_H_W_M2K * this.area;
    const plate = this.plate_C;
    const gPlate = plate === null ? 0 : PLATE_H_W_M2K * this.bottom;
    // backward Euler on C dT/dt = gRoom (Troom − T) + gPlate (Tplate − T)
    const target = gRoom * ROOM_TEMPERATURE_C + (plate === null ? 0 : gPlate * plate);
    let next = (C * T + dt * target) / (C + dt * (gRoom + gPlate));
    if (next > BOILING_C && next > T) next = Math.max(T, BOILING_C);
    const q = C * (next - T);
    if (q !== 0 && Number.isFinite(q)) {
      const qRoom = dt * gRoom * (ROOM_TEMPERATURE_C - next);
      this.roomExchange_J += qRoom;
      this.plateExchange_J += q - qRoom;
      this.addHeat(q);
    }
    return Math.abs(this.temperature_C - this.solvedAt_C) > RESOLVE_DT_K;
  }
}
