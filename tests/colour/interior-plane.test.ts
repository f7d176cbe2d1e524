// The interior plane (MODEL.md §3 "Interior"): conservation, conservative resizing as the
// level moves, agreement with the surface lattice where they meet, and the side-face colour.
import { describe, expect, it } from 'vitest';
import { InteriorPlane } from '../../src/liquid/colour/interior-plane';
import { SurfaceLattice } from '../../src/liquid/colour/surface-lattice';
import { discMask, relErr } from './helpers';

const RED = [1, 0, 0];
const BLUE = [0, 0, 1];
const WHITE = [1, 1, 1];

function plane(level = 0.04): InteriorPlane {
  return new InteriorPlane({ radius: 0.03, columns: 20, rowHeight: 0.003, maxHeight: 0.09, channels: 3, level });
}

function sums(p: { totalP(): number; totalQ(k: number): number }): number[] {
  return [p.totalP(), p.totalQ(0), p.totalQ(1), p.totalQ(2)];
}

describe('interior plane', () => {
  it('conserves ΣP and ΣQ while diffusing and settles to the volume-weighted mean', () => {
    const p = plane();
    p.inject(-0.025, 0.002, 2, RED);
    p.inject(0.025, 0.035, 6, BLUE);
    const before = sums(p);
    let sub = 0;
    while (sub < 20_000) {
      p.step(1, 1e-4);
      sub += p.lattice.lastSubsteps;
    }
    const after = sums(p);
    for (let k = 0; k < 4; k++) expect(relErr(after[k], before[k])).toBeLessThan(1e-12);
    const out = [0, 0, 0];
    p.colourAt(0, 0.02, out);
    expect(out[0]).toBeCloseTo(0.25, 3);
    expect(out[2]).toBeCloseTo(0.75, 3);
  });

  it('keeps its sums as the level rises and falls, even in a flaring glass', () => {
    const p = plane(0.03);
    p.fill(1, WHITE);
    p.inject(0, 0.028, 10, RED);
    const before = sums(p);
    const flare = (h: number): number => 0.01 + h * 0.2;
    for (const level of [0.05, 0.08, 0.012, 0.0005, 0.09, 0.02]) {
      p.resize(level, flare);
      expect(p.rows).toBe(Math.max(1, Math.ceil(level / 0.003 - 1e-9)));
      const now = sums(p);
      for (let k = 0; k < 4; k++) expect(relErr(now[k], before[k])).toBeLessThan(1e-12);
    }
  });

  it('new rows on top take the colour of the liquid below them', () => {
    const p = plane(0.03);
    p.fill(1, WHITE);
    // colour the top row red on the left half only
    for (let c = 0; c < 10; c++) p.inject(p.columnOffset(c), 0.029, 20, RED);
    p.resize(0.045);
    const out = [0, 0, 0];
    p.colourAt(-0.02, 0.044, out);
    expect(out[1]).toBeLessThan(0.2);
    p.colourAt(0.02, 0.044, out);
    expect(out[1]).toBeCloseTo(1, 12);
  });

  it('couple() makes the plane top and the surface line above it agree, conserving ΣQ over both', () => {
    const n = 20;
    const d = 0.003;
    const s = new SurfaceLattice({ nx: n, nz: n, cell: d, layers: 2, channels: 3, mask: discMask(n, d, 0.03) });
    s.fill(1, RED);
    const p = plane(0.04);
    p.fill(3, BLUE);
    const total = (k: number): number => s.totalQ(k) + p.totalQ(k);
    const before = [0, 1, 2].map(total);
    const pBefore = [s.totalP(), p.totalP()];
    for (let i = 0; i < 30; i++) p.couple(s, 0.03, 0.03, 20, 1 / 90);
    for (let k = 0; k < 3; k++) expect(relErr(total(k), before[k])).toBeLessThan(1e-12);
    expect(s.totalP()).toBe(pBefore[0]);
    expect(p.totalP()).toBe(pBefore[1]);
    const top = [0, 0, 0];
    const surf = [0, 0, 0];
    for (let c = 2; c < 18; c++) {
      p.topColour(c, top);
      const ix = Math.floor((0.03 + p.columnOffset(c)) / d);
      s.colourAt(ix, 10, surf, 1);
      for (let k = 0; k < 3; k++) expect(Math.abs(top[k] - surf[k])).toBeLessThan(1e-2);
    }
    // the exchanged colour sits between the two: no overshoot
    expect(top[0]).toBeGreaterThan(0.2);
    expect(top[0]).toBeLessThan(0.8);
  });

  it('the side faces show a bilinear blend by offset and height', () => {
    const p = new InteriorPlane({ radius: 0.02, columns: 2, rowHeight: 0.01, maxHeight: 0.02, channels: 3, level: 0.02 });
    p.inject(-0.01, 0.005, 1, RED);
    p.inject(0.01, 0.005, 1, BLUE);
    p.inject(-0.01, 0.015, 1, RED);
    p.inject(0.01, 0.015, 1, BLUE);
    const out = [0, 0, 0];
    p.colourAt(0, 0.01, out);
    expect(out[0]).toBeCloseTo(0.5, 12);
    expect(out[2]).toBeCloseTo(0.5, 12);
    p.colourAt(-0.005, 0.01, out);
    expect(out[0]).toBeCloseTo(0.75, 12);
    p.colourAt(-1, Number.NaN, out);
    expect(out[0]).toBeCloseTo(1, 12);
  });

  it('liquid drawn off near the bottom carries the bottom colour', () => {
    const p = plane(0.03);
    p.fill(1, WHITE);
    p.inject(0, 0.001, 5, BLUE);
    const out = [0, 0, 0];
    const got = p.extract(0, 0.001, 1, out);
    expect(got).toBeCloseTo(1, 12);
    expect(out[2]).toBeCloseTo(1, 12);
    expect(out[0]).toBeCloseTo(1 / 6, 12);
  });
});
