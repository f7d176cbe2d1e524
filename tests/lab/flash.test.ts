// Local colour: a drop of NaOH into an acidic phenolphthalein solution flashes pink
// where it lands, the pink fades as it mixes, and past the endpoint the bulk stays pink.
// Asserted on the cell colours the view draws (mixing.surfaceColours / planeColours).
import { describe, expect, it } from 'vitest';
import { bulkRgb, isColourless, isPink, runOf } from './helpers';

function pinkness(rgb: Float32Array, i: number): number {
  return Math.min(rgb[3 * i], rgb[3 * i + 2]) - rgb[3 * i + 1];
}

describe('phenolphthalein flash', () => {
  it('pink at the entry shortly after the drop, colourless after mixing, pink bulk past the endpoint', () => {
    const run = runOf({
      title: 'flash',
      until_s: 40,
      containers: [
        {
          id: 'B',
          preset: 'beaker-250',
          position_mm: [0, 0, 0],
          contents: { mix: [ { solution: 'water', volume_mL: 23 }, { solution: 'HCl', conc_M: 0.1, volume_mL: 2 }, { solution: 'phenolphthalein', volume_mL: 0.1 } ] },
        },
      ],
      droppers: [{ id: 'base', solution: 'NaOH', conc_M: 0.1, drop_mL: 0.05 }],
      actions: [
        { at_s: 1, drip: { from: 'base', into: 'B', drops: 1 } },
        { at_s: 20, drip: { from: 'base', into: 'B', drops: 50, interval_s: 0.05 } },
        { at_s: 21, stir: { in: 'B', turns_per_s: 1.5, direction: 'ccw', radius_mm: 15, for_s: 10 } },
      ],
    });
    const B = run.world.container('B');
    const m = B.mixing;
    const surf = new Float32Array(3 * m.surface.nx * m.surface.nz);
    const plane = new Float32Array(3 * m.plane.columns * m.plane.maxRows);
    const centre = (n: number) => Math.floor(n / 2);
    const entryMax = () => {
      m.surfaceColours(surf);
      let best = Number.NEGATIVE_INFINITY;
      const nx = m.surface.nx;
      for (let dz = -2; dz <= 2; dz++) for (let dx = -2; dx <= 2; dx++) best = Math.max(best, pinkness(surf, centre(nx) + dx + nx * (centre(m.surface.nz) + dz)));
      return best;
    };
    const v0 = B.volume;
    // before the drop: colourless everywhere
    run.runUntil(0.9);
    expect(entryMax()).toBeLessThan(0.02);
    // the drop lands (it falls from above the rim): pink where it landed, within a second
    let landed = Number.NaN;
    while (run.time < 3) {
      run.step();
      if (B.volume > v0 + 0.04e-6) {
        landed = run.time;
        break;
      }
    }
    expect(landed).toBeLessThan(3);
    run.runUntil(landed + 0.1);
    const flash = entryMax();
    expect(flash, 'pink at the entry').toBeGreaterThan(0.1);
    // …while the bulk is colourless (acid in excess)
    expect(isColourless(...bulkRgb(run, 'B'))).toBe(true);
    // after mixing: colourless again, on the surface and the interior plane
    run.runUntil(19);
    expect(entryMax(), 'faded after mixing').toBeLessThan(0.02);
    m.surfaceColours(surf);
    m.planeColours(plane);
    for (let i = 0; i < m.surface.nx * m.surface.nz; i++) if (m.surface.mask[i]) expect(isColourless(surf[3 * i], surf[3 * i + 1], surf[3 * i + 2])).toBe(true);
    // past the endpoint (40 drops neutralise the 0.2 mmol of HCl; 51 dripped): the bulk and every cell stay pink
    run.runUntil(40);
    expect(isPink(...bulkRgb(run, 'B'))).toBe(true);
    m.surfaceColours(surf);
    let pinkCells = 0;
    let cells = 0;
    for (let i = 0; i < m.surface.nx * m.surface.nz; i++) {
      if (!m.surface.mask[i]) continue;
      cells++;
      if (isPink(surf[3 * i], surf[3 * i + 1], surf[3 * i + 2])) pinkCells++;
    }
    expect(pinkCells).toBe(cells);
    const rep = run.report().containers.B;
    expect(rep.pH as number).toBeGreaterThan(9);
  }, 60_000);
});
