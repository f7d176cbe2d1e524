// High-contrast outlines on the glassware: each container gets a two-tone band
// drawn just outside its outer profile — a light inner line and a dark outer one, so it stands
// out on a light bench and a dark wall alike — turned each frame about the glass's own axis to
// face the eye (the silhouette of a lathe), with a ring round the rim. The held or focused glass
// is drawn in yellow and black. Added to each ContainerMesh's group; a held or focused prop
// (a dropper, the rod, the wash bottle) gets the same yellow band round its bounding cylinder.
// View-only, hidden unless high contrast is on.

import { Box3, BufferAttribute, BufferGeometry, DoubleSide, Group, Matrix4, Mesh, MeshBasicMaterial, type Object3D, RingGeometry, Vector3 } from 'three';

/** the bands' widths, m: light inside, dark outside */
const INNER_W = 0.002;
const OUTER_W = 0.0026;
const LIGHT = [1, 1, 1];
const DARK = [0.02, 0.02, 0.02];
const FOCUS = [1, 0.82, 0];

interface ProfileShape {
  wall: number;
  profile: { heights: ArrayLike<number>; radii: ArrayLike<number> };
}

/** The outer profile of a glass as glassGeometry draws it: (r, y) from the base to the lip. */
function outerProfile(shape: ProfileShape): [number, number][] {
  const { heights, radii } = shape.profile;
  const w = shape.wall;
  const pts: [number, number][] = [];
  for (let i = 0; i < heights.length; i++) pts.push([radii[i] + w, heights[i] + (i === 0 ? 0 : w)]);
  const n = heights.length - 1;
  pts.push([radii[n] + w * 0.5, heights[n] + w * 1.3]);
  return pts;
}

/** Both sides' bands and the base line, in the local XY plane (normal +z), vertex-coloured. */
function sideGeometry(pts: [number, number][]): BufferGeometry {
  const pos: number[] = [];
  const idx: number[] = [];
  const add = (x: number, y: number) => {
    pos.push(x, y, 0);
    return pos.length / 3 - 1;
  };
  const strip = (a: [number, number][], b: [number, number][]) => {
    for (let i = 0; i + 1 < a.length; i++) {
      const p = add(...a[i]);
      const q = add(...b[i]);
      const r = add(...a[i + 1]);
      const s = add(...b[i + 1]);
      idx.push(p, q, r, r, q, s);
    }
  };
  const colourRuns: number[] = [];
  for (const side of [1, -1]) {
    for (const [r0, r1] of [
      [0, INNER_W],
      [INNER_W, INNER_W + OUTER_W],
    ]) {
      const start = pos.length / 3;
      strip(
        pts.map(([r, y]) => [side * (r + r0), y]),
        pts.map(([r, y]) => [side * (r + r1), y]),
      );
      colourRuns.push(start, pos.length / 3, r0 === 0 ? 1 : 0);
    }
  }
  // the base: a dark line along the bench
  const rb = pts[0][0] + INNER_W + OUTER_W;
  const start = pos.length / 3;
  strip(
    [
      [-rb, 0],
      [rb, 0],
    ],
    [
      [-rb, OUTER_W],
      [rb, OUTER_W],
    ],
  );
  colourRuns.push(start, pos.length / 3, 0);
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(new Float32Array(pos), 3));
  // 1: the light (or focus) tone, 0: dark; the colours are set by tone()
  const tone = new Float32Array(pos.length / 3);
  for (let i = 0; i < colourRuns.length; i += 3) tone.fill(colourRuns[i + 2], colourRuns[i], colourRuns[i + 1]);
  g.setAttribute('tone', new BufferAttribute(tone, 1));
  g.setAttribute('color', new BufferAttribute(new Float32Array(pos.length), 3));
  g.setIndex(idx);
  return g;
}

function paint(g: BufferGeometry, light: number[]): void {
  const tone = g.getAttribute('tone');
  const col = g.getAttribute('color') as BufferAttribute;
  for (let i = 0; i < tone.count; i++) {
    const c = tone.getX(i) > 0.5 ? light : DARK;
    col.setXYZ(i, c[0], c[1], c[2]);
  }
  col.needsUpdate = true;
}

const _eye = new Vector3();
const _m = new Matrix4();
const _box = new Box3();

