// Transmitted colour against colour-science (goldens from scripts/golden/colour_golden.py).
import { describe, expect, it } from 'vitest';
import {
  N_LAMBDA,
  SPECTRA,
  Solution,
  encodeSrgb,
  lambdaAt,
  sampleBands,
  solutionColour,
  transmittanceToXYZ,
  xyzToLinearSrgb,
} from '../../src/chem';
import golden from '../fixtures/chem/colour-golden.json';

describe('colour pipeline vs colour-science (CIE 1931 2°, D65)', () => {
  for (const c of golden.cases) {
    it(`${c.species} ${c.conc_M} M, ${c.path_cm} cm`, () => {
      // the fixture's bands are the database's bands (drift guard)
      expect(SPECTRA[c.species]).toEqual(c.bands);
      const eps = sampleBands(c.bands);
      const T = new Float64Array(N_LAMBDA);
      for (let k = 0; k < N_LAMBDA; k++) T[k] = 10 ** (-eps[k] * c.conc_M * c.path_cm);
      const xyz = [0, 0, 0];
      transmittanceToXYZ(T, xyz);
      for (let i = 0; i < 3; i++) expect(Math.abs(xyz[i] - c.XYZ[i])).toBeLessThan(0.004);
      const lin = [0, 0, 0];
      xyzToLinearSrgb(xyz, lin);
      for (let i = 0; i < 3; i++) {
        const want = Math.min(1, Math.max(0, c.srgb[i]));
        expect(Math.abs(encodeSrgb(lin[i]) - want)).toBeLessThan(0.008);
      }
    });
  }

  it('clear water is white and the grid spans 380–780 nm', () => {
    expect(lambdaAt(0)).toBe(380);
    expect(lambdaAt(N_LAMBDA - 1)).toBe(780);
    const c = solutionColour(Solution.water(0.1), 0.05);
    expect(c.hex).toBe('#ffffff');
    expect(c.turbidity).toBe(0);
  });
});
