// Drag (docs/model.md "Beyond the paper: solids in the liquid"): the terminal speed of a
// sphere sinking through water, measured in the model, against Stokes' law at small Reynolds
// number and Newton's quadratic drag (C_D = 0.44) at large, within 20 %.
import { describe, expect, it } from 'vitest';
import { KIND_INFO, LIQUID_DENSITY, LIQUID_VISCOSITY } from '../../src/liquid/solids/kinds';
import { NEWTON_CD } from '../../src/liquid/solids/drag';
import { addBody, glassWorld, run } from './helpers';

/** Stokes' terminal speed of a sphere, m/s: g d²(ρ_s − ρ)/(18μ). */
const stokesTerminal = (d: number, rhoS: number, g = 9.81) => (g * d * d * (rhoS - LIQUID_DENSITY)) / (18 * LIQUID_VISCOSITY);
/** Newton's terminal speed of a sphere, m/s: √(4 g d (ρ_s − ρ)/(3 C_N ρ)). */
const newtonTerminal = (d: number, rhoS: number, g = 9.81) => Math.sqrt((4 * g * d * (rhoS - LIQUID_DENSITY)) / (3 * NEWTON_CD * LIQUID_DENSITY));
/** The Reynolds number ρ|u|d/μ. */
const reynolds = (u: number, d: number) => (LIQUID_DENSITY * Math.abs(u) * d) / LIQUID_VISCOSITY;

function terminal(kind: 'marble' | 'zinc', d: number, seconds: number): number {
  // a tall column of water: 0.6 m deep
  const w = glassWorld({ radius: 0.05, height: 0.7, volume: Math.PI * 0.05 * 0.05 * 0.6 });
  const c = w.container('g');
  const b = addBody(w, kind, kind, d, c.level - 0.01);
  let vMax = 0;
  run(w, seconds, () => {
    if (b.position.y > 0.05) vMax = Math.max(vMax, -b.velocity.y);
  });
  return vMax;
}

describe('terminal speed of a sinking sphere', () => {
  it('a 3 mm zinc granule: Newton drag (Re ≈ 2000)', () => {
    const v = terminal('zinc', 0.003, 1.5);
    const closed = newtonTerminal(0.003, KIND_INFO.zinc.density);
    expect(reynolds(closed, 0.003)).toBeGreaterThan(1000);
    expect(Math.abs(v - closed) / closed).toBeLessThan(0.2);
  });

  it('a 50 µm marble grain: Stokes drag (Re ≈ 0.1)', () => {
    const v = terminal('marble', 50e-6, 3);
    const closed = stokesTerminal(50e-6, KIND_INFO.marble.density);
    expect(reynolds(closed, 50e-6)).toBeLessThan(0.2);
    expect(Math.abs(v - closed) / closed).toBeLessThan(0.2);
  });
});
