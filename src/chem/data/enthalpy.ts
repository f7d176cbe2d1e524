/**
 * Standard enthalpies of formation ΔH°f (kJ/mol, 25 °C, 1 bar; aqueous species in the
 * hypothetical 1 molal ideal standard state) of the species, solids and gases the tableau
 * knows, and of liquid water. thermo.ts turns them into the enthalpy of each tableau
 * reaction (heats of neutralisation, dissolving and precipitation; van 't Hoff for the log K
 * values): docs/chemistry.md §6 "Heat and temperature".
 *
 *   ΔH_r(species) = ΔH°f(species) − Σ_j ν_j ΔH°f(component j) − n_w ΔH°f(H₂O, l)
 *
 * with n_w the water a row takes (the tableau leaves water out): by default −ν(H+) for a row
 * with a negative proton coefficient (a hydroxo complex or hydroxide: Cu²⁺ + 2H₂O − 2H⁺ =
 * Cu(OH)₂), else 0; `water` overrides it (redox rows such as MnO₄⁻ + 8H⁺ + 5e⁻ = Mn²⁺ + 4H₂O).
 *
 * Sources, quoted per value:
 *   NBS82 = Wagman et al., "The NBS tables of chemical thermodynamic properties",
 *           J. Phys. Chem. Ref. Data 11, Suppl. 2 (1982), as quoted in the CRC Handbook of
 *           Chemistry and Physics ("Standard thermodynamic properties of chemical substances").
 *   CODATA = Cox, Wagman & Medvedev, CODATA Key Values for Thermodynamics (1989).
 * A species, solid or component without an entry has no heat of reaction and its log K does
 * not move with temperature (listed by `npx vitest run tests/chem/thermo.test.ts`). Entries for
 * ids the tableau does not have yet (the stockroom's coming ions) are kept for when they arrive.
 */
export interface EnthalpyData {
  readonly id: string;
  /** kJ/mol */
  readonly dHf_kJ: number;
  readonly source: string;
  /** the water the species' or solid's tableau row takes (overrides the −ν(H+) rule) */
  readonly water?: number;
}

const f = (id: string, dHf_kJ: number, source: string, water?: number): EnthalpyData => (water === undefined ? { id, dHf_kJ, source } : { id, dHf_kJ, source, water });

/** liquid water, kJ/mol (CODATA −285.830) */
export const WATER_DHF_KJ = -285.83;

/** Aqueous species and components, by tableau id. */
export const AQUEOUS_ENTHALPY: readonly EnthalpyData[] = [
  // components
  f('H+', 0, 'convention'),
  f('Na+', -240.12, 'NBS82; CODATA -240.34'),
  f('K+', -252.38, 'NBS82; CODATA -252.14'),
  f('Ag+', 105.579, 'NBS82; CODATA 105.79'),
  f('Pb+2', -1.7, 'NBS82; CODATA 0.92'),
  f('Cu+2', 64.77, 'NBS82; CODATA 64.9'),
  f('Fe+3', -48.5, 'NBS82'),
  f('Ba+2', -537.64, 'NBS82; CODATA -532.5'),
  f('Cl-', -167.159, 'NBS82; CODATA -167.08'),
  f('I-', -55.19, 'NBS82; CODATA -56.78'),
  f('NO3-', -205.0, 'NBS82; CODATA -206.85'),
  f('SO4-2', -909.27, 'NBS82; CODATA -909.34'),
  f('CO3-2', -677.14, 'NBS82; CODATA -675.23'),
  f('SCN-', 76.44, 'NBS82'),
  f('Ac-', -486.01, 'NBS82 (CH3COO-)'),
  f('NH3', -80.29, 'NBS82 (NH3, aq)'),
  f('MnO4-', -541.4, 'NBS82'),
  f('I2', 22.6, 'NBS82 (I2, aq)'),
  f('PO4-3', -1277.4, 'NBS82'),
  // water, acids and bases
  f('OH-', -229.994, 'NBS82; CODATA -230.015'),
  f('HSO4-', -887.34, 'NBS82; CODATA -886.9'),
  f('HCO3-', -691.99, 'NBS82; CODATA -689.93'),
  f('H2CO3', -699.65, 'NBS82 (CO2(aq) + H2O: -413.80 - 285.83)'),
  f('NH4+', -132.51, 'NBS82; CODATA -133.26'),
  f('HAc', -485.76, 'NBS82 (CH3COOH, aq, un-ionized)'),
  f('HPO4-2', -1292.14, 'NBS82'),
  f('H2PO4-', -1296.29, 'NBS82'),
  f('H3PO4', -1288.34, 'NBS82 (un-ionized)'),
  // complexes
  f('AgCl', -72.8, 'NBS82 (AgCl, aq, un-ionized)'),
  f('AgCl2-', -245.2, 'NBS82'),
  f('Ag(NH3)2+', -111.29, 'NBS82'),
  f('Cu(NH3)4+2', -348.5, 'NBS82'),
  f('FeOH+2', -290.8, 'NBS82'),
  f('I3-', -51.5, 'NBS82'),
  // the ions of the ion tests and the redox shelf, by their PHREEQC ids
  f('Fe+2', -89.1, 'NBS82'),
  f('Zn+2', -153.89, 'NBS82'),
  f('Al+3', -531, 'NBS82'),
  f('Ca+2', -542.83, 'NBS82; CODATA -543.0'),
  f('Mg+2', -466.85, 'NBS82; CODATA -467.0'),
  f('Br-', -121.55, 'NBS82; CODATA -121.41'),
  f('Mn+2', -220.75, 'NBS82'),
  f('S2O3-2', -652.3, 'NBS82'),
  f('S4O6-2', -1224.2, 'NBS82 (tetrathionate)'),
  f('H2O2', -191.17, 'NBS82 (H2O2, aq)'),
  f('C2O4-2', -825.1, 'NBS82 (oxalate)'),
  f('HC2O4-', -818.4, 'NBS82'),
];

