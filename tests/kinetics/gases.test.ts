// Gases leaving the liquid (docs/kinetics.md): H2CO3 supersaturated 13× above its
// one-atmosphere solubility falls to it with the documented time constant — compared with the
// closed-form exponential of the documented law (TAU_BUBBLE_S, the surface two-film exchange,
// Sander's Henry constant) —; the elements of liquid + gas account stay constant; a run's
// channels are only those its primaries can feed.

import { describe, expect, it } from 'vitest';
import { SYSTEM } from '../../src/chem/index';
import { CO2_DEGAS, K_LIQUID_FILM, P_ATM, TAU_BUBBLE_S, henryConstant, HENRY } from '../../src/chem/kinetics/gases';
import { RATE_PROCESSES } from '../../src/chem/kinetics/index';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import type { LabModel } from '../../src/lab/lab-model';
import { runOf } from '../lab/helpers';

/** 0.45 mol/L of carbonate in excess strong acid: all of it H2CO3 (CO₂(aq)), 13× the 0.0334 M it holds under 1 atm of CO₂. */
function fizz(extra: unknown[] = [], actions: unknown[] = [], until_s = 30) {
  return runOf({
    title: 'fizz',
    until_s,
    containers: [
      { id: 'b', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { mix: [ { solution: 'Na2CO3', conc_M: 1, volume_mL: 45 }, { solution: 'HCl', conc_M: 2, volume_mL: 55 } ] } },
      ...extra,
    ],
    actions,
  });
}

/** Every element of the run (liquids, drops in flight, spilled, and each gas account), mol. */
function elementTotals(m: LabModel): Float64Array {
  const w = m.world;
  const K = w.tracers;
  const t = new Float64Array(K);
  w.tracerDrift(t);
  for (let k = 0; k < K; k++) t[k] += w.initialTracer[k] + w.sourcedTracer[k];
  const amounts = new Float64Array(SYSTEM.nComp);
  m.primaries.amountsOf(t, amounts, false);
  // each gas account, in the component basis (−ν of the process that released it)
  const rates = m.chemistry.rates!;
  for (const cc of m.chemistry.containers) {
    const k = cc.kinetics;
    if (!k) continue;
    for (let r = 0; r < rates.size; r++) {
      const g = rates.gasOf[r];
      if (g < 0 || rates.processOfGas(rates.gases[g]) !== r) continue;
      for (const [id, nu] of Object.entries(rates.processes[r].stoich)) amounts[SYSTEM.componentIndex.get(id)!] -= nu * k.gas_mol[g];
    }
  }
  const E = SYSTEM.elements.length;
  const out = new Float64Array(E);
  for (let j = 0; j < SYSTEM.nComp; j++) for (let e = 0; e < E; e++) out[e] += amounts[j] * SYSTEM.componentElements[j * E + e];
  return out;
}

