// A restored lab's chemistry is a function of the snapshot alone (lab-snapshot.ts: the chemistry
// is re-solved cold from the restored tracers, the temperature's fixed point from the room's).
// The same snapshot restored onto a fresh bench, onto the bench that saved it, and onto one that
// ran something else first, then run on the same inputs, must show the same equilibrium bit for
// bit: pH, species, solids, ionic strength, temperature, gases. That is what an autosave resumed,
// or a model restarted from its last snapshot, relies on. (The liquid's waves and colour
// lattices are not in a snapshot, so only the chemistry is compared here.)
import { describe, expect, it } from 'vitest';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import type { LabModel } from '../../src/lab/lab-model';
import { HOTPLATE } from '../../src/lab/layout';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

const q = new Quat();
const over = new Vec3(HOTPLATE.position[0], 0.14, HOTPLATE.position[2]);

/** acid dripped onto marble in the beaker on the hot plate */
function acidOnMarble(m: LabModel, steps: number): void {
  m.setPose('dropper-hcl', over, q);
  for (let s = 0; s < steps; s++) {
    if (s % 40 === 5) m.drop('dropper-hcl');
    m.step();
  }
}

function chemistry(m: LabModel): string {
  const r = m.report();
  const out: Record<string, unknown> = {};
  for (const [id, c] of Object.entries(r.containers)) {
    out[id] = [c.pH, c.species_mol_L, c.solids_mg, c.ionic_strength, c.temperature_C, c.chem_status, c.gas_mol, c.gas_released_mol, c.bubbles_mL_s];
  }
  return JSON.stringify({ out, gas: r.gas_mol, solids: r.solids });
}

describe('a restore', () => {
  it('gives the same chemistry whatever the bench ran before it', () => {
    const saver = benchModel(freeBench());
    saver.setPose('beaker-100', new Vec3(...HOTPLATE.position), q);
    saver.setHotplate(HOTPLATE.id, 300);
    saver.dropSolid('ice-1', 'beaker-250');
    saver.dropSolid('marble-chip', 'beaker-100');
    acidOnMarble(saver, 600);
    const snap = JSON.parse(JSON.stringify(saver.snapshot(new Date(0))));
    // another history: silver nitrate into the salt, the other ice cube into the copper
    const other = benchModel(freeBench());
    other.setPose('dropper-agno3', new Vec3(0.12, 0.2, -0.16), q);
    other.dropSolid('ice-2', 'beaker-250');
    for (let s = 0; s < 300; s++) {
      if (s % 30 === 1) other.drop('dropper-agno3');
      other.step();
    }
    const fresh = benchModel(freeBench());
    const runs = [saver, other, fresh];
    for (const m of runs) m.restore(snap);
    const restored = runs.map(chemistry);
    for (const m of runs) acidOnMarble(m, 600);
    const after = runs.map(chemistry);
    // the scene did what the test is about: the beaker on the plate is warm and gives off CO₂
    const r = saver.report();
    expect(r.containers['beaker-100'].temperature_C).toBeGreaterThan(25.2);
    expect(r.containers['beaker-100'].gas_released_mol?.CO2).toBeGreaterThan(0);
    expect(r.containers['tube-1'].solids_mg.AgCl).toBeUndefined();
    expect(restored[1]).toBe(restored[0]);
    expect(restored[2]).toBe(restored[0]);
    expect(after[1]).toBe(after[0]);
    expect(after[2]).toBe(after[0]);
  }, 120_000);
});
