// Truer colours: the model's colours against measured spectra (colour-science
// CIELAB, tests/fixtures/chem/colour-reference.json from scripts/golden/colour_reference.py)
// and against textbook descriptions in words, judged by HSV hue ranges (tests/chem/hue.ts).
import { describe, expect, it } from 'vitest';
import { colouredSpecies } from '../../src/chem/absorbance';
import { scatterPathFraction } from '../../src/chem/turbidity';
import {
  N_LAMBDA,
  SPECIES_IDS,
  SPECTRA,
  SYSTEM,
  Solution,
  epsilonAt,
  makeStock,
  solutionColour,
  speciate,
  speciationColour,
  transmittance,
  transmittanceToXYZ,
} from '../../src/chem';
import ref from '../fixtures/chem/colour-reference.json';
import { type Lab, deltaE2000, hexToLab, xyzToLab } from './ciede2000';
import { hsv } from './hue';

const WHITE = (() => {
  const xyz = [0, 0, 0];
  transmittanceToXYZ(new Float64Array(N_LAMBDA).fill(1), xyz);
  return xyz;
})();

/** CIELAB of the model's transmitted colour (speciation → spectra → XYZ; no sRGB clipping). */
function modelLab(s: Solution, path_m: number): Lab {
  const spec = speciate(s);
  expect(spec.converged).toBe(true);
  const T = new Float64Array(N_LAMBDA);
  transmittance(spec.species_M, path_m, T);
  const xyz = [0, 0, 0];
  transmittanceToXYZ(T, xyz);
  return xyzToLab(xyz, WHITE);
}

const mix = (...xs: Solution[]) => xs.reduce((a, b) => Solution.mix(a, b));

describe('CIEDE2000 helper', () => {
  it('agrees with colour-science on the reference colours and small steps', () => {
    expect(ref.dE00_pairs.length).toBeGreaterThan(10);
    for (const p of ref.dE00_pairs) expect(deltaE2000(p.a as Lab, p.b as Lab)).toBeCloseTo(p.dE00, 3);
  });
});

describe('measured spectra (PhET Beer’s Law Lab, J. Chamberlain): ΔE₀₀ of the model', () => {
  for (const c of ref.cases) {
    it(`${c.stock} ${c.conc_M} M through ${c.path_cm} cm is within ΔE₀₀ 5 of the measured spectrum's colour (${c.hex})`, () => {
      const lab = modelLab(makeStock(c.stock, { volume_mL: 100, conc_M: c.conc_M }), c.path_cm / 100);
      const dE = deltaE2000(lab, c.Lab as Lab);
      expect(dE, `model Lab ${lab.map((v) => v.toFixed(1))} vs ${c.Lab}`).toBeLessThan(5);
    });
  }

  it('permanganate peaks near 2000 at 525 and 545 nm and is not transparent at 450 or 620 nm (as measured)', () => {
    const mn = SPECTRA['MnO4-'];
    const at = (l: number) => epsilonAt(mn, l);
    const meas = (l: number) => ref.spectra.KMnO4[(l - 380) / 5];
    for (const l of [450, 525, 545, 620]) expect(Math.abs(at(l) - meas(l)) / meas(l), `${l} nm`).toBeLessThan(0.1);
    expect(at(525)).toBeLessThan(2200); // not the 4200 of overlapping bands
    expect(at(535)).toBeLessThan(at(525)); // the vibronic dip between the two maxima
  });
});

