// The world's state as the report object of the CLI and of the browser test hook, in the
// units at the edge: mL, mm, degrees, sRGB hex. Fields are added by later layers (colour
// lattice, vortex, chemistry), never renamed.

import * as pm from './math/portable';
import { dyeToHex } from './dye';
import { linearToHex } from './math/srgb';
import { Vec3 } from './math/vec3';
import type { LiquidWorld } from './world';
import { trueReading } from './volumetric/scale';

export interface ContainerReport {
  volume_mL: number;
  level_mm: number;
  capacity_mL: number;
  tilt_deg: number;
  surface_rms_mm: number;
  color: string;
  /** 0..1: one minus the normalised spread of colour over the lattices */
  mixedness: number;
  vortex: { direction: 'cw' | 'ccw' | null; omega: number; a_mm: number; dip_mm: number };
  /** the conserved sums over both lattices (P, Q), and of the surface lattice and the interior plane apart (weights in mL, colour masses in optical density·mL, see dye.ts) */
  color_mass: { P: number; Q: number[]; surface_P: number; surface_Q: number[]; plane_P: number; plane_Q: number[]; injected_P: number; injected_Q: number[]; extracted_P: number; extracted_Q: number[] };
  /** cumulative volume that left over the rim, that arrived (absorbed), and of this glass's outflow that landed on the bench, mL */
  outflow_mL: number;
  inflow_mL: number;
  spilled_from_mL: number;
  /** the free surface's height over the lowest point of the rim while it overflows, mm (0 when not) */
  head_mm: number;
  /** the glass's pose: its base centre (mm, y up, bench at 0) and its axis' azimuth of tilt (deg; tilt_deg is the tilt) */
  position_mm: [number, number, number];
  tilt_azimuth_deg: number;
  /** liquid on the outside of the glass: its wall film and hanging drops, mL; drops it has let fall (films/wall-film.ts) */
  film_mL: number;
  drips: number;
  /** liquid left on the inner wall above the surface, draining back (films/inner-film.ts), mL; 0 for volumetric glass */
  inner_film_mL: number;
  /** the share of the last step's outflow that dribbled down the outside (0..1), and whether a glass rod held at the lip guided it */
  dribbling: number;
  rod_guided: boolean;
  /** graduated glass: the true reading of its scale at the meniscus bottom, mL (a burette reads down from 0 at the top); null for glass without a graduated scale */
  reading_mL: number | null;
}

export interface WorldReport {
  time_s: number;
  steps: number;
  containers: Record<string, ContainerReport>;
  totals: {
    initial_mL: number;
    sourced_mL: number;
    in_containers_mL: number;
    in_flight_mL: number;
    spilled_mL: number;
    /** spilled_mL split: on the bench (the puddle and the towels), run or fallen onto the floor, run off or wrung out into the sink */
    on_bench_mL: number;
    on_floor_mL: number;
    in_sink_mL: number;
    /** in the glasses' outer wall films and hanging drops */
    on_glass_mL: number;
    /** the solids' water (an ice cube as the water it melts to), mL */
    in_solids_mL: number;
    drained_mL: number;
    drift_mL: number;
  };
  /** the paper towels: what each holds, has soaked up and has been wrung out of, mL */
  towels: Record<string, { held_mL: number; soaked_mL: number; wrung_mL: number; position_mm: [number, number, number] }>;
  diagnostics: {
    nan_count: number;
    max_substeps: number;
    /** steps in which a surface or colour lattice hit its sub-step cap and fell behind real time */
    capped_steps: number;
    /** liquid a source released while the particle pool was full, still waiting for room, mL (counted in in_flight_mL) */
    queued_mL: number;
    step_ms_median: number;
    step_ms_p99: number;
    particles: number;
  };
}

const ML = 1e6;

const _rgb = [0, 0, 0];

/** The colour a container shows: its mixing's colourer (chemistry, when the lab set one), else its dye tracers. */
function containerHex(c: LiquidWorld['containers'][number]): string {
  if (c.mixing.colourer) {
    c.mixing.colourer.mean(_rgb);
    return linearToHex(_rgb[0], _rgb[1], _rgb[2]);
  }
  const inv = c.volume > 0 ? 1 / c.volume : 0;
  return dyeToHex(c.tracer[0] * inv, c.tracer[1] * inv, c.tracer[2] * inv);
}

