/**
 * Components of the tableau (PHREEQC/MINEQL style): the basis from which every
 * aqueous species and solid is formed. Amounts of a Solution are kept in mol of
 * these components. Units: charge in elementary charges, molar mass in g/mol.
 *
 * Water is the solvent and is not a component; `H+` is the proton component
 * ("TOTH"): its total is the proton excess over water, so NaOH contributes −1 H+
 * (OH− = H2O − H+). Elements are therefore counted relative to water.
 *
 * Indicators are components in their fully deprotonated form (In⁻ or In²⁻); their
 * acid forms are species (see species.ts). Sources: formulas from IUPAC names;
 * molar masses from IUPAC 2021 standard atomic weights (rounded).
 */
export interface ComponentData {
  readonly id: string;
  readonly charge: number;
  /** Element composition of the component, relative to water (H+ = {H:1}). */
  readonly elements: Readonly<Record<string, number>>;
  readonly molarMass_g_mol: number;
  /**
   * minteq.v4's `-gamma a b` where the database gives the ion one (activity.ts): there Fe²⁺
   * and Mn²⁺ are species of their redox reactions with `-gamma 0 0` (the Debye–Hückel
   * limiting law) and MnO₄⁻ has a = 3 Å. Absent: Davies (minteq.v4's master species).
   */
  readonly gamma?: readonly [number, number];
}

