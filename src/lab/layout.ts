// Where everything sits on the bench, in model coordinates (SI metres; y up; the bench top
// is model y = 0, x to the learner's right, +z toward the learner). The view puts the whole
// lab group at LAB_OFFSET in the three.js scene, so the bench top stands 0.9 m above a
// `local-floor` origin, 0.5 m in front of it. Liquids are stockroom solutions: their colours
// come from the chemistry (src/lab). Names are locale keys (src/i18n), resolved when shown.

import type { PresetName } from '../liquid/geometry/shape';
import type { SolidKind } from '../liquid/solids/kinds';

export const LAB_OFFSET = { x: 0, y: 0.9, z: -0.5 } as const;

/** A piece of text shown to the learner: a locale key and its values (i18n at display time). */
export interface Label {
  key: string;
  values?: Record<string, string | number>;
}

/** What a container or dropper holds: stockroom solutions (mol/L, null: the stockroom's) and volumes, mL. */
export interface ContentsPart {
  solution: string;
  concM: number | null;
  volume_mL: number;
}

export interface ContainerSpec {
  id: string;
  name: Label;
  preset: PresetName;
  position: [number, number, number];
  volume_mL: number;
  contents: readonly ContentsPart[];
  /** surface grid cells across the diameter (default: the world's). Narrow glass gets fewer:
   * tiny cells make the colour lattices' explicit diffusion take many sub-steps per step. */
  gridN?: number;
}

const water = (volume_mL: number): ContentsPart[] => (volume_mL > 0 ? [{ solution: 'water', concM: null, volume_mL }] : []);

/** The free-exploration bench: real stockroom solutions (colours come from their chemistry). */
export const CONTAINERS: readonly ContainerSpec[] = [
  { id: 'beaker-250', name: { key: 'glass.beaker250' }, preset: 'beaker-250', position: [-0.16, 0, 0.06], volume_mL: 150, contents: [{ solution: 'CuSO4', concM: 0.5, volume_mL: 150 }] },
  {
    id: 'beaker-100',
    name: { key: 'glass.beaker100' },
    preset: 'beaker-100',
    position: [0.02, 0, 0.08],
    volume_mL: 30,
    contents: [
      { solution: 'HCl', concM: 1e-4, volume_mL: 29.5 },
      { solution: 'phenolphthalein', concM: null, volume_mL: 0.5 },
    ],
  },
  { id: 'flask', name: { key: 'glass.flask' }, preset: 'erlenmeyer-250', position: [-0.36, 0, -0.04], volume_mL: 100, contents: [{ solution: 'FeCl3', concM: 0.02, volume_mL: 100 }] },
  { id: 'cylinder', name: { key: 'glass.cylinder' }, preset: 'graduated-cylinder-100', position: [0.3, 0, -0.02], volume_mL: 40, contents: water(40), gridN: 14 },
  { id: 'tube-1', name: { key: 'glass.testTube', values: { n: 1 } }, preset: 'test-tube', position: [0.12, 0.012, -0.16], volume_mL: 8, contents: [{ solution: 'NaCl', concM: 0.1, volume_mL: 8 }], gridN: 10 },
  { id: 'tube-2', name: { key: 'glass.testTube', values: { n: 2 } }, preset: 'test-tube', position: [0.16, 0.012, -0.16], volume_mL: 5, contents: water(5), gridN: 10 },
  { id: 'tube-3', name: { key: 'glass.testTube', values: { n: 3 } }, preset: 'test-tube', position: [0.2, 0.012, -0.16], volume_mL: 0, contents: [], gridN: 10 },
  { id: 'waste', name: { key: 'glass.waste' }, preset: 'beaker-600', position: [-0.56, 0, 0.1], volume_mL: 0, contents: [] },
];

export interface DropperSpec {
  id: string;
  position: [number, number, number];
  solution: string;
  /** mol/L; null: the stockroom's */
  concM: number | null;
  /** one drop, mL */
  drop_mL: number;
}

/** The back row of dropper bottles, left to right. */
export function dropperRow(i: number): [number, number, number] {
  return [-0.27 + 0.055 * i, 0, -0.2];
}

