// Chemistry benchmark cases: equilibrium solves (cold and warm-started after a drop), the
// colour of a speciation, and local-colour LUT lookups. Target: a warm re-solve of a
// typical 5–10 component mixture well within a frame (< 0.2 ms).
import type { BenchCase } from './case';
import { MixtureColourLUT, SYSTEM, Speciation, Speciator, makeStock, speciationColourInto, type Solution } from '../src/chem';
import { MNO4_FE2 } from '../src/chem/kinetics/redox';

/** A 9-component beaker: copper ammine with chloride, iodide traces, phenolphthalein, partly neutralised acid. */
function beaker(): Solution {
  return makeStock('CuSO4', { volume_mL: 10, conc_M: 0.05 })
    .add(makeStock('NH3', { volume_mL: 10, conc_M: 1 }))
    .add(makeStock('HCl', { volume_mL: 5, conc_M: 0.1 }))
    .add(makeStock('NaOH', { volume_mL: 2, conc_M: 0.1 }))
    .add(makeStock('KI', { volume_mL: 0.05, conc_M: 1e-3 }))
    .add(makeStock('phenolphthalein', { volume_mL: 0.1 }));
}

export const chemCases: BenchCase[] = [
  {
    name: 'chem-solve-cold',
    frames: 300,
    setup() {
      const s = beaker();
      const solver = new Speciator();
      const out = new Speciation();
      return () => {
        solver.solve(s, out);
        if (!out.converged) throw new Error(`chem-solve-cold: ${out.message}`);
      };
    },
  },
  {
    name: 'chem-solve-warm',
    frames: 600,
    setup() {
      const s = beaker();
      const base = makeStock('NaOH', { volume_mL: 0.05, conc_M: 0.1 });
      const acid = makeStock('HCl', { volume_mL: 0.05, conc_M: 0.1 });
      const solver = new Speciator();
      const out = new Speciation();
      solver.solve(s, out);
      let n = 0;
      return () => {
        s.add(n++ % 2 === 0 ? base : acid); // a drop lands: contents changed, re-solve
        solver.solve(s, out, { warm: out });
        if (!out.converged) throw new Error(`chem-solve-warm: ${out.message}`);
      };
    },
  },
  {
    // a permanganate titration flask part way (Fe2+, Fe3+, Mn2+, sulfate, acid), a drop of
    // KMnO4 lands: the warm re-solve plus what the redox process costs per solve (rate + headroom)
    name: 'chem-solve-warm-redox',
    frames: 600,
    setup() {
      const s = makeStock('FeSO4', { volume_mL: 20, conc_M: 0.05 }).add(makeStock('KMnO4', { volume_mL: 5, conc_M: 0.02 }));
      const drop = makeStock('KMnO4', { volume_mL: 0.05, conc_M: 0.02 });
      const react = (sol: Solution, xi: number) => {
        for (const [id, nu] of Object.entries(MNO4_FE2.stoich)) sol.amounts_mol[SYSTEM.componentIndex.get(id) as number] += nu * xi;
      };
      react(s, s.amountOf('MnO4-'));
      const solver = new Speciator();
      const out = new Speciation();
      solver.solve(s, out);
      const st = { speciation: out, volume_L: s.volume_L, T_K: 298.15, surfaceArea_m2: 0.003, totals_mol: s.amounts_mol };
      return () => {
        s.add(drop);
        solver.solve(s, out, { warm: out });
        if (!out.converged) throw new Error(`chem-solve-warm-redox: ${out.message}`);
        st.volume_L = s.volume_L;
        MNO4_FE2.rate(st);
        react(s, MNO4_FE2.headroom(st)); // the drop reacts away (the flask stays before its end point)
        if (s.amountOf('Fe+2') < 1e-4) react(s, -s.amountOf('Fe+3') * 0.1); // keep it there over the frames
      };
    },
  },
  {
    // the same warm re-solve as the liquid's temperature moves (a cooling or heated
    // beaker): the constants recomputed by van 't Hoff every solve, the chemical enthalpy summed
    name: 'chem-solve-warm-T',
    frames: 600,
    setup() {
      const s = beaker();
      const base = makeStock('NaOH', { volume_mL: 0.05, conc_M: 0.1 });
      const acid = makeStock('HCl', { volume_mL: 0.05, conc_M: 0.1 });
      const solver = new Speciator();
      const out = new Speciation();
      solver.solve(s, out, { temperature_C: 40 });
      let n = 0;
      return () => {
        s.add(n % 2 === 0 ? base : acid);
        solver.solve(s, out, { warm: out, temperature_C: 40 + 0.2 * (n++ % 10) });
        if (!out.converged) throw new Error(`chem-solve-warm-T: ${out.message}`);
      };
    },
  },
  {
    name: 'chem-colour',
    frames: 600,
    setup() {
      const solver = new Speciator();
      const out = new Speciation();
      solver.solve(beaker(), out);
      const rgb = new Float64Array(3);
      return () => {
        speciationColourInto(out, 0.05, rgb);
      };
    },
  },
  {
    name: 'chem-lut-4096',
    frames: 300,
    setup() {
      const bulk = makeStock('HCl', { volume_mL: 25, conc_M: 0.1 }).add(makeStock('phenolphthalein', { volume_mL: 0.1 }));
      const drop = makeStock('NaOH', { volume_mL: 0.05, conc_M: 0.1 });
      const lut = new MixtureColourLUT([bulk, drop], { pathLength_m: 0.01 });
      lut.prefill();
      const f = new Float64Array(2);
      const out = new Float32Array(4096 * 4);
      return () => {
        for (let i = 0; i < 4096; i++) {
          f[1] = ((i * 2654435761) % 4096) / 4096; // a spread of local fractions
          f[0] = 1 - f[1];
          lut.lookup(f, out, i * 4);
        }
      };
    },
  },
];
