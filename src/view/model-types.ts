// The slice of the liquid model that the view and input layers read and write. It mirrors
// the names in src/liquid/world.ts structurally, so the real LiquidWorld satisfies it, and
// the view never reaches into the model's internals. Units are SI (m, m³, s); linear RGB.

import type { ContainerShape } from '../liquid/geometry/shape';
import type { Quat } from '../liquid/math/quat';
import type { Vec3 } from '../liquid/math/vec3';
import type { MixingView } from './liquid-colours';

export interface SurfaceView {
  nx: number;
  nz: number;
  /** cell size, m */
  cell: number;
  mask: Uint8Array;
  /** deviations from the plane, m, row-major ix + nx·iz, grid centred on the axis */
  heights: Float64Array;
}

export interface ContainerView {
  readonly id: string;
  readonly shape: ContainerShape;
  readonly position: Vec3;
  readonly orientation: Quat;
  /** m³ */
  readonly volume: number;
  /** the free surface's normal in cavity-local coordinates */
  readonly up: Vec3;
  /** the free surface is the plane up·p = planeOffset in cavity-local coordinates, m */
  readonly planeOffset: number;
  readonly surface: SurfaceView;
  /** the colour lattices (surface and interior plane), when the model has them */
  readonly mixing?: MixingView;
  /** mean tracer concentrations (per m³) into out; channels 0..2 are dye optical densities */
  concentration(out: number[]): void;
}

export interface ParticlesView {
  readonly count: number;
  readonly px: Float64Array;
  readonly py: Float64Array;
  readonly pz: Float64Array;
  /** velocities, m/s (the stream is swept back along them) */
  readonly vx: Float64Array;
  readonly vy: Float64Array;
  readonly vz: Float64Array;
  /** the index of the container a particle left, −1 for the tap and the droppers */
  readonly origin: Int32Array;
  readonly tracer: Float64Array;
  readonly vol: Float64Array;
  /** tracer channels per particle */
  readonly tracers: number;
}

/** A container's chemistry as the view reads it (src/lab's ContainerChemistry satisfies it). */
export interface ChemistryView {
  /** displayed bulk colour (linear RGB) into out; returns the turbidity 0..1 */
  bulkColour(out: number[]): number;
  readonly sediment: { readonly suspended_mol: ArrayLike<number>; readonly settled_mol: ArrayLike<number> };
}