describe('CO2 leaving carbonate + acid', () => {
  it('starts 13× above its solubility and falls to it as the closed-form exponential of the documented law', () => {
    const run = fizz();
    const m = run.model;
    const cc = m.chemistry.container('b');
    cc.sync();
    const c0 = cc.speciation.concentration('H2CO3');
    const cb = henryConstant(HENRY[0], 298.15) * P_ATM * 1e-3;
    expect(cb).toBeCloseTo(0.0334, 3); // Sander: 3.3e-4 mol/(m³ Pa) × 101325 Pa
    expect(c0 / cb).toBeGreaterThan(12);
    expect(c0 / cb).toBeLessThan(14);
    // the closed form: dc/dt = −(c − c_b)/τ_b − k_s (c − c_air), k_s = K_L·A/V, while c > c_b
    const c = m.world.container('b');
    const rs = c.shape.profile.radiusAt(c.level);
    const A = Math.PI * rs * rs;
    const KL = CO2_DEGAS.surfaceK(298.15);
    expect(KL).toBeGreaterThan(0.99 * K_LIQUID_FILM); // the liquid film limits CO₂
    const ks = (KL * A) / c.volume;
    const ca = henryConstant(HENRY[0], 298.15) * HENRY[0].pAir_Pa * 1e-3;
    const k = 1 / TAU_BUBBLE_S + ks;
    const cInf = (cb / TAU_BUBBLE_S + ks * ca) / k;
    for (const t of [1, 3, 6, 10, 15]) {
      m.runUntil(t);
      cc.sync();
      const want = cInf + (c0 - cInf) * Math.exp(-k * t);
      const got = cc.speciation.concentration('H2CO3');
      expect(Math.abs(got - want) / (c0 - cb), `t = ${t} s: ${got} vs ${want}`).toBeLessThan(0.01);
    }
    m.runUntil(40);
    cc.sync();
    const end = cc.speciation.concentration('H2CO3');
    // at the liquid's own temperature (the gas leaving takes its heat of solution with it: heat.ts)
    const cbT = henryConstant(HENRY[0], 273.15 + cc.speciation.temperature_C) * P_ATM * 1e-3;
    expect(end / cbT).toBeGreaterThan(0.98);
    expect(end / cbT).toBeLessThan(1.02);
    // the gas counted: carbon that left = what the liquid lost
    const rep = m.report();
    const left = rep.containers.b.gas_mol!.CO2;
    expect(left).toBeCloseTo(0.045 - end * c.volume * 1e3 - cc.speciation.concentration('HCO3-') * c.volume * 1e3, 6);
    expect(rep.gas_mol.CO2).toBe(left);
    expect(rep.containers.b.bubbles_mL_s).toBeLessThan(0.01);
  });

  it('bubbles while above the solubility, at the rate the extent leaves (mL/s at 1 atm)', () => {
    const m = fizz().model;
    m.runUntil(2);
    const r = m.report().containers.b;
    expect(r.bubbles_mL_s!).toBeGreaterThan(10);
    expect(r.smell).toBeNull();
  });

  it('keeps every element of liquid + gas account (C, N, H, O, Na, Cl) to 1e-9 through a pour of acid onto carbonate and ammonia', () => {
    const run = runOf({
      title: 'pour',
      until_s: 14,
      containers: [
        { id: 'carb', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { mix: [ { solution: 'Na2CO3', conc_M: 1, volume_mL: 30 }, { solution: 'NH3', conc_M: 1, volume_mL: 20 } ] } },
        { id: 'acid', preset: 'beaker-100', position_mm: [-120, 0, 40], contents: { solution: 'HCl', conc_M: 2, volume_mL: 40 } },
        { id: 'amm', preset: 'beaker-100', position_mm: [130, 0, 40], contents: { solution: 'NH3', conc_M: 2, volume_mL: 50 } },
      ],
      actions: [ { at_s: 0.2, pour: { from: 'acid', into: 'carb', tilt_deg: 120, for_s: 3 } } ],
    });
    const m = run.model;
    expect(m.chemistry.rates!.processes.map((p) => p.id)).toEqual(['co2-degas', 'nh3-degas']);
    const e0 = elementTotals(m);
    const idx = (el: string) => SYSTEM.elements.indexOf(el);
    for (const t of [3, 6, 10, 14]) {
      m.runUntil(t);
      const e = elementTotals(m);
      for (const el of ['C', 'N', 'H', 'O', 'Na', 'Cl']) {
        const i = idx(el);
        expect(Math.abs(e[i] - e0[i]) / Math.abs(e0[i]), `${el} at ${t} s`).toBeLessThan(1e-9);
      }
    }
    const rep = m.report();
    expect(rep.gas_mol.CO2).toBeGreaterThan(0.005);
    expect(rep.containers.amm.gas_mol!.NH3).toBeGreaterThan(0);
    expect(rep.containers.amm.smell).toContain('ammonia');
  });
});