/** Solids, by tableau id (SOLIDS). */
export const SOLID_ENTHALPY: readonly EnthalpyData[] = [
  f('AgCl', -127.068, 'NBS82; CODATA -127.01'),
  f('AgI', -61.84, 'NBS82'),
  f('Ag2CO3', -505.8, 'NBS82'),
  f('PbI2', -175.48, 'NBS82'),
  f('PbCl2', -359.41, 'NBS82'),
  f('PbSO4', -919.94, 'NBS82'),
  f('PbCO3', -699.1, 'NBS82'),
  f('Cu(OH)2', -449.8, 'NBS82'),
  f('Fe(OH)3', -823.0, 'NBS82'),
  f('BaSO4', -1473.2, 'NBS82'),
  f('BaCO3', -1216.3, 'NBS82 (witherite)'),
  // the ion tests' solids
  f('AgBr', -100.37, 'NBS82'),
  f('Ag2O', -31.05, 'NBS82'),
  f('Mg(OH)2', -924.54, 'NBS82 (brucite)'),
  f('Ca(OH)2', -986.09, 'NBS82 (portlandite)'),
  f('CaCO3', -1206.92, 'NBS82 (calcite)'),
  f('Zn(OH)2', -641.91, 'NBS82 (ε-Zn(OH)2)'),
  f('Fe(OH)2', -569.0, 'NBS82'),
  f('Al(OH)3', -1276, 'NBS82 (amorphous)'),
];

/** A gas: ΔH°f (kJ/mol) and its oxygen atoms (the water balance of a process releasing it). */
export interface GasEnthalpyData {
  /** as the kinetics names it: 'CO2', 'NH3', 'H2', … */
  readonly id: string;
  readonly dHf_kJ: number;
  readonly oxygen: number;
  readonly source: string;
}

/**
 * Gases (kJ/mol): what leaves a liquid as a gas carries this enthalpy out of it (thermo.ts
 * extentHeat: a slow process's heat per mol of extent).
 */
export const GAS_ENTHALPY: readonly GasEnthalpyData[] = [
  { id: 'CO2', dHf_kJ: -393.509, oxygen: 2, source: 'CODATA (CO2, g)' },
  { id: 'NH3', dHf_kJ: -45.94, oxygen: 0, source: 'CODATA (NH3, g); NBS82 -46.11' },
  { id: 'H2', dHf_kJ: 0, oxygen: 0, source: 'element' },
  { id: 'O2', dHf_kJ: 0, oxygen: 2, source: 'element' },
  { id: 'Cl2', dHf_kJ: 0, oxygen: 0, source: 'element' },
  { id: 'H2O', dHf_kJ: -241.826, oxygen: 1, source: 'CODATA (H2O, g)' },
  { id: 'SO2', dHf_kJ: -296.81, oxygen: 2, source: 'CODATA (SO2, g)' },
];
