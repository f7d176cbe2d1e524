// The meniscus drawn: in a narrow glass the liquid's surface is the concave
// Young–Laplace profile of src/liquid/volumetric/meniscus.ts, climbing the wall above the flat
// level that holds the liquid's volume and dipping below it in the middle by its mean height. A
// lathe of that profile, darker than the liquid (the dark band a learner reads the bottom of),
// placed at the model's free-surface plane while the glass stands upright. It is drawn over the
// liquid body (no depth test; the glass, drawn after it, still veils it). Container frame, m.

import { Color, DoubleSide, LatheGeometry, Mesh, MeshBasicMaterial, Vector2 } from 'three';
import type { ContainerShape } from '../liquid/geometry/shape';
import { meniscus } from '../liquid/volumetric/meniscus';
import type { ContainerView } from './model-types';

/** Glass wider than this shows its surface as the flat wave grid instead, m. */
export const MENISCUS_MAX_RADIUS = 0.02;

export class MeniscusMesh {
  readonly mesh: Mesh<LatheGeometry, MeshBasicMaterial>;
  private radius = -1;

  constructor(private readonly shape: ContainerShape) {
    this.mesh = new Mesh(new LatheGeometry([new Vector2(0, 0), new Vector2(0.001, 0)], 32), new MeshBasicMaterial({ color: 0x556677, transparent: true, opacity: 0.85, side: DoubleSide, depthWrite: false, depthTest: false }));
    this.mesh.renderOrder = 2;
    this.mesh.visible = false;
  }

  /** Follows the liquid: its level (the model's plane), the tube's radius there, the liquid's colour. Returns whether it shows. */
  sync(c: ContainerView, colour: Color): boolean {
    const upright = c.up.y > 0.985;
    const show = upright && c.volume > 0 && c.planeOffset > 0.001;
    this.mesh.visible = show;
    if (!show) return false;
    const level = c.planeOffset / c.up.y;
    const r = this.shape.profile.radiusAt(level);
    if (Math.abs(r - this.radius) > 1e-5) {
      this.radius = r;
      const m = meniscus(r);
      const pts: Vector2[] = [];
      for (let i = 0; i < m.r.length; i++) pts.push(new Vector2(Math.min(r * 0.995, m.r[i]), m.z[i] - m.meanHeight));
      this.mesh.geometry.dispose();
      this.mesh.geometry = new LatheGeometry(pts, 48);
    }
    this.mesh.position.set(0, this.shape.wall + level, 0);
    this.mesh.material.color.copy(colour).multiplyScalar(0.3);
    return true;
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}

export { Color };
