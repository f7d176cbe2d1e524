// The normalised experiment: what load.ts makes of a valid file, in SI (m, m³, s, rad) with
// shapes built by the geometry makers and orientations as quaternions. The world and the
// compiler read only this, never the raw file.

import type { ContainerShape, PresetName } from '../liquid/geometry/shape';
import type { Quat } from '../liquid/math/quat';
import type { Vec3 } from '../liquid/math/vec3';
import type { SolidKind } from '../liquid/solids/kinds';

export interface Pose {
  /** m; for glassware the centre of the outer base, for a rod or dropper its bottom tip */
  position: Vec3;
  /** local → world */
  quaternion: Quat;
}

export interface ContentsPart {
  /** a stockroom id, e.g. `HCl`; `water` for plain (coloured) water */
  solution: string;
  /** mol/L, or null for the stockroom's own concentration */
  concM: number | null;
  /** m³ */
  volume: number;
}

export interface ContentsSpec {
  /** total initial volume, m³ (0 for an empty container) */
  volume: number;
  /** '#rrggbb', or null to take the colour from the chemistry */
  color: string | null;
  parts: ContentsPart[];
  /** the colour that inflowing liquid without its own colour is drawn with, or null */
  inflowColor: string | null;
}

export interface ContainerSpec {
  id: string;
  shape: ContainerShape;
  preset: PresetName | null;
  pose: Pose;
  contents: ContentsSpec;
  /** a bung with a delivery tube into this other glass from the start (the file's gas_to), or null */
  gasTo: string | null;
}

export interface DropperSpec {
  id: string;
  solution: string;
  concM: number | null;
  color: string | null;
  /** one drop, m³ */
  dropVolume: number;
  /** the resting pose; the position is the dropper's tip */
  pose: Pose;
}

export interface RodSpec {
  id: string;
  /** m */
  length: number;
  /** m */
  radius: number;
  /** the resting pose; the position is the bottom tip and the rod's axis is local +y */
  pose: Pose;
}

export interface FrameSpec {
  /** s after the action's start */
  t: number;
  position: Vec3;
  /** null: keep the previous frame's orientation */
  quaternion: Quat | null;
}

export type ActionBody =
  | { kind: 'pour'; from: string; into: string; tilt: number; hold: number; azimuth: number | null }
  | { kind: 'move'; object: string; to: Vec3; over: number; quaternion: Quat | null }
  | { kind: 'tilt'; container: string; tilt: number; azimuth: number | null; over: number }
  | { kind: 'wait'; for: number }
  | { kind: 'shake'; container: string; amplitude: number; hz: number; for: number; axis: Vec3 }
  | { kind: 'keyframes'; object: string; frames: FrameSpec[] }
  | { kind: 'stir'; in: string; rod: string; turnsPerS: number; direction: 'cw' | 'ccw'; radius: number; for: number; depth: number | null }
  | { kind: 'drip'; from: string; into: string; drops: number; interval: number }
  | { kind: 'faucet'; on: boolean; flow: number }
  | { kind: 'stopcock'; burette: string; open: number; over: number }
  /** fill: how long the filler draws to the mark, s; deliver: free delivery and the touch-off, s */
  | { kind: 'pipette'; pipette: string; from: string; into: string; fill: number; deliver: number }
  /** x: the tip's offset from the axis, h: its height above the inside bottom, m; calibrate: a buffer's pH or null */
  | { kind: 'probe'; meter: string; in: string; for: number; x: number; h: number; calibrate: number | null }
  | { kind: 'dip'; strip: string; in: string }
  | { kind: 'invert'; container: string; times: number }
  /** a delivery tube leads the gas `from` releases into `into` for `for` s (null: to the end) */
  | { kind: 'gas_to'; from: string; into: string; for: number | null }
  /** a solid dropped into a glass */
  | { kind: 'drop_solid'; solid: string; into: string }
  /** a hot plate's stirrer at rpm for `for` s */
  | { kind: 'stirrer'; plate: string; rpm: number; for: number }
  /** a hot plate's heater at `set` °C (null: off), for `for` s then off (null: stays) */
  | { kind: 'hotplate'; plate: string; set: number | null; for: number | null };

export type ActionSpec = ActionBody & {
  /** the action's index in the file, for messages */
  index: number;
  /** s */
  start: number;
  /** s; when the objects it moves are free again */
  end: number;
};

export type ObjectKind = 'container' | 'dropper' | 'rod';

export interface InstrumentModelSpec {
  id: string;
  kind: 'ph-meter' | 'thermometer' | 'ph-strips';
  seed: number;
}

/** A solid body: size m (edge, diameter or length), its centre's starting position m. */
export interface SolidModelSpec {
  id: string;
  kind: SolidKind;
  size: number;
  position: Vec3;
}

/** A hot plate: the centre of its top, m. */
export interface HotplateModelSpec {
  id: string;
  position: Vec3;
}

export interface Experiment {
  fileName: string;
  title: string;
  /** s */
  untilS: number;
  containers: ContainerSpec[];
  droppers: DropperSpec[];
  rods: RodSpec[];
  /** pH meters, thermometers, pH strips */
  instruments: InstrumentModelSpec[];
  /** ice, marble chips, zinc granules, stir bars */
  solids: SolidModelSpec[];
  /** hot plates with a stirrer */
  hotplates: HotplateModelSpec[];
  /** in file order */
  actions: ActionSpec[];
}