describe('Beer’s law for copper sulfate (every Cu(II) species is coloured)', () => {
  for (const cl of [0.25, 2.5]) {
    it(`the same c × ℓ = ${cl} M·cm gives the same colour within ΔE₀₀ 2 from 0.05 to 0.5 M`, () => {
      const labs = [0.05, 0.1, 0.2, 0.5].map((c) => modelLab(makeStock('CuSO4', { volume_mL: 100, conc_M: c }), cl / c / 100));
      for (const lab of labs.slice(1)) expect(deltaE2000(labs[0], lab)).toBeLessThan(2);
      expect(Math.hypot(labs[0][1], labs[0][2]), 'visibly blue').toBeGreaterThan(5);
    });
  }

  it('CuSO4⁰, CuOH⁺, Cu₂(OH)₂²⁺, Fe₂(OH)₂⁴⁺, FeSO₄⁺ and every other complex of Cu²⁺, Fe³⁺ or Fe²⁺ absorb', () => {
    const coloured = colouredSpecies();
    for (const id of ['CuSO4', 'CuOH+', 'Cu2(OH)2+2', 'Fe2(OH)2+4', 'FeSO4+']) expect(coloured.has(id), id).toBe(true);
    const metals = new Set(['Cu+2', 'Fe+3', 'Fe+2'].map((m) => SYSTEM.componentIndex.get(m)));
    const rows = SYSTEM.speciesRows;
    let n = 0;
    for (let i = 0; i < SYSTEM.nSpecies; i++) {
      let hasMetal = false;
      for (let k = rows.start[i]; k < rows.start[i + 1]; k++) if (metals.has(rows.comp[k]) && rows.coef[k] > 0) hasMetal = true;
      if (!hasMetal) continue;
      const id = SPECIES_IDS[SYSTEM.nComp + i];
      n++;
      expect(coloured.has(id), `${id} has a spectrum`).toBe(true);
    }
    expect(n).toBeGreaterThan(15);
    // the dimer carries two Cu²⁺ chromophores
    expect(epsilonAt(coloured.get('Cu2(OH)2+2')!, 780)).toBeCloseTo(2 * epsilonAt(SPECTRA['Cu+2'], 780), 9);
  });
});

describe('band shapes: Gaussians in energy for the d–d and charge-transfer bands', () => {
  it('an energy band is at half height Γ/2 either side in wavenumber, so wider in nm on its red side', () => {
    const band = { lambdaMax_nm: 600, fwhm_cm1: 4000, epsilonMax_L_mol_cm: 50 };
    const nu0 = 1e7 / 600;
    expect(epsilonAt([band], 1e7 / (nu0 - 2000))).toBeCloseTo(25, 9);
    expect(epsilonAt([band], 1e7 / (nu0 + 2000))).toBeCloseTo(25, 9);
    expect(1e7 / (nu0 - 2000) - 600).toBeGreaterThan(600 - 1e7 / (nu0 + 2000));
  });

  it('the copper–ammine complex is a deep royal blue, not near-black (0.05 M through 5 cm)', () => {
    const s = mix(makeStock('CuSO4', { volume_mL: 50, conc_M: 0.1 }), makeStock('NH3', { volume_mL: 50, conc_M: 2 }));
    expect(speciate(s).concentration('Cu(NH3)4+2')).toBeGreaterThan(0.04);
    const c = solutionColour(s, 0.05);
    const { hue, sat, val } = hsv(c.hex);
    // CSS royalblue #4169e1 is 225°, blue 240°; violet starts near 260°
    expect(hue, c.hex).toBeGreaterThan(215);
    expect(hue, c.hex).toBeLessThan(255);
    expect(sat).toBeGreaterThan(0.6);
    expect(val, `${c.hex} is not near-black`).toBeGreaterThan(0.5);
    expect(modelLab(s, 0.05)[0]).toBeGreaterThan(10);
  });
});

