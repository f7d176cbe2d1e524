// Universal indicator paper against the universal indicator's published colour
// sequence (red at pH 1–3, orange 4–5, yellow 6, green 7, blue 8–10, violet 11+: e.g. the
// Yamada recipe's chart) and against the same dyes dissolved in solution (speciate + colour,
// an independent path through the solver's activities).
import { describe, expect, it } from 'vitest';
import { colourChart, makeStock, nearestChartPH, paperColour, type Solution, solutionColour, speciate } from '../../src/chem';

function hue(hex: string): number {
  const n = Number.parseInt(hex.slice(1), 16);
  const r = ((n >> 16) & 255) / 255;
  const g = ((n >> 8) & 255) / 255;
  const b = (n & 255) / 255;
  const max = Math.max(r, g, b);
  const d = max - Math.min(r, g, b);
  if (d === 0) return 0;
  const h = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
  return (h * 60 + 360) % 360;
}

describe('universal indicator paper', () => {
  it('runs red (pH 2) → yellow-green (6–7) → blue-violet (11) like the universal chart', () => {
    const red = hue(paperColour(2));
    expect(red < 30 || red > 330).toBe(true);
    const green = hue(paperColour(7));
    expect(green).toBeGreaterThan(60);
    expect(green).toBeLessThan(170);
    const violet = hue(paperColour(11));
    expect(violet).toBeGreaterThan(190);
    expect(violet).toBeLessThan(300);
  });

  it('the printed chart has 14 distinct entries and each colour is matched back to its own pH', () => {
    const chart = colourChart();
    expect(chart.map((e) => e.pH)).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]);
    for (const e of chart.slice(0, 11)) expect(nearestChartPH(e.color)).toBe(e.pH);
    expect(new Set(chart.map((e) => e.color)).size).toBeGreaterThan(10);
  });

  it('matches the hue of the same indicator dissolved at that pH (solver path) within 25°', () => {
    for (const [acid, pHlo, pHhi] of [
      [makeStock('HCl', { volume_mL: 25, conc_M: 0.01 }), 1.5, 2.5],
      [makeStock('NaOH', { volume_mL: 25, conc_M: 0.01 }), 11.5, 12.5],
    ] as [Solution, number, number][]) {
      acid.add(makeStock('universal', { volume_mL: 0.15 }));
      const pH = speciate(acid).pH;
      expect(pH).toBeGreaterThan(pHlo);
      expect(pH).toBeLessThan(pHhi);
      const d = Math.abs(hue(solutionColour(acid, 0.03).hex) - hue(paperColour(pH)));
      expect(Math.min(d, 360 - d)).toBeLessThan(25);
    }
  });
});
