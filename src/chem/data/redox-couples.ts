/**
 * Redox couples (docs/chemistry.md "Redox"): standard reduction half-reactions
 * written in the tableau's component basis (data/components.ts),
 *     Σ ox[j]·component_j + n e⁻  →  Σ red[j]·component_j   (+ water, not a component),
 * with E° in volts at 25 °C against the standard hydrogen electrode. Each oxidation state is
 * its own component, so a redox reaction is a change of component amounts (a rate process,
 * src/chem/kinetics/redox.ts); its equilibrium constant follows from the couples:
 *     ln K = n F (E°_oxidant − E°_reductant) / (R T).
 * Where the literature couple is written with other species than our components (I₂(s), CO₂(g),
 * H₂C₂O₄), E° is converted with the constants named in `source`, so that K is in the basis of
 * the components' free activities.
 *
 * Sources: CRC = CRC Handbook of Chemistry and Physics, "Electrochemical series" (Vanýsek),
 * which follows Bard, Parsons & Jordan, "Standard Potentials in Aqueous Solution" (1985);
 * minteq.v4 = the same couple in minteq.v4.dat (PHREEQC 3) as log K of the e⁻ reaction,
 * quoted as a check (E° = 0.05916 V · log K / n).
 */
export interface RedoxCouple {
  readonly id: string;
  /** components on the oxidised side (H+ included), mol per n electrons */
  readonly ox: Readonly<Record<string, number>>;
  /** components on the reduced side, mol per n electrons (water omitted) */
  readonly red: Readonly<Record<string, number>>;
  /** electrons of the half-reaction as written */
  readonly n: number;
  /** standard reduction potential at 25 °C, V */
  readonly E0_V: number;
  readonly source: string;
}

export const REDOX_COUPLES: readonly RedoxCouple[] = [
  {
    id: 'MnO4-/Mn+2',
    ox: { 'MnO4-': 1, 'H+': 8 },
    red: { 'Mn+2': 1 },
    n: 5,
    E0_V: 1.507,
    source: 'CRC: MnO4- + 8H+ + 5e- = Mn2+ + 4H2O, 1.507 V (minteq.v4 log K 127.794 ⇒ 1.512 V)',
  },
  {
    id: 'Fe+3/Fe+2',
    ox: { 'Fe+3': 1 },
    red: { 'Fe+2': 1 },
    n: 1,
    E0_V: 0.771,
    source: 'CRC: Fe3+ + e- = Fe2+, 0.771 V (minteq.v4 log K 13.032 ⇒ 0.771 V)',
  },
  {
    id: 'I2/I-',
    ox: { I2: 1 },
    red: { 'I-': 2 },
    n: 2,
    E0_V: 0.621,
    source:
      'I2(aq) + 2e- = 2I-: CRC I3- + 2e- = 3I-, 0.536 V, with I3- = I2 + I- log K 2.87 (species.ts): 0.536 + 0.05916/2·2.87 = 0.621 V (CRC lists I2(s) at 0.5355 V)',
  },
  {
    id: 'S4O6-2/S2O3-2',
    ox: { 'S4O6-2': 1 },
    red: { 'S2O3-2': 2 },
    n: 2,
    E0_V: 0.08,
    source: 'CRC: S4O6^2- + 2e- = 2S2O3^2-, 0.08 V',
  },
  {
    id: 'CO2/C2O4-2',
    ox: { 'CO3-2': 2, 'H+': 4 },
    red: { 'C2O4-2': 1 },
    n: 2,
    E0_V: 0.4206,
    source:
      'CRC: 2CO2(g) + 2H+ + 2e- = H2C2O4, -0.49 V (log K -16.565); with H2C2O4 = C2O4^2- + 2H+ (-5.516, species.ts), CO2(aq) = CO2(g) (+1.47, Henry, Sander 2015), CO3^2- + 2H+ = CO2(aq) (16.681, species.ts H2CO3): log K 14.221 for 2CO3^2- + 4H+ + 2e- = C2O4^2-, E° = 0.4206 V',
  },
  {
    // the oxygen leaves as a gas at one atmosphere (the kinetics' O2 account), so it is no component
    id: 'O2/H2O2',
    ox: { 'H+': 2 },
    red: { H2O2: 1 },
    n: 2,
    E0_V: 0.695,
    source: 'CRC: O2 + 2H+ + 2e- = H2O2, 0.695 V (O2 as the gas at 1 atm)',
  },
  {
    id: 'H2O2/H2O',
    ox: { H2O2: 1, 'H+': 2 },
    red: {},
    n: 2,
    E0_V: 1.776,
    source: 'CRC: H2O2 + 2H+ + 2e- = 2H2O, 1.776 V',
  },
];
