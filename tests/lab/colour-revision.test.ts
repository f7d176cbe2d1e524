// The view re-reads a glass's colour cells only when they can have changed (the browser
// budget): the lattices' revision (src/liquid/mixing.ts) and the chemistry colourer's revision
// (src/lab/container-chemistry.ts) stay put while a glass sits still and even, and move when
// liquid arrives, diffuses, or its chemistry changes the colour. The display passes are checked
// against the per-cell API they stand for (the plane's colourAt at each row's height).
import { describe, expect, it } from 'vitest';
import { LiquidColours } from '../../src/view/liquid-colours';
import { runOf } from './helpers';

function bench() {
  return runOf({
    title: 'revision',
    until_s: 60,
    containers: [
      { id: 'B', preset: 'beaker-250', position_mm: [0, 0, 0], contents: { mix: [{ solution: 'HCl', conc_M: 0.01, volume_mL: 100 }, { solution: 'phenolphthalein', volume_mL: 0.2 }] } },
      { id: 'S', preset: 'beaker-100', position_mm: [200, 0, 0], contents: { solution: 'CuSO4', conc_M: 0.1, volume_mL: 60 } },
    ],
    droppers: [{ id: 'base', solution: 'NaOH', conc_M: 1 }],
    actions: [{ at_s: 2, drip: { from: 'base', into: 'B', drops: 3, interval_s: 0.2 } }],
  });
}

describe('colour revisions', () => {
  it('a still, even glass keeps its revisions, so the view skips it; a drop and its spreading move them', () => {
    const run = bench();
    run.runUntil(1);
    const still = run.world.containers.find((c) => c.id === 'S')!.mixing;
    const b = run.world.containers.find((c) => c.id === 'B')!.mixing;
    const view = new LiquidColours(b);
    const viewStill = new LiquidColours(still);
    const r0 = still.revision;
    const c0 = still.colourer!.revision!();
    const b0 = b.revision;
    run.runUntil(1.9);
    expect(still.revision, 'nothing reached the copper sulfate').toBe(r0);
    expect(still.colourer!.revision!()).toBe(c0);
    expect(b.revision, 'nor the acid, before the drops').toBe(b0);
    expect(viewStill.update(), 'the view skips a glass that did not change').toBe(false);
    expect(view.update()).toBe(false);
    run.runUntil(2.5);
    expect(b.revision, 'the drops arrived and spread').toBeGreaterThan(b0);
    expect(view.update(), 'the view re-reads it').toBe(true);
    expect(view.update(), 'and not again until it changes').toBe(false);
    run.runUntil(2.6);
    expect(view.update(), 'the pink flash spreads every step').toBe(true);
    expect(still.revision).toBe(r0);
  });

  it('mixedness read twice in a step is the same number as a fresh pass over the lattices', () => {
    const run = bench();
    run.runUntil(2.4);
    const b = run.world.containers.find((c) => c.id === 'B')!.mixing;
    const first = b.mixedness();
    const fresh = Math.min(b.surface.mixedness(), b.plane.mixedness());
    expect(b.mixedness()).toBe(first);
    expect(first).toBe(fresh);
    expect(first).toBeLessThan(1);
    run.step();
    expect(b.mixedness()).toBe(Math.min(b.surface.mixedness(), b.plane.mixedness()));
  });

  it('the plane pass shows at each row what the plane shows at that height, and the rows above the liquid repeat the top one', () => {
    const run = bench();
    run.runUntil(2.5);
    const m = run.world.containers.find((c) => c.id === 'B')!.mixing;
    const pl = m.plane;
    expect(pl.rows).toBeLessThan(pl.maxRows);
    const out = new Float32Array(3 * pl.columns * pl.maxRows);
    m.planeColours(out);
    const cc = new Float64Array(m.channels);
    const rgb = new Float32Array(3);
    m.colourer!.begin!();
    let pinkish = 0;
    for (let r = 0; r < pl.maxRows; r++) {
      const h = (Math.min(r, pl.rows - 1) + 0.5) * pl.rowHeight;
      for (let col = 0; col < pl.columns; col++) {
        pl.colourAt(pl.columnOffset(col), h, cc);
        m.colourer!.cell(cc, rgb, 0);
        const o = 3 * (col + pl.columns * r);
        for (let k = 0; k < 3; k++) expect(out[o + k]).toBeCloseTo(rgb[k], 6);
        if (rgb[1] < 0.9 * rgb[0]) pinkish++;
      }
    }
    expect(pinkish, 'the drop shows as pink somewhere on the plane').toBeGreaterThan(0);
  });

  it('a pass read in parts over several frames gives the same textures as one read, uploaded only once complete', () => {
    const run = bench();
    run.runUntil(2.5);
    const m = run.world.containers.find((c) => c.id === 'B')!.mixing;
    const whole = new LiquidColours(m);
    const parts = new LiquidColours(m);
    run.step();
    expect(whole.update()).toBe(true);
    const v0 = parts.surfaceTex.version;
    const cells = m.surface.nx * m.surface.nz + m.plane.columns * m.plane.maxRows;
    let frames = 0;
    let read = 0;
    do {
      const n = parts.read(300);
      expect(n).toBeGreaterThan(0);
      read += n;
      frames++;
      if (parts.reading) expect(parts.surfaceTex.version, 'no half-read texture is uploaded').toBe(v0);
    } while (parts.reading);
    expect(frames).toBeGreaterThan(3);
    expect(read).toBeGreaterThanOrEqual(cells);
    expect(parts.surfaceTex.version).toBe(v0 + 1);
    expect(Array.from(parts.surfaceTex.image.data as Uint8Array)).toEqual(Array.from(whole.surfaceTex.image.data as Uint8Array));
    expect(Array.from(parts.planeTex.image.data as Uint8Array)).toEqual(Array.from(whole.planeTex.image.data as Uint8Array));
    expect(parts.read(300), 'then nothing until the glass changes').toBe(0);
  });
});
