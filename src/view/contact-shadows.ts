// Soft contact shadows under the glassware: one blurred disc per container on the bench top,
// as wide as the glass's foot and fading as the glass is lifted (it darkens when set down).
// A shared radial-gradient texture (made once on a canvas) on small quads: one draw per glass,
// no shadow-map pass. Model metres.

import { CanvasTexture, Mesh, MeshBasicMaterial, PlaneGeometry } from 'three';
import type { ContainerView } from './model-types';

let shared: CanvasTexture | null = null;

function gradient(): CanvasTexture {
  if (shared) return shared;
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const g = c.getContext('2d')!;
  const r = g.createRadialGradient(32, 32, 4, 32, 32, 32);
  r.addColorStop(0, 'rgba(0,0,0,0.8)');
  r.addColorStop(0.5, 'rgba(0,0,0,0.45)');
  r.addColorStop(1, 'rgba(0,0,0,0)');
  g.fillStyle = r;
  g.fillRect(0, 0, 64, 64);
  shared = new CanvasTexture(c);
  return shared;
}

export class ContactShadow {
  readonly mesh: Mesh<PlaneGeometry, MeshBasicMaterial>;
  private readonly r: number;

  constructor(private readonly c: ContainerView) {
    this.r = c.shape.profile.radiusAt(0) + c.shape.wall;
    const geo = new PlaneGeometry(1, 1);
    geo.rotateX(-Math.PI / 2);
    this.mesh = new Mesh(geo, new MeshBasicMaterial({ map: gradient(), transparent: true, depthWrite: false }));
    this.mesh.renderOrder = -1;
    this.mesh.name = 'contact-shadow';
  }

  sync(): void {
    const p = this.c.position;
    const lift = Math.max(0, p.y);
    const fade = Math.max(0, 1 - lift / 0.15);
    this.mesh.visible = fade > 0.02;
    if (!this.mesh.visible) return;
    const s = this.r * 2.6 * (1 + lift * 4);
    this.mesh.position.set(p.x, 0.0006, p.z);
    this.mesh.scale.set(s, 1, s);
    this.mesh.material.opacity = fade;
  }

  dispose(): void {
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}
