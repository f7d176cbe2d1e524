/**
 * Meniscus chemistry — the public API. Import from here only ('src/chem').
 * Pure TypeScript, headless: no DOM, no three.js. SI/mol/L inside; names carry units.
 *
 * Solutions and the stockroom
 *   class Solution { volume_L; amounts_mol: Float64Array; add(o, fraction?); take(f); portion(f);
 *                    static mix(a, b); static water(V_L); static empty(); concentrations(out?);
 *                    charge_mol(); elements_mol(); amountOf(componentId) }
 *   makeStock(id, { volume_mL, conc_M? }): Solution      // unknown id → Error naming it
 *   stock(id): StockData;  STOCK_IDS; STOCKROOM;  solutionFromContents(json): Solution
 * Equilibrium
 *   speciate(solution, { warm?, out?, temperature_C?, precipitate?, maxIterations? }): Speciation
 *   class Speciator { solve(solution, out?, opts?) }     // one per container for warm starts
 *   Speciation { status, converged, iterations, message, pH, ionicStrength_M, volume_L,
 *                species_M, solids_mol, solids_mg, saturationIndex, concentration(id),
 *                solid_mg(id), si(id), mainSpecies(min_M?), solidsReport_mg() }
 * Colour
 *   solutionColour(solution, pathLength_m, { speciation?, suspended_mol? }): ColourResult
 *   speciationColour(spec, pathLength_m, suspended_mol?): ColourResult   // {hex, linear, turbidity}
 *   class MixtureColourLUT(sources: Solution[], { pathLength_m, nodes? }) { lookup(f, out, offset) }
 *   class Sediment(settlingTime_s?) { update(solids_mol, dt_s); stir(); suspended_mol; settled_mol }
 (A container's chemistry in the running lab — Speciator + Sediment + colour per cell — is
 src/lab/container-chemistry.ts, which builds on these pieces.)
 * Data
 *   COMPONENT_IDS, SPECIES_IDS, SOLID_IDS, COMPONENTS, SPECIES, SOLIDS, SPECTRA, SYSTEM
 */
export { COMPONENTS } from './data/components';
export { SOLIDS } from './data/solids';
export { SPECIES } from './data/species';
export { SPECTRA, type Band } from './data/spectra';
export { STOCKROOM } from './data/stockroom';
export { SYSTEM, type ChemSystem } from './database';
export { Solution } from './solution';
export { STOCK_IDS, stock, makeStock, solutionFromContents, contentsSchema, type Contents, type StockData } from './stockroom';
export { speciate, type SpeciateCallOptions } from './speciate';
export { Speciator, type SpeciateOptions } from './speciator';
export { Speciation, type SolveStatus, SI_FLOOR } from './speciation';
export { solutionColour, speciationColour, speciationColourInto, type ColourResult, type SolutionColourOptions } from './colour';
export { MixtureColourLUT, MAX_SOURCES, lutNodes, type MixtureLutOptions } from './mixture-colour-lut';
export { Sediment, SETTLING_TIME_S } from './sediment';
export { linearToHex, hexToLinear, encodeSrgb, decodeSrgb, transmittanceToXYZ, xyzToLinearSrgb } from './colorimetry';
export { sampleBands, epsilonAt, transmittance } from './absorbance';
export { N_LAMBDA, LAMBDA_START_NM, LAMBDA_STEP_NM, lambdaAt } from './cmf';

import { SYSTEM as S } from './database';
export const COMPONENT_IDS: readonly string[] = S.componentIds;
export const SPECIES_IDS: readonly string[] = S.speciesIds;
export const SOLID_IDS: readonly string[] = S.solidIds;
export { paperColour, paperColourInto, colourChart, nearestChartPH, CHART_PH, PAPER_PATH_M } from './indicator-paper';
