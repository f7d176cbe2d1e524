/**
 * Beer–Lambert absorbance of a speciated solution on the 380–780 nm grid:
 *   A(λ) = Σ_i ε_i(λ) · c_i · ℓ,   T(λ) = 10^(−A(λ)),
 * with ε from data/spectra.ts (Gaussian bands, L mol⁻¹ cm⁻¹), c in mol/L and the
 * path ℓ given in metres (converted to cm here). The per-species ε(λ) tables are
 * built once at load; evaluating a spectrum allocates nothing.
 */
import { N_LAMBDA as N_LAMBDA_CMF, lambdaAt } from './cmf';
import { SYSTEM } from './database';
import { type Band, SPECTRA } from './data/spectra';

const N_LAMBDA = N_LAMBDA_CMF; // module-local: read in hot loops

const FOUR_LN2 = 4 * Math.LN2;

/** ε(λ) of a band list at λ (nm), L mol⁻¹ cm⁻¹. */
export function epsilonAt(bands: readonly Band[], lambda_nm: number): number {
  let e = 0;
  for (const b of bands) {
    const d = (lambda_nm - b.lambdaMax_nm) / b.fwhm_nm;
    e += b.epsilonMax_L_mol_cm * Math.exp(-FOUR_LN2 * d * d);
  }
  return e;
}

/** Sample a band list on the colour grid. */
export function sampleBands(bands: readonly Band[], out = new Float64Array(N_LAMBDA)): Float64Array {
  for (let k = 0; k < N_LAMBDA; k++) out[k] = epsilonAt(bands, lambdaAt(k));
  return out;
}

const ids = Object.keys(SPECTRA);
for (const id of ids) if (!SYSTEM.speciesIndex.has(id)) throw new Error(`spectra: unknown species "${id}"`);
/** Species index (SYSTEM.speciesIds) of each coloured species. */
export const COLOURED_SPECIES = Int32Array.from(ids.map((id) => SYSTEM.speciesIndex.get(id)!));
/** ε tables, row per coloured species, N_LAMBDA columns. */
const EPS = new Float64Array(ids.length * N_LAMBDA);
ids.forEach((id, r) => {
  sampleBands(SPECTRA[id], EPS.subarray(r * N_LAMBDA, (r + 1) * N_LAMBDA));
});

/** Transmittance T(λ) into `out` for species concentrations (mol/L) and path (m). */
export function transmittance(species_M: ArrayLike<number>, pathLength_m: number, out: Float64Array): Float64Array {
  out.fill(0);
  const l_cm = pathLength_m * 100;
  for (let r = 0; r < COLOURED_SPECIES.length; r++) {
    const cl = species_M[COLOURED_SPECIES[r]] * l_cm;
    if (!(cl > 0)) continue;
    const off = r * N_LAMBDA;
    for (let k = 0; k < N_LAMBDA; k++) out[k] += EPS[off + k] * cl;
  }
  for (let k = 0; k < N_LAMBDA; k++) out[k] = 10 ** -out[k];
  return out;
}
