// ?ea: no NaN or Infinity in what the view uploads to the GPU. Walks the scene and checks every
// Float32Array the renderer draws from: geometry attributes (up to each object's draw range, so
// the particle buffer's unused tail is skipped) and float DataTextures bound as uniforms (the
// surface height textures).

import { type BufferGeometry, DataTexture, type Material, type Object3D, type ShaderMaterial } from 'three';

export interface GpuCheck {
  /** arrays and numbers checked */
  arrays: number;
  values: number;
  /** the first non-finite value found, or null */
  bad: string | null;
}

export function checkGpuBuffers(root: Object3D): GpuCheck {
  const out: GpuCheck = { arrays: 0, values: 0, bad: null };
  root.traverse((o) => {
    if (out.bad || !o.visible) return;
    const geo = (o as { geometry?: BufferGeometry }).geometry;
    if (geo?.attributes) {
      for (const [name, attr] of Object.entries(geo.attributes)) {
        const a = (attr as { array?: unknown }).array;
        if (!(a instanceof Float32Array)) continue;
        const isize = (attr as { itemSize: number }).itemSize;
        const limit = Number.isFinite(geo.drawRange.count) ? Math.min(a.length, (geo.drawRange.start + geo.drawRange.count) * isize) : a.length;
        if (!scan(a, limit, out, () => `${o.type} ${o.name || o.uuid.slice(0, 8)} attribute ${name}`)) return;
      }
    }
    const mats = (o as { material?: Material | Material[] }).material;
    for (const m of Array.isArray(mats) ? mats : mats ? [mats] : []) {
      const u = (m as ShaderMaterial).uniforms;
      if (!u) continue;
      for (const [name, { value }] of Object.entries(u)) {
        if (value instanceof DataTexture && value.image.data instanceof Float32Array) {
          const d = value.image.data;
          if (!scan(d, d.length, out, () => `${o.type} ${o.name || o.uuid.slice(0, 8)} texture ${name}`)) return;
        }
      }
    }
  });
  return out;
}

function scan(a: Float32Array, n: number, out: GpuCheck, where: () => string): boolean {
  out.arrays++;
  out.values += n;
  for (let i = 0; i < n; i++) {
    if (!Number.isFinite(a[i])) {
      out.bad = `${where()}[${i}] = ${a[i]}`;
      return false;
    }
  }
  return true;
}
