// The model's limits: drops released while the particle pool is full wait and all arrive
// (conservation sees them on the way), and a surface that would need unbounded wave sub-steps
// takes at most MAX_WAVE_SUBSTEPS, stays finite and says so in the report.
import { describe, expect, it } from 'vitest';
import { cylinder, preset } from '../../src/liquid/geometry/shape';
import { Quat } from '../../src/liquid/math/quat';
import { Vec3 } from '../../src/liquid/math/vec3';
import { worldReport } from '../../src/liquid/report';
import { restoreWorld, snapshotWorld } from '../../src/liquid/snapshot';
import { MAX_LATTICE_SUBSTEPS } from '../../src/liquid/colour/surface-lattice';
import { MAX_WAVE_SUBSTEPS } from '../../src/liquid/surface/heightfield';
import { LiquidWorld } from '../../src/liquid/world';

const ML = 1e-6;

describe('a full particle pool', () => {
  it('loses no drop: 20 drops into a pool of 10 all reach the beaker, and the drift stays 0 on the way', () => {
    const w = new LiquidWorld({ particleCapacity: 10, particleVolume: 0.05 * ML });
    w.addContainer({ id: 'B', shape: preset('beaker-250'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 0 });
    const tip = new Vec3(0, 0.15, 0);
    const down = new Vec3(0, -0.3, 0);
    for (let d = 0; d < 20; d++) w.emit(tip, down, 0.05 * ML, [0, 0, 0.5]);
    let r = worldReport(w);
    expect(r.diagnostics.particles).toBe(10);
    expect(r.diagnostics.queued_mL).toBeCloseTo(0.5, 9);
    expect(r.totals.sourced_mL).toBeCloseTo(1, 9);
    expect(Math.abs(r.totals.drift_mL)).toBeLessThan(1e-12);
    let maxDrift = 0;
    for (let s = 0; s < 240; s++) {
      w.step();
      maxDrift = Math.max(maxDrift, Math.abs(w.totals().drift));
    }
    r = worldReport(w);
    expect(r.containers.B.volume_mL).toBeCloseTo(1, 9);
    expect(r.diagnostics.queued_mL).toBe(0);
    expect(r.totals.in_flight_mL).toBeCloseTo(0, 12);
    expect(maxDrift).toBeLessThan(1e-15);
    // the dye came along too
    const td = w.tracerDrift(new Float64Array(w.tracers));
    for (const v of td) expect(Math.abs(v)).toBeLessThan(1e-15);
  });

  it('a squirt larger than the whole pool waits in order and arrives whole', () => {
    const w = new LiquidWorld({ particleCapacity: 8, particleVolume: 0.02 * ML });
    w.addContainer({ id: 'B', shape: preset('beaker-250'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 0 });
    for (let k = 0; k < 50; k++) w.emit(new Vec3(0, 0.15, 0), new Vec3(0, -0.3, 0), 1 * ML, [0.1, 0, 0]);
    expect(w.queued.count).toBeGreaterThan(100);
    for (let s = 0; s < 120 * 60 && (w.queued.count > 0 || w.particles.count > 0); s++) w.step();
    expect(w.container('B').volume / ML).toBeCloseTo(50, 9);
    expect(Math.abs(w.totals().drift)).toBeLessThan(1e-15);
  });
});

describe('drops waiting for the pool in a snapshot', () => {
  it('are saved and restored, and all arrive in the restored world', () => {
    const make = () => {
      const w = new LiquidWorld({ particleCapacity: 4, particleVolume: 0.05 * ML });
      w.addContainer({ id: 'B', shape: preset('beaker-250'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 0 });
      return w;
    };
    const a = make();
    for (let d = 0; d < 12; d++) a.emit(new Vec3(0, 0.15, 0), new Vec3(0, -0.3, 0), 0.05 * ML, [0.2, 0, 0]);
    a.step();
    expect(a.queued.count).toBe(8);
    const b = make();
    restoreWorld(b, JSON.parse(JSON.stringify(snapshotWorld(a))));
    expect(b.queued.count).toBe(8);
    expect(Math.abs(b.totals().drift)).toBeLessThan(1e-15);
    for (let s = 0; s < 360; s++) b.step();
    expect(b.container('B').volume / ML).toBeCloseTo(0.6, 9);
    expect(b.queued.count).toBe(0);
    const td = b.tracerDrift(new Float64Array(b.tracers));
    for (const v of td) expect(Math.abs(v)).toBeLessThan(1e-15);
  });
});

describe('the wave sub-step cap', () => {
  it('a 0.01 mm glass takes at most the cap, stays finite, and the report counts the capped steps', () => {
    const w = new LiquidWorld({ dt: 0.05 });
    w.addContainer({ id: 'T', shape: cylinder({ radius: 1e-5, height: 0.01 }), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 1e-12 });
    w.container('T').surface.kick(w.container('T').surface.cellAt(0, 0), 1e-6);
    const t0 = performance.now();
    for (let s = 0; s < 20; s++) w.step();
    const ms = performance.now() - t0;
    const r = worldReport(w);
    expect(r.diagnostics.max_substeps).toBe(MAX_WAVE_SUBSTEPS);
    expect(r.diagnostics.capped_steps).toBeGreaterThan(0);
    expect(r.diagnostics.nan_count).toBe(0);
    expect(ms).toBeLessThan(2000);
  });

  it('the colour lattice of a 2 mm capillary takes at most its cap, and the colour still spreads', () => {
    const w = new LiquidWorld({});
    w.addContainer({ id: 'T', shape: cylinder({ radius: 0.002, height: 0.05 }), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 0.3 * ML, tracer: [0, 0, 0] });
    w.emit(new Vec3(0, 0.06, 0), new Vec3(0, -0.3, 0), 0.05 * ML, [0, 0, 20]);
    const L = w.container('T').mixing.surface;
    let most = 0;
    for (let s = 0; s < 120; s++) {
      w.step();
      most = Math.max(most, L.lastSubsteps);
    }
    expect(most).toBe(MAX_LATTICE_SUBSTEPS);
    expect(worldReport(w).diagnostics.capped_steps).toBeGreaterThan(0);
    expect(worldReport(w).containers.T.mixedness).toBeGreaterThan(0);
    expect(Math.abs(w.totals().drift)).toBeLessThan(1e-15);
  });

  it('an ordinary beaker never reaches the cap', () => {
    const w = new LiquidWorld({});
    w.addContainer({ id: 'A', shape: preset('beaker-250'), position: new Vec3(0, 0, 0), orientation: new Quat(), volume_m3: 100 * ML });
    w.container('A').surface.kick(w.container('A').surface.cellAt(0, 0), 1e-4);
    for (let s = 0; s < 120; s++) w.step();
    const r = worldReport(w);
    expect(r.diagnostics.max_substeps).toBeGreaterThan(0);
    expect(r.diagnostics.max_substeps).toBeLessThan(MAX_WAVE_SUBSTEPS);
    expect(r.diagnostics.capped_steps).toBe(0);
  });
});
