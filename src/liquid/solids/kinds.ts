// The kinds of solid body in the liquid (docs/model.md, "Beyond the paper: solids in the
// liquid"): shape, density, and the cloud of volume cells (buoyancy) and contact spheres
// (contact with the glass and the bench) each is built from, in the body's own frame (m).
// Units: SI (m, kg/m³).

export const SOLID_KINDS = ['ice', 'marble', 'zinc', 'iron', 'stir-bar'] as const;
export type SolidKind = (typeof SOLID_KINDS)[number];

/** Whether a string names a solid kind. */
export function isSolidKind(k: string): k is SolidKind {
  return (SOLID_KINDS as readonly string[]).includes(k);
}

/** kg/m³ */
export const ICE_DENSITY = 917;
/** the model's water for melt: 1.000 g/mL, so melt volume = 0.917 × the ice volume */
export const MELT_WATER_DENSITY = 1000;
/** buoyancy's liquid density, kg/m³ (water at 20 °C) */
export const LIQUID_DENSITY = 998;
/** dynamic viscosity of water at 20 °C, Pa·s */
export const LIQUID_VISCOSITY = 1.0e-3;

export interface KindInfo {
  shape: 'cube' | 'sphere' | 'capsule';
  density: number;
  /** cells per axis for a cube or sphere; along the axis for a capsule */
  cells: number;
  /** a capsule's diameter over its length (default CAPSULE_ASPECT) */
  aspect?: number;
}

export const KIND_INFO: Readonly<Record<SolidKind, KindInfo>> = {
  ice: { shape: 'cube', density: ICE_DENSITY, cells: 4 },
  marble: { shape: 'sphere', density: 2710, cells: 3 },
  zinc: { shape: 'sphere', density: 7140, cells: 3 },
  // an iron nail: a 50 mm nail has a 3 mm shank (aspect 0.06); mild steel 7850 kg/m³
  iron: { shape: 'capsule', density: 7850, cells: 8, aspect: 0.06 },
  'stir-bar': { shape: 'capsule', density: 4000, cells: 6 },
};

/**
 * The material a body's surface reaction consumes (src/chem/kinetics/surface.ts),
 * kg/mol: calcite CaCO₃ 100.087 g/mol, zinc 65.38 g/mol, iron 55.845 g/mol (IUPAC 2021 atomic
 * weights; a nail's steel taken as iron). Ice and the
 * PTFE of a stir bar take no part.
 */
export const MOLAR_MASS: Readonly<Partial<Record<SolidKind, number>>> = { marble: 0.100087, zinc: 0.06538, iron: 0.055845 };

/** A capsule's diameter over its length (a stir bar). */
export const CAPSULE_ASPECT = 0.25;

/** A capsule kind's diameter over its length (a stir bar 0.25, a nail 0.06). */
export function capsuleAspect(kind: SolidKind): number {
  return KIND_INFO[kind].aspect ?? CAPSULE_ASPECT;
}

/** A body's volume, m³, for its size s (edge, diameter or length). */
export function solidVolume(kind: SolidKind, s: number): number {
  const sh = KIND_INFO[kind].shape;
  if (sh === 'cube') return s * s * s;
  if (sh === 'sphere') return (Math.PI / 6) * s * s * s;
  const d = capsuleAspect(kind) * s;
  const r = d / 2;
  return Math.PI * r * r * (s - d) + (4 / 3) * Math.PI * r * r * r;
}

/** Its whole surface area, m². */
export function solidArea(kind: SolidKind, s: number): number {
  const sh = KIND_INFO[kind].shape;
  if (sh === 'cube') return 6 * s * s;
  if (sh === 'sphere') return Math.PI * s * s;
  const d = capsuleAspect(kind) * s;
  return Math.PI * d * (s - d) + Math.PI * d * d;
}

/** The drag's reference size (m): a cube's edge, a sphere's diameter, a capsule's diameter. */
export function dragSize(kind: SolidKind, s: number): number {
  return KIND_INFO[kind].shape === 'capsule' ? capsuleAspect(kind) * s : s;
}

/** The isotropic moment of inertia per unit mass, m²: cube s²/6, sphere d²/10, capsule about a short axis ≈ L²/12. */
export function inertiaPerMass(kind: SolidKind, s: number): number {
  const sh = KIND_INFO[kind].shape;
  if (sh === 'cube') return (s * s) / 6;
  if (sh === 'sphere') return (s * s) / 10;
  return (s * s) / 12;
}

/** Cell centres in the body frame for size 1 (scaled by the size), 3 floats each, and each cell's height (a fraction of the size). */
export function unitCells(kind: SolidKind): { points: Float64Array; height: number } {
  const info = KIND_INFO[kind];
  const n = info.cells;
  const pts: number[] = [];
  if (info.shape === 'capsule') {
    // cells along the axis (local x), each a slice of the capsule
    for (let i = 0; i < n; i++) pts.push(-0.5 + (i + 0.5) / n, 0, 0);
    return { points: Float64Array.from(pts), height: capsuleAspect(kind) };
  }
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++)
      for (let k = 0; k < n; k++) {
        const x = -0.5 + (i + 0.5) / n;
        const y = -0.5 + (j + 0.5) / n;
        const z = -0.5 + (k + 0.5) / n;
        // a sphere keeps the cells of its cube in equal share (its volume is divided equally; centres stay inside)
        pts.push(info.shape === 'sphere' ? x * 0.8 : x, info.shape === 'sphere' ? y * 0.8 : y, info.shape === 'sphere' ? z * 0.8 : z);
      }
  return { points: Float64Array.from(pts), height: info.shape === 'sphere' ? 0.8 / n : 1 / n };
}

/** Contact spheres in the body frame for size 1: [x, y, z, r] each. */
export function unitContacts(kind: SolidKind): Float64Array {
  const sh = KIND_INFO[kind].shape;
  if (sh === 'sphere') return Float64Array.from([0, 0, 0, 0.5]);
  if (sh === 'capsule') {
    const r = capsuleAspect(kind) / 2;
    return Float64Array.from([-0.5 + r, 0, 0, r, 0.5 - r, 0, 0, r]);
  }
  const c: number[] = [];
  for (const x of [-0.5, 0.5]) for (const y of [-0.5, 0.5]) for (const z of [-0.5, 0.5]) c.push(x, y, z, 0);
  return Float64Array.from(c);
}