export const COMPONENTS: readonly ComponentData[] = [
  { id: 'H+', charge: 1, elements: { H: 1 }, molarMass_g_mol: 1.008 },
  { id: 'Na+', charge: 1, elements: { Na: 1 }, molarMass_g_mol: 22.99 },
  { id: 'K+', charge: 1, elements: { K: 1 }, molarMass_g_mol: 39.098 },
  { id: 'Ag+', charge: 1, elements: { Ag: 1 }, molarMass_g_mol: 107.868 },
  { id: 'Pb+2', charge: 2, elements: { Pb: 1 }, molarMass_g_mol: 207.2 },
  { id: 'Cu+2', charge: 2, elements: { Cu: 1 }, molarMass_g_mol: 63.546 },
  { id: 'Fe+3', charge: 3, elements: { Fe: 1 }, molarMass_g_mol: 55.845 },
  { id: 'Ba+2', charge: 2, elements: { Ba: 1 }, molarMass_g_mol: 137.327 },
  // The ion tests' stockroom (non-redox): zinc, aluminium, calcium, magnesium, bromide.
  { id: 'Zn+2', charge: 2, elements: { Zn: 1 }, molarMass_g_mol: 65.38 },
  { id: 'Al+3', charge: 3, elements: { Al: 1 }, molarMass_g_mol: 26.982 },
  { id: 'Ca+2', charge: 2, elements: { Ca: 1 }, molarMass_g_mol: 40.078 },
  { id: 'Mg+2', charge: 2, elements: { Mg: 1 }, molarMass_g_mol: 24.305 },
  { id: 'Br-', charge: -1, elements: { Br: 1 }, molarMass_g_mol: 79.904 },
  { id: 'Cl-', charge: -1, elements: { Cl: 1 }, molarMass_g_mol: 35.45 },
  { id: 'I-', charge: -1, elements: { I: 1 }, molarMass_g_mol: 126.904 },
  { id: 'NO3-', charge: -1, elements: { N: 1, O: 3 }, molarMass_g_mol: 62.004 },
  { id: 'SO4-2', charge: -2, elements: { S: 1, O: 4 }, molarMass_g_mol: 96.06 },
  { id: 'CO3-2', charge: -2, elements: { C: 1, O: 3 }, molarMass_g_mol: 60.008 },
  { id: 'SCN-', charge: -1, elements: { S: 1, C: 1, N: 1 }, molarMass_g_mol: 58.08 },
  { id: 'Ac-', charge: -1, elements: { C: 2, H: 3, O: 2 }, molarMass_g_mol: 59.044 },
  { id: 'NH3', charge: 0, elements: { N: 1, H: 3 }, molarMass_g_mol: 17.031 },
  { id: 'MnO4-', charge: -1, elements: { Mn: 1, O: 4 }, molarMass_g_mol: 118.936, gamma: [3, 0] },
  { id: 'I2', charge: 0, elements: { I: 2 }, molarMass_g_mol: 253.809 },
  // Redox couples: each oxidation state is its own component; electron transfer
  // between them is a rate process (src/chem/kinetics/redox.ts, data/redox-couples.ts).
  /** Iron(II) (FeSO₄); Fe³⁺ is Fe+3 above. */
  { id: 'Fe+2', charge: 2, elements: { Fe: 1 }, molarMass_g_mol: 55.845, gamma: [0, 0] },
  /** Manganese(II), the product of permanganate in acid. */
  { id: 'Mn+2', charge: 2, elements: { Mn: 1 }, molarMass_g_mol: 54.938, gamma: [0, 0] },
  /** Hydrogen peroxide (neutral; HO₂⁻ is a species). */
  { id: 'H2O2', charge: 0, elements: { H: 2, O: 2 }, molarMass_g_mol: 34.014 },
  /** Oxalate C₂O₄²⁻ (oxalic acid, sodium oxalate). */
  { id: 'C2O4-2', charge: -2, elements: { C: 2, O: 4 }, molarMass_g_mol: 88.018 },
  /** Thiosulfate S₂O₃²⁻ and its oxidation product tetrathionate S₄O₆²⁻ (iodometry). */
  { id: 'S2O3-2', charge: -2, elements: { S: 2, O: 3 }, molarMass_g_mol: 112.124 },
  { id: 'S4O6-2', charge: -2, elements: { S: 4, O: 6 }, molarMass_g_mol: 224.248 },
  /**
   * Starch as iodine-binding sites: one site = one I₃⁻ place in the amylose helix, taken as
   * 12 glucose units (C₆H₁₀O₅)₁₂ (two helix turns hold one I₃⁻; Teitelbaum, Ruby & Marks,
   * J. Am. Chem. Soc. 100 (1978) 3215). The starch–iodine complex is a species (species.ts).
   */
  { id: 'starch', charge: 0, elements: { C: 72, H: 120, O: 60 }, molarMass_g_mol: 1945.7 },
  /** Phthalate dianion C₆H₄(COO)₂²⁻ (the pH 4.01 standard buffer, potassium hydrogen phthalate). */
  { id: 'Pht-2', charge: -2, elements: { C: 8, H: 4, O: 4 }, molarMass_g_mol: 164.116 },
  /** Phosphate PO₄³⁻ (the pH 6.86 standard buffer, KH₂PO₄ + Na₂HPO₄). */
  { id: 'PO4-3', charge: -3, elements: { P: 1, O: 4 }, molarMass_g_mol: 94.971 },
  // Indicators, fully deprotonated forms.
  /** Phenolphthalein dianion P²⁻ (C20H12O4²⁻), the pink form. */
  { id: 'Php-2', charge: -2, elements: { C: 20, H: 12, O: 4 }, molarMass_g_mol: 316.31 },
  /** Bromothymol blue dianion In²⁻ (C27H26Br2O5S²⁻), the blue form. */
  { id: 'BTB-2', charge: -2, elements: { C: 27, H: 26, Br: 2, O: 5, S: 1 }, molarMass_g_mol: 622.4 },
  /** Methyl orange anion In⁻ (C14H14N3O3S⁻), the yellow form. */
  { id: 'MO-', charge: -1, elements: { C: 14, H: 14, N: 3, O: 3, S: 1 }, molarMass_g_mol: 304.35 },
  /** Methyl red anion In⁻ (C15H14N3O2⁻), the yellow form. */
  { id: 'MR-', charge: -1, elements: { C: 15, H: 14, N: 3, O: 2 }, molarMass_g_mol: 268.29 },
  /** Thymol blue dianion In²⁻ (C27H28O5S²⁻), the blue form (universal indicator only). */
  { id: 'TB-2', charge: -2, elements: { C: 27, H: 28, O: 5, S: 1 }, molarMass_g_mol: 464.57 },
];
