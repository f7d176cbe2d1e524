// The pH standard buffers of the stockroom against their certified pH at 25 °C
// (NIST/IUPAC primary standards: Buck et al., Pure Appl. Chem. 74 (2002) 2169, Table 4):
// KHP 0.05 mol/kg 4.005, KH2PO4 + Na2HPO4 0.025 each 6.865, NaHCO3 + Na2CO3 0.025 each 10.012.
// The solver uses Davies activities: phthalate and phosphate land within 0.02; the carbonate
// buffer reads 0.15 low (its NaCO3⁻ ion pair, log K 1.27, with Davies at I ≈ 0.08), a known
// limit documented in docs/chemistry.md, so it is held to 0.2.
import { describe, expect, it } from 'vitest';
import { makeStock, speciate } from '../../src/chem';

const CERTIFIED: [string, number, number][] = [
  ['buffer-4.01', 4.005, 0.02],
  ['buffer-6.86', 6.865, 0.02],
  ['buffer-10.01', 10.012, 0.2],
];

describe('pH standard buffers', () => {
  it.each(CERTIFIED)('%s is at its certified pH %f within %f', (id, pH, tol) => {
    const r = speciate(makeStock(id, { volume_mL: 50 }));
    expect(r.status).toBe('ok');
    expect(Math.abs(r.pH - pH)).toBeLessThan(tol);
  });

  it.each(CERTIFIED)('%s buffers: 1 mL of 0.1 M HCl in 50 mL moves it by less than 0.15', (id) => {
    const s = makeStock(id, { volume_mL: 50 });
    const before = speciate(s).pH;
    s.add(makeStock('HCl', { volume_mL: 1 }));
    const after = speciate(s).pH;
    expect(before - after).toBeGreaterThan(0);
    expect(before - after).toBeLessThan(0.15);
  });
});