const _axis = new Vec3();
const _y = new Vec3(0, 1, 0);

/** The world azimuth (deg, from +x toward +z) the glass's axis leans toward; 0 when upright. */
function tiltAzimuthDeg(c: LiquidWorld['containers'][number]): number {
  c.orientation.rotate(_y, _axis);
  if (pm.hypot(_axis.x, _axis.z) < 1e-9) return 0;
  return (pm.atan2(_axis.z, _axis.x) * 180) / Math.PI;
}

/** The scale's true reading, mL, rounded to 1e-9 mL so that float residue never shows as −0.000000001. */
function readingMl(c: LiquidWorld['containers'][number]): number | null {
  const r = trueReading(c.shape, c.volume);
  return r === null ? null : Math.round(r * ML * 1e9) / 1e9;
}

export function worldReport(world: LiquidWorld): WorldReport {
  // null prototype: a container id is never an inherited name (ids are also restricted)
  const containers: Record<string, ContainerReport> = Object.create(null);
  for (let ci = 0; ci < world.containers.length; ci++) {
    const c = world.containers[ci];
    const m = c.mixing;
    containers[c.id] = {
      volume_mL: c.volume * ML,
      level_mm: c.level * 1e3,
      capacity_mL: c.capacity * ML,
      tilt_deg: (c.tilt() * 180) / Math.PI,
      outflow_mL: c.outflowTotal * ML,
      inflow_mL: c.inflowTotal * ML,
      spilled_from_mL: c.spilledFrom * ML,
      head_mm: c.head * 1e3,
      position_mm: [c.position.x * 1e3, c.position.y * 1e3, c.position.z * 1e3],
      tilt_azimuth_deg: tiltAzimuthDeg(c),
      reading_mL: readingMl(c),
      film_mL: world.wet.films[ci].totalVolume() * ML,
      drips: world.wet.films[ci].drops,
      inner_film_mL: (world.wet.innerFilms[ci]?.film.totalVolume() ?? 0) * ML,
      dribbling: world.wet.dribbled[ci],
      rod_guided: world.wet.rodGuided[ci],
      surface_rms_mm: c.surface.rms() * 1e3,
      color: containerHex(c),
      mixedness: c.volume > 0 ? m.mixedness() : 1,
      vortex: c.stirring.report(),
      color_mass: {
        P: m.totalP(),
        Q: [0, 1, 2].map((k) => m.totalQ(k)),
        surface_P: m.surface.totalP(),
        surface_Q: [0, 1, 2].map((k) => m.surface.totalQ(k)),
        plane_P: m.plane.totalP(),
        plane_Q: [0, 1, 2].map((k) => m.plane.totalQ(k)),
        injected_P: m.injectedP,
        injected_Q: Array.from(m.injected.subarray(0, 3)),
        extracted_P: m.extractedP,
        extracted_Q: Array.from(m.extracted.subarray(0, 3)),
      },
    };
  }
  const t = world.totals();
  const towels: WorldReport['towels'] = Object.create(null);
  for (const tw of world.wet.towels) {
    const p = tw.kin.position;
    towels[tw.id] = { held_mL: tw.volume * ML, soaked_mL: tw.soaked * ML, wrung_mL: tw.wrung * ML, position_mm: [p.x * 1e3, p.y * 1e3, p.z * 1e3] };
  }
  return {
    time_s: world.time,
    steps: world.steps,
    containers,
    totals: {
      initial_mL: t.initial * ML,
      sourced_mL: t.sourced * ML,
      in_containers_mL: t.inContainers * ML,
      in_flight_mL: t.inFlight * ML,
      spilled_mL: t.spilled * ML,
      on_bench_mL: t.onBench * ML,
      on_floor_mL: t.onFloor * ML,
      in_sink_mL: t.inSink * ML,
      on_glass_mL: t.onGlass * ML,
      in_solids_mL: t.inSolids * ML,
      drained_mL: t.drained * ML,
      drift_mL: t.drift * ML,
    },
    towels,
    diagnostics: {
      nan_count: world.nanCount(),
      max_substeps: world.maxSubsteps,
      capped_steps: world.cappedSteps,
      queued_mL: world.queued.totalVolume() * ML,
      step_ms_median: world.timer.quantile(0.5),
      step_ms_p99: world.timer.quantile(0.99),
      particles: world.particles.count,
    },
  };
}
