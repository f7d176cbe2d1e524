// `meniscus run FILE --trace OUT.ndjson [--trace-hz N]`: runs the experiment and
// writes one JSON line per sample — the time, each container's volume, level, tilt, surface
// rms, the surface heights at its centre and at 4 points on its rim (local +x, +z, −x, −z, just
// inside the wall), vortex and mixedness, and the world's totals — so a time series comes from
// one run. A progress bar goes to stderr when stderr is a terminal. Units at the edge: s, mL,
// mm, degrees (docs/model.md, "Observables").

import { closeSync, openSync, writeSync } from 'node:fs';
import type { ExperimentRun } from '../lab/experiment-run';
import type { Container } from '../liquid/container';

const ML = 1e6;
const MM = 1e3;

export interface TraceOptions {
  /** the file to write */
  path: string;
  /** samples per second of simulated time */
  hz: number;
  /** writes the progress bar (stderr), or null for none */
  progress: ((s: string) => void) | null;
}

/** The surface height (mm, relative to the mean plane) at local (x, z), or 0 off the surface. */
function heightAt(c: Container, x: number, z: number): number {
  const i = c.surface.cellAt(x, z);
  return i >= 0 ? c.surface.heights[i] * MM : 0;
}

const round = (v: number, digits: number) => {
  const f = 10 ** digits;
  return Math.round(v * f) / f;
};

/** One sample line (no newline). */
export function traceLine(run: ExperimentRun): string {
  const w = run.world;
  const containers: Record<string, unknown> = {};
  for (const c of w.containers) {
    const r = Math.max(0, c.surface.radius - c.surface.cell);
    const v = c.stirring.report();
    containers[c.id] = {
      volume_mL: round(c.volume * ML, 6),
      level_mm: round(c.level * MM, 4),
      tilt_deg: round((c.tilt() * 180) / Math.PI, 4),
      surface_rms_mm: round(c.surface.rms() * MM, 5),
      heights_mm: { centre: round(heightAt(c, 0, 0), 5), rim: [heightAt(c, r, 0), heightAt(c, 0, r), heightAt(c, -r, 0), heightAt(c, 0, -r)].map((h) => round(h, 5)) },
      head_mm: round(c.head * MM, 5),
      outflow_mL: round(c.outflowTotal * ML, 6),
      vortex: { direction: v.direction, omega: round(v.omega, 5), a_mm: round(v.a_mm, 4), dip_mm: round(v.dip_mm, 5) },
      mixedness: c.volume > 0 ? round(c.mixing.mixedness(), 6) : 1,
    };
  }
  const t = w.totals();
  return JSON.stringify({
    time_s: round(w.time, 9),
    containers,
    totals: {
      in_containers_mL: round(t.inContainers * ML, 6),
      in_flight_mL: round(t.inFlight * ML, 6),
      spilled_mL: round(t.spilled * ML, 6),
      drained_mL: round(t.drained * ML, 6),
      sourced_mL: round(t.sourced * ML, 6),
      drift_mL: t.drift * ML,
    },
  });
}

function bar(frac: number, t: number, until: number): string {
  const n = 30;
  const k = Math.round(Math.max(0, Math.min(1, frac)) * n);
  return `\r[${'#'.repeat(k)}${'-'.repeat(n - k)}] ${(frac * 100).toFixed(0).padStart(3)}%  ${t.toFixed(1)}/${until.toFixed(1)} s`;
}

/** Runs `run` to `until` s, writing a sample at t = 0 and every 1/hz s of simulated time. */
export function runWithTrace(run: ExperimentRun, until: number, o: TraceOptions): number {
  const fd = openSync(o.path, 'w');
  let samples = 0;
  try {
    const dt = run.world.dt;
    const steps = Math.max(0, Math.round((until - run.time) / dt));
    const every = Math.max(1, Math.round(1 / (o.hz * dt)));
    const t0 = run.time;
    writeSync(fd, `${traceLine(run)}\n`);
    samples++;
    let lastBar = -1;
    for (let i = 1; i <= steps; i++) {
      run.step();
      if (i % every === 0 || i === steps) {
        writeSync(fd, `${traceLine(run)}\n`);
        samples++;
      }
      if (o.progress) {
        const pct = Math.floor((100 * i) / steps);
        if (pct !== lastBar) {
          lastBar = pct;
          o.progress(bar(i / steps, t0 + i * dt, until));
        }
      }
    }
    if (o.progress) o.progress('\n');
  } finally {
    closeSync(fd);
  }
  return samples;
}