export const DROPPERS: readonly DropperSpec[] = [
  { id: 'dropper-php', solution: 'phenolphthalein', concM: null },
  { id: 'dropper-naoh', solution: 'NaOH', concM: 0.1 },
  { id: 'dropper-hcl', solution: 'HCl', concM: 0.1 },
  { id: 'dropper-btb', solution: 'BTB', concM: null },
  { id: 'dropper-agno3', solution: 'AgNO3', concM: 0.1 },
  { id: 'dropper-nh3', solution: 'NH3', concM: 1 },
].map((d, i) => ({ ...d, position: dropperRow(i), drop_mL: 0.05 }));

/** Display names of glassware presets (lesson benches name their glass by its kind and id). */
export const PRESET_LABEL: Readonly<Record<string, string>> = {
  'beaker-250': 'glass.beaker250',
  'beaker-100': 'glass.beaker100',
  'beaker-600': 'glass.beaker600',
  'erlenmeyer-250': 'glass.flask',
  'graduated-cylinder-100': 'glass.cylinder',
  'test-tube': 'glass.testTubePlain',
  'cylinder-70': 'glass.jar',
  'funnel-55': 'glass.funnel',
  'burette-50': 'glass.burette50',
  'pipette-10': 'glass.pipette10',
  'pipette-25': 'glass.pipette25',
  'graduated-pipette-10': 'glass.gpipette10',
  'cylinder-10': 'glass.cylinder10',
  'cylinder-100': 'glass.cylinder',
  'cylinder-250': 'glass.cylinder250',
  'vol-flask-100': 'glass.volFlask100',
  'vol-flask-250': 'glass.volFlask250',
};

export const ROD = { id: 'rod', name: { key: 'glass.rod' } as Label, length: 0.25, radius: 0.003, position: [0.05, 0.003, 0.24] as [number, number, number] };

export const WASH_BOTTLE = { id: 'wash-bottle', name: { key: 'glass.washBottle' } as Label, position: [-0.6, 0, -0.18] as [number, number, number] };

/** The sink basin beside the bench and the faucet above it. */
export const SINK = {
  min: [0.56, -0.2, -0.26] as [number, number, number],
  max: [0.94, -0.005, 0.24] as [number, number, number],
  faucet: [0.75, 0.32, -0.02] as [number, number, number],
};

export const BENCH = { minX: -0.75, maxX: 0.55, minZ: -0.3, maxZ: 0.3, thickness: 0.04 };

/** The paper towel (liquid/films/towel.ts): folded on the bench at the front right, near the sink; lying on the bench it soaks up what it lies in. */
export const TOWEL = { id: 'towel', name: { key: 'glass.towel' } as Label, position: [0.44, 0.004, 0.2] as [number, number, number] };

/**
 * The solids on the free bench: two ice cubes, a marble chip, a zinc granule, a stir bar
 * and an iron nail in a row in front of the glassware at the left, in front of the pH chart (not on
 * it); [id, kind, size m, centre].
 */
export const FREE_SOLIDS: readonly { id: string; kind: SolidKind; size: number; position: [number, number, number] }[] = [
  { id: 'ice-1', kind: 'ice', size: 0.018, position: [-0.31, 0.009, 0.25] },
  { id: 'ice-2', kind: 'ice', size: 0.016, position: [-0.27, 0.008, 0.25] },
  { id: 'marble-chip', kind: 'marble', size: 0.008, position: [-0.235, 0.004, 0.25] },
  { id: 'zinc-granule', kind: 'zinc', size: 0.004, position: [-0.21, 0.002, 0.25] },
  { id: 'stir-bar', kind: 'stir-bar', size: 0.025, position: [-0.175, 0.003125, 0.25] },
  { id: 'iron-nail', kind: 'iron', size: 0.05, position: [-0.125, 0.0015, 0.25] },
];

/** The hot plate with its magnetic stirrer: the centre of its 8 mm high top, at the front left. */
export const HOTPLATE = { id: 'hotplate', name: { key: 'glass.hotplate' } as Label, position: [-0.42, 0.008, 0.2] as [number, number, number], thickness: 0.008 };

/** How high a dragged object is lifted above the bench, m. */
export const LIFT = 0.12;