describe('channels', () => {
  it('the free bench (lab-default) carries only the channels its ammonia dropper and its marble, zinc and iron can feed', () => {
    const m = benchModel(freeBench());
    expect(m.primaries.list.some((p) => p.label === 'dropper-nh3')).toBe(true);
    // marble (CaCO3) on the bench can free CO2 into acid; zinc and the iron nail can meet acid or Cu2+
    expect(m.primaries.channels.filter((c) => c.name.startsWith('extent:')).map((c) => c.name).sort()).toEqual(
      ['extent:co2-degas', 'extent:iron-acid', 'extent:iron-copper', 'extent:marble-acid', 'extent:nh3-degas', 'extent:zinc-acid', 'extent:zinc-copper'],
    );
  });

  it('a run without carbonate or ammonia has none; one with ammonia only the NH3 one', () => {
    const salt = runOf({ title: 's', containers: [ { id: 'a', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'NaCl', volume_mL: 20 } } ] });
    expect(salt.model.chemistry.rates!.size).toBe(0);
    const amm = runOf({ title: 'n', containers: [ { id: 'a', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'NH3', volume_mL: 20 } } ] });
    expect(amm.model.chemistry.rates!.processes.map((p) => p.id)).toEqual(['nh3-degas']);
  });

  it('every registered process names known components and a unique id', () => {
    const ids = new Set<string>();
    for (const p of RATE_PROCESSES) {
      expect(ids.has(p.id), p.id).toBe(false);
      ids.add(p.id);
      for (const c of Object.keys(p.stoich)) expect(SYSTEM.componentIndex.has(c), `${p.id}: ${c}`).toBe(true);
    }
  });
});

describe('a delivery tube into limewater', () => {
  it('turns it milky (CaCO3), keeps C, Ca, H, O of liquids + gas, and lets the gas it cannot take into the air', () => {
    const run = fizz([{ id: 'lime', preset: 'test-tube', position_mm: [120, 0, 0], contents: { solution: 'limewater', volume_mL: 12 } }], [{ at_s: 0, gas_to: { from: 'b', into: 'lime', for_s: 20 } }]);
    const m = run.model;
    const e0 = elementTotals(m);
    m.runUntil(3);
    const early = m.report().containers.lime;
    // 12 mL of 0.020 M Ca(OH)2 holds 0.24 mmol Ca: up to 24 mg CaCO3
    expect(early.solids_mg.CaCO3).toBeGreaterThan(10);
    expect(early.turbidity).toBeGreaterThan(0.5);
    expect(early.bubbles_mL_s!).toBeGreaterThan(0);
    m.runUntil(25);
    const e = elementTotals(m);
    for (const el of ['C', 'Ca', 'H', 'O', 'Na', 'Cl']) {
      const i = SYSTEM.elements.indexOf(el);
      expect(Math.abs(e[i] - e0[i]) / Math.abs(e0[i]), el).toBeLessThan(1e-9);
    }
    expect(m.chemistry.tubeOf('b')).toBeNull();
    const rep = m.report();
    expect(rep.containers.b.gas_mol!.CO2).toBeGreaterThan(0); // after the tube came out, into the air again
    expect(rep.containers.lime.gas_mol!.CO2).toBeGreaterThan(0); // what the limewater could not take
  });

  it('a tube into itself or an unknown glass is refused', () => {
    const m = fizz().model;
    expect(m.setGasTube('b', 'b')).toBe(false);
    expect(m.setGasTube('b', 'nope')).toBe(false);
    expect(m.setGasTube('nope', 'b')).toBe(false);
  });
});

