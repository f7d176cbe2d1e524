/**
 * Heat and temperature of the tableau (docs/chemistry.md §6): the enthalpy of every tableau
 * reaction from the ΔH°f table (data/enthalpy.ts), the equilibrium constants at a temperature
 * by van 't Hoff with those enthalpies, and the chemical enthalpy of a speciation — the heat
 * its species and solids took up when they formed from the free components (and water).
 *
 *   ln K(T) = ln K(25 °C) − (ΔH_r / R)(1/T − 1/T₀)      (ΔH_r constant: ΔC_p = 0)
 *   H_chem  = Σ_i n_i ΔH_r,i + Σ_s n_s ΔH_f,s            (J; components and water: 0)
 *
 * A liquid's conserved heat tracer is H = H_chem + C (T − T₀) (src/lab/heat.ts); adiabatic
 * mixing conserves it, so a neutralisation's heat appears as its sensible part. Units: J/mol,
 * J, K; temperatures in °C at the API.
 */
import { AQUEOUS_ENTHALPY, type EnthalpyData, GAS_ENTHALPY, SOLID_ENTHALPY, WATER_DHF_KJ } from './data/enthalpy';
import { SYSTEM } from './database';
import type { Speciation } from './speciation';
import type { OutsideTerm } from './kinetics/rate-process';

/** the gas constant, J mol⁻¹ K⁻¹ (CODATA 2018) */
export const GAS_CONSTANT = 8.314462618;
/** the reference temperature of the log K data, K */
export const T0_K = 298.15;
export const ZERO_C_K = 273.15;

const NC = SYSTEM.nComp;
const NS = SYSTEM.nSpecies;
const NP = SYSTEM.nSolids;

export interface ThermoTable {
  /** ΔH_r of each species' formation from the components (and water), J/mol; 0 for the components (length NC + NS) */
  readonly speciesDH: Float64Array;
  /** ΔH of forming each solid from the components (and water), J/mol (= −its dissolution enthalpy) */
  readonly solidDH: Float64Array;
  /** ΔH°f of each component, J/mol (NaN where the table has none) */
  readonly componentDHf: Float64Array;
  /** species and solids with no heat of reaction (no ΔH°f for them or one of their components) */
  readonly missing: readonly string[];
}

function byId(rows: readonly EnthalpyData[]): Map<string, EnthalpyData> {
  const m = new Map<string, EnthalpyData>();
  for (const r of rows) {
    if (!Number.isFinite(r.dHf_kJ)) throw new Error(`enthalpy table: ${r.id} has no finite ΔHf`);
    if (m.has(r.id)) throw new Error(`enthalpy table: duplicate ${r.id}`);
    m.set(r.id, r);
  }
  return m;
}

/** ΔH of a tableau row (formation of `self` from Σ ν_j component_j and the water), J/mol; NaN where a value is missing. */
function rowEnthalpy(self: EnthalpyData | undefined, start: Int32Array, comp: Int32Array, coef: Float64Array, i: number, compDHf: Float64Array): number {
  if (!self) return Number.NaN;
  let dh = self.dHf_kJ;
  let nuH = 0;
  for (let k = start[i]; k < start[i + 1]; k++) {
    const j = comp[k];
    dh -= coef[k] * compDHf[j];
    if (j === SYSTEM.hIndex) nuH = coef[k];
  }
  const water = self.water ?? (nuH < 0 ? -nuH : 0);
  dh -= water * WATER_DHF_KJ;
  return dh * 1e3;
}

export function compileThermo(): ThermoTable {
  const aq = byId(AQUEOUS_ENTHALPY);
  const so = byId(SOLID_ENTHALPY);
  const compDHf = new Float64Array(NC);
  for (let j = 0; j < NC; j++) compDHf[j] = aq.get(SYSTEM.componentIds[j])?.dHf_kJ ?? Number.NaN;
  const speciesDH = new Float64Array(NC + NS);
  const solidDH = new Float64Array(NP);
  const missing: string[] = [];
  const { start, comp, coef } = SYSTEM.speciesRows;
  for (let i = 0; i < NS; i++) {
    const id = SYSTEM.speciesIds[NC + i];
    const dh = rowEnthalpy(aq.get(id), start, comp, coef, i, compDHf);
    if (Number.isFinite(dh)) speciesDH[NC + i] = dh;
    else missing.push(id);
  }
  const sr = SYSTEM.solidRows;
  for (let s = 0; s < NP; s++) {
    const id = SYSTEM.solidIds[s];
    const dh = rowEnthalpy(so.get(id), sr.start, sr.comp, sr.coef, s, compDHf);
    if (Number.isFinite(dh)) solidDH[s] = dh;
    else missing.push(`${id}(s)`);
  }
  const cj = new Float64Array(NC);
  for (let j = 0; j < NC; j++) cj[j] = compDHf[j] * 1e3;
  return { speciesDH, solidDH, componentDHf: cj, missing };
}

