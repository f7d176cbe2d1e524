/**
 * Aqueous species as formation reactions from the components (tableau rows):
 *   species = Σ stoich[j] · component[j],   log10 K at 25 °C, infinite dilution.
 * The free components themselves are species with log K = 0 and are not listed.
 * Concentrations are mol/L. Activity coefficients as PHREEQC computes them from
 * minteq.v4.dat (activity.ts): a species with minteq.v4's `-gamma a b` (the last
 * argument, a in Å, b in kg/mol) gets the WATEQ extended Debye–Hückel form,
 * log γ = −A z² √I / (1 + B a √I) + b I; `-gamma 0 0` is therefore the Debye–Hückel
 * limiting law for a charged species (PHREEQC 3 does exactly this; checked against its
 * log γ output) and γ = 1 for a neutral one. Without `-gamma` (the components, the
 * species not from minteq.v4) a charged species gets Davies and a neutral one γ = 1.
 *
 * Sources, quoted per constant:
 *   minteq.v4  = minteq.v4.dat as shipped with PHREEQC 3 (USGS), whose own cited
 *                source (NIST46.x = NIST SRD 46, Smith & Martell) follows in brackets.
 *   phreeqc    = phreeqc.dat (USGS PHREEQC 3).
 *   NIST46     = NIST SRD 46 / Martell & Smith "Critical Stability Constants", I→0
 *                values as quoted in standard texts (Harris, Quantitative Chemical
 *                Analysis, App. I) where the PHREEQC databases lack the species.
 *   indicator  = indicator pKa from the CRC Handbook (indicators table) / Sabnis,
 *                Handbook of Acid-Base Indicators (2008); see docs/chemistry.md.
 * Conversions: minteq.v4 writes ammines from NH4+, e.g. Ag+ + 2NH4+ = Ag(NH3)2+ + 2H+
 * (−11.268); with NH4+ = NH3 + H+ (−9.244) this is Ag+ + 2NH3 (+7.220).
 */
export interface SpeciesData {
  readonly id: string;
  readonly stoich: Readonly<Record<string, number>>;
  readonly logK: number;
  readonly source: string;
  /** minteq.v4's `-gamma a b` (WATEQ Debye–Hückel ion size a, Å, and b, kg/mol); absent: Davies. */
  readonly gamma?: readonly [number, number];
}

const s = (id: string, stoich: Record<string, number>, logK: number, source: string, gamma?: readonly [number, number]): SpeciesData =>
  gamma ? { id, stoich, logK, source, gamma } : { id, stoich, logK, source };

