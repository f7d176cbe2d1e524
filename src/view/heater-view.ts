// The hot plates' heaters drawn (the model is src/lab/hotplate.ts): on each plate's top
// a heating disc that glows from dull to bright red as the top heats (its opacity and colour
// follow the top's temperature, so a plate switched off stays visibly hot while it cools; not
// drawn while the top is at room temperature), and a small display beside the knob with a power
// lamp (red while on), the setting ("OFF" or "200 °C") and a flashing "HOT" while the top is above
// PLATE_HOT_C. Two draws a plate while it is hot, one while it is cold. Read-only: the
// view never writes the model. Units: model metres (this group lives in LabView.lab).

import { CanvasTexture, CircleGeometry, Group, Mesh, MeshBasicMaterial, PlaneGeometry, SRGBColorSpace } from 'three';
import { PLATE_HOT_C } from '../lab/hotplate';

/** What the view reads of the model: each plate's heater. */
export interface HeatersSource {
  readonly plates: ReadonlyMap<string, { readonly position: { x: number; y: number; z: number }; readonly halfWidth: number; readonly set_C: number | null; readonly surface_C: number }>;
}

interface PlateParts {
  disc: Mesh<CircleGeometry, MeshBasicMaterial>;
  ctx: CanvasRenderingContext2D;
  tex: CanvasTexture;
  shown: string;
}

/** how hot the disc looks: 0 at the room's temperature, 1 at this top temperature, °C */
const GLOW_FULL_C = 300;

export class HeaterView {
  readonly group = new Group();
  private readonly parts = new Map<string, PlateParts>();

  constructor(private readonly heaters: HeatersSource) {
    this.group.name = 'heaters';
    for (const [id, p] of heaters.plates) {
      const g = new Group();
      g.name = `${id}-heater`;
      g.position.set(p.position.x, p.position.y, p.position.z);
      const disc = new Mesh(new CircleGeometry(p.halfWidth * 0.62, 40), new MeshBasicMaterial({ color: 0xff3010, transparent: true, opacity: 0, depthWrite: false }));
      disc.rotation.x = -Math.PI / 2;
      disc.position.y = 0.0004;
      disc.renderOrder = 2;
      const canvas = document.createElement('canvas');
      canvas.width = 128;
      canvas.height = 48;
      const tex = new CanvasTexture(canvas);
      tex.colorSpace = SRGBColorSpace;
      const label = new Mesh(new PlaneGeometry(0.04, 0.015), new MeshBasicMaterial({ map: tex, transparent: true }));
      label.position.set(-p.halfWidth * 0.05, -0.003, p.halfWidth + 0.0021);
      g.add(disc, label);
      this.group.add(g);
      this.parts.set(id, { disc, ctx: canvas.getContext('2d')!, tex, shown: '' });
    }
    this.sync(0);
  }

  /** Follows the model (once a frame); `t_s` blinks the HOT warning. */
  sync(t_s: number): void {
    for (const [id, p] of this.heaters.plates) {
      const parts = this.parts.get(id);
      if (!parts) continue;
      const heat = Math.max(0, Math.min(1, (p.surface_C - 25) / (GLOW_FULL_C - 25)));
      parts.disc.material.opacity = 0.85 * Math.sqrt(heat);
      parts.disc.visible = heat > 0;
      // dull red to orange as it heats
      parts.disc.material.color.setRGB(0.6 + 0.4 * heat, 0.08 + 0.3 * heat * heat, 0.02);
      const hot = p.surface_C > PLATE_HOT_C;
      const text = `${p.set_C === null ? 'OFF' : `${Math.round(p.set_C)} °C`}|${hot && Math.floor(t_s * 2) % 2 === 0 ? 'HOT' : ''}`;
      if (text === parts.shown) continue;
      parts.shown = text;
      const [setting, warn] = text.split('|');
      const c = parts.ctx;
      c.fillStyle = '#111';
      c.fillRect(0, 0, 128, 48);
      // the power lamp: red while on
      c.fillStyle = p.set_C !== null ? '#ff2a10' : '#331111';
      c.fillRect(4, 16, 14, 16);
      c.fillStyle = p.set_C === null ? '#8a8a8a' : '#ff6a3a';
      c.font = 'bold 20px sans-serif';
      c.textBaseline = 'middle';
      c.fillText(setting, 24, 24, 60);
      if (warn) {
        c.fillStyle = '#ffcc00';
        c.fillText(warn, 86, 24, 40);
      }
      parts.tex.needsUpdate = true;
    }
  }

  dispose(): void {
    for (const p of this.parts.values()) p.tex.dispose();
    this.group.traverse((o) => {
      const m = o as Mesh;
      if (m.geometry) m.geometry.dispose();
      const mat = m.material as MeshBasicMaterial | undefined;
      mat?.dispose?.();
    });
  }
}
