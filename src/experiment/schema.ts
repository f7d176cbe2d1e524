// The zod schema of an experiment file. The file is in lab units: mm, mL,
// degrees, seconds. Objects are strict: an unknown key is an error naming its path, so a typo
// never passes silently. Names may be added here but never renamed: teachers' files use them.
// Cross-references (ids, stockroom solutions, overlapping actions) are checked in load.ts.

import { z } from 'zod';
import { PRESET_NAMES } from '../liquid/geometry/shape';
import { SOLID_KINDS } from '../liquid/solids/kinds';
import { quote } from './errors';
import { CHEM_ID_PATTERN, ID_PATTERN, LIMITS, MIN_GLASS_HEIGHT_MM, MIN_GLASS_RADIUS_MM, RESERVED_IDS } from './limits';

/** The message for a wrong type, or `required: …` when the field is missing. */
const typeError = (msg: string) => (iss: { input?: unknown }) => (iss.input === undefined ? `required: ${msg}` : msg);

const between = (min: number, max: number, what = 'number') => {
  const msg = `expected ${what} between ${min} and ${max}`;
  return z.number({ error: typeError(msg) }).min(min, msg).max(max, msg);
};
const positive = (max: number, what = 'number') => {
  const msg = `expected ${what} greater than 0 and at most ${max}`;
  return z.number({ error: typeError(msg) }).gt(0, msg).max(max, msg);
};
const count = (min: number, max: number) => {
  const msg = `expected a whole number between ${min} and ${max}`;
  return z.number({ error: typeError(msg) }).int(msg).min(min, msg).max(max, msg);
};

const idMsg = `expected an id: 1 to ${LIMITS.maxIdLength} letters, digits, '_', '-' or '.'`;
const reservedMsg = (what: string) => (iss: { input?: unknown }) =>
  `${quote(iss.input)} is a name every JavaScript object already has; choose another ${what}`;
/** An object id (container, dropper, rod, step, question, unknown): the id pattern, and no name of Object.prototype. */
export const Id = z
  .string({ error: typeError(idMsg) })
  .regex(ID_PATTERN, idMsg)
  .max(LIMITS.maxIdLength, idMsg)
  .refine((s) => !RESERVED_IDS.has(s), { error: reservedMsg('id') });

const chemMsg = `expected a chemical id: 1 to ${LIMITS.maxIdLength} letters, digits, '(', ')', '+', '-', '_' or '.'`;
/** A stockroom solution, species or solid id, e.g. "Pb(NO3)2", "Cu(NH3)4+2" (no other characters). */
export const ChemId = (what: string) =>
  z
    .string({ error: typeError(`${chemMsg} (${what})`) })
    .regex(CHEM_ID_PATTERN, chemMsg)
    .max(LIMITS.maxIdLength, chemMsg)
    .refine((s) => !RESERVED_IDS.has(s), { error: reservedMsg(what) });

