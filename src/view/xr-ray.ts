// The VR pointing ray: a thin line out of a controller's target-ray space, as long as the
// distance to what it points at, and a reticle ring lying on that surface (glassware, a prop,
// the lesson board, the bench top). Hidden for hands and while the controller holds something.
// Scene metres. No allocation per frame.

import { BufferAttribute, BufferGeometry, DoubleSide, Line, LineBasicMaterial, Mesh, MeshBasicMaterial, type Object3D, RingGeometry, Vector3 } from 'three';

const MAX_M = 3;
const _n = new Vector3();
const UP = new Vector3(0, 1, 0);

export class XRRay {
  readonly line: Line<BufferGeometry, LineBasicMaterial>;
  readonly reticle: Mesh<RingGeometry, MeshBasicMaterial>;

  constructor(raySpace: Object3D, scene: Object3D) {
    const geo = new BufferGeometry();
    geo.setAttribute('position', new BufferAttribute(new Float32Array([0, 0, 0, 0, 0, -1]), 3));
    this.line = new Line(geo, new LineBasicMaterial({ color: 0xdfeeff, transparent: true, opacity: 0.7 }));
    this.line.name = 'xr-ray';
    this.line.visible = false;
    raySpace.add(this.line);
    this.reticle = new Mesh(new RingGeometry(0.006, 0.01, 24), new MeshBasicMaterial({ color: 0xffffff, side: DoubleSide, transparent: true, opacity: 0.9, depthTest: false }));
    this.reticle.name = 'xr-reticle';
    this.reticle.renderOrder = 10;
    this.reticle.visible = false;
    scene.add(this.reticle);
  }

  /** Shows the ray to a hit at `point` with surface normal `normal` (world), or a short ray to nothing. */
  show(distance: number | null, point: Vector3 | null, normal: Vector3 | null): void {
    this.line.visible = true;
    this.line.scale.set(1, 1, distance ?? MAX_M * 0.1);
    const hit = distance !== null && point !== null;
    this.reticle.visible = hit;
    if (!hit) return;
    this.reticle.position.copy(point);
    this.reticle.lookAt(_n.copy(point).add(normal ?? UP));
    // the same angular size at any distance
    const s = Math.max(0.6, Math.min(4, distance / 0.5));
    this.reticle.scale.set(s, s, s);
  }

  hide(): void {
    this.line.visible = false;
    this.reticle.visible = false;
  }
}
