// The furniture and the non-container objects: bench, sink and faucet, test-tube rack, glass
// rod, dropper bottles and wash bottle, with canvas-texture labels. Cheap Lambert materials.

import {
  BoxGeometry,
  type BufferGeometry,
  CanvasTexture,
  Color,
  CylinderGeometry,
  Group,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  type Object3D,
  PlaneGeometry,
  SRGBColorSpace,
  SphereGeometry,
} from 'three';
import { TAP_ID } from '../lab/dispensers';
import { glassMaterial } from './glass-material';
import { mergeChildrenByMaterial, painted } from './merge-static';

export interface BenchDims {
  minX: number;
  maxX: number;
  minZ: number;
  maxZ: number;
  thickness: number;
}

export function bench(d: BenchDims, sinkMin: readonly number[], sinkMax: readonly number[], faucet: readonly number[]): Group {
  const g = new Group();
  const top = new MeshLambertMaterial({ color: 0x2f3b40 });
  const body = new MeshLambertMaterial({ color: 0xd9d4c7 });
  const w = d.maxX - d.minX;
  const depth = d.maxZ - d.minZ;
  const slab = new Mesh(new BoxGeometry(w, d.thickness, depth), top);
  slab.position.set((d.minX + d.maxX) / 2, -d.thickness / 2, (d.minZ + d.maxZ) / 2);
  const cabinet = new Mesh(new BoxGeometry(w - 0.04, 0.86 - d.thickness, depth - 0.06), body);
  cabinet.position.set(slab.position.x, -d.thickness - (0.86 - d.thickness) / 2, slab.position.z - 0.01);
  g.add(slab, cabinet);
  // sink: a steel basin flush with the bench top
  const steel = new MeshLambertMaterial({ color: 0x9aa3a8 });
  const sx = sinkMax[0] - sinkMin[0];
  const sz = sinkMax[2] - sinkMin[2];
  const frame = d.thickness;
  const rim = (x: number, z: number, w2: number, d2: number) => {
    const m = new Mesh(new BoxGeometry(w2, frame, d2), top);
    m.position.set(x, -frame / 2, z);
    g.add(m);
  };
  const cx = (sinkMin[0] + sinkMax[0]) / 2;
  const cz = (sinkMin[2] + sinkMax[2]) / 2;
  rim(cx, d.minZ + (sinkMin[2] - d.minZ) / 2, sx + 0.06, sinkMin[2] - d.minZ);
  rim(cx, sinkMax[2] + (d.maxZ - sinkMax[2]) / 2, sx + 0.06, d.maxZ - sinkMax[2]);
  rim(sinkMax[0] + 0.015, cz, 0.03, sz);
  const basin = new Mesh(new BoxGeometry(sx, 0.005, sz), steel);
  basin.position.set(cx, sinkMin[1], cz);
  g.add(basin);
  for (const [x, z, w2, d2] of [
    [sinkMin[0], cz, 0.004, sz],
    [sinkMax[0], cz, 0.004, sz],
    [cx, sinkMin[2], sx, 0.004],
    [cx, sinkMax[2], sx, 0.004],
  ]) {
    const wall = new Mesh(new BoxGeometry(w2, -sinkMin[1], d2), steel);
    wall.position.set(x, sinkMin[1] / 2, z);
    g.add(wall);
  }
  const sinkCab = new Mesh(new BoxGeometry(sx + 0.06, 0.86 + sinkMin[1], depth - 0.06), body);
  sinkCab.position.set(cx, sinkMin[1] - (0.86 + sinkMin[1]) / 2, slab.position.z - 0.01);
  g.add(sinkCab);
  // faucet: a post at the back and a gooseneck ending above `faucet`
  const chrome = new MeshLambertMaterial({ color: 0xc8cdd2, emissive: 0x202428 });
  const postH = faucet[1] + 0.03;
  const post = new Mesh(new CylinderGeometry(0.012, 0.014, postH, 16), chrome);
  post.position.set(faucet[0], postH / 2, d.minZ + 0.03);
  const armLen = faucet[2] - (d.minZ + 0.03);
  const arm = new Mesh(new CylinderGeometry(0.009, 0.009, armLen, 12), chrome);
  arm.rotation.x = Math.PI / 2;
  arm.position.set(faucet[0], postH, d.minZ + 0.03 + armLen / 2);
  const nozzle = new Mesh(new CylinderGeometry(0.01, 0.008, 0.03, 12), chrome);
  nozzle.position.set(faucet[0], faucet[1] + 0.015, faucet[2]);
  nozzle.userData.pickId = TAP_ID;
  g.add(post, arm, nozzle);
  mergeChildrenByMaterial(g, (m) => m === nozzle); // the tap stays its own, pickable mesh
  return g;
}

