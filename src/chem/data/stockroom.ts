/**
 * The stockroom catalogue: what a learner can take off the shelf. Each entry gives
 * the moles of each component per mole of the named formula unit, a default
 * concentration (mol/L of that formula unit) and display names (en, ja).
 *
 * Indicator stocks are dilute, as in a school lab, so that two drops (0.1 mL) in
 * 25 mL give µM levels: phenolphthalein 5 mM (≈0.16 % w/v), BTB 0.64 mM (0.04 %,
 * sodium salt), methyl orange 1.5 mM (0.05 %, sodium salt), methyl red 0.74 mM
 * (0.02 %). Universal indicator is the Yamada-type mixture (per litre of 50 %
 * ethanol: thymol blue 0.10 g, methyl red 0.25 g, bromothymol blue 0.50 g,
 * phenolphthalein 1.0 g, neutralised to green); its conc_M is that of BTB and the
 * other dyes follow in the recipe's molar ratio (TB 0.26, MR 1.16, Php 3.9 per BTB).
 * The pH standard buffers are the NIST/IUPAC primary standards at 25 °C, as
 * sold for calibrating a pH meter: `buffer-4.01` potassium hydrogen phthalate 0.05 mol/L
 * (pH 4.005), `buffer-6.86` KH₂PO₄ + Na₂HPO₄ 0.025 mol/L each (pH 6.865), `buffer-10.01`
 * NaHCO₃ + Na₂CO₃ 0.025 mol/L each (pH 10.012) (Bates 1973; IUPAC 2002, Buck et al.,
 * Pure Appl. Chem. 74, 2169). Their conc_M is that of one formula unit as written.
 * `iodine` is Lugol-type iodine in KI (I2 : KI = 1 : 3).
 * For the ion tests: H2SO4 and HNO3 (0.1 M), the salts of the classic cation tests (ZnSO4,
 * Al2(SO4)3 0.05 M, i.e. 0.1 M Al³⁺, CaCl2, MgSO4, NH4Cl, KBr at 0.1 M) and `limewater`,
 * Ca(OH)₂ at 0.020 M: just below saturation at 25 °C (PHREEQC minteq.v4: portlandite
 * SI −0.06; the solubility, about 1.7 g/L = 0.023 M, CRC Handbook), as a clear filtrate.
 */
import { REDOX_STOCK } from './stockroom-redox';

export interface StockData {
  readonly id: string;
  readonly formula: string;
  readonly name: { readonly en: string; readonly ja: string };
  readonly defaultConc_M: number;
  /** mol of component per mol of formula unit */
  readonly composition: Readonly<Record<string, number>>;
  readonly kind: 'acid' | 'base' | 'salt' | 'indicator' | 'oxidant' | 'solvent' | 'buffer';
}

