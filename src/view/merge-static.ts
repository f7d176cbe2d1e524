// Fewer draw calls for furniture: the direct mesh children of a group that share a material
// (and a pick id, if any) become one mesh, their local transforms baked into one geometry.
// Used once at build time on props whose parts never move relative to each other.

import { BufferAttribute, type BufferGeometry, Color, type Group, type Material, Mesh } from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

/** Merges `group`'s mesh children by (material, pickId); children for which `keep` is true stay as they are. */
export function mergeChildrenByMaterial(group: Group, keep: (m: Mesh) => boolean = () => false): void {
  const buckets = new Map<string, Mesh[]>();
  const ids = new Map<Material, number>();
  for (const c of [...group.children]) {
    const m = c as Mesh;
    if (!m.isMesh || Array.isArray(m.material) || keep(m)) continue;
    const mat = m.material as Material;
    if (!ids.has(mat)) ids.set(mat, ids.size);
    const key = `${ids.get(mat)}|${m.userData.pickId ?? ''}`;
    const list = buckets.get(key) ?? [];
    list.push(m);
    buckets.set(key, list);
  }
  for (const list of buckets.values()) {
    if (list.length < 2) continue;
    const geos: BufferGeometry[] = [];
    for (const m of list) {
      m.updateMatrix();
      const g = m.geometry.index ? m.geometry.toNonIndexed() : m.geometry.clone();
      g.applyMatrix4(m.matrix);
      geos.push(g);
    }
    const merged = mergeGeometries(geos, false);
    for (const g of geos) g.dispose();
    if (!merged) continue;
    const one = new Mesh(merged, list[0].material);
    one.userData = { ...list[0].userData };
    one.renderOrder = list[0].renderOrder;
    for (const m of list) {
      group.remove(m);
      m.geometry.dispose();
    }
    group.add(one);
  }
}

const _c = new Color();

/** `geo` with every vertex coloured `colour` (a hex number is sRGB; three's vertex colours are
 * stored linear, as a Color holds them): parts of one vertex-coloured material merge into one draw. */
export function painted<T extends BufferGeometry>(geo: T, colour: number | Color): T {
  if (typeof colour === 'number') _c.set(colour);
  else _c.copy(colour);
  const n = geo.getAttribute('position').count;
  const rgb = new Float32Array(n * 3);
  for (let i = 0; i < n; i++) rgb.set([_c.r, _c.g, _c.b], i * 3);
  geo.setAttribute('color', new BufferAttribute(rgb, 3));
  return geo;
}