export function testTubeRack(x: number, z: number, holes: number, pitch: number): Group {
  const g = new Group();
  const wood = new MeshLambertMaterial({ color: 0xa8743f });
  const len = holes * pitch + 0.03;
  const base = new Mesh(new BoxGeometry(len, 0.012, 0.05), wood);
  base.position.set(x, 0.006, z);
  const shelf = new Mesh(new BoxGeometry(len, 0.008, 0.05), wood);
  shelf.position.set(x, 0.075, z);
  g.add(base, shelf);
  for (const sx of [-1, 1]) {
    const end = new Mesh(new BoxGeometry(0.01, 0.08, 0.05), wood);
    end.position.set(x + (sx * (len - 0.01)) / 2, 0.04, z);
    g.add(end);
  }
  mergeChildrenByMaterial(g);
  return g;
}

/** A glass rod, drawn along its local +y from the tip (origin) up. */
export function glassRod(length: number, radius: number, id: string): Group {
  const g = new Group();
  const m = new Mesh(new CylinderGeometry(radius, radius, length, 12, 1), glassMaterial());
  m.position.y = length / 2;
  m.renderOrder = 3;
  m.userData.pickId = id;
  const core = new Mesh(new CylinderGeometry(radius * 0.45, radius * 0.45, length, 8), new MeshLambertMaterial({ color: 0xdde8ee }));
  core.position.y = length / 2;
  core.userData.pickId = id;
  // a fatter, undrawn proxy so that a 6 mm rod is easy to pick with a mouse or a finger
  const proxy = new Mesh(new CylinderGeometry(radius * 4, radius * 4, length, 8), new MeshBasicMaterial({ visible: false }));
  proxy.position.y = length / 2;
  proxy.userData.pickId = id;
  g.add(core, m, proxy);
  return g;
}

/** A label's texture; `dot` ('#rrggbb') paints the reagent's colour swatch in its top-right corner. */
export function label(text: string, sub: string, w = 256, h = 128, dot: string | null = null): CanvasTexture {
  const canvas = document.createElement('canvas');
  canvas.width = w;
  canvas.height = h;
  const ctx = canvas.getContext('2d')!;
  ctx.fillStyle = '#f7f3e8';
  ctx.fillRect(0, 0, w, h);
  ctx.strokeStyle = '#333';
  ctx.lineWidth = 4;
  ctx.strokeRect(4, 4, w - 8, h - 8);
  ctx.fillStyle = '#111';
  ctx.font = "bold 34px sans-serif, 'Noto Sans CJK JP'";
  ctx.textAlign = 'center';
  ctx.fillText(text, w / 2, h * 0.45, w - 20);
  ctx.font = "24px sans-serif, 'Noto Sans CJK JP'";
  ctx.fillText(sub, w / 2, h * 0.8, w - 20);
  if (dot) {
    ctx.fillStyle = dot;
    ctx.fillRect(w - 44, 10, 34, 26);
    ctx.strokeStyle = '#333';
    ctx.lineWidth = 2;
    ctx.strokeRect(w - 44, 10, 34, 26);
  }
  const t = new CanvasTexture(canvas);
  t.colorSpace = SRGBColorSpace;
  return t;
}

/** Redraws a bottle's label (a language switch): the tag mesh marked userData.label gets a new texture. */
export function relabel(bottle: Object3D, text: string, sub: string): void {
  bottle.traverse((o) => {
    if (!o.userData.label) return;
    const mat = (o as Mesh<BufferGeometry, MeshLambertMaterial>).material;
    mat.map?.dispose();
    mat.map = label(text, sub, 256, 128, (o.userData.dot as string | undefined) ?? null);
    mat.needsUpdate = true;
  });
}

/** An amber dropper bottle with a rubber bulb, its label carrying the reagent's colour swatch;
 * origin at the base centre. One draw: glass, bulb and label are one mesh (onLabel). */