describe('tails of the UV bands', () => {
  it('FeCl₃ solution is yellow-orange, not lemon (0.1 M through 5 cm: hue between orange 30° and 50°)', () => {
    // "FeCl₃ gives yellow-orange to brown solutions" (Greenwood & Earnshaw, ch. 25); lemon is ~55–60°
    const c = solutionColour(makeStock('FeCl3', { volume_mL: 100, conc_M: 0.1 }), 0.05);
    const { hue, sat } = hsv(c.hex);
    expect(hue, c.hex).toBeGreaterThan(30);
    expect(hue, c.hex).toBeLessThan(50);
    expect(sat).toBeGreaterThan(0.5);
  });

  it('iodine in KI (triiodide) and aqueous iodine are amber to brown (hue 15–45°), darker when stronger', () => {
    const lugol = (c: number) => solutionColour(makeStock('iodine', { volume_mL: 100, conc_M: c }), 0.05).hex;
    for (const c of [1e-3, 5e-3]) {
      const { hue, sat } = hsv(lugol(c));
      expect(hue, `${c} M ${lugol(c)}`).toBeGreaterThan(15);
      expect(hue, `${c} M ${lugol(c)}`).toBeLessThan(45);
      expect(sat).toBeGreaterThan(0.5);
    }
    expect(hsv(lugol(1e-2)).val).toBeLessThan(hsv(lugol(1e-3)).val);
    const i2 = solutionColour(Solution.fromAmounts(0.1, { I2: 1e-4 }), 0.05).hex; // 1 mM I₂ alone
    expect(hsv(i2).hue, i2).toBeGreaterThan(15);
    expect(hsv(i2).hue, i2).toBeLessThan(45);
  });

  it('the starch–iodine complex is blue-black', () => {
    // a starch test: 20 µM iodine in KI with starch (1 mM binding sites)
    const s = Solution.fromAmounts(0.1, { starch: 1e-4, I2: 2e-6, 'I-': 6e-6, 'K+': 6e-6 });
    const spec = speciate(s);
    expect(spec.concentration('starch-I3')).toBeGreaterThan(1e-5);
    const c = speciationColour(spec, 0.05);
    const lab = modelLab(s, 0.05);
    expect(lab[0], c.hex).toBeLessThan(40); // dark
    expect(lab[2], c.hex).toBeLessThan(-10); // and blue (b* < 0)
    const { hue } = hsv(c.hex);
    expect(hue, c.hex).toBeGreaterThan(200);
    expect(hue, c.hex).toBeLessThan(260);
    // the same iodine without starch is pale yellow
    const noStarch = solutionColour(Solution.fromAmounts(0.1, { I2: 2e-6, 'I-': 6e-6, 'K+': 6e-6 }), 0.05).hex;
    expect(hsv(noStarch).hue, noStarch).toBeLessThan(70);
  });
});

describe('turbidity: the scattered light crosses the coloured liquid too', () => {
  it('the scattered light’s path is the whole glass for a haze and 2ℓ/τ for a dense cloud', () => {
    expect(scatterPathFraction(0)).toBe(1);
    expect(scatterPathFraction(1e-6)).toBe(1);
    expect(scatterPathFraction(0.01)).toBeCloseTo(1 - 0.01 / 6, 5);
    expect(scatterPathFraction(50)).toBeCloseTo(2 / 50, 9);
    expect(scatterPathFraction(1e9)).toBeCloseTo(2e-9, 15);
    let prev = 1;
    for (let tau = 0.1; tau < 100; tau *= 1.5) {
      const f = scatterPathFraction(tau);
      expect(f).toBeLessThanOrEqual(prev);
      expect(f).toBeGreaterThan(0);
      prev = f;
    }
  });

  it('a little Cu(OH)₂ left in the deep-blue ammine does not paint the liquid the powder’s pale blue', () => {
    const ammine = mix(makeStock('CuSO4', { volume_mL: 50, conc_M: 0.1 }), makeStock('NH3', { volume_mL: 50, conc_M: 2 }));
    const spec = speciate(ammine);
    const clear = speciationColour(spec, 0.05);
    const suspended = new Float64Array(SYSTEM.nSolids);
    suspended[SYSTEM.solidIndex.get('Cu(OH)2')!] = 2e-5; // 20 µmol in 0.1 L: ~20 mg/L, τ ≈ 0.8
    const hazy = speciationColour(spec, 0.05, suspended);
    expect(hazy.turbidity).toBeGreaterThan(0.3);
    const powder = SYSTEM.solidColour[SYSTEM.solidIndex.get('Cu(OH)2')!];
    expect(deltaE2000(hexToLab(hazy.hex), hexToLab(clear.hex))).toBeLessThan(deltaE2000(hexToLab(hazy.hex), hexToLab(powder)) / 2);
    expect(hsv(hazy.hex).hue, hazy.hex).toBeGreaterThan(215);
  });

  it('in water a precipitate keeps its own colour (white AgCl, yellow PbI₂)', () => {
    const agcl = mix(makeStock('AgNO3', { volume_mL: 10 }), makeStock('NaCl', { volume_mL: 10 }));
    const c = solutionColour(agcl, 0.05);
    expect(c.turbidity).toBeGreaterThan(0.5);
    expect(hsv(c.hex).sat).toBeLessThan(0.05);
    const pbi2 = mix(makeStock('Pb(NO3)2', { volume_mL: 10 }), makeStock('KI', { volume_mL: 20 }));
    const y = hsv(solutionColour(pbi2, 0.05).hex);
    expect(y.hue).toBeGreaterThan(40);
    expect(y.hue).toBeLessThan(60);
  });
});