export const STOCKROOM: readonly StockData[] = [
  { id: 'HCl', formula: 'HCl', name: { en: 'hydrochloric acid', ja: '塩酸' }, defaultConc_M: 0.1, composition: { 'H+': 1, 'Cl-': 1 }, kind: 'acid' },
  { id: 'NaOH', formula: 'NaOH', name: { en: 'sodium hydroxide solution', ja: '水酸化ナトリウム水溶液' }, defaultConc_M: 0.1, composition: { 'Na+': 1, 'H+': -1 }, kind: 'base' },
  { id: 'CH3COOH', formula: 'CH₃COOH', name: { en: 'acetic acid', ja: '酢酸' }, defaultConc_M: 0.1, composition: { 'Ac-': 1, 'H+': 1 }, kind: 'acid' },
  { id: 'NH3', formula: 'NH₃', name: { en: 'aqueous ammonia', ja: 'アンモニア水' }, defaultConc_M: 0.1, composition: { NH3: 1 }, kind: 'base' },
  { id: 'NaCl', formula: 'NaCl', name: { en: 'sodium chloride solution', ja: '塩化ナトリウム水溶液' }, defaultConc_M: 0.1, composition: { 'Na+': 1, 'Cl-': 1 }, kind: 'salt' },
  { id: 'AgNO3', formula: 'AgNO₃', name: { en: 'silver nitrate solution', ja: '硝酸銀水溶液' }, defaultConc_M: 0.1, composition: { 'Ag+': 1, 'NO3-': 1 }, kind: 'salt' },
  { id: 'Pb(NO3)2', formula: 'Pb(NO₃)₂', name: { en: 'lead(II) nitrate solution', ja: '硝酸鉛(II)水溶液' }, defaultConc_M: 0.1, composition: { 'Pb+2': 1, 'NO3-': 2 }, kind: 'salt' },
  { id: 'KI', formula: 'KI', name: { en: 'potassium iodide solution', ja: 'ヨウ化カリウム水溶液' }, defaultConc_M: 0.1, composition: { 'K+': 1, 'I-': 1 }, kind: 'salt' },
  { id: 'CuSO4', formula: 'CuSO₄', name: { en: 'copper(II) sulfate solution', ja: '硫酸銅(II)水溶液' }, defaultConc_M: 0.1, composition: { 'Cu+2': 1, 'SO4-2': 1 }, kind: 'salt' },
  { id: 'FeCl3', formula: 'FeCl₃', name: { en: 'iron(III) chloride solution', ja: '塩化鉄(III)水溶液' }, defaultConc_M: 0.1, composition: { 'Fe+3': 1, 'Cl-': 3 }, kind: 'salt' },
  { id: 'KSCN', formula: 'KSCN', name: { en: 'potassium thiocyanate solution', ja: 'チオシアン酸カリウム水溶液' }, defaultConc_M: 0.1, composition: { 'K+': 1, 'SCN-': 1 }, kind: 'salt' },
  { id: 'Na2CO3', formula: 'Na₂CO₃', name: { en: 'sodium carbonate solution', ja: '炭酸ナトリウム水溶液' }, defaultConc_M: 0.1, composition: { 'Na+': 2, 'CO3-2': 1 }, kind: 'salt' },
  { id: 'BaCl2', formula: 'BaCl₂', name: { en: 'barium chloride solution', ja: '塩化バリウム水溶液' }, defaultConc_M: 0.1, composition: { 'Ba+2': 1, 'Cl-': 2 }, kind: 'salt' },
  { id: 'Na2SO4', formula: 'Na₂SO₄', name: { en: 'sodium sulfate solution', ja: '硫酸ナトリウム水溶液' }, defaultConc_M: 0.1, composition: { 'Na+': 2, 'SO4-2': 1 }, kind: 'salt' },
  // The ion tests (non-redox): their salts, two more strong acids and limewater.
  { id: 'H2SO4', formula: 'H₂SO₄', name: { en: 'sulfuric acid', ja: '硫酸' }, defaultConc_M: 0.1, composition: { 'H+': 2, 'SO4-2': 1 }, kind: 'acid' },
  { id: 'HNO3', formula: 'HNO₃', name: { en: 'nitric acid', ja: '硝酸' }, defaultConc_M: 0.1, composition: { 'H+': 1, 'NO3-': 1 }, kind: 'acid' },
  { id: 'ZnSO4', formula: 'ZnSO₄', name: { en: 'zinc sulfate solution', ja: '硫酸亜鉛水溶液' }, defaultConc_M: 0.1, composition: { 'Zn+2': 1, 'SO4-2': 1 }, kind: 'salt' },
  { id: 'Al2(SO4)3', formula: 'Al₂(SO₄)₃', name: { en: 'aluminium sulfate solution', ja: '硫酸アルミニウム水溶液' }, defaultConc_M: 0.05, composition: { 'Al+3': 2, 'SO4-2': 3 }, kind: 'salt' },
  { id: 'CaCl2', formula: 'CaCl₂', name: { en: 'calcium chloride solution', ja: '塩化カルシウム水溶液' }, defaultConc_M: 0.1, composition: { 'Ca+2': 1, 'Cl-': 2 }, kind: 'salt' },
  { id: 'MgSO4', formula: 'MgSO₄', name: { en: 'magnesium sulfate solution', ja: '硫酸マグネシウム水溶液' }, defaultConc_M: 0.1, composition: { 'Mg+2': 1, 'SO4-2': 1 }, kind: 'salt' },
  { id: 'NH4Cl', formula: 'NH₄Cl', name: { en: 'ammonium chloride solution', ja: '塩化アンモニウム水溶液' }, defaultConc_M: 0.1, composition: { NH3: 1, 'H+': 1, 'Cl-': 1 }, kind: 'salt' },
  { id: 'KBr', formula: 'KBr', name: { en: 'potassium bromide solution', ja: '臭化カリウム水溶液' }, defaultConc_M: 0.1, composition: { 'K+': 1, 'Br-': 1 }, kind: 'salt' },
  { id: 'limewater', formula: 'Ca(OH)₂', name: { en: 'limewater (calcium hydroxide, saturated)', ja: '石灰水' }, defaultConc_M: 0.02, composition: { 'Ca+2': 1, 'H+': -2 }, kind: 'base' },
  { id: 'KMnO4', formula: 'KMnO₄', name: { en: 'potassium permanganate solution', ja: '過マンガン酸カリウム水溶液' }, defaultConc_M: 0.01, composition: { 'K+': 1, 'MnO4-': 1 }, kind: 'oxidant' },
  { id: 'water', formula: 'H₂O', name: { en: 'water', ja: '水' }, defaultConc_M: 0, composition: {}, kind: 'solvent' },
  { id: 'phenolphthalein', formula: 'H₂P', name: { en: 'phenolphthalein solution', ja: 'フェノールフタレイン溶液' }, defaultConc_M: 5e-3, composition: { 'Php-2': 1, 'H+': 2 }, kind: 'indicator' },
  // BTB as a school stock is neutralised to green (NaOH until green, pH 7.0: 30 % In2−), so water and salt water with it stay green
  { id: 'BTB', formula: 'NaHIn + 0.3 NaOH (bromothymol blue, neutralised to green)', name: { en: 'bromothymol blue (BTB) solution', ja: 'BTB溶液' }, defaultConc_M: 6.4e-4, composition: { 'Na+': 1.3, 'BTB-2': 1, 'H+': 0.7 }, kind: 'indicator' },
  { id: 'methyl-orange', formula: 'NaIn (methyl orange)', name: { en: 'methyl orange solution', ja: 'メチルオレンジ溶液' }, defaultConc_M: 1.5e-3, composition: { 'Na+': 1, 'MO-': 1 }, kind: 'indicator' },
  { id: 'methyl-red', formula: 'HIn (methyl red)', name: { en: 'methyl red solution', ja: 'メチルレッド溶液' }, defaultConc_M: 7.4e-4, composition: { 'MR-': 1, 'H+': 1 }, kind: 'indicator' },
  {
    id: 'universal',
    formula: 'thymol blue + methyl red + BTB + phenolphthalein',
    name: { en: 'universal indicator', ja: '万能指示薬' },
    defaultConc_M: 8e-4,
    composition: { 'BTB-2': 1, 'TB-2': 0.26, 'MR-': 1.16, 'Php-2': 3.9, 'Na+': 2.42, 'H+': 9.06 },
    kind: 'indicator',
  },
  { id: 'buffer-4.01', formula: 'KHC₈H₄O₄ (KHP)', name: { en: 'pH 4.01 buffer (phthalate)', ja: 'pH 4.01 標準液（フタル酸塩）' }, defaultConc_M: 0.05, composition: { 'K+': 1, 'Pht-2': 1, 'H+': 1 }, kind: 'buffer' },
  { id: 'buffer-6.86', formula: 'KH₂PO₄ + Na₂HPO₄', name: { en: 'pH 6.86 buffer (phosphate)', ja: 'pH 6.86 標準液（リン酸塩）' }, defaultConc_M: 0.025, composition: { 'K+': 1, 'Na+': 2, 'PO4-3': 2, 'H+': 3 }, kind: 'buffer' },
  { id: 'buffer-10.01', formula: 'NaHCO₃ + Na₂CO₃', name: { en: 'pH 10.01 buffer (carbonate)', ja: 'pH 10.01 標準液（炭酸塩）' }, defaultConc_M: 0.025, composition: { 'Na+': 3, 'CO3-2': 2, 'H+': 1 }, kind: 'buffer' },
  { id: 'iodine', formula: 'I₂ + 3 KI', name: { en: "iodine solution (Lugol's)", ja: 'ヨウ素液' }, defaultConc_M: 0.01, composition: { I2: 1, 'K+': 3, 'I-': 3 }, kind: 'oxidant' },
  // The redox shelf: FeSO4 (acidified), H2O2, starch, Na2S2O3, oxalic acid, sodium oxalate
  ...REDOX_STOCK,
];
