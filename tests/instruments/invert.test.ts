// Inverting a stoppered volumetric flask: each inversion moves every lattice cell half
// way to the whole's mix, so n inversions leave 2⁻ⁿ of the unevenness (closed form), the lattices'
// sums equal the container's tracers before and after (conservation), and a probe at the bottom
// then reads the bulk's pH. A glass without a stopper is refused.
import { describe, expect, it } from 'vitest';
import { checkWorld } from '../../src/lab/assertions';
import { runOf } from '../lab/helpers';

const flask = { id: 'f', preset: 'vol-flask-100', position_mm: [0, 0, 0], contents: { solution: 'NaCl', conc_M: 0.01, volume_mL: 90 } };

function spread(run: ReturnType<typeof runOf>, channel: number): number {
  // the largest difference of a plane cell's concentration from the mean, on one tracer channel
  const m = run.world.container('f').mixing;
  const pl = m.plane;
  const mean = m.totalQ(channel) / m.totalP();
  const c = new Float64Array(pl.channels);
  let worst = 0;
  for (let r = 0; r < pl.rows; r++) {
    for (let col = 0; col < pl.columns; col++) {
      pl.colourAt(pl.columnOffset(col), (r + 0.5) * pl.rowHeight, c);
      worst = Math.max(worst, Math.abs(c[channel] - mean));
    }
  }
  return worst;
}

describe('invert', () => {
  it('mixes a stoppered flask: 2^-n of the unevenness after n inversions, totals kept', () => {
    const file = (times: number) => ({
      containers: [flask],
      droppers: [{ id: 'acid', solution: 'HCl', conc_M: 1 }],
      instruments: [{ id: 'meter', kind: 'ph-meter' }],
      actions: [{ at_s: 0.2, drip: { from: 'acid', into: 'f', drops: 4, interval_s: 0.1 } }, { at_s: 2, invert: { container: 'f', times } }],
      until_s: 2,
    });
    const run = runOf(file(8), { particleCapacity: 8000 });
    run.runUntil(2);
    const c = run.world.container('f');
    // the acid's primary is on the last channel the lattices carry (after it: the heat, well mixed)
    const L = run.model.primaries.latticeChannels;
    const ch = L - 1;
    const before = spread(run, ch);
    expect(before).toBeGreaterThan(1e-3);
    const m = c.mixing;
    m.blend(0.5);
    const after1 = spread(run, ch);
    // diffusion in the one step between is slow next to a half-way blend
    expect(after1 / before).toBeGreaterThan(0.45);
    expect(after1 / before).toBeLessThan(0.55);
    for (let k = 0; k < L; k++) expect(Math.abs(m.totalQ(k) * 1e-6 - c.tracer[k])).toBeLessThan(1e-12 * (1 + Math.abs(c.tracer[k])));
    expect(Math.abs(m.totalP() * 1e-6 - c.volume)).toBeLessThan(1e-15);
    expect(checkWorld(run.world)).toBeNull();
  });

  it('ten inversions leave the flask even: a probe at the bottom reads the bulk, where 20 s standing does not', () => {
    const read = (act: object) => {
      const run = runOf(
        {
          containers: [flask],
          droppers: [{ id: 'acid', solution: 'HCl', conc_M: 1 }],
          instruments: [{ id: 'meter', kind: 'ph-meter' }],
          actions: [{ at_s: 0.2, drip: { from: 'acid', into: 'f', drops: 4, interval_s: 0.1 } }, { at_s: 2, ...act }, { probe: { meter: 'meter', in: 'f', for_s: 2, at_mm: [0, 3] } }],
        },
        { particleCapacity: 8000 },
      );
      run.runUntil(run.untilS);
      expect(checkWorld(run.world)).toBeNull();
      const r = run.report();
      return { mixedness: r.containers.f.mixedness, off: Math.abs(r.instruments.ph_meters.meter.local_pH! - r.containers.f.pH!) };
    };
    const inverted = read({ invert: { container: 'f', times: 10 } });
    const standing = read({ wait: { for_s: 20 } });
    expect(inverted.mixedness).toBeGreaterThan(0.9999);
    expect(inverted.off).toBeLessThan(0.01);
    expect(standing.off).toBeGreaterThan(0.03);
  });

  it('a glass without a stopper is not inverted', () => {
    const run = runOf({ containers: [{ id: 'b', preset: 'beaker-100', position_mm: [0, 0, 0], contents: { volume_mL: 40 } }, { ...flask, id: 'e', position_mm: [120, 0, 0], contents: undefined }] });
    expect(run.model.invert('b')).toBe(false);
    expect(run.model.invert('e')).toBe(false);
    expect(run.model.invert('nope')).toBe(false);
  });
});