export const SPECIES: readonly SpeciesData[] = [
  // Water and simple acids/bases
  s('OH-', { 'H+': -1 }, -14.0, 'phreeqc (H2O = OH- + H+, 25 °C); minteq.v4 -13.997', [3.5, 0]),
  s('HSO4-', { 'H+': 1, 'SO4-2': 1 }, 1.99, 'minteq.v4 [NIST46.3]', [4.5, 0]),
  s('HCO3-', { 'H+': 1, 'CO3-2': 1 }, 10.329, 'phreeqc; minteq.v4 [NIST46.4]', [5.4, 0]),
  s('H2CO3', { 'H+': 2, 'CO3-2': 1 }, 16.681, 'phreeqc (as CO2(aq)); minteq.v4 [NIST46.4]'),
  s('NH4+', { NH3: 1, 'H+': 1 }, 9.244, 'minteq.v4 [NIST46.3]; phreeqc 9.252', [2.5, 0]),
  s('HAc', { 'Ac-': 1, 'H+': 1 }, 4.757, 'minteq.v4 H(Acetate) [NIST46.4]'),
  s('HSCN', { 'SCN-': 1, 'H+': 1 }, -1.28, 'NIST46 (HSCN is a strong acid)'),
  // Buffers: phthalate and phosphate, no alkali ion pairs (Davies activities only)
  s('HPht-', { 'Pht-2': 1, 'H+': 1 }, 5.408, 'phthalic acid pKa2 5.408 (Hamer, Pinching & Acree 1945; CRC)'),
  s('H2Pht', { 'Pht-2': 1, 'H+': 2 }, 8.351, 'phthalic acid pKa1 2.943 + pKa2 5.408 (Hamer, Pinching & Acree 1945; CRC)'),
  s('HPO4-2', { 'PO4-3': 1, 'H+': 1 }, 12.375, 'minteq.v4 [NIST46.3] (pKa3 12.375)', [5, 0]),
  s('H2PO4-', { 'PO4-3': 1, 'H+': 2 }, 19.573, 'minteq.v4 [NIST46.3] (pKa2 7.198)', [5.4, 0]),
  s('H3PO4', { 'PO4-3': 1, 'H+': 3 }, 21.721, 'minteq.v4 [NIST46.3] (pKa1 2.148)'),
  // Alkali ion pairs
  s('NaSO4-', { 'Na+': 1, 'SO4-2': 1 }, 0.73, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('KSO4-', { 'K+': 1, 'SO4-2': 1 }, 0.85, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('NaCO3-', { 'Na+': 1, 'CO3-2': 1 }, 1.27, 'minteq.v4 [NIST46.3]; phreeqc 1.27', [5.4, 0]),
  s('NaHCO3', { 'Na+': 1, 'H+': 1, 'CO3-2': 1 }, 10.079, 'minteq.v4 [NIST46.3]'),
  s('NaAc', { 'Na+': 1, 'Ac-': 1 }, -0.18, 'minteq.v4 Na(Acetate) [NIST46.4]'),
  s('KAc', { 'K+': 1, 'Ac-': 1 }, -0.1955, 'minteq.v4 K(Acetate) [NIST46.4]'),
  s('NH4SO4-', { NH3: 1, 'H+': 1, 'SO4-2': 1 }, 10.274, 'minteq.v4 (1.03 from NH4+) [NIST46.3]', [5, 0]),
  // Silver
  s('AgOH', { 'Ag+': 1, 'H+': -1 }, -11.997, 'minteq.v4 [NIST46.3]'),
  s('Ag(OH)2-', { 'Ag+': 1, 'H+': -2 }, -24.004, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgCl', { 'Ag+': 1, 'Cl-': 1 }, 3.31, 'minteq.v4 [NIST46.3]'),
  s('AgCl2-', { 'Ag+': 1, 'Cl-': 2 }, 5.25, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgCl3-2', { 'Ag+': 1, 'Cl-': 3 }, 5.2, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgCl4-3', { 'Ag+': 1, 'Cl-': 4 }, 5.51, 'minteq.v4 [MTQ3.11]', [0, 0]),
  s('AgI', { 'Ag+': 1, 'I-': 1 }, 6.6, 'minteq.v4 [NIST46.3]'),
  s('AgI2-', { 'Ag+': 1, 'I-': 2 }, 11.7, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgI3-2', { 'Ag+': 1, 'I-': 3 }, 12.6, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgNH3+', { 'Ag+': 1, NH3: 1 }, 3.31, 'minteq.v4 (-5.934 from NH4+) [NIST46.4]', [0, 0]),
  s('Ag(NH3)2+', { 'Ag+': 1, NH3: 2 }, 7.22, 'minteq.v4 (-11.268 from NH4+) [NIST46.4]', [0, 0]),
  s('AgNO3', { 'Ag+': 1, 'NO3-': 1 }, -0.1, 'minteq.v4 [NIST46.3]'),
  s('AgSO4-', { 'Ag+': 1, 'SO4-2': 1 }, 1.3, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgAc', { 'Ag+': 1, 'Ac-': 1 }, 0.73, 'minteq.v4 Ag(Acetate) [NIST46.4]'),
  s('AgI4-3', { 'Ag+': 1, 'I-': 4 }, 14.229, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgAc2-', { 'Ag+': 1, 'Ac-': 2 }, 0.64, 'minteq.v4 Ag(Acetate)2- [NIST46.4]', [0, 0]),
  // Lead
  s('PbOH+', { 'Pb+2': 1, 'H+': -1 }, -7.597, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Pb(OH)2', { 'Pb+2': 1, 'H+': -2 }, -17.094, 'minteq.v4 [NIST46.3]'),
  s('Pb(OH)3-', { 'Pb+2': 1, 'H+': -3 }, -28.091, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Pb(OH)4-2', { 'Pb+2': 1, 'H+': -4 }, -39.699, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Pb2OH+3', { 'Pb+2': 2, 'H+': -1 }, -6.397, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Pb3(OH)4+2', { 'Pb+2': 3, 'H+': -4 }, -23.888, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Pb4(OH)4+4', { 'Pb+2': 4, 'H+': -4 }, -19.988, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('PbCl4-2', { 'Pb+2': 1, 'Cl-': 4 }, 1.46, 'minteq.v4 [SCD3.02 (1984 SEa)]', [0, 0]),
  s('Pb(SO4)2-2', { 'Pb+2': 1, 'SO4-2': 2 }, 3.47, 'minteq.v4 [SCD3.02 (1960 RKa)]', [0, 0]),
  s('Pb(NO3)2', { 'Pb+2': 1, 'NO3-': 2 }, 1.4, 'minteq.v4 [NIST46.4]'),
  s('Pb(CO3)2-2', { 'Pb+2': 1, 'CO3-2': 2 }, 9.938, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('PbHCO3+', { 'Pb+2': 1, 'CO3-2': 1, 'H+': 1 }, 13.2, 'minteq.v4 [MTQ3.11]', [0, 0]),
  s('PbCl+', { 'Pb+2': 1, 'Cl-': 1 }, 1.55, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('PbCl2', { 'Pb+2': 1, 'Cl-': 2 }, 2.2, 'minteq.v4 [NIST46.3]'),
  s('PbCl3-', { 'Pb+2': 1, 'Cl-': 3 }, 1.8, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('PbI+', { 'Pb+2': 1, 'I-': 1 }, 2.0, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('PbI2', { 'Pb+2': 1, 'I-': 2 }, 3.2, 'minteq.v4 [NIST46.3]'),
  s('PbNO3+', { 'Pb+2': 1, 'NO3-': 1 }, 1.17, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('PbSO4', { 'Pb+2': 1, 'SO4-2': 1 }, 2.69, 'minteq.v4 [NIST46.3]'),
  s('PbCO3', { 'Pb+2': 1, 'CO3-2': 1 }, 6.478, 'minteq.v4 [NIST46.3]'),
  s('PbAc+', { 'Pb+2': 1, 'Ac-': 1 }, 2.68, 'minteq.v4 Pb(Acetate)+ [NIST46.4]', [0, 0]),
  s('PbAc2', { 'Pb+2': 1, 'Ac-': 2 }, 4.08, 'minteq.v4 Pb(Acetate)2 [NIST46.4]'),
  // Copper(II)
  s('CuOH+', { 'Cu+2': 1, 'H+': -1 }, -7.497, 'minteq.v4 [NIST46.3]', [4, 0]),
  s('Cu(OH)2', { 'Cu+2': 1, 'H+': -2 }, -16.194, 'minteq.v4 [NIST46.3]'),
  s('Cu(OH)3-', { 'Cu+2': 1, 'H+': -3 }, -26.879, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Cu(OH)4-2', { 'Cu+2': 1, 'H+': -4 }, -39.98, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Cu2(OH)2+2', { 'Cu+2': 2, 'H+': -2 }, -10.594, 'minteq.v4 [NIST46.3]', [0, 0]),
  // Copper ammines: Bjerrum's stepwise set (log K 4.31, 3.67, 3.04, 2.30; 2 M NH4NO3,
  // 30 °C; J. Bjerrum 1941, as tabulated in Cotton & Wilkinson), β4 = 10^13.32, close to
  // the textbook Kf 1.1e13. NIST 46's I→0 set (4.04/7.47/10.27/11.75) and minteq.v4's
  // β1 4.01 would leave Cu(OH)2 undissolved in 1 M ammonia, against the classic
  // observation that excess ammonia gives a clear deep-blue solution.
  s('CuNH3+2', { 'Cu+2': 1, NH3: 1 }, 4.31, 'Bjerrum 1941 log β1 (minteq.v4: 4.01)'),
  s('Cu(NH3)2+2', { 'Cu+2': 1, NH3: 2 }, 7.98, 'Bjerrum 1941 log β2 (NIST46 I→0: 7.47)'),
  s('Cu(NH3)3+2', { 'Cu+2': 1, NH3: 3 }, 11.02, 'Bjerrum 1941 log β3 (NIST46 I→0: 10.27)'),
  s('Cu(NH3)4+2', { 'Cu+2': 1, NH3: 4 }, 13.32, 'Bjerrum 1941 log β4 (NIST46 I→0: 11.75)'),
  s('CuCl+', { 'Cu+2': 1, 'Cl-': 1 }, 0.2, 'minteq.v4 [NIST46.3]', [4, 0]),
  s('CuSO4', { 'Cu+2': 1, 'SO4-2': 1 }, 2.36, 'minteq.v4 [NIST46.3]'),
  s('CuCO3', { 'Cu+2': 1, 'CO3-2': 1 }, 6.77, 'minteq.v4 [NIST46.4]'),
  s('CuAc+', { 'Cu+2': 1, 'Ac-': 1 }, 2.21, 'minteq.v4 Cu(Acetate)+ [NIST46.4]', [0, 0]),
  s('CuCl2', { 'Cu+2': 1, 'Cl-': 2 }, -0.26, 'minteq.v4 [SCD3.02 (1989 IPa)]'),
  s('CuCl3-', { 'Cu+2': 1, 'Cl-': 3 }, -2.29, 'minteq.v4 [MTQ3.11]', [4, 0]),
  s('CuCl4-2', { 'Cu+2': 1, 'Cl-': 4 }, -4.59, 'minteq.v4 [MTQ3.11]', [5, 0]),
  s('CuNO3+', { 'Cu+2': 1, 'NO3-': 1 }, 0.5, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('Cu(NO3)2', { 'Cu+2': 1, 'NO3-': 2 }, -0.4, 'minteq.v4 [NIST46.4]'),
  s('CuHCO3+', { 'Cu+2': 1, 'H+': 1, 'CO3-2': 1 }, 12.129, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('Cu(CO3)2-2', { 'Cu+2': 1, 'CO3-2': 2 }, 10.2, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('CuAc2', { 'Cu+2': 1, 'Ac-': 2 }, 3.4, 'minteq.v4 Cu(Acetate)2 [NIST46.4]'),
  s('CuAc3-', { 'Cu+2': 1, 'Ac-': 3 }, 3.9434, 'minteq.v4 Cu(Acetate)3- [NIST46.4]', [0, 0]),
  // Iron(III)
  s('FeOH+2', { 'Fe+3': 1, 'H+': -1 }, -2.187, 'minteq.v4 [NIST46.3]', [5, 0]),
  // Fe(OH)2+: −5.67 as phreeqc.dat, wateq4f.dat, minteq.dat (v2) and llnl.dat all give it
  // (Baes & Mesmer 1976); minteq.v4 alone has −4.594 [NIST46.3], which makes Fe(OH)2+ the
  // main iron(III) species at pH 2–3 and leaves 1 mM Fe³⁺ + 1 mM SCN⁻ pale peach instead
  // of blood red (docs/chemistry.md, "Iron(III) hydrolysis").
  s('Fe(OH)2+', { 'Fe+3': 1, 'H+': -2 }, -5.67, 'phreeqc, wateq4f, llnl (Baes & Mesmer 1976); minteq.v4 -4.594', [5.4, 0]),
  s('Fe(OH)3', { 'Fe+3': 1, 'H+': -3 }, -12.56, 'minteq.v4 [Nord90]'),
  s('Fe(OH)4-', { 'Fe+3': 1, 'H+': -4 }, -21.588, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('Fe2(OH)2+4', { 'Fe+3': 2, 'H+': -2 }, -2.854, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('FeCl+2', { 'Fe+3': 1, 'Cl-': 1 }, 1.48, 'minteq.v4 [NIST46.3]', [5, 0]),
  s('FeCl2+', { 'Fe+3': 1, 'Cl-': 2 }, 2.13, 'minteq.v4 [NIST46.3]', [5, 0]),
  s('FeSO4+', { 'Fe+3': 1, 'SO4-2': 1 }, 4.05, 'minteq.v4 [NIST46.3]', [5, 0]),
  s('FeSCN+2', { 'Fe+3': 1, 'SCN-': 1 }, 3.03, 'NIST46 log β1, I→0 (Martell & Smith)'),
  s('Fe(SCN)2+', { 'Fe+3': 1, 'SCN-': 2 }, 4.6, 'NIST46 log β2, I→0 (Martell & Smith), approximate'),
  s('FeAc+2', { 'Fe+3': 1, 'Ac-': 1 }, 4.0234, 'minteq.v4 Fe(Acetate)+2 [NIST46.4]', [0, 0]),
  s('Fe3(OH)4+5', { 'Fe+3': 3, 'H+': -4 }, -6.288, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('FeCl3', { 'Fe+3': 1, 'Cl-': 3 }, 1.13, 'minteq.v4 [Nord90]'),
  s('Fe(SO4)2-', { 'Fe+3': 1, 'SO4-2': 2 }, 5.38, 'minteq.v4 [Nord90]', [0, 0]),
  s('FeNO3+2', { 'Fe+3': 1, 'NO3-': 1 }, 1.0, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('FeH2PO4+2', { 'Fe+3': 1, 'H+': 2, 'PO4-3': 1 }, 23.8515, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('FeHPO4+', { 'Fe+3': 1, 'H+': 1, 'PO4-3': 1 }, 22.292, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('FeAc2+', { 'Fe+3': 1, 'Ac-': 2 }, 7.5723, 'minteq.v4 Fe(Acetate)2+ [NIST46.4]', [0, 0]),
  s('FeAc3', { 'Fe+3': 1, 'Ac-': 3 }, 9.5867, 'minteq.v4 Fe(Acetate)3 [NIST46.4]'),
  // Zinc: minteq.v4; the ammines, which minteq.v4 lacks, from llnl.dat
  s('ZnOH+', { 'Zn+2': 1, 'H+': -1 }, -8.997, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Zn(OH)2', { 'Zn+2': 1, 'H+': -2 }, -17.794, 'minteq.v4 [NIST46.3]'),
  s('Zn(OH)3-', { 'Zn+2': 1, 'H+': -3 }, -28.091, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('Zn(OH)4-2', { 'Zn+2': 1, 'H+': -4 }, -40.488, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('ZnCl+', { 'Zn+2': 1, 'Cl-': 1 }, 0.4, 'minteq.v4 [NIST46.3]', [4, 0]),
  s('ZnCl2', { 'Zn+2': 1, 'Cl-': 2 }, 0.6, 'minteq.v4 [NIST46.3]'),
  s('ZnCl3-', { 'Zn+2': 1, 'Cl-': 3 }, 0.5, 'minteq.v4 [MTQ3.11]', [4, 0]),
  s('ZnCl4-2', { 'Zn+2': 1, 'Cl-': 4 }, 0.199, 'minteq.v4 [MTQ3.11]', [5, 0]),
  s('ZnOHCl', { 'Zn+2': 1, 'Cl-': 1, 'H+': -1 }, -7.48, 'minteq.v4 [MTQ3.11]'),
  s('ZnBr+', { 'Zn+2': 1, 'Br-': 1 }, -0.07, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('ZnBr2', { 'Zn+2': 1, 'Br-': 2 }, -0.98, 'minteq.v4 [MTQ3.11]'),
  s('ZnI+', { 'Zn+2': 1, 'I-': 1 }, -2.0427, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('ZnI2', { 'Zn+2': 1, 'I-': 2 }, -1.69, 'minteq.v4 [MTQ3.11]'),
  s('ZnSO4', { 'Zn+2': 1, 'SO4-2': 1 }, 2.34, 'minteq.v4 [NIST46.3]'),
  s('Zn(SO4)2-2', { 'Zn+2': 1, 'SO4-2': 2 }, 3.28, 'minteq.v4 [MTQ3.11]', [0, 0]),
  s('ZnNO3+', { 'Zn+2': 1, 'NO3-': 1 }, 0.4, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('Zn(NO3)2', { 'Zn+2': 1, 'NO3-': 2 }, -0.3, 'minteq.v4 [NIST46.4]'),
  s('ZnCO3', { 'Zn+2': 1, 'CO3-2': 1 }, 4.76, 'minteq.v4 [NIST46.4]'),
  s('ZnHCO3+', { 'Zn+2': 1, 'H+': 1, 'CO3-2': 1 }, 11.829, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('ZnAc+', { 'Zn+2': 1, 'Ac-': 1 }, 1.58, 'minteq.v4 Zn(Acetate)+ [NIST46.4]', [0, 0]),
  s('ZnAc2', { 'Zn+2': 1, 'Ac-': 2 }, 2.6434, 'minteq.v4 Zn(Acetate)2 [NIST46.4]'),
  s('ZnNH3+2', { 'Zn+2': 1, NH3: 1 }, 2.0527, 'llnl Zn(NH3)+2'),
  s('Zn(NH3)2+2', { 'Zn+2': 1, NH3: 2 }, 4.259, 'llnl'),
  s('Zn(NH3)3+2', { 'Zn+2': 1, NH3: 3 }, 6.4653, 'llnl'),
  s('Zn(NH3)4+2', { 'Zn+2': 1, NH3: 4 }, 8.3738, 'llnl'),
  // Aluminium
  s('AlOH+2', { 'Al+3': 1, 'H+': -1 }, -4.997, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('Al(OH)2+', { 'Al+3': 1, 'H+': -2 }, -10.094, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('Al(OH)3', { 'Al+3': 1, 'H+': -3 }, -16.791, 'minteq.v4 [NIST46.3]'),
  s('Al(OH)4-', { 'Al+3': 1, 'H+': -4 }, -22.688, 'minteq.v4 [NIST46.3]', [4.5, 0]),
  s('AlSO4+', { 'Al+3': 1, 'SO4-2': 1 }, 3.89, 'minteq.v4 [NIST46.3]', [4.5, 0]),
  s('Al(SO4)2-', { 'Al+3': 1, 'SO4-2': 2 }, 4.92, 'minteq.v4 [Nord90]', [4.5, 0]),
  // Calcium
  s('CaOH+', { 'Ca+2': 1, 'H+': -1 }, -12.697, 'minteq.v4 [NIST46.3]', [6, 0]),
  s('CaSO4', { 'Ca+2': 1, 'SO4-2': 1 }, 2.36, 'minteq.v4 [NIST46.3]'),
  s('CaNH3+2', { 'Ca+2': 1, NH3: 1 }, 0.1, 'minteq.v4 (-9.144 from NH4+) [NIST46.4]', [0, 0]),
  s('Ca(NH3)2+2', { 'Ca+2': 1, NH3: 2 }, -0.3, 'minteq.v4 (-18.788 from NH4+) [NIST46.4]', [0, 0]),
  s('CaNO3+', { 'Ca+2': 1, 'NO3-': 1 }, 0.5, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('CaHPO4', { 'Ca+2': 1, 'H+': 1, 'PO4-3': 1 }, 15.035, 'minteq.v4 [NIST46.3]'),
  s('CaPO4-', { 'Ca+2': 1, 'PO4-3': 1 }, 6.46, 'minteq.v4 [SCD3.02 (1993 GMa)]', [5.4, 0]),
  s('CaH2PO4+', { 'Ca+2': 1, 'H+': 2, 'PO4-3': 1 }, 20.923, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('CaHCO3+', { 'Ca+2': 1, 'H+': 1, 'CO3-2': 1 }, 11.599, 'minteq.v4 [NIST46.3]', [6, 0]),
  s('CaCO3', { 'Ca+2': 1, 'CO3-2': 1 }, 3.2, 'minteq.v4 [NIST46.3]'),
  s('CaAc+', { 'Ca+2': 1, 'Ac-': 1 }, 1.18, 'minteq.v4 Ca(Acetate)+ [NIST46.4]', [0, 0]),
  // Magnesium
  s('MgOH+', { 'Mg+2': 1, 'H+': -1 }, -11.397, 'minteq.v4 [NIST46.3]', [6.5, 0]),
  s('MgSO4', { 'Mg+2': 1, 'SO4-2': 1 }, 2.26, 'minteq.v4 [NIST46.3]'),
  s('MgPO4-', { 'Mg+2': 1, 'PO4-3': 1 }, 4.654, 'minteq.v4 [SCD3.02 (1993 GMa)]', [5.4, 0]),
  s('MgH2PO4+', { 'Mg+2': 1, 'H+': 2, 'PO4-3': 1 }, 21.2561, 'minteq.v4 [NIST46.3]', [5.4, 0]),
  s('MgHPO4', { 'Mg+2': 1, 'H+': 1, 'PO4-3': 1 }, 15.175, 'minteq.v4 [NIST46.3]'),
  s('MgCO3', { 'Mg+2': 1, 'CO3-2': 1 }, 2.92, 'minteq.v4 [NIST46.3]'),
  s('MgHCO3+', { 'Mg+2': 1, 'H+': 1, 'CO3-2': 1 }, 11.339, 'minteq.v4 [NIST46.3]', [4, 0]),
  s('MgAc+', { 'Mg+2': 1, 'Ac-': 1 }, 1.27, 'minteq.v4 Mg(Acetate)+ [NIST46.4]', [0, 0]),
  // Bromide
  s('PbBr+', { 'Pb+2': 1, 'Br-': 1 }, 1.7, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('PbBr2', { 'Pb+2': 1, 'Br-': 2 }, 2.6, 'minteq.v4 [NIST46.3]'),
  s('AgBr', { 'Ag+': 1, 'Br-': 1 }, 4.6, 'minteq.v4 [NIST46.3]'),
  s('AgBr2-', { 'Ag+': 1, 'Br-': 2 }, 7.5, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('AgBr3-2', { 'Ag+': 1, 'Br-': 3 }, 8.1, 'minteq.v4 [NIST46.3]', [0, 0]),
  // Barium
  s('BaOH+', { 'Ba+2': 1, 'H+': -1 }, -13.357, 'minteq.v4 [NIST46.3]', [5, 0]),
  s('BaCO3', { 'Ba+2': 1, 'CO3-2': 1 }, 2.71, 'minteq.v4 [NIST46.4]'),
  s('BaHCO3+', { 'Ba+2': 1, 'H+': 1, 'CO3-2': 1 }, 11.309, 'minteq.v4 [NIST46.4]', [6, 0]),
  s('BaNO3+', { 'Ba+2': 1, 'NO3-': 1 }, 0.7, 'minteq.v4 [NIST46.4]', [0, 0]),
  s('BaAc+', { 'Ba+2': 1, 'Ac-': 1 }, 1.07, 'minteq.v4 Ba(Acetate)+ [NIST46.4]', [0, 0]),
  // Iodine
  s('I3-', { I2: 1, 'I-': 1 }, 2.87, 'NIST46 (K ≈ 740, Ramette & Sandford 1965)'),
  // Starch–iodine: the blue complex is I₃⁻ (with I₅⁻) held in the amylose helix.
  // One 'starch' component is one binding site (components.ts). Apparent binding constant of
  // I₃⁻ to amylose taken as 1e5 L/mol (order of magnitude: published values run 1e4–1e6 with
  // the chain length); log K = 2.87 (I₃⁻) + 5.0. With it the complex shows at ~1e-6 M iodine,
  // the detection limit a textbook gives for the starch indicator (Harris, Quantitative
  // Chemical Analysis, ch. 16, "Starch as an indicator").
  s('starch-I3', { starch: 1, I2: 1, 'I-': 1 }, 7.87, 'I3- (2.87) + binding to amylose log K 5.0 (order of magnitude, see comment)'),
  // Iron(II)
  s('FeOH+', { 'Fe+2': 1, 'H+': -1 }, -9.397, 'minteq.v4 [NIST46.3]', [5, 0]),
  s('Fe(OH)2(aq)', { 'Fe+2': 1, 'H+': -2 }, -20.494, 'minteq.v4 Fe(OH)2 [NIST46.3]', [0, 0]),
  s('Fe(OH)3-', { 'Fe+2': 1, 'H+': -3 }, -28.991, 'minteq.v4 [NIST46.3]', [5, 0]),
  s('FeSO4(aq)', { 'Fe+2': 1, 'SO4-2': 1 }, 2.39, 'minteq.v4 FeSO4 [NIST46.3]', [0, 0]),
  s('FeHCO3+', { 'Fe+2': 1, 'H+': 1, 'CO3-2': 1 }, 11.429, 'minteq.v4 [MTQ3.11]', [6, 0]),
  // Manganese(II)
  s('MnOH+', { 'Mn+2': 1, 'H+': -1 }, -10.597, 'minteq.v4 [NIST46.3]', [5, 0]),
  s('Mn(OH)3-', { 'Mn+2': 1, 'H+': -3 }, -34.8, 'minteq.v4 [MTQ3.11]', [5, 0]),
  s('MnCl+', { 'Mn+2': 1, 'Cl-': 1 }, 0.1, 'minteq.v4 [MTQ3.11]', [5, 0]),
  s('MnCl2', { 'Mn+2': 1, 'Cl-': 2 }, 0.25, 'minteq.v4 [MTQ3.11]', [0, 0]),
  s('MnSO4', { 'Mn+2': 1, 'SO4-2': 1 }, 2.25, 'minteq.v4 [NIST46.3]', [0, 0]),
  s('MnHCO3+', { 'Mn+2': 1, 'H+': 1, 'CO3-2': 1 }, 11.629, 'minteq.v4 [NIST46.4]', [5, 0]),
  // Hydrogen peroxide: pKa 11.65 (CRC, dissociation constants of inorganic acids)
  s('HO2-', { H2O2: 1, 'H+': -1 }, -11.65, 'CRC Handbook: H2O2 pKa 11.65'),
  // Oxalate: pKa1 1.25, pKa2 4.27 (Harris, App. G / NIST46 at I→0; minteq.v4 has no oxalate)
  s('HC2O4-', { 'C2O4-2': 1, 'H+': 1 }, 4.266, 'NIST46 oxalic acid pKa2 4.266'),
  s('H2C2O4', { 'C2O4-2': 1, 'H+': 2 }, 5.516, 'NIST46 oxalic acid pKa1 1.25 + pKa2 4.266'),
  s('MnC2O4', { 'Mn+2': 1, 'C2O4-2': 1 }, 3.97, 'NIST46 Mn(II) oxalate log β1 ≈ 3.97 (I→0), approximate'),
  // Thiosulfate
  s('HS2O3-', { 'S2O3-2': 1, 'H+': 1 }, 1.0139, 'llnl.dat (PHREEQC 3) HS2O3-'),
  // Indicators (pKa → log K of protonation)
  s('HPhp-', { 'Php-2': 1, 'H+': 1 }, 9.5, 'indicator: phenolphthalein pKa2 9.50 (Tamura et al. 1963; CRC 9.3–9.7)'),
  s('H2Php', { 'Php-2': 1, 'H+': 2 }, 18.55, 'indicator: phenolphthalein pKa1 9.05 + pKa2 9.50'),
  s('HBTB-', { 'BTB-2': 1, 'H+': 1 }, 7.42, 'indicator: bromothymol blue pKa 7.1 (CRC), an apparent value at I ≈ 0.1 M; 7.42 at I → 0 with Davies (docs/chemistry.md §3)'),
  s('HMO', { 'MO-': 1, 'H+': 1 }, 3.46, 'indicator: methyl orange pKa 3.46 (CRC)'),
  s('HMR', { 'MR-': 1, 'H+': 1 }, 5.0, 'indicator: methyl red pKa 5.0 (CRC 4.95–5.1)'),
  s('HTB-', { 'TB-2': 1, 'H+': 1 }, 8.9, 'indicator: thymol blue pKa2 8.9 (CRC)'),
  s('H2TB', { 'TB-2': 1, 'H+': 2 }, 10.55, 'indicator: thymol blue pKa1 1.65 + pKa2 8.9 (CRC)'),
];
