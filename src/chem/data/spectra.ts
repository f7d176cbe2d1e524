/**
 * Molar absorptivity spectra ε(λ) of the coloured species, each a sum of Gaussian
 * bands  ε(λ) = Σ εmax · exp(−4 ln2 · (λ − λmax)² / fwhm²).
 * Units: λmax and fwhm in nm, εmax in L mol⁻¹ cm⁻¹ (the chemist's unit; absorbance.ts
 * converts the path from m to cm). Bands centred outside 380–780 nm are UV/NIR bands
 * whose tails colour the solution (Fe(III) charge transfer, I3−, Cu2+ d–d).
 *
 * Values are rounded literature band positions and absorptivities:
 *  - indicators: Sabnis, Handbook of Acid-Base Indicators (2008); Green, The Sigma-
 *    Aldrich Handbook of Stains, Dyes and Indicators (1990); widths estimated from
 *    published spectra (visual fit, ±20 %). Asymmetric bands are two Gaussians: the
 *    blue-side vibronic shoulder of phenolphthalein P2− (515 nm) and of BTB In2−
 *    (570 nm), the 480 nm flank of methyl red HIn, and P2−'s near-UV band (374 nm).
 *  - Cu2+(aq) 810 nm ε≈12, Cu(NH3)4 2+ 600 nm ε≈50 (Bjerrum 1941; Cotton & Wilkinson);
 *    lower ammines interpolated between them (band moves to the blue with each NH3).
 *  - FeSCN2+ 460 nm ε≈4700 (Frank & Oswalt, JACS 69 (1947) 1321; λmax 447–480).
 *  - Fe(III): FeOH2+ 297 nm ε≈2000, FeCl2+ 336 nm ε≈1600 (Milburn 1957; Knight &
 *    Sylva 1975), Fe3+(aq) 240 nm ε≈4200 — their visible tails give the yellow.
 *  - MnO4−: vibronic progression 507/526/546/566 nm, ε≈2400 at 526/546 (Carrington &
 *    Symons 1956; CRC).
 *  - I3−: 288 nm ε≈40000, 353 nm ε≈26400 (Awtrey & Connick, JACS 73 (1951) 1842);
 *    I2(aq): 460 nm ε≈750 (same source).
 */
export interface Band {
  readonly lambdaMax_nm: number;
  readonly fwhm_nm: number;
  readonly epsilonMax_L_mol_cm: number;
}

const b = (lambdaMax_nm: number, fwhm_nm: number, epsilonMax_L_mol_cm: number): Band => ({
  lambdaMax_nm,
  fwhm_nm,
  epsilonMax_L_mol_cm,
});

/** Spectra by species id (free components use their component id). */
export const SPECTRA: Readonly<Record<string, readonly Band[]>> = {
  // Phenolphthalein: H2P and HP− colourless, P2− pink-magenta.
  'Php-2': [b(555, 55, 30000), b(515, 60, 12000), b(374, 60, 9000)],
  // Bromothymol blue: HIn− yellow, In2− blue.
  'HBTB-': [b(432, 110, 20000)],
  'BTB-2': [b(617, 75, 38000), b(570, 90, 14000)],
  // Methyl orange: HIn red (quinoid), In− yellow (azo).
  HMO: [b(507, 95, 40000)],
  'MO-': [b(464, 110, 27000)],
  // Methyl red: HIn red, In− yellow.
  HMR: [b(525, 75, 40000), b(480, 80, 14000)],
  'MR-': [b(430, 100, 20000)],
  // Thymol blue: H2In red, HIn− yellow, In2− blue.
  H2TB: [b(544, 90, 30000)],
  'HTB-': [b(430, 90, 15000)],
  'TB-2': [b(596, 100, 33000)],
  // Copper(II)
  'Cu+2': [b(810, 300, 12)],
  'CuNH3+2': [b(720, 280, 22)],
  'Cu(NH3)2+2': [b(670, 260, 32)],
  'Cu(NH3)3+2': [b(630, 240, 42)],
  'Cu(NH3)4+2': [b(600, 220, 50)],
  // Iron(III)
  'Fe+3': [b(240, 80, 4200)],
  'FeOH+2': [b(297, 110, 2000)],
  'FeCl+2': [b(336, 100, 1600)],
  'FeCl2+': [b(345, 110, 2000)],
  'FeSCN+2': [b(460, 130, 4700)],
  'Fe(SCN)2+': [b(470, 130, 6000)],
  // Permanganate
  'MnO4-': [b(507, 34, 1700), b(526, 34, 2400), b(546, 34, 2400), b(566, 34, 1300)],
  // Iodine
  'I3-': [b(288, 70, 40000), b(353, 80, 26400)],
  I2: [b(460, 110, 750)],
};
