// Solids in the liquid: AgNO3 poured into NaCl gives white AgCl that settles over
// tens of seconds and that stirring lifts again; ammonia dripped into CuSO4 gives pale blue
// Cu(OH)2 first and the deep blue ammine complex in excess.
import { describe, expect, it } from 'vitest';
import { runOf } from './helpers';

const mg = (o: unknown, id: string) => ((o as Record<string, number>)[id] ?? 0);

describe('precipitates', () => {
  it('AgNO3 + NaCl: white AgCl, settling over tens of seconds, stirred up again', () => {
    const run = runOf({
      title: 'agcl',
      until_s: 80,
      containers: [
        { id: 'salt', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { solution: 'NaCl', conc_M: 0.1, volume_mL: 80 } },
        { id: 'silver', shape: { kind: 'test-tube', inner_radius_mm: 8, height_mm: 150 }, position_mm: [-90, 0, 60], contents: { solution: 'AgNO3', conc_M: 0.1, volume_mL: 10 } },
      ],
      actions: [
        { at_s: 0.5, pour: { from: 'silver', into: 'salt', tilt_deg: 125, for_s: 3 } },
        { at_s: 60, stir: { in: 'salt', turns_per_s: 1.5, direction: 'ccw', radius_mm: 18, for_s: 6 } },
      ],
    });
    run.runUntil(6);
    let r = run.report().containers.salt;
    const agcl = mg(r.solids_mg, 'AgCl');
    expect(agcl).toBeGreaterThan(50); // ≤ 1 mmol AgCl = 143 mg
    expect(r.turbidity as number).toBeGreaterThan(0.5);
    const [R, G, B] = hexRgb(r.color);
    expect(Math.min(R, G, B)).toBeGreaterThan(0.6); // white, not coloured
    expect(Math.max(R, G, B) - Math.min(R, G, B)).toBeLessThan(0.1);
    const settled6 = mg(r.solids_settled_mg, 'AgCl');
    run.runUntil(16);
    const settled16 = mg(run.report().containers.salt.solids_settled_mg, 'AgCl');
    run.runUntil(56);
    r = run.report().containers.salt;
    const settled56 = mg(r.solids_settled_mg, 'AgCl');
    // first-order settling with τ of tens of seconds: partly settled after 10 s, mostly after 50 s
    expect(settled6 / agcl).toBeLessThan(0.3);
    expect(settled16 / agcl).toBeGreaterThan(0.2);
    expect(settled16 / agcl).toBeLessThan(0.75);
    expect(settled56 / agcl).toBeGreaterThan(0.8);
    run.runUntil(65);
    const stirred = run.report().containers.salt;
    expect(mg(stirred.solids_settled_mg, 'AgCl') / agcl).toBeLessThan(0.2);
    expect(stirred.turbidity as number).toBeGreaterThan(0.5);
  }, 60_000);

  it('CuSO4 + NH3: pale blue Cu(OH)2 first, deep blue Cu(NH3)4 2+ in excess', () => {
    const run = runOf({
      title: 'copper ammine',
      until_s: 30,
      containers: [{ id: 'T', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { solution: 'CuSO4', conc_M: 0.1, volume_mL: 10 } }],
      droppers: [{ id: 'nh3', solution: 'NH3', conc_M: 6, drop_mL: 0.05 }],
      actions: [
        { at_s: 0.5, drip: { from: 'nh3', into: 'T', drops: 8, interval_s: 0.1 } },
        { at_s: 5, drip: { from: 'nh3', into: 'T', drops: 200, interval_s: 0.05 } },
        { at_s: 8, stir: { in: 'T', turns_per_s: 1.5, direction: 'cw', radius_mm: 10, for_s: 10 } },
      ],
    });
    const before = run.report().containers.T;
    const [r0, , b0] = hexRgb(before.color);
    expect(b0).toBeGreaterThan(r0); // Cu2+ is blue
    run.runUntil(4);
    let r = run.report().containers.T;
    expect(mg(r.solids_mg, 'Cu(OH)2')).toBeGreaterThan(5);
    expect(r.turbidity as number).toBeGreaterThan(0.3);
    let [R, G, B] = hexRgb(r.color);
    expect(B).toBeGreaterThan(R); // pale blue
    expect(Math.max(R, G, B)).toBeGreaterThan(0.2);
    run.runUntil(30);
    r = run.report().containers.T;
    expect(mg(r.solids_mg, 'Cu(OH)2')).toBe(0);
    expect((r.species_mol_L as Record<string, number>)['Cu(NH3)4+2']).toBeGreaterThan(0.01);
    [R, G, B] = hexRgb(r.color);
    expect(B).toBeGreaterThan(2 * R); // deep royal blue (not near-black)
    expect(B).toBeGreaterThan(2 * G);
    expect(B).toBeGreaterThan(0.5);
  }, 60_000);
});

function hexRgb(hex: unknown): [number, number, number] {
  const h = String(hex);
  const lin = (i: number) => {
    const v = Number.parseInt(h.slice(i, i + 2), 16) / 255;
    return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  };
  return [lin(1), lin(3), lin(5)];
}
