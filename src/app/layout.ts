// Where everything sits on the bench, in model coordinates (SI metres; y up; the bench top
// is model y = 0, x to the learner's right, +z toward the learner). The view puts the whole
// lab group at LAB_OFFSET in the three.js scene, so the bench top stands 0.9 m above a
// `local-floor` origin, 0.5 m in front of it. Colours here are what the liquid looks like
// (linear-RGB transmittance); the model carries them as dye optical densities (dye.ts), see
// dyeOf() below.

import type { PresetName } from '../liquid/geometry/shape';

export const LAB_OFFSET = { x: 0, y: 0.9, z: -0.5 } as const;

export interface ContainerSpec {
  id: string;
  name: string;
  preset: PresetName;
  position: [number, number, number];
  volume_mL: number;
  /** linear RGB */
  colour: [number, number, number];
  /** surface grid cells across the diameter (default: the world's). Narrow glass gets fewer:
   * tiny cells make the colour lattices' explicit diffusion take many sub-steps per step. */
  gridN?: number;
}

const WATER: [number, number, number] = [0.93, 0.97, 1.0];

/** linear-RGB transmittance → dye optical densities per channel (liquid/dye.ts), × strength */
export function dyeOf(rgb: readonly number[], strength = 1): [number, number, number] {
  const a = (c: number) => -Math.log(Math.max(1e-3, Math.min(1, c))) * strength;
  return [a(rgb[0]), a(rgb[1]), a(rgb[2])];
}

/** a dropper's dye is concentrated: one 0.05 mL drop visibly tints 30 mL */
export const DROPPER_STRENGTH = 60;

export const CONTAINERS: readonly ContainerSpec[] = [
  { id: 'beaker-250', name: 'Beaker 250 mL', preset: 'beaker-250', position: [-0.16, 0, 0.06], volume_mL: 150, colour: [0.05, 0.18, 0.75] },
  { id: 'beaker-100', name: 'Beaker 100 mL', preset: 'beaker-100', position: [0.02, 0, 0.08], volume_mL: 30, colour: [0.85, 0.75, 0.08] },
  { id: 'flask', name: 'Erlenmeyer 250 mL', preset: 'erlenmeyer-250', position: [-0.36, 0, -0.04], volume_mL: 100, colour: [0.75, 0.08, 0.3] },
  { id: 'cylinder', name: 'Graduated cylinder 100 mL', preset: 'graduated-cylinder-100', position: [0.3, 0, -0.02], volume_mL: 40, colour: WATER, gridN: 14 },
  { id: 'tube-1', name: 'Test tube 1', preset: 'test-tube', position: [0.12, 0.012, -0.16], volume_mL: 8, colour: [0.1, 0.6, 0.15], gridN: 10 },
  { id: 'tube-2', name: 'Test tube 2', preset: 'test-tube', position: [0.16, 0.012, -0.16], volume_mL: 5, colour: WATER, gridN: 10 },
  { id: 'tube-3', name: 'Test tube 3', preset: 'test-tube', position: [0.2, 0.012, -0.16], volume_mL: 0, colour: WATER, gridN: 10 },
  { id: 'waste', name: 'Waste beaker 600 mL', preset: 'beaker-600', position: [-0.56, 0, 0.1], volume_mL: 0, colour: WATER },
];

export interface DropperSpec {
  id: string;
  name: string;
  position: [number, number, number];
  colour: [number, number, number];
}

export const DROPPERS: readonly DropperSpec[] = [
  { id: 'dropper-red', name: 'Red dye', position: [-0.02, 0, -0.18], colour: [0.8, 0.02, 0.02] },
  { id: 'dropper-blue', name: 'Blue dye', position: [0.03, 0, -0.2], colour: [0.02, 0.05, 0.8] },
];

export const ROD = { id: 'rod', name: 'Glass rod', length: 0.25, radius: 0.003, position: [0.05, 0.003, 0.24] as [number, number, number] };

export const WASH_BOTTLE = { id: 'wash-bottle', name: 'Wash bottle (water)', position: [-0.6, 0, -0.18] as [number, number, number], colour: WATER };

/** The sink basin beside the bench and the faucet above it. */
export const SINK = {
  min: [0.56, -0.2, -0.26] as [number, number, number],
  max: [0.94, -0.005, 0.24] as [number, number, number],
  faucet: [0.75, 0.32, -0.02] as [number, number, number],
  /** m³/s: 30 mL/s */
  flow_m3s: 30e-6,
};

export const BENCH = { minX: -0.75, maxX: 0.55, minZ: -0.3, maxZ: 0.3, thickness: 0.04 };

/** How high a dragged object is lifted above the bench, m. */
export const LIFT = 0.12;
