// The burette's stopcock and tip drawn: below the cavity, a glass stem to the PTFE
// plug's barrel, a handle that turns with the opening (0 across the flow: closed; a quarter
// turn: fully open), and the tip tapering to its end BURETTE_TIP_BELOW under the cavity, where
// the model releases the drops. The handle is the desktop's control (src/input/stopcock-control.ts
// picks it). Container frame, m. No model writes here.

import { CylinderGeometry, Group, Mesh, MeshLambertMaterial, MeshStandardMaterial } from 'three';
import { BURETTE_TIP_BELOW } from '../lab/burette';
import type { ContainerShape } from '../liquid/geometry/shape';

/** How the view reads a burette's stopcock: its opening, 0..1 (the model's Burette). */
export interface StopcockView {
  readonly id: string;
  readonly open: number;
}

export class StopcockMesh {
  readonly group = new Group();
  /** the handle: the pick target of the desktop control */
  readonly handle: Mesh;
  private readonly key = new Group();

  constructor(
    readonly stopcock: StopcockView,
    shape: ContainerShape,
  ) {
    const glass = new MeshStandardMaterial({ color: 0xdde8ee, transparent: true, opacity: 0.45, roughness: 0.1 });
    const ptfe = new MeshLambertMaterial({ color: 0xf4f4f0 });
    const y0 = shape.wall; // the cavity's bottom
    const barrelY = y0 - 0.015;
    const stem = new Mesh(new CylinderGeometry(0.0032, 0.0032, 0.015, 12), glass);
    stem.position.y = y0 - 0.0075;
    const barrel = new Mesh(new CylinderGeometry(0.006, 0.0055, 0.03, 16), glass);
    barrel.rotation.z = Math.PI / 2;
    barrel.position.y = barrelY;
    const tipLen = BURETTE_TIP_BELOW - 0.015;
    const tip = new Mesh(new CylinderGeometry(0.003, 0.0012, tipLen, 12), glass);
    tip.position.y = barrelY - tipLen / 2;
    // the plug's key, on the +x end of the barrel (ASTM E287: the handle to the right)
    this.handle = new Mesh(new CylinderGeometry(0.0035, 0.0035, 0.028, 10), ptfe);
    this.handle.userData.stopcockId = stopcock.id;
    this.key.add(this.handle);
    this.key.position.set(0.019, barrelY, 0);
    const knob = new Mesh(new CylinderGeometry(0.005, 0.005, 0.004, 16), ptfe);
    knob.rotation.z = Math.PI / 2;
    knob.position.set(0.017, barrelY, 0);
    knob.userData.stopcockId = stopcock.id;
    this.group.add(stem, barrel, tip, knob, this.key);
    this.group.name = `${stopcock.id}#stopcock`;
    this.sync();
  }

  /** The handle across the flow when closed, along it when fully open. */
  sync(): void {
    this.key.rotation.x = (1 - this.stopcock.open) * (Math.PI / 2);
  }
}
