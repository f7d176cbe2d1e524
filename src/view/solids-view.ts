// The solid bodies and the hot plate, drawn (docs/model.md "Beyond the paper: solids in
// the liquid"): an ice cube translucent and pale blue, a marble chip white and faceted, a zinc
// granule grey and metallic, an iron nail a dark grey rod with a head, a stir bar a white capsule; each a group named by its id whose
// origin is the body's centre, pickable through a slightly larger invisible proxy (small bodies
// are hard to hit), scaled as ice melts. The hot plate: a grey slab with a white ceramic top and a
// knob on its front, its origin the centre of its top. Model coordinates, m.

import { BoxGeometry, type BufferGeometry, CapsuleGeometry, Color, CylinderGeometry, DodecahedronGeometry, Group, IcosahedronGeometry, Mesh, MeshBasicMaterial, MeshStandardMaterial, type Object3D } from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { mergeChildrenByMaterial, painted } from './merge-static';
import { capsuleAspect, type SolidKind } from '../liquid/solids/kinds';

/** The body's object at its starting size (m); setSolidSize scales it as it shrinks. */
export function solidMesh(id: string, kind: SolidKind, size: number): Group {
  const g = new Group();
  g.name = id;
  let m: Mesh;
  if (kind === 'ice') {
    m = new Mesh(new BoxGeometry(size, size, size), new MeshStandardMaterial({ color: 0xdff4ff, roughness: 0.15, metalness: 0, transparent: true, opacity: 0.55, depthWrite: false }));
    m.renderOrder = 3;
  } else if (kind === 'marble') {
    m = new Mesh(new IcosahedronGeometry(size / 2, 0), new MeshStandardMaterial({ color: 0xf2f0ea, roughness: 0.8, flatShading: true }));
  } else if (kind === 'zinc') {
    m = new Mesh(new DodecahedronGeometry(size / 2, 0), new MeshStandardMaterial({ color: ZINC.getHex(), roughness: 0.45, metalness: 0.8, flatShading: true }));
  } else {
    const r = (capsuleAspect(kind) * size) / 2;
    const iron = kind === 'iron';
    let geo: BufferGeometry = new CapsuleGeometry(r, size - 2 * r, 4, 12);
    // the nail's head: a flat disc at its +x end, in the same geometry (one draw)
    if (iron) geo = mergeGeometries([geo.toNonIndexed(), new CylinderGeometry(2.2 * r, 2.2 * r, 0.6 * r, 16).translate(0, size / 2 - 0.3 * r, 0).toNonIndexed()]) ?? geo;
    m = new Mesh(geo, new MeshStandardMaterial(iron ? { color: IRON.getHex(), roughness: 0.5, metalness: 0.75 } : { color: 0xfafafa, roughness: 0.35 }));
    // the capsule's axis is the body's local x
    m.rotation.z = Math.PI / 2;
  }
  m.name = `${id}-body`;
  m.userData.pickId = id;
  g.add(m);
  const proxy = new Mesh(new IcosahedronGeometry(Math.max(size * 0.6, 0.007), 1), new MeshBasicMaterial({ visible: false }));
  proxy.userData.pickId = id;
  g.add(proxy);
  g.userData.size0 = size;
  g.userData.kind = kind;
  return g;
}

/** Scales a body's object to its current size (m); a melted body (0) is hidden. */
export function setSolidSize(g: Object3D, size: number): void {
  const s0 = (g.userData.size0 as number | undefined) ?? size;
  g.visible = size > 0;
  const k = s0 > 0 ? Math.max(1e-3, size / s0) : 1;
  g.scale.set(k, k, k);
}

const ZINC = new Color(0x9aa0a6);
const IRON = new Color(0x6e7277);
/** copper plated from solution: spongy and dull red-brown, not polished copper */
const PLATED_COPPER = new Color(0x7a3f22);
/** kg/m³ */
const COPPER_DENSITY = 8960;
/** a plated layer this thick (m) hides the zinc under it to 1/e */
const COVER_THICKNESS = 0.5e-6;

/**
 * Tints a zinc granule by the copper plated on it (a displacement, src/chem/kinetics/surface.ts):
 * `deposit` kg over `area` m² is a layer deposit/(ρ_Cu·area) thick, and the zinc shows through as
 * exp(−thickness/0.5 µm) — brown within seconds in 0.5 M CuSO₄, as at the bench.
 */
export function setSolidCoating(g: Object3D, deposit: number, area: number): void {
  const m = g.getObjectByName(`${g.name}-body`) as Mesh | undefined;
  const mat = m?.material as MeshStandardMaterial | undefined;
  if (!mat) return;
  const t = area > 0 && deposit > 0 ? deposit / (COPPER_DENSITY * area) : 0;
  const k = 1 - Math.exp(-t / COVER_THICKNESS);
  if (g.userData.coating === k) return;
  g.userData.coating = k;
  mat.color.lerpColors(g.userData.kind === 'iron' ? IRON : ZINC, PLATED_COPPER, k);
  mat.metalness = 0.8 * (1 - k) + 0.2 * k;
  mat.roughness = 0.45 * (1 - k) + 0.85 * k;
}

/** A hot plate with a magnetic stirrer: its top's centre is the origin; `halfWidth` m each way. */
export function hotplateMesh(id: string, halfWidth: number, thickness: number): Group {
  const g = new Group();
  g.name = id;
  const w = 2 * halfWidth;
  // grey case, ceramic top and black knob told apart by vertex colour: one draw
  const mat = new MeshStandardMaterial({ vertexColors: true, roughness: 0.7 });
  const body = new Mesh(painted(new BoxGeometry(w, thickness, w), 0x5b6066), mat);
  body.position.y = -thickness / 2;
  const top = new Mesh(painted(new BoxGeometry(w * 0.92, 0.0015, w * 0.92), 0xe9e7e2), mat);
  top.position.y = -0.0006;
  const knob = new Mesh(painted(new CylinderGeometry(0.008, 0.008, 0.008, 16), 0x222222), mat);
  knob.rotation.x = Math.PI / 2;
  knob.position.set(halfWidth * 0.5, -thickness / 2, halfWidth + 0.004);
  g.add(body, top, knob);
  mergeChildrenByMaterial(g);
  return g;
}
