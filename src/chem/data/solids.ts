/**
 * Solid phases as dissolution reactions into the components:
 *   solid = Σ stoich[j] · component[j],   log10 Ksp at 25 °C (activities).
 * Saturation index SI = log10(IAP) − log10 Ksp; the solver precipitates a solid
 * while SI would be > 0 and dissolves it back when it is undersaturated.
 * For hydroxides the H+ coefficient is negative: Cu(OH)2 + 2H+ = Cu+2 + 2H2O.
 *
 * Appearance: `colour` is the sRGB colour of the suspended powder (by eye, standard
 * descriptions, e.g. Greenwood & Earnshaw); `scatter_L_g_cm` is the specific
 * turbidity (optical depth per g/L per cm of path), an order-of-magnitude value:
 * gelatinous hydroxides scatter more per gram than dense crystalline salts.
 * Sources of Ksp: minteq.v4.dat (PHREEQC 3) unless noted; phreeqc = phreeqc.dat.
 */
export interface SolidData {
  readonly id: string;
  readonly name: string;
  readonly stoich: Readonly<Record<string, number>>;
  readonly logKsp: number;
  readonly source: string;
  readonly molarMass_g_mol: number;
  readonly colour: string;
  readonly scatter_L_g_cm: number;
}

export const SOLIDS: readonly SolidData[] = [
  { id: 'AgCl', name: 'silver chloride', stoich: { 'Ag+': 1, 'Cl-': 1 }, logKsp: -9.75, source: 'minteq.v4 Cerargyrite', molarMass_g_mol: 143.32, colour: '#f4f4f1', scatter_L_g_cm: 4 },
  { id: 'AgI', name: 'silver iodide', stoich: { 'Ag+': 1, 'I-': 1 }, logKsp: -16.08, source: 'minteq.v4 Iodyrite', molarMass_g_mol: 234.77, colour: '#f2e8a4', scatter_L_g_cm: 3 },
  { id: 'Ag2CO3', name: 'silver carbonate', stoich: { 'Ag+': 2, 'CO3-2': 1 }, logKsp: -11.09, source: 'minteq.v4 Ag2CO3', molarMass_g_mol: 275.75, colour: '#eee5c4', scatter_L_g_cm: 3 },
  { id: 'PbI2', name: 'lead(II) iodide', stoich: { 'Pb+2': 1, 'I-': 2 }, logKsp: -8.1, source: 'minteq.v4 PbI2', molarMass_g_mol: 461.01, colour: '#f7d21a', scatter_L_g_cm: 2 },
  { id: 'PbCl2', name: 'lead(II) chloride', stoich: { 'Pb+2': 1, 'Cl-': 2 }, logKsp: -4.78, source: 'minteq.v4 Cotunnite', molarMass_g_mol: 278.1, colour: '#f3f3f3', scatter_L_g_cm: 2 },
  { id: 'PbSO4', name: 'lead(II) sulfate', stoich: { 'Pb+2': 1, 'SO4-2': 1 }, logKsp: -7.79, source: 'minteq.v4 Anglesite', molarMass_g_mol: 303.26, colour: '#f5f5f5', scatter_L_g_cm: 3 },
  { id: 'PbCO3', name: 'lead(II) carbonate', stoich: { 'Pb+2': 1, 'CO3-2': 1 }, logKsp: -13.13, source: 'minteq.v4 Cerussite', molarMass_g_mol: 267.21, colour: '#f5f5f5', scatter_L_g_cm: 3 },
  { id: 'Cu(OH)2', name: 'copper(II) hydroxide', stoich: { 'Cu+2': 1, 'H+': -2 }, logKsp: 8.674, source: 'minteq.v4 Cu(OH)2', molarMass_g_mol: 97.56, colour: '#6fa9dc', scatter_L_g_cm: 8 },
  { id: 'Fe(OH)3', name: 'iron(III) hydroxide (amorphous)', stoich: { 'Fe+3': 1, 'H+': -3 }, logKsp: 4.891, source: 'phreeqc Fe(OH)3(a) (fresh precipitate; minteq.v4 ferrihydrite 3.191)', molarMass_g_mol: 106.87, colour: '#9b4a1e', scatter_L_g_cm: 10 },
  { id: 'BaSO4', name: 'barium sulfate', stoich: { 'Ba+2': 1, 'SO4-2': 1 }, logKsp: -9.98, source: 'minteq.v4 Barite', molarMass_g_mol: 233.39, colour: '#f7f7f7', scatter_L_g_cm: 4 },
  { id: 'BaCO3', name: 'barium carbonate', stoich: { 'Ba+2': 1, 'CO3-2': 1 }, logKsp: -8.57, source: 'minteq.v4 Witherite', molarMass_g_mol: 197.34, colour: '#f6f6f6', scatter_L_g_cm: 4 },
  // The solids of the classic ion tests. Fresh precipitates: the amorphous or
  // hydrous phase where minteq.v4 has one, not the aged mineral.
  { id: 'Ag2O', name: 'silver(I) oxide', stoich: { 'Ag+': 2, 'H+': -2 }, logKsp: 12.574, source: 'minteq.v4 Ag2O', molarMass_g_mol: 231.735, colour: '#4b3020', scatter_L_g_cm: 5 },
  // minteq.v4's own "Pb(OH)2" (8.15, Ksp 10^−19.9) would never redissolve in excess NaOH; the white
  // precipitate is hydrous lead oxide, minteq.v4 PbO:0.3H2O (12.98), amphoteric as observed.
  { id: 'Pb(OH)2', name: 'lead(II) hydroxide (hydrous oxide)', stoich: { 'Pb+2': 1, 'H+': -2 }, logKsp: 12.98, source: 'minteq.v4 PbO:0.3H2O (minteq.v4 Pb(OH)2 8.15)', molarMass_g_mol: 229.14, colour: '#f3f3f1', scatter_L_g_cm: 6 },
  { id: 'Zn(OH)2', name: 'zinc hydroxide', stoich: { 'Zn+2': 1, 'H+': -2 }, logKsp: 12.474, source: 'minteq.v4 Zn(OH)2(am)', molarMass_g_mol: 99.4, colour: '#f1f2f1', scatter_L_g_cm: 8 },
  { id: 'Al(OH)3', name: 'aluminium hydroxide (amorphous)', stoich: { 'Al+3': 1, 'H+': -3 }, logKsp: 10.8, source: 'minteq.v4 Al(OH)3(am); phreeqc Al(OH)3(a) 10.8', molarMass_g_mol: 78.0, colour: '#eef0f0', scatter_L_g_cm: 8 },
  { id: 'Mg(OH)2', name: 'magnesium hydroxide', stoich: { 'Mg+2': 1, 'H+': -2 }, logKsp: 16.844, source: 'minteq.v4 Brucite; phreeqc 16.84', molarMass_g_mol: 58.32, colour: '#f3f3f3', scatter_L_g_cm: 6 },
  { id: 'Fe(OH)2', name: 'iron(II) hydroxide', stoich: { 'Fe+2': 1, 'H+': -2 }, logKsp: 13.564, source: 'minteq.v4 Fe(OH)2', molarMass_g_mol: 89.86, colour: '#b3c39a', scatter_L_g_cm: 8 },
  { id: 'AgBr', name: 'silver bromide', stoich: { 'Ag+': 1, 'Br-': 1 }, logKsp: -12.3, source: 'minteq.v4 Bromyrite', molarMass_g_mol: 187.77, colour: '#f0e7bf', scatter_L_g_cm: 4 },
  { id: 'CaCO3', name: 'calcium carbonate', stoich: { 'Ca+2': 1, 'CO3-2': 1 }, logKsp: -8.48, source: 'minteq.v4 Calcite; phreeqc -8.48', molarMass_g_mol: 100.09, colour: '#f7f7f5', scatter_L_g_cm: 4 },
  { id: 'Cu2(OH)2CO3', name: 'basic copper(II) carbonate (malachite)', stoich: { 'Cu+2': 2, 'CO3-2': 1, 'H+': -2 }, logKsp: -5.306, source: 'minteq.v4 Malachite', molarMass_g_mol: 221.12, colour: '#5aa99a', scatter_L_g_cm: 6 },
  { id: 'Ca(OH)2', name: 'calcium hydroxide', stoich: { 'Ca+2': 1, 'H+': -2 }, logKsp: 22.804, source: 'minteq.v4 Portlandite; phreeqc 22.804', molarMass_g_mol: 74.09, colour: '#f5f5f5', scatter_L_g_cm: 4 },
  { id: 'CaSO4', name: 'calcium sulfate (gypsum)', stoich: { 'Ca+2': 1, 'SO4-2': 1 }, logKsp: -4.61, source: 'minteq.v4 Gypsum CaSO4:2H2O; phreeqc -4.58', molarMass_g_mol: 172.17, colour: '#f6f6f4', scatter_L_g_cm: 3 },
];
