// Chemistry in the puddle (docs/model.md "Chemistry in the puddle"): base dropped on the
// bench makes a basic puddle; acid dropped on it reacts where it lands. The whole puddle's pH is
// compared with the closed form of a strong acid in excess over a strong base,
// pH = −log10((c_a V_a − c_b V_b)/(V_a + V_b)), within 0.1 (activity coefficients aside).
import { describe, expect, it } from 'vitest';
import { benchModel, freeBench } from '../../src/lab/bench-layout';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';

describe('the puddle has chemistry', () => {
  it('a drop of acid on spilled base reacts: the cell turns from basic to acidic, the mix matches the closed form', () => {
    const m = benchModel(freeBench());
    const spot = new Vec3(-0.2, 0.1, -0.08);
    const drip = (id: string, n: number) => {
      m.setPose(id, spot, new Quat());
      for (let i = 0; i < n; i++) {
        m.drop(id);
        m.runUntil(m.time + 0.25);
      }
      m.runUntil(m.time + 1.5);
    };
    drip('dropper-naoh', 20);
    const base = m.chemistry.puddle.pHAt(spot.x, spot.z);
    expect(base).not.toBeNull();
    expect(base!).toBeGreaterThan(12.5);
    drip('dropper-hcl', 30);
    const acid = m.chemistry.puddle.pHAt(spot.x, spot.z);
    expect(acid!).toBeLessThan(3);
    const r = m.report();
    const Vb = 20 * 0.05;
    const Va = 30 * 0.05;
    const closed = -Math.log10((0.1 * Va - 0.1 * Vb) / (Va + Vb));
    expect(r.puddle.volume_mL).toBeCloseTo(Va + Vb, 6);
    expect(Math.abs(r.puddle.pH! - closed)).toBeLessThan(0.1);
    expect(Math.abs(r.totals.drift_mL)).toBeLessThan(1e-9);
  });
});