export function dropperBottle(id: string, name: string, sub: string, rgb: readonly number[]): Group {
  const g = new Group();
  const hex = `#${[0, 1, 2].map((i) => Math.round(Math.min(1, rgb[i]) ** (1 / 2.2) * 255).toString(16).padStart(2, '0')).join('')}`;
  const mat = new MeshLambertMaterial({ vertexColors: true, map: label(name, sub, 256, 128, hex) });
  const body = new Mesh(onLabel(new CylinderGeometry(0.017, 0.017, 0.055, 20), 0x6b3a12), mat);
  body.position.y = 0.0275;
  const neck = new Mesh(onLabel(new CylinderGeometry(0.008, 0.012, 0.012, 16), 0x6b3a12), mat);
  neck.position.y = 0.061;
  const cap = new Mesh(onLabel(new CylinderGeometry(0.009, 0.009, 0.012, 16), 0x1e1e1e), mat);
  cap.position.y = 0.073;
  const bulb = new Mesh(onLabel(new SphereGeometry(0.008, 12, 8), 0x1e1e1e), mat);
  bulb.scale.y = 1.6;
  bulb.position.y = 0.088;
  const tag = new Mesh(painted(new PlaneGeometry(0.032, 0.022), 0xffffff), mat);
  tag.position.set(0, 0.03, 0.0172);
  for (const m of [body, neck, cap, bulb, tag]) m.userData.pickId = id;
  g.add(body, neck, cap, bulb, tag);
  mergeChildrenByMaterial(g);
  markLabel(g, hex);
  return g;
}

/** A squeezable polyethylene wash bottle with a bent nozzle toward local +x. Two draws: the
 * translucent body, and the cap, nozzle and label as one mesh (onLabel). */
export function washBottle(id: string, name: string, sub: string): Group {
  const g = new Group();
  const pe = new MeshLambertMaterial({ color: 0xe8f0f4, transparent: true, opacity: 0.85 });
  const body = new Mesh(new CylinderGeometry(0.03, 0.032, 0.14, 20), pe);
  body.position.y = 0.07;
  const mat = new MeshLambertMaterial({ vertexColors: true, map: label(name, sub) });
  const cap = new Mesh(onLabel(new CylinderGeometry(0.014, 0.016, 0.018, 16), 0x2266cc), mat);
  cap.position.y = 0.149;
  const tube = new Mesh(onLabel(new CylinderGeometry(0.0025, 0.0025, 0.07, 8), 0xdddddd), mat);
  tube.rotation.z = -Math.PI / 3;
  tube.position.set(0.03, 0.175, 0);
  const tag = new Mesh(painted(new PlaneGeometry(0.045, 0.03), 0xffffff), mat);
  tag.position.set(0, 0.07, 0.0322);
  for (const m of [body, cap, tube, tag]) m.userData.pickId = id;
  g.add(body, cap, tube, tag);
  mergeChildrenByMaterial(g);
  markLabel(g, null);
  return g;
}

/** the label's plain ground: its colour, and where a part that is not the label reads it (a texel
 * inside the border, above the text; v from the bottom, as a CanvasTexture is flipped) */
const LABEL_GROUND = new Color('#f7f3e8');
const GROUND_U = 10.5 / 256;
const GROUND_V = 1 - 10.5 / 128;

/** A part drawn with its label's material: every vertex reads the label's plain ground and is
 * coloured so that ground × colour = `hex`, so the part and its label are one mesh, one draw. */
function onLabel<T extends BufferGeometry>(geo: T, hex: number): T {
  const c = new Color(hex);
  painted(geo, c.setRGB(c.r / LABEL_GROUND.r, c.g / LABEL_GROUND.g, c.b / LABEL_GROUND.b));
  const uv = geo.getAttribute('uv');
  for (let i = 0; i < uv.count; i++) uv.setXY(i, GROUND_U, GROUND_V);
  return geo;
}

/** Marks the mesh that carries the label (relabel redraws its texture). */
function markLabel(g: Group, dot: string | null): void {
  for (const o of g.children) {
    const mat = (o as Mesh).material as MeshLambertMaterial | undefined;
    if (!mat?.map) continue;
    o.userData.label = true;
    o.userData.dot = dot;
  }
}

