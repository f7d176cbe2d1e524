/**
 * Universal indicator paper (pH test strips): the colour of the Yamada-type universal
 * indicator (stockroom `universal`: thymol blue, methyl red, bromothymol blue, phenolphthalein in
 * the recipe's ratio) at a given pH, from each dye's acid–base forms at that pH (their log K of
 * protonation in species.ts, unit activity coefficients: the paper's own buffer is not modelled)
 * and their absorption spectra (spectra.ts), seen in reflection through the impregnated paper as
 * Beer–Lambert through PAPER_PATH_M of the stock. The printed colour chart is the same function
 * at whole pH units 1…14. Units: pH, m; colours linear sRGB 0..1 and '#rrggbb'.
 * Allocation-free after the first call (one scratch array).
 */
import { transmittance } from './absorbance';
import { N_LAMBDA } from './cmf';
import { hexToLinear, linearToHex, transmittanceToXYZ, xyzToLinearSrgb } from './colorimetry';
import { SYSTEM } from './database';
import { stock } from './stockroom';

/** Light goes through the impregnated paper and back: an effective 0.2 mm of the indicator stock (about what 3 cm of a glass with a few drops in 25 mL shows), m. */
export const PAPER_PATH_M = 0.0002;
/** The printed chart's entries, pH. */
export const CHART_PH: readonly number[] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14];

interface DyeForm {
  species: number;
  /** ln K of protonation from the free dye */
  lnK: number;
  /** protons taken up */
  n: number;
}
interface Dye {
  component: number;
  /** mol/L of the dye in the stock */
  total: number;
  forms: DyeForm[];
}

const NC = SYSTEM.nComp;
const H = SYSTEM.hIndex;
const species = new Float64Array(NC + SYSTEM.nSpecies);
const T = new Float64Array(N_LAMBDA);
const xyz = new Float64Array(3);
let dyes: Dye[] | null = null;

function dyeTable(): Dye[] {
  if (dyes) return dyes;
  const u = stock('universal');
  const { start, comp, coef } = SYSTEM.speciesRows;
  dyes = [];
  for (const [id, ratio] of Object.entries(u.composition)) {
    const j = SYSTEM.componentIndex.get(id);
    if (j === undefined || j === H || SYSTEM.componentCharge[j] >= 0) continue; // the dyes are the anions
    const forms: DyeForm[] = [];
    for (let i = 0; i < SYSTEM.nSpecies; i++) {
      let dye = 0;
      let n = 0;
      let other = false;
      for (let k = start[i]; k < start[i + 1]; k++) {
        if (comp[k] === j) dye = coef[k];
        else if (comp[k] === H) n = coef[k];
        else other = true;
      }
      if (dye === 1 && n > 0 && !other) forms.push({ species: NC + i, lnK: SYSTEM.speciesLnK[i], n });
    }
    dyes.push({ component: j, total: ratio * u.defaultConc_M, forms });
  }
  return dyes;
}

/** The paper's colour at `pH` (linear sRGB into out[0..2]). */
export function paperColourInto(pH: number, out: Float64Array | number[]): void {
  const p = Number.isFinite(pH) ? Math.max(-1, Math.min(15, pH)) : 7;
  species.fill(0);
  for (const d of dyeTable()) {
    // free dye weight 1; each form exp(ln K − n·pH·ln 10)
    let sum = 1;
    for (const f of d.forms) sum += Math.exp(f.lnK - f.n * p * Math.LN10);
    species[d.component] = d.total / sum;
    for (const f of d.forms) species[f.species] = (d.total * Math.exp(f.lnK - f.n * p * Math.LN10)) / sum;
  }
  transmittance(species, PAPER_PATH_M, T);
  transmittanceToXYZ(T, xyz);
  xyzToLinearSrgb(xyz, out);
  for (let k = 0; k < 3; k++) out[k] = Math.max(0, Math.min(1, out[k]));
}

/** The paper's colour at `pH`, '#rrggbb'. */
export function paperColour(pH: number): string {
  const c = [0, 0, 0];
  paperColourInto(pH, c);
  return linearToHex(c[0], c[1], c[2]);
}

/** The printed colour chart: pH 1…14 and the paper's colour at each. */
export function colourChart(): { pH: number; color: string }[] {
  return CHART_PH.map((pH) => ({ pH, color: paperColour(pH) }));
}

/** The chart entry whose colour is nearest (in linear RGB) to `color` — what a learner matches by eye. */
export function nearestChartPH(color: string): number {
  const c = hexToLinear(color);
  let best = CHART_PH[0];
  let bd = Number.POSITIVE_INFINITY;
  for (const pH of CHART_PH) {
    const e = [0, 0, 0];
    paperColourInto(pH, e);
    const d = (e[0] - c[0]) ** 2 + (e[1] - c[1]) ** 2 + (e[2] - c[2]) ** 2;
    if (d < bd) {
      bd = d;
      best = pH;
    }
  }
  return best;
}
