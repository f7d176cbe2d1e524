// The printed scale on volumetric glassware: every mark of the glass's scale
// (src/liquid/volumetric/scale.ts — each sits where the meniscus bottom is when the glass holds
// that reading) as white enamel lines on the outside of the glass, the long ones numbered, and
// a volumetric glass's ring mark all the way round. In the container's frame (m; the cavity
// starts `wall` above the pose origin); the marks face local +z. No model writes here.

import { BufferGeometry, CanvasTexture, DoubleSide, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, Mesh, MeshBasicMaterial, PlaneGeometry } from 'three';
import type { ContainerShape } from '../liquid/geometry/shape';
import { scaleMarks } from '../liquid/volumetric/scale';

/** Half the arc a mark spans, rad: long marks, short marks. */
const MAJOR_ARC = 0.45;
const MINOR_ARC = 0.22;
const SEGMENTS = 6;

/** A number painted as a small decal, m tall. */
function label(text: string, height: number): Mesh {
  const canvas = document.createElement('canvas');
  canvas.width = 64;
  canvas.height = 32;
  const g = canvas.getContext('2d')!;
  g.fillStyle = '#ffffff';
  g.font = 'bold 26px sans-serif';
  g.textAlign = 'left';
  g.textBaseline = 'middle';
  g.fillText(text, 2, 17);
  const tex = new CanvasTexture(canvas);
  tex.anisotropy = 4;
  const m = new Mesh(new PlaneGeometry(height * 2, height), new MeshBasicMaterial({ map: tex, transparent: true, depthWrite: false, side: DoubleSide }));
  m.renderOrder = 4;
  return m;
}

/** The scale of `shape` as a group in the container's frame, or null for glass without one. */
export function graduations(shape: ContainerShape): Group | null {
  const s = shape.scale;
  if (!s) return null;
  const marks = scaleMarks(shape);
  const pos: number[] = [];
  const group = new Group();
  group.name = 'graduations';
  const ring = s.direction === 'mark';
  // label every major mark; on a dense scale (the burette) text 2.6 mm tall beside the mark
  const textH = Math.min(0.004, Math.max(0.0022, (marks.length > 1 ? Math.abs(marks[0].h - marks[marks.length - 1].h) / marks.length : 0.003) * 3));
  for (const k of marks) {
    const r = shape.profile.radiusAt(k.h) + shape.wall + 0.0002;
    const y = shape.wall + k.h;
    const arc = ring ? Math.PI : k.major ? MAJOR_ARC : MINOR_ARC;
    const n = ring ? 48 : SEGMENTS;
    for (let i = 0; i < n; i++) {
      const a0 = Math.PI / 2 - arc + (2 * arc * i) / n;
      const a1 = Math.PI / 2 - arc + (2 * arc * (i + 1)) / n;
      pos.push(r * Math.cos(a0), y, r * Math.sin(a0), r * Math.cos(a1), y, r * Math.sin(a1));
    }
    if (k.label && !ring) {
      const v = Math.round(k.value * 1e9) / 1000; // mL
      const m = label(String(v), textH);
      // beside the mark's right end, facing out along +z
      const a = Math.PI / 2 - MAJOR_ARC - 0.12;
      m.position.set(r * Math.cos(a) + textH * 0.9, y, r * Math.sin(a) + 0.0003);
      group.add(m);
    }
  }
  const geo = new BufferGeometry();
  geo.setAttribute('position', new Float32BufferAttribute(pos, 3));
  const lines = new LineSegments(geo, new LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.95, depthWrite: false }));
  lines.renderOrder = 4;
  group.add(lines);
  return group;
}
