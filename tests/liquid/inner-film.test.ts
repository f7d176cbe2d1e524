// The inner wall's film above the liquid (docs/model.md "The inner film",
// src/liquid/films/inner-film.ts) against closed forms computed here: the Landau–Levich–Derjaguin
// thickness h₀ = 0.94 ℓ_c (μU/σ)^(2/3) the falling surface leaves, Jeffreys' thinning
// h = √(μx/(ρgt)) of the film that drains, its volume P·⅔·L^{3/2}·√(μ/(ρgt)); all of it back in
// the liquid when the level rises again; volume and tracers conserved; volumetric glass dry; a
// save keeps it.
import { describe, expect, it } from 'vitest';
import { preset } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { restoreWorld, snapshotWorld } from '../../src/liquid/snapshot';
import { LiquidWorld } from '../../src/liquid/world';
import { runOf } from '../lab/helpers';

const ML = 1e-6;
const MU = 1e-3;
const RHO = 1000;
const SIGMA = 0.072;

/** A cylinder-70 (R 35 mm, vertical wall) holding 300 mL with a solute (tracer 3, well mixed), drawn down to 30 mL at U m/s. */
function drawnDown(U: number) {
  const w = new LiquidWorld({ tracers: 4 });
  const c = w.addContainer({ id: 'J', shape: preset('cylinder-70'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 300 * ML });
  c.tracer[3] = 300 * ML * 0.5;
  w.initialTracer[3] += 300 * ML * 0.5;
  for (let s = 0; s < 12; s++) w.step();
  const R = 0.035;
  const area = Math.PI * R * R;
  const level0 = c.level;
  const out = new Float64Array(4);
  // remove liquid through the bottom (counted as drained) at U m/s of level
  const dt = w.dt;
  while (c.volume > 30 * ML + 1e-12) {
    out.fill(0);
    const v = Math.min(c.volume - 30 * ML, U * dt * area);
    c.withdraw(v, out, 0, 0);
    w.drained += v;
    w.drainedTracer[3] += out[3];
    c.updatePlane();
    w.step();
  }
  return { w, c, R, L: level0 - c.level, g: w.gravity };
}

describe('the inner film', () => {
  it('a surface falling at U leaves h₀ = 0.94 ℓ_c (μU/σ)^(2/3) on the wall (Landau–Levich–Derjaguin)', () => {
    for (const U of [0.02, 0.1]) {
      const { w, c, R, L, g } = drawnDown(U);
      const lc = Math.sqrt(SIGMA / (RHO * g));
      const h0 = 0.94 * lc * ((MU * U) / SIGMA) ** (2 / 3);
      const deposited = w.wet.innerFilms[0]!.deposited;
      // the wall the surface uncovered, 2πR·L (its rows are 7.9 mm, so whole rows: within a row's share)
      const expected = 2 * Math.PI * R * L * h0;
      expect(Math.abs(deposited - expected) / expected, `U ${U}`).toBeLessThan(0.15);
      expect(c.volume).toBeGreaterThan(0);
    }
  });

  it('drains by Jeffreys law: the film holds P·⅔·L^{3/2}·√(μ/(ρgt)) once it has forgotten h₀, and the rest is back in the liquid', () => {
    const { w, c, R, L, g } = drawnDown(0.7);
    const f = w.wet.innerFilms[0]!;
    const t0 = w.time;
    const v0 = c.volume;
    const onWall = () => f.film.totalVolume();
    const film0 = onWall();
    const at: number[] = [];
    for (const T of [3, 12]) {
      while (w.time - t0 < T - 1e-9) w.step();
      const jeff = 2 * Math.PI * R * (2 / 3) * L ** 1.5 * Math.sqrt(MU / (RHO * g * T));
      // Jeffreys holds where √(μx/(ρgT)) < h₀ (capped at 0.1 mm): over the whole wall by 3 s
      expect(Math.sqrt((MU * L) / (RHO * g * T))).toBeLessThan(1e-4);
      expect(Math.abs(onWall() - jeff) / jeff, `at ${T} s`).toBeLessThan(0.2);
      at.push(onWall());
    }
    // four times as long, half the film
    expect(at[0] / at[1]).toBeGreaterThan(1.7);
    expect(at[0] / at[1]).toBeLessThan(2.3);
    // what drained is in the glass, with its dye
    expect(c.volume - v0).toBeCloseTo(film0 - onWall(), 12);
    const t = w.totals();
    expect(Math.abs(t.drift) / t.initial).toBeLessThan(1e-12);
    expect(Math.abs(w.tracerDrift(new Float64Array(4))[3]) / w.initialTracer[3]).toBeLessThan(1e-12);
    // the solute went with it: the glass's concentration is the 0.5 it started at
    expect(c.tracer[3] / c.volume).toBeCloseTo(0.5, 9);
  });

  it('all of it goes back when the level rises over it again', () => {
    const { w, c } = drawnDown(0.2);
    const f = w.wet.innerFilms[0]!;
    expect(f.film.totalVolume()).toBeGreaterThan(0.05 * ML);
    const total = c.volume + f.film.totalVolume();
    // refill from a source to the top of the old level
    const conc = new Float64Array(4);
    for (let s = 0; s < 240 && c.volume < 300 * ML; s++) {
      w.emit(new Vec3(0, 0.12, 0), new Vec3(0, -0.5, 0), 1.2 * ML, conc);
      w.step();
    }
    for (let s = 0; s < 120; s++) w.step();
    // above the new level (a little over the old one) nothing is left but the film of the first rows, still draining
    let wet = 0;
    const ff = f.film;
    for (let j = 0; j < ff.ns; j++) for (let i = 0; i < ff.na; i++) if (ff.rowY[j] < c.level) wet += ff.vol[j * ff.na + i];
    expect(wet).toBe(0);
    expect(c.volume + ff.totalVolume() + w.particles.totalVolume()).toBeGreaterThan(total);
  });

  it('a save keeps the film; volumetric glass has none, so a burette reads what it delivered', () => {
    const { w } = drawnDown(0.2);
    const snap = JSON.parse(JSON.stringify(snapshotWorld(w)));
    const again = new LiquidWorld({ tracers: 4 });
    again.addContainer({ id: 'J', shape: preset('cylinder-70'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 0 });
    restoreWorld(again, snap);
    expect(again.wet.innerFilms[0]!.film.totalVolume()).toBe(w.wet.innerFilms[0]!.film.totalVolume());
    expect(again.totals().onGlass).toBe(w.totals().onGlass);
    const run = runOf({ containers: [{ id: 'bur', preset: 'burette-50', position_mm: [0, 220, 0], contents: { solution: 'HCl', conc_M: 0.1, volume_mL: 50 } }, { id: 'f', preset: 'erlenmeyer-250', position_mm: [0, 0, 0] }] });
    const i = run.world.containers.findIndex((x) => x.id === 'bur');
    expect(run.world.wet.innerFilms[i]).toBeNull();
  });
});
