// Melting (docs/model.md "Beyond the paper: solids in the liquid"): ice in warm water
// melts into water of the same mass — liquid volume + ice volume × 0.917 (its mass as water) is
// conserved to 1e-9, and the water primary's tracer with it; a cube's melt time against the closed
// form t = s·ρ·L/(2hφT) for a constant temperature and wetted fraction; in the lab, the glass cools
// by the heat balance m(L + c_p·T) = C·ΔT, through the heat channel.
import { describe, expect, it } from 'vitest';
import { parseExperimentValue } from '../../src/experiment/index';
import { ExperimentRun } from '../../src/lab/experiment-run';
import { RHO_CP } from '../../src/lab/heat';
import { ICE_DENSITY } from '../../src/liquid/solids/kinds';
import { LATENT_HEAT, MELT_H } from '../../src/liquid/solids/melt';
import { addBody, glassWorld, run } from './helpers';

/**
 * The time a cube of edge s (m) and density ρ takes to melt in liquid held at T (°C), a fraction φ
 * of it wetted, still: its edge shrinks at the constant rate ds/dt = −2hφT/(ρL), so t = s·ρ·L/(2hφT).
 */
const cubeMeltTime = (s: number, tempC: number, wetted = 1, rho = 917) => (s * rho * LATENT_HEAT) / (2 * MELT_H * wetted * tempC);

describe('ice melting in warm water', () => {
  it('conserves liquid volume + ice volume × 0.917, and the water tracer, to 1e-9', () => {
    const w = glassWorld({ temperature: 60 });
    const c = w.container('g');
    const b = addBody(w, 'ice', 'ice', 0.012, c.level - 0.004);
    const iceVolume = () => (b.mass > 0 ? b.size ** 3 : 0);
    const total0 = c.volume + iceVolume() * 0.917;
    const drift = new Float64Array(4);
    let worst = 0;
    run(w, 30, () => {
      const total = c.volume + iceVolume() * 0.917;
      worst = Math.max(worst, Math.abs(total - total0) / total0);
    });
    expect(b.melted).toBeGreaterThan(0.2 * ICE_DENSITY * 0.012 ** 3);
    expect(worst).toBeLessThan(1e-9);
    expect(Math.abs(w.totals().drift) / total0).toBeLessThan(1e-9);
    w.tracerDrift(drift);
    expect(Math.abs(drift[3]) / total0).toBeLessThan(1e-9);
    // the melt is water: the tracer of the water primary grew by the melt's volume
    expect(c.tracer[3]).toBeCloseTo(c.volume, 12);
  });

  it('melts away in about s·ρ·L/(2hφT) at a constant temperature', () => {
    const s = 0.01;
    const T = 50;
    const w = glassWorld({ temperature: T });
    const c = w.container('g');
    const b = addBody(w, 'ice', 'ice', s, c.level - 0.003);
    let phi = 0;
    let n = 0;
    let t = 0;
    run(w, 200, (time) => {
      if (b.mass > 0) {
        phi += b.fraction;
        n++;
        t = time;
      }
    });
    expect(b.mass).toBe(0);
    const closed = cubeMeltTime(s, T, phi / n);
    // the body moves a little relative to the liquid while it bobs: forced convection speeds it
    expect(t).toBeLessThan(closed * 1.02);
    expect(t).toBeGreaterThan(closed * 0.8);
  });
});

describe('in the lab', () => {
  it('the glass cools by the heat the melt took: m·(L + c_p·T) = C·ΔT', () => {
    const run = new ExperimentRun(
      parseExperimentValue(
        {
          containers: [{ id: 'glass', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { volume_mL: 150, solution: 'water' } }],
          solids: [{ id: 'ice', kind: 'ice', size_mm: 20 }],
          actions: [{ at_s: 0.2, drop_solid: { solid: 'ice', into: 'glass' } }],
          until_s: 30,
        },
        'melt.json',
      ),
    );
    run.runUntil(30);
    const r = run.report();
    const melted_g = r.solids.ice.melted_mL;
    expect(melted_g).toBeGreaterThan(0.3);
    expect(r.solids.ice.in).toBe('glass');
    const T = r.containers.glass.temperature_C ?? Number.NaN;
    // heat taken from the liquid (25 °C, cooled slightly, room exchange negligible over 30 s)
    const Tm = (25 + T) / 2;
    const q = melted_g * 1e-3 * (LATENT_HEAT + (RHO_CP / 1000) * Tm);
    const dT = q / (RHO_CP * r.containers.glass.volume_mL * 1e-6);
    expect(25 - T).toBeGreaterThan(dT * 0.9);
    expect(25 - T).toBeLessThan(dT * 1.1);
    expect(Math.abs(r.totals.drift_mL)).toBeLessThan(1e-9 * 170);
  });
});
