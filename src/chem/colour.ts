/**
 * The colour of a solution as seen through `pathLength_m` of it under daylight:
 * speciate → Beer–Lambert transmittance (absorbance.ts) → CIE XYZ under D65
 * (colorimetry.ts) → linear sRGB, then blended with the turbidity of the suspended
 * precipitate (turbidity.ts), whose scattered light the liquid tints over the path that
 * light travels in it. Returns hex (gamma-encoded sRGB), linear RGB (0..1) and
 * turbidity (0..1). Units: path in m, amounts in mol, volumes in L. docs/chemistry.md §3.
 */
import { transmittance } from './absorbance';
import { N_LAMBDA } from './cmf';
import { linearToHex, transmittanceToXYZ, xyzToLinearSrgb } from './colorimetry';
import type { Solution } from './solution';
import { speciate } from './speciate';
import type { Speciation } from './speciation';
import { blendTurbidity, scatterPathFraction, turbidity } from './turbidity';

export interface ColourResult {
  /** '#rrggbb', gamma-encoded sRGB. */
  readonly hex: string;
  /** linear sRGB, each 0..1 (what a renderer wants). */
  readonly linear: [number, number, number];
  /** 0 (clear) … 1 (opaque) from suspended solids. */
  readonly turbidity: number;
}

const T = new Float64Array(N_LAMBDA);
const xyz = new Float64Array(3);
const turb = new Float64Array(5);
const tint = new Float64Array(3);

/** Linear RGB (out[0..2]) and turbidity (returned) of a speciation; allocates nothing. */
export function speciationColourInto(
  spec: Speciation,
  pathLength_m: number,
  out: Float64Array | number[],
  suspended_mol?: ArrayLike<number>,
): number {
  transmittance(spec.species_M, pathLength_m, T);
  transmittanceToXYZ(T, xyz);
  xyzToLinearSrgb(xyz, out);
  turbidity(suspended_mol ?? spec.solids_mol, spec.volume_L, pathLength_m, turb);
  if (turb[0] > 0) {
    // the scattered light crosses the liquid too: its colour over the scattered light's path
    const f = scatterPathFraction(turb[4]);
    if (f < 1) {
      transmittance(spec.species_M, pathLength_m * f, T);
      transmittanceToXYZ(T, xyz);
      xyzToLinearSrgb(xyz, tint);
    } else {
      tint[0] = out[0];
      tint[1] = out[1];
      tint[2] = out[2];
    }
    blendTurbidity(out, turb, tint);
  }
  return turb[0];
}

/** Colour of a speciation; `suspended_mol` (e.g. Sediment.suspended_mol) defaults to all solids. */
export function speciationColour(spec: Speciation, pathLength_m: number, suspended_mol?: ArrayLike<number>): ColourResult {
  const linear: [number, number, number] = [0, 0, 0];
  const t = speciationColourInto(spec, pathLength_m, linear, suspended_mol);
  return { hex: linearToHex(linear[0], linear[1], linear[2]), linear, turbidity: t };
}

export interface SolutionColourOptions {
  /** Reuse a speciation already computed for this solution. */
  readonly speciation?: Speciation;
  /** Suspended solid amounts (mol); defaults to every precipitated solid. */
  readonly suspended_mol?: ArrayLike<number>;
}

/** The colour of `solution` seen through `pathLength_m` metres of it. */
export function solutionColour(solution: Solution, pathLength_m: number, opts: SolutionColourOptions = {}): ColourResult {
  const spec = opts.speciation ?? speciate(solution);
  return speciationColour(spec, pathLength_m, opts.suspended_mol);
}