/** A prop's bounding cylinder in its own frame: a profile for GlassOutline and where its base is. */
function propProfile(obj: Object3D): { shape: ProfileShape; base: Vector3 } | null {
  obj.updateWorldMatrix(true, true);
  const inv = new Matrix4().copy(obj.matrixWorld).invert();
  const box = new Box3();
  obj.traverse((o) => {
    const g = (o as Mesh).geometry;
    if (!(o as Mesh).isMesh || !g || o.userData.outline) return;
    g.computeBoundingBox();
    if (!g.boundingBox) return;
    _box.copy(g.boundingBox).applyMatrix4(_m.multiplyMatrices(inv, o.matrixWorld));
    box.union(_box);
  });
  if (box.isEmpty()) return null;
  const r = Math.max(box.max.x - box.min.x, box.max.z - box.min.z) / 2;
  const h = box.max.y - box.min.y;
  return { shape: { wall: 0, profile: { heights: [0, h], radii: [r, r] } }, base: new Vector3((box.min.x + box.max.x) / 2, box.min.y, (box.min.z + box.max.z) / 2) };
}

export class GlassOutline {
  readonly group = new Group();
  private readonly sides: Mesh<BufferGeometry, MeshBasicMaterial>;
  private readonly rim: Mesh<RingGeometry, MeshBasicMaterial>;
  private focused: boolean | null = null;

  constructor(shape: ProfileShape) {
    const pts = outerProfile(shape);
    const material = new MeshBasicMaterial({ vertexColors: true, side: DoubleSide, toneMapped: false });
    this.sides = new Mesh(sideGeometry(pts), material);
    const [rTop, yTop] = pts[pts.length - 1];
    this.rim = new Mesh(new RingGeometry(rTop, rTop + OUTER_W, 48), new MeshBasicMaterial({ color: 0x050505, side: DoubleSide, toneMapped: false }));
    this.rim.rotation.x = -Math.PI / 2;
    this.rim.position.y = yTop;
    for (const m of [this.sides, this.rim]) {
      m.renderOrder = 4; // after the glass
      m.userData.outline = true;
    }
    this.group.name = 'high-contrast-outline';
    this.group.add(this.sides, this.rim);
    this.setFocused(false);
  }

  setFocused(on: boolean): void {
    if (this.focused === on) return;
    this.focused = on;
    paint(this.sides.geometry, on ? FOCUS : LIGHT);
  }

  /** Turns the bands about the glass's axis to face `eyeWorld`. */
  face(eyeWorld: Vector3): void {
    const parent = this.group.parent;
    if (!parent) return;
    _eye.copy(eyeWorld);
    parent.worldToLocal(_eye);
    this.sides.rotation.y = Math.atan2(_eye.x, _eye.z);
  }

  dispose(): void {
    this.sides.geometry.dispose();
    this.sides.material.dispose();
    this.rim.geometry.dispose();
    this.rim.material.dispose();
  }
}

/** One outline per container, made on first need, and one on the held or focused prop; shown only while `visible`. */
export class Outlines {
  private readonly outlines = new Map<string, GlassOutline>();
  private readonly propOutlines = new Map<string, GlassOutline>();
  /** the prop outlined now (null: none) */
  focusedProp: string | null = null;
  visible = false;

  /** Per frame: hidden, or each container's outline facing the eye, the held/focused one in yellow. */
  update(containers: ReadonlyMap<string, { readonly group: Object3D; readonly container: { readonly shape: ProfileShape } }>, eyeWorld: Vector3, focused: string | null): void {
    for (const [id, m] of containers) {
      let o = this.outlines.get(id);
      if (!o && !this.visible) continue;
      if (!o) {
        o = new GlassOutline(m.container.shape);
        m.group.add(o.group);
        this.outlines.set(id, o);
      }
      o.group.visible = this.visible;
      if (!this.visible) continue;
      o.setFocused(id === focused);
      o.face(eyeWorld);
    }
  }

  /** Per frame: the held or focused prop's outline (the others hidden). */
  updateProps(props: ReadonlyMap<string, Object3D>, eyeWorld: Vector3, focused: string | null): void {
    const id = this.visible && focused && props.has(focused) ? focused : null;
    for (const [k, o] of this.propOutlines) o.group.visible = k === id;
    this.focusedProp = null;
    if (!id) return;
    let o = this.propOutlines.get(id);
    if (!o) {
      const obj = props.get(id)!;
      const p = propProfile(obj);
      if (!p) return;
      o = new GlassOutline(p.shape);
      o.group.position.copy(p.base);
      o.setFocused(true);
      obj.add(o.group);
      this.propOutlines.set(id, o);
    }
    o.group.visible = true;
    o.face(eyeWorld);
    this.focusedProp = id;
  }

  /** For the test hook: how many outlines are drawn. */
  get shown(): number {
    let n = 0;
    for (const o of this.outlines.values()) if (o.group.visible && o.group.parent) n++;
    return n;
  }
}
