/**
 * The redox shelf of the stockroom (docs/chemistry.md "Redox"): spread into STOCKROOM
 * (data/stockroom.ts). Same shape and units: conc_M in mol/L of the formula unit as written,
 * composition in mol of component per mol of formula unit; every entry is neutral.
 *
 * - `FeSO4`: iron(II) sulfate in dilute sulfuric acid, as an Fe²⁺ solution is kept and titrated
 *   (0.05 M FeSO₄ in 0.10 M H₂SO₄: the acid keeps Fe²⁺ from hydrolysing and air-oxidising, and
 *   supplies the 8 H⁺ per MnO₄⁻ of the titration; Vogel, Quantitative Chemical Analysis).
 * - `H2O2`: "3 %" hydrogen peroxide, 0.88 mol/L (30 g/L ÷ 34.01 g/mol).
 * - `starch`: 1 % soluble starch; its conc_M is of iodine-binding sites (components.ts: one site
 *   per 12 glucose units of amylose, about 25 % of starch): 2.5 g/L ÷ 1945.7 g/mol = 1.3 mM.
 * - `Na2S2O3` 0.1 M (the iodometric titrant), `H2C2O4` oxalic acid and `Na2C2O4` sodium oxalate
 *   0.05 M (the primary standard for permanganate).
 */
import type { StockData } from './stockroom';

export const REDOX_STOCK: readonly StockData[] = [
  {
    id: 'FeSO4',
    formula: 'FeSO₄ + 2 H₂SO₄',
    name: { en: 'iron(II) sulfate solution (in dilute sulfuric acid)', ja: '硫酸鉄(II)水溶液（硫酸酸性）' },
    defaultConc_M: 0.05,
    composition: { 'Fe+2': 1, 'SO4-2': 3, 'H+': 4 },
    kind: 'salt',
  },
  { id: 'H2O2', formula: 'H₂O₂', name: { en: 'hydrogen peroxide (3 %)', ja: '過酸化水素水（3 %）' }, defaultConc_M: 0.88, composition: { H2O2: 1 }, kind: 'oxidant' },
  { id: 'starch', formula: '(C₆H₁₀O₅)ₙ', name: { en: 'starch solution (1 %)', ja: 'デンプン水溶液（1 %）' }, defaultConc_M: 1.3e-3, composition: { starch: 1 }, kind: 'indicator' },
  { id: 'Na2S2O3', formula: 'Na₂S₂O₃', name: { en: 'sodium thiosulfate solution', ja: 'チオ硫酸ナトリウム水溶液' }, defaultConc_M: 0.1, composition: { 'Na+': 2, 'S2O3-2': 1 }, kind: 'salt' },
  { id: 'H2C2O4', formula: 'H₂C₂O₄', name: { en: 'oxalic acid solution', ja: 'シュウ酸水溶液' }, defaultConc_M: 0.05, composition: { 'C2O4-2': 1, 'H+': 2 }, kind: 'acid' },
  { id: 'Na2C2O4', formula: 'Na₂C₂O₄', name: { en: 'sodium oxalate solution', ja: 'シュウ酸ナトリウム水溶液' }, defaultConc_M: 0.05, composition: { 'Na+': 2, 'C2O4-2': 1 }, kind: 'salt' },
];