/** The one table everything uses. */
export const THERMO: ThermoTable = compileThermo();

/** (1/T − 1/T₀)/R for a temperature in °C: multiply by −ΔH to get the ln K shift. */
export function vantHoffFactor(temperature_C: number): number {
  return (1 / (temperature_C + ZERO_C_K) - 1 / T0_K) / GAS_CONSTANT;
}

/** ln K of every complex and ln Ksp of every solid at `temperature_C` into the two arrays (van 't Hoff). Exactly the 25 °C data at 25 °C. */
export function lnKAt(temperature_C: number, lnK: Float64Array, lnKsp: Float64Array): void {
  const g = vantHoffFactor(temperature_C);
  const dh = THERMO.speciesDH;
  for (let i = 0; i < NS; i++) lnK[i] = SYSTEM.speciesLnK[i] - dh[NC + i] * g;
  // Ksp is the dissolution constant: its ΔH is −(the solid's formation enthalpy)
  for (let s = 0; s < NP; s++) lnKsp[s] = SYSTEM.solidLnKsp[s] + THERMO.solidDH[s] * g;
}

/** The chemical enthalpy of a speciation, J (species and solids relative to the free components and water). */
export function chemicalEnthalpy(spec: Speciation): number {
  const V = spec.volume_L;
  if (!(V > 0)) return 0;
  const dh = THERMO.speciesDH;
  let h = 0;
  const c = spec.species_M;
  for (let i = NC; i < NC + NS; i++) if (c[i] > 0) h += c[i] * dh[i];
  h *= V;
  for (let s = 0; s < NP; s++) if (spec.solids_mol[s] > 0) h += spec.solids_mol[s] * THERMO.solidDH[s];
  return h;
}

function gasData(gas: string) {
  const g = GAS_ENTHALPY.find((r) => r.id === gas);
  if (!g) throw new Error(`no ΔHf for gas "${gas}" (known: ${GAS_ENTHALPY.map((r) => r.id).join(', ')})`);
  return g;
}

const O_INDEX = SYSTEM.elements.indexOf('O');

/**
 * What one mol of a slow process's extent does to a liquid's heat tracer, J/mol: the process
 * changes the components by ν (`stoich`, tableau ids → mol, negative: consumed), makes the water
 * the oxygen balance needs (n_w = −Σ ν_j O_j − O(gas); components count elements relative to
 * water) and, when it releases `gas`, that gas takes its ΔH°f out of the liquid. The tracer is
 * counted relative to the components and water, so it changes by
 *   q = −(Σ ν_j ΔH°f,j + n_w ΔH°f(H₂O) + ΔH°f(gas)).
 * CO₂ leaving ({CO3-2: −1, H+: −2}, 'CO2') is +2.2 kJ/mol; with the dissolved CO₂'s −22.5 kJ/mol
 * of chemical enthalpy gone, the liquid cools by CO₂'s 20.3 kJ/mol heat of solution. A gas made
 * `gasPerExtent` times per mol counts that many times; `outside` adds the other phases the process
 * makes or takes (a dissolving solid: ν −1, so its ΔH°f enters the liquid). NaN where a component
 * has no ΔH°f.
 */
export function extentHeat(stoich: Readonly<Record<string, number>>, gas: string | null = null, gasPerExtent = 1, outside: readonly OutsideTerm[] = []): number {
  const g = gas === null ? null : gasData(gas);
  let sum = g ? gasPerExtent * g.dHf_kJ : 0;
  let oxygen = g ? -gasPerExtent * g.oxygen : 0;
  for (const o of outside) {
    sum += o.nu * o.dHf_kJ;
    oxygen -= o.nu * o.oxygen;
  }
  const nE = SYSTEM.elements.length;
  for (const [id, nu] of Object.entries(stoich)) {
    const j = SYSTEM.componentIndex.get(id);
    if (j === undefined) throw new Error(`extentHeat: unknown component "${id}"`);
    sum += nu * THERMO.componentDHf[j] * 1e-3;
    if (O_INDEX >= 0) oxygen -= nu * SYSTEM.componentElements[j * nE + O_INDEX];
  }
  sum += oxygen * WATER_DHF_KJ;
  return -sum * 1e3;
}
