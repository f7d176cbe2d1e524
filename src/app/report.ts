// The report the test hook and the HUD read: the CLI report's shape ({time_s, steps,
// containers: {id: {volume_mL, …}}, totals: {…_mL}}), computed from the world's public state.
// Plain JSON: a copy, never a live reference into the model.

import type { LiquidWorld } from '../liquid/world';

export interface ContainerReport {
  volume_mL: number;
  level_mm: number;
  capacity_mL: number;
  tilt_deg: number;
  surface_rms_mm: number;
  color: [number, number, number];
}

export interface LabReport {
  time_s: number;
  steps: number;
  particles: number;
  containers: Record<string, ContainerReport>;
  totals: { initial_mL: number; sourced_mL: number; in_containers_mL: number; in_flight_mL: number; spilled_mL: number; drained_mL: number; drift_mL: number };
}

const mL = (v: number) => v * 1e6;
const conc = [0, 0, 0, 0, 0, 0, 0, 0];

export function labReport(world: LiquidWorld): LabReport {
  const containers: Record<string, ContainerReport> = {};
  for (const c of world.containers) {
    const h = c.surface.heights;
    const m = c.surface.mask;
    let ss = 0;
    let n = 0;
    for (let i = 0; i < h.length; i++) {
      if (!m[i]) continue;
      ss += h[i] * h[i];
      n++;
    }
    c.concentration(conc);
    containers[c.id] = {
      volume_mL: mL(c.volume),
      level_mm: c.level * 1e3,
      capacity_mL: mL(c.capacity),
      tilt_deg: (c.tilt() * 180) / Math.PI,
      surface_rms_mm: n ? Math.sqrt(ss / n) * 1e3 : 0,
      color: [conc[0], conc[1], conc[2]],
    };
  }
  const t = world.totals();
  return {
    time_s: world.time,
    steps: world.steps,
    particles: world.particles.count,
    containers,
    totals: {
      initial_mL: mL(t.initial),
      sourced_mL: mL(t.sourced),
      in_containers_mL: mL(t.inContainers),
      in_flight_mL: mL(t.inFlight),
      spilled_mL: mL(t.spilled),
      drained_mL: mL(t.drained),
      drift_mL: mL(t.drift),
    },
  };
}