describe('the integrator', () => {
  it('never overshoots or goes negative at a huge step (dt 0.05 s), nor leaves NaN', () => {
    const run = runOf({ title: 'big dt', until_s: 20, containers: [ { id: 'b', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { mix: [ { solution: 'Na2CO3', conc_M: 1, volume_mL: 20 }, { solution: 'HCl', conc_M: 2, volume_mL: 25 } ] } } ] }, { dt: 0.05 });
    const m = run.model;
    const cc = m.chemistry.container('b');
    const cb = henryConstant(HENRY[0], 298.15) * P_ATM * 1e-3;
    let prev = Number.POSITIVE_INFINITY;
    for (let t = 0.5; t <= 20; t += 0.5) {
      m.runUntil(t);
      cc.sync();
      const c = cc.speciation.concentration('H2CO3');
      expect(Number.isFinite(c)).toBe(true);
      expect(c).toBeLessThanOrEqual(prev * (1 + 1e-9));
      expect(c / cb).toBeGreaterThan(0.9); // the fizz stops at the solubility, not below it
      prev = c;
      const a = cc.amounts();
      for (let j = 0; j < a.length; j++) if (SYSTEM.componentIds[j] !== 'H+') expect(a[j]).toBeGreaterThanOrEqual(0);
    }
    expect(m.world.nanCount()).toBe(0);
  });
});

describe('reset', () => {
  it('a reset bench has released no gas and fizzes again as at the start', () => {
    const m = fizz().model;
    m.runUntil(2);
    const first = m.report().containers.b.gas_released_mol!.CO2;
    expect(first).toBeGreaterThan(0);
    m.reset();
    expect(m.report().containers.b.gas_released_mol!.CO2).toBe(0);
    expect(m.report().gas_mol.CO2).toBe(0);
    m.runUntil(m.time + 2);
    // the same fizz again (within 1 %: the solver's warm start and the throttle's phase differ after a reset)
    const again = m.report().containers.b.gas_released_mol!.CO2;
    expect(Math.abs(again - first) / first).toBeLessThan(0.01);
  });
});

describe('the tube as an input', () => {
  it('is recorded (op 13) and a replay leads the ammonia the same way, to the same bits', async () => {
    const { ActionRecorder } = await import('../../src/lab/action-log');
    const { parseActionLog, replay } = await import('../../src/lab/replay');
    const model = benchModel(freeBench());
    const rec = new ActionRecorder(model, 3, 'desktop');
    const glasses = model.world.containers.filter((c) => c.volume > 0).map((c) => c.id);
    // ammonia from its dropper into one glass; a tube from it into another
    const drops = model.droppers.get('dropper-nh3')!;
    const [from, into] = glasses;
    const top = model.world.container(from);
    expect(model.setPose('dropper-nh3', top.toWorld({ x: 0, y: top.shape.profile.height + 0.02, z: 0 } as never, top.position.clone()), drops.orientation)).toBe(true);
    for (let i = 0; i < 20; i++) {
      model.drop('dropper-nh3');
      model.advance(1 / 12);
    }
    expect(model.setGasTube(from, into)).toBe(true);
    for (let f = 0; f < 60; f++) model.advance(1 / 12);
    const log = rec.data();
    expect(log.frames.some((fr) => fr.slice(1).some((op) => Array.isArray(op) && op[0] === 13))).toBe(true);
    const r = replay(parseActionLog(JSON.stringify(log)));
    expect(r.violation).toBeNull();
    expect(r.bitIdentical).toBe(true);
    expect(r.model.chemistry.tubeOf(from)).toBe(into);
    expect(r.model.report().containers[into].gas_mol).toEqual(model.report().containers[into].gas_mol);
  }, 120_000);
});

describe('snapshots', () => {
  it('a saved and restored bench keeps its gas accounts (JSON round trip)', () => {
    const m = fizz().model;
    m.runUntil(3);
    const before = m.report();
    const snap = JSON.parse(JSON.stringify(m.snapshot()));
    expect(snap.gas.b.CO2[1]).toBe(before.containers.b.gas_released_mol!.CO2);
    m.runUntil(6);
    m.restore(snap);
    const after = m.report();
    expect(after.containers.b.gas_mol).toEqual(before.containers.b.gas_mol);
    expect(after.containers.b.gas_released_mol).toEqual(before.containers.b.gas_released_mol);
    expect(after.gas_mol).toEqual(before.gas_mol);
    // a malformed entry restores as nothing released
    snap.gas.b.CO2 = ['x', -1];
    m.restore(snap);
    expect(m.report().containers.b.gas_released_mol!.CO2).toBe(0);
  });
});