const colorMsg = 'expected an sRGB hex colour like "#3a7bd5"';
export const Color = z.string({ error: typeError(colorMsg) }).regex(/^#(?:[0-9a-fA-F]{3}|[0-9a-fA-F]{6})$/, colorMsg);

const C = LIMITS.maxCoord_mm;
const coord = between(-C, C);
export const Vec3mm = z.tuple([coord, coord, coord], { error: typeError('expected [x, y, z] in mm') });
const qc = between(-1, 1);
export const Quaternion = z
  .tuple([qc, qc, qc, qc], { error: 'expected a quaternion [x, y, z, w]' })
  .refine((q) => Math.hypot(...q) > 1e-6, 'expected a non-zero quaternion');

const Time = between(0, LIMITS.maxTime_s, 'seconds');
const Duration = between(0, LIMITS.maxTime_s, 'seconds');
const Tilt = between(0, 180, 'number');
const Azimuth = between(-360, 360, 'number');
const Mm = (max: number) => positive(max, 'mm');
const Volume = between(0, 10_000, 'mL');
const Conc = between(0, 20, 'mol/L');

export const Orientation = {
  /** tips the axis from vertical, deg */
  tilt_deg: Tilt.optional().describe('tips the axis from vertical, degrees (0 upright, 180 upside down)'),
  /** the world direction the axis tips toward, deg from +x toward +z */
  azimuth_deg: Azimuth.optional().describe('the direction the axis tips toward, degrees (0 is +x, 90 is +z)'),
  /** turns the object about its own axis first, deg (the spout's direction) */
  yaw_deg: Azimuth.optional().describe("turns the object about its own axis first, degrees (a beaker's spout is at local +x)"),
  /** [x, y, z, w]; instead of tilt_deg/azimuth_deg/yaw_deg */
  quaternion: Quaternion.optional().describe('orientation [x, y, z, w], instead of tilt_deg/azimuth_deg/yaw_deg'),
};

// ---- glassware ----------------------------------------------------------------------------
const wall_mm = between(0.3, 10, 'mm').optional();
/** The smallest glass the model resolves (a capillary tube): radii ≥ 2 mm, heights ≥ 5 mm. */
const Radius = between(MIN_GLASS_RADIUS_MM, 500, 'mm');
const Height = between(MIN_GLASS_HEIGHT_MM, 2000, 'mm');
const RoundDims = { inner_radius_mm: Radius, height_mm: Height, wall_mm };
export const Shape = z.discriminatedUnion('kind', [
  z.strictObject({ kind: z.literal('cylinder'), ...RoundDims }),
  z.strictObject({
    kind: z.literal('beaker'),
    ...RoundDims,
    spout_depth_mm: between(0, 50, 'mm').optional(),
  }),
  z.strictObject({
    kind: z.literal('erlenmeyer'),
    base_radius_mm: Radius,
    neck_radius_mm: Radius,
    cone_height_mm: Height,
    neck_height_mm: Mm(2000),
    wall_mm,
  }),
  z.strictObject({ kind: z.literal('test-tube'), ...RoundDims }),
  z.strictObject({ kind: z.literal('graduated-cylinder'), ...RoundDims }),
]);

const presetMsg = `expected one of the presets ${PRESET_NAMES.join(', ')}`;
export const Preset = z.enum(PRESET_NAMES as [string, ...string[]], { error: typeError(presetMsg) });

const SolutionId = ChemId('stockroom solution id');

export const MixPart = z.strictObject({
  solution: SolutionId,
  conc_M: Conc.optional(),
  volume_mL: Volume,
});

/**
 * One of three forms (checked in load.ts, so that the error names the field):
 * `{ volume_mL, color }` coloured water; `{ solution, conc_M?, volume_mL, color? }`;
 * `{ mix: [{ solution, conc_M?, volume_mL }, …], color? }`.
 */
export const Contents = z.strictObject({
  volume_mL: Volume.optional(),
  color: Color.optional(),
  solution: SolutionId.optional(),
  conc_M: Conc.optional(),
  mix: z.array(MixPart).min(1, 'expected at least one part').max(LIMITS.maxMixParts, `expected at most ${LIMITS.maxMixParts} parts`).optional(),
  /** the colour that liquid flowing into this container is drawn with, when it has none */
  inflow_color: Color.optional(),
});

export const Container = z.strictObject({
  id: Id,
  preset: Preset.optional().describe('named glassware; give this or shape'),
  shape: Shape.optional().describe('explicit inner dimensions in mm; give this or preset'),
  position_mm: Vec3mm.describe('[x, y, z] mm of the centre of the outer base; y up, bench top y = 0'),
  ...Orientation,
  contents: Contents.optional().describe('{ volume_mL, color } or { solution, conc_M?, volume_mL, color? } or { mix: [...] }'),
  inflow_color: Color.optional().describe('colour for liquid poured in that has none of its own'),
  gas_to: Id.optional().describe('a bung with a delivery tube into this other glass: the gas this liquid releases dissolves there'),
});

export const Dropper = z.strictObject({
  id: Id,
  solution: SolutionId,
  conc_M: Conc.optional(),
  color: Color.optional(),
  /** one drop's volume, mL (default 0.05) */
  drop_mL: between(0.005, 1, 'mL').optional(),
  /** where the dropper rests, tip position, mm (default: a rack behind the bench) */
  position_mm: Vec3mm.optional(),
});

export const Rod = z.strictObject({
  id: Id,
  /** where the rod rests, its bottom tip, mm */
  position_mm: Vec3mm.optional(),
  length_mm: between(20, 1000, 'mm').optional(),
  radius_mm: between(0.5, 20, 'mm').optional(),
});

// ---- actions -------------------------------------------------------------------------------
export const Pour = z.strictObject({
  from: Id,
  into: Id,
  tilt_deg: Tilt,
  for_s: Duration,
  /** the direction of the pour, deg: from the lip toward the centre of `into` (default: from where `from` starts) */
  azimuth_deg: Azimuth.optional(),
});

export const Move = z.strictObject({
  object: Id,
  to_mm: Vec3mm,
  over_s: Duration,
  ...Orientation,
});

export const Tilt_ = z.strictObject({
  container: Id,
  tilt_deg: Tilt,
  azimuth_deg: Azimuth.optional(),
  over_s: Duration,
});

export const Wait = z.strictObject({ for_s: Duration });

export const Axis = z.union([z.enum(['x', 'y', 'z']), z.tuple([between(-1, 1), between(-1, 1), between(-1, 1)])], {
  error: 'expected "x", "y", "z" or a direction [x, y, z]',
});

export const Shake = z.strictObject({
  container: Id,
  amplitude_mm: between(0, 100, 'mm'),
  hz: between(0, 30, 'Hz'),
  for_s: Duration,
  axis: Axis.optional(),
});

export const Frame = z.strictObject({
  t_s: Duration,
  position_mm: Vec3mm,
  ...Orientation,
});

export const Keyframes = z.strictObject({
  object: Id,
  frames: z.array(Frame, { error: typeError('expected an array of frames') }).min(1, 'expected at least one frame').max(LIMITS.maxKeyframes, `expected at most ${LIMITS.maxKeyframes} frames`),
});

export const Stir = z.strictObject({
  in: Id,
  turns_per_s: between(0, 10, 'turns/s'),
  direction: z.enum(['cw', 'ccw'], { error: typeError('expected "cw" or "ccw" (as seen from above)') }),
  radius_mm: between(0, 500, 'mm'),
  for_s: Duration,
  /** how far the rod's tip goes below the container's rim, mm (default: to 10 mm above the inside bottom) */
  depth_mm: between(0, 2000, 'mm').optional(),
  /** which rod (default: the first rod, "rod" unless `rods` says otherwise) */
  rod: Id.optional(),
});

export const Drip = z.strictObject({
  from: Id,
  into: Id,
  drops: count(1, LIMITS.maxDrops),
  /** seconds between drops (default 0.5) */
  interval_s: between(0.05, 60, 'seconds').optional(),
});

export const Faucet = z.strictObject({
  on: z.boolean({ error: typeError('expected true or false') }),
  /** flow while on, mL/s (default 10) */
  flow_mL_s: between(0, 200, 'mL/s').optional(),
});

/** A burette's stopcock turned to `open` (0 closed … 1 fully open) over `over_s`. */
export const Stopcock = z.strictObject({
  burette: Id,
  open: between(0, 1, 'number'),
  over_s: Duration,
});

/** A transfer with a volumetric pipette: fill it to its mark in `from`, deliver it into `into`. */
export const Pipette = z.strictObject({
  from: Id,
  into: Id,
  /** the pipette's nominal volume, mL: a volumetric pipette delivers that and nothing else */
  volume_mL: positive(1000, 'mL'),
  /** which pipette (default: the bench's volumetric pipette of that volume) */
  pipette: Id.optional(),
});

/** A pH meter's (or thermometer's) probe in a glass for `for_s`; then back in its holder, the display holding its last reading. */
export const Probe = z.strictObject({
  /** a "ph-meter" or "thermometer" of `instruments` */
  meter: Id,
  in: Id,
  for_s: positive(LIMITS.maxTime_s, 'seconds'),
  /** the tip: [offset from the glass's axis, height above the inside bottom], mm (default [0, 8]) */
  at_mm: z.tuple([between(-500, 500, 'mm'), between(0, 2000, 'mm')], { error: typeError('expected [offset, height] in mm') }).optional(),
  /** calibrate the meter at the end against this buffer's pH (the glass holds that buffer) */
  calibrate_pH: between(0, 14, 'pH').optional(),
});

/** A fresh pH test strip dipped into a glass. */
export const Dip = z.strictObject({
  /** a "ph-strips" pad of `instruments` */
  strip: Id,
  in: Id,
});

/** A stoppered volumetric flask inverted `times` times to mix it. */
export const Invert = z.strictObject({
  container: Id,
  times: count(1, 100),
});

/** A delivery tube from a glass closed by a bung into another glass's liquid: the gas the first releases dissolves in the second. */
export const GasTo = z.strictObject({
  from: Id,
  into: Id,
  /** how long the tube stays in, s (default: to the end of the run) */
  for_s: positive(LIMITS.maxTime_s, 'seconds').optional(),
});

/** A solid body dropped into a glass: let go just over its mouth. */
export const DropSolid = z.strictObject({
  solid: Id,
  into: Id,
});

/** A hot plate's magnetic stirrer run at `rpm` for `for_s`, then off. */
export const StirrerAction = z.strictObject({
  /** a plate of `hotplates` */
  plate: Id,
  rpm: between(0, 1500, 'rpm'),
  for_s: Duration,
});

/** A hot plate's heater set to `set_C` °C or "off"; with `for_s`, off again after that long. */
export const HotplateAction = z.strictObject({
  /** a plate of `hotplates` */
  plate: Id,
  set_C: z.union([between(30, 350, '°C'), z.literal('off')], { error: typeError('expected a temperature from 30 to 350 °C or "off"') }),
  for_s: Duration.optional(),
});

/** The action kinds, each a key of an action object; exactly one per action. */
export const ACTION_KINDS = ['pour', 'move', 'tilt', 'wait', 'shake', 'keyframes', 'stir', 'drip', 'faucet', 'stopcock', 'pipette', 'probe', 'dip', 'invert', 'gas_to', 'drop_solid', 'stirrer', 'hotplate'] as const;
export type ActionKind = (typeof ACTION_KINDS)[number];

export const Action = z.strictObject({
  /** when the action starts, s (default: when the action before it in the file ends) */
  at_s: Time.optional().describe('start time, s (default: when the previous action in the file ends)'),
  pour: Pour.optional().describe('carry `from` over `into`, tilt to tilt_deg, hold for_s, bring it back'),
  move: Move.optional().describe('move an object to to_mm over over_s'),
  tilt: Tilt_.optional().describe('tip a container in place to tilt_deg toward azimuth_deg'),
  wait: Wait.optional().describe('do nothing for for_s'),
  shake: Shake.optional().describe('shake a container back and forth'),
  keyframes: Keyframes.optional().describe('low-level poses; frame times are relative to at_s'),
  stir: Stir.optional().describe('stir with a glass rod, cw or ccw as seen from above'),
  drip: Drip.optional().describe('drops from a dropper into a container'),
  faucet: Faucet.optional().describe('turn the bench tap on or off'),
  stopcock: Stopcock.optional().describe("turn a burette's stopcock to open (0 closed … 1 fully open) over over_s"),
  pipette: Pipette.optional().describe('fill a volumetric pipette to its mark in `from` and deliver it into `into`'),
  probe: Probe.optional().describe("put a pH meter's or thermometer's probe in a glass for for_s (optionally calibrating against a buffer at the end)"),
  dip: Dip.optional().describe('dip a fresh pH test strip into a glass'),
  invert: Invert.optional().describe('invert a stoppered volumetric flask `times` times to mix it'),
  drop_solid: DropSolid.optional().describe('drop a solid body (ice, marble, zinc, stir bar) into a glass'),
  stirrer: StirrerAction.optional().describe("run a hot plate's magnetic stirrer at rpm for for_s, then stop it"),
  hotplate: HotplateAction.optional().describe("switch a hot plate's heater to set_C °C (30-350) or \"off\"; with for_s, off again after that long"),
  gas_to: GasTo.optional().describe('a delivery tube leads the gas `from` releases (CO2 …) into the liquid of `into` for for_s (default: to the end)'),
});

/** An instrument on the bench. */
export const Instrument = z.strictObject({
  id: Id,
  kind: z.enum(['ph-meter', 'thermometer', 'ph-strips'], { error: typeError('expected "ph-meter", "thermometer" or "ph-strips"') }),
  /** a pH meter's electrode error is drawn from this seed (default 1) */
  seed: count(0, 2 ** 31 - 1).optional(),
});

const solidKindMsg = `expected one of ${SOLID_KINDS.map((k) => JSON.stringify(k)).join(', ')}`;
/** A solid body on the bench: where its centre starts (default: on the bench in front of the glassware). */
export const Solid = z.strictObject({
  id: Id,
  kind: z.enum(SOLID_KINDS, { error: typeError(solidKindMsg) }),
  /** an ice cube's edge, a marble chip's or zinc granule's diameter, a stir bar's length, mm */
  size_mm: between(1, 60, 'mm'),
  position_mm: Vec3mm.optional(),
});

/** A hot plate with a magnetic stirrer: the centre of its top, mm; a glass stands on it when its base is there. */
export const Hotplate = z.strictObject({
  id: Id,
  position_mm: Vec3mm,
});

export const ExperimentFile = z.strictObject({
  /** a link to docs/experiment.schema.json, for editors; ignored */
  $schema: z.string().max(LIMITS.maxStringLength).optional(),
  title: z.string().max(200, 'expected a title of at most 200 characters').optional(),
  /** how long to simulate, s (default: 2 s after the last action ends) */
  until_s: positive(LIMITS.maxTime_s, 'seconds').optional().describe('how long to simulate, s (default: 2 s after the last action)'),
  containers: z.array(Container, { error: typeError('expected an array of containers') }).min(1, 'expected at least one container').max(LIMITS.maxContainers, `expected at most ${LIMITS.maxContainers} containers`),
  droppers: z.array(Dropper).max(LIMITS.maxDroppers, `expected at most ${LIMITS.maxDroppers} droppers`).optional(),
  rods: z.array(Rod).max(LIMITS.maxRods, `expected at most ${LIMITS.maxRods} rods`).optional(),
  instruments: z.array(Instrument).max(16, 'expected at most 16 instruments').optional().describe('pH meters, thermometers and pads of pH strips'),
  solids: z.array(Solid).max(32, 'expected at most 32 solids').optional().describe('ice cubes, marble chips, zinc granules and stir bars'),
  hotplates: z.array(Hotplate).max(8, 'expected at most 8 hot plates').optional().describe('hot plates with a magnetic stirrer; a glass stands on one when its base is at the plate top'),
  actions: z.array(Action).max(LIMITS.maxActions, `expected at most ${LIMITS.maxActions} actions`).optional(),
});

export type ExperimentFileData = z.infer<typeof ExperimentFile>;
export type ContainerData = z.infer<typeof Container>;
export type ContentsData = z.infer<typeof Contents>;
export type ShapeData = z.infer<typeof Shape>;
export type ActionData = z.infer<typeof Action>;
export type FrameData = z.infer<typeof Frame>;
export type OrientationData = Pick<FrameData, 'tilt_deg' | 'azimuth_deg' | 'yaw_deg' | 'quaternion'>;
