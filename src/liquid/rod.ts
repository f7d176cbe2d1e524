// The glass rod (MODEL.md §4): a kinematic cylinder driven by poses like the glassware. Its
// pose position is its bottom tip; its axis is local +y. Units: m.

import { Kinematics } from './kinematics';
import type { Quat } from './math/quat';
import type { Vec3 } from './math/vec3';

export interface RodSpec {
  id: string;
  position: Readonly<Vec3>;
  orientation: Readonly<Quat>;
  /** m (default 3 mm) */
  radius?: number;
  /** m (default 200 mm) */
  length?: number;
}

export class Rod {
  readonly id: string;
  readonly kin: Kinematics;
  readonly radius: number;
  readonly length: number;

  constructor(spec: RodSpec) {
    this.id = spec.id;
    this.kin = new Kinematics(spec.position, spec.orientation);
    this.radius = spec.radius ?? 0.003;
    this.length = spec.length ?? 0.2;
  }
}
