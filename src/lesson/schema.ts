// The zod schema of a lesson file (lesson files). A lesson extends the experiment
// format: `apparatus` is an experiment's containers, droppers and rods (the schema pieces of
// src/experiment, unchanged), and `script` is a list of its actions. Text the learner reads is
// given in both languages, `{ "ja": …, "en": … }`. Objects are strict, so a typo is an error
// naming its path. Cross-references (ids, species, unknowns) are checked in load.ts.

import { z } from 'zod';
import { LIMITS } from '../experiment/index';
import { GAS_IDS } from '../chem/kinetics/index';
import { Action, ChemId, Container, Dropper, Id, Instrument, Rod } from './experiment-parts';

const typeError = (msg: string) => (iss: { input?: unknown }) => (iss.input === undefined ? `required: ${msg}` : msg);
const num = (min: number, max: number, what = 'number') => {
  const msg = `expected ${what} between ${min} and ${max}`;
  return z.number({ error: typeError(msg) }).min(min, msg).max(max, msg);
};
const text = (max: number) => {
  const msg = `expected text of 1 to ${max} characters`;
  return z.string({ error: typeError(msg) }).min(1, msg).max(max, msg);
};

/** Text in both languages; both are required. */
export const Localized = (max = 1000) =>
  z.strictObject({ ja: text(max), en: text(max) }, { error: typeError('expected { "ja": "…", "en": "…" }') });

export const LANGS = ['ja', 'en'] as const;
export type Lang = (typeof LANGS)[number];

// ---- completion checks ---------------------------------------------------------------------
const Conc = num(0, 20, 'mol/L');
const mL = num(0, 10_000, 'mL');
const species = ChemId('species id such as "Cu(NH3)4+2"');

export const Check: z.ZodType<CheckData> = z.lazy(() =>
  z.union(
    [
      z.strictObject({ volume: z.strictObject({ container: Id, min_mL: mL.optional(), max_mL: mL.optional() }) }),
      z.strictObject({ species: z.strictObject({ container: Id, id: species, min_mol_L: Conc.optional(), max_mol_L: Conc.optional() }) }),
      z.strictObject({ solid: z.strictObject({ container: Id, id: species, min_mg: num(0, 1e6, 'mg').optional(), max_mg: num(0, 1e6, 'mg').optional() }) }),
      z.strictObject({ pH: z.strictObject({ container: Id, min: num(-2, 16).optional(), max: num(-2, 16).optional() }) }),
      z.strictObject({ stirred: z.strictObject({ container: Id, min_s: num(0, LIMITS.maxTime_s, 'seconds') }) }),
      z.strictObject({ mixed: z.strictObject({ container: Id, min_mixedness: num(0, 1) }) }),
      z.strictObject({ spilled: z.strictObject({ max_mL: mL }) }),
      z.strictObject({ drops: z.strictObject({ dropper: Id, min: num(0, 100_000, 'drops') }) }),
      z.strictObject({ added: z.strictObject({ container: Id, min_mL: mL.optional(), max_mL: mL.optional() }) }),
      z.strictObject({
        meter: z.strictObject({
          /** a "ph-meter" of the apparatus's instruments */
          meter: Id,
          /** at least this many calibration points (1 or 2) */
          calibrated: num(1, 2, 'calibration points').optional(),
          /** the glass the probe is in or was last in */
          container: Id.optional(),
          /** the pH the meter shows */
          min: num(-2, 16).optional(),
          max: num(-2, 16).optional(),
        }),
      }),
      z.strictObject({
        /** the liquid's temperature in a glass, °C; with `thermometer`, that probe thermometer is in the glass and reads min_C..max_C */
        temperature: z.strictObject({ container: Id, thermometer: Id.optional(), min_C: num(-50, 500, '°C').optional(), max_C: num(-50, 500, '°C').optional() }),
      }),
      z.strictObject({
        /** a pH strip: the last strip from pad `strips` was dipped in `container`, and the printed chart's pH it matches is min_pH..max_pH */
        dip: z.strictObject({ strips: Id, container: Id.optional(), min_pH: num(0, 14).optional(), max_pH: num(0, 14).optional() }),
      }),
      z.strictObject({
        /** the gas a glass's liquid has released in all (also what a delivery tube led away), mmol */
        gas: z.strictObject({ container: Id, id: z.enum(GAS_IDS as [string, ...string[]], { error: typeError(`expected a gas: ${GAS_IDS.join(', ')}`) }), min_mmol: num(0, 1e6, 'mmol').optional(), max_mmol: num(0, 1e6, 'mmol').optional() }),
      }),
      z.strictObject({
        /** a funnel stands in the glass `in` (its stem in that glass's mouth), or, with `in` null, in none: taken out */
        funnel: z.strictObject({ container: Id, in: z.union([Id, z.null()], { error: typeError('expected a container id, or null for none') }) }),
      }),
      z.strictObject({ all: z.array(Check).min(1, 'expected at least one check').max(16, 'expected at most 16 checks') }),
      z.strictObject({ any: z.array(Check).min(1, 'expected at least one check').max(16, 'expected at most 16 checks') }),
    ],
    { error: 'expected one check: volume, species, solid, pH, stirred, mixed, spilled, drops, added, meter, temperature, gas, dip, funnel, all or any' },
  ),
);

export type CheckData =
  | { volume: { container: string; min_mL?: number; max_mL?: number } }
  | { species: { container: string; id: string; min_mol_L?: number; max_mol_L?: number } }
  | { solid: { container: string; id: string; min_mg?: number; max_mg?: number } }
  | { pH: { container: string; min?: number; max?: number } }
  | { stirred: { container: string; min_s: number } }
  | { mixed: { container: string; min_mixedness: number } }
  | { spilled: { max_mL: number } }
  | { drops: { dropper: string; min: number } }
  | { added: { container: string; min_mL?: number; max_mL?: number } }
  /** a pH meter: calibrated with at least `calibrated` points, its probe in (or last in) `container`, showing min..max */
  | { meter: { meter: string; calibrated?: number; container?: string; min?: number; max?: number } }
  /** the liquid's temperature in a glass, °C; with `thermometer`, that thermometer's probe is in it and reads min_C..max_C */
  | { temperature: { container: string; thermometer?: string; min_C?: number; max_C?: number } }
  /** a pH strip from pad `strips` last dipped in `container`, its chart pH min_pH..max_pH */
  | { dip: { strips: string; container?: string; min_pH?: number; max_pH?: number } }
  /** the gas `id` the glass's liquid has released in all, mmol */
  | { gas: { container: string; id: string; min_mmol?: number; max_mmol?: number } }
  /** funnel `container` stands in glass `in`, or (null) in none */
  | { funnel: { container: string; in: string | null } }
  | { all: CheckData[] }
  | { any: CheckData[] };

// ---- steps, questions, unknowns --------------------------------------------------------------
export const Step = z.strictObject({
  id: Id,
  instructions: Localized(),
  hints: z.array(Localized()).max(10, 'expected at most 10 hints').optional(),
  check: Check,
  /** points for completing the step (default 1) */
  points: num(0, 1000, 'points').optional(),
});

const Tolerance = z.strictObject({
  abs: num(0, 1e9).optional(),
  /** a fraction of the answer, e.g. 0.05 for ±5 % */
  rel: num(0, 10).optional(),
});

/**
 * A graduated glass's true reading (the report's reading_mL): when the learner answers;
 * with `at_step`, when that step was done; with `at_start`, at the lesson's start (an initial reading).
 */
export const ReadingAnswer = z.strictObject({ reading: Id, at_step: Id.optional(), at_start: z.literal(true).optional() });

/** How much a glass's liquid has warmed since the lesson's start: its temperature now less then, °C (negative: cooled). */
export const TemperatureRiseAnswer = z.strictObject({ temperature_rise: Id });

/** A number, the value of a hidden unknown (the learner's own), a glass's reading, or its liquid's temperature rise. */
const NumericAnswer = z.union([z.number(), z.strictObject({ unknown: Id }), ReadingAnswer, TemperatureRiseAnswer], {
  error: typeError('expected a number, { "unknown": "<id>" }, { "reading": "<container>" } or { "temperature_rise": "<container>" }'),
});

export const NumericQuestion = z.strictObject({
  id: Id,
  kind: z.literal('numeric'),
  prompt: Localized(),
  answer: NumericAnswer,
  tolerance: Tolerance,
  units: text(32),
  points: num(0, 1000, 'points').optional(),
  max_attempts: num(1, 100, 'attempts').optional(),
  hints: z.array(Localized()).max(10).optional(),
});

export const ChoiceQuestion = z.strictObject({
  id: Id,
  kind: z.literal('choice'),
  prompt: Localized(),
  choices: z
    .array(z.strictObject({ id: Id, text: Localized(200) }))
    .min(2, 'expected at least two choices')
    .max(10, 'expected at most 10 choices'),
  answer: Id,
  points: num(0, 1000, 'points').optional(),
  max_attempts: num(1, 100, 'attempts').optional(),
  hints: z.array(Localized()).max(10).optional(),
});

export const Question = z.discriminatedUnion('kind', [NumericQuestion, ChoiceQuestion], {
  error: 'expected a question with "kind": "numeric" or "choice"',
});

/** A value the teacher bounds and each learner draws from their seed. */
export const Unknown = z.strictObject({
  id: Id,
  min: num(0, 1e6),
  max: num(0, 1e6),
  /** decimals kept (default 3) */
  decimals: num(0, 8, 'decimals').int('expected a whole number').optional(),
  units: text(32),
  /** the concentration it sets: a container's contents or a dropper */
  sets: z.union([z.strictObject({ container: Id }), z.strictObject({ dropper: Id })], {
    error: typeError('expected { "container": "<id>" } or { "dropper": "<id>" }'),
  }),
});

export const Score = z.strictObject({
  /** the fraction of points needed to pass, 0..1 */
  pass_at: num(0, 1),
  /** points taken off per hint shown (default 0) */
  hint_penalty: num(0, 1000, 'points').optional(),
});

/** The answers a play-through gives: a number, a choice id, or the learner's unknown. */
export const ScriptAnswer = z.strictObject({
  question: Id,
  value: z.union([z.number(), Id, z.strictObject({ unknown: Id }), ReadingAnswer, TemperatureRiseAnswer], { error: typeError('expected a number, a choice id, { "unknown": "<id>" }, { "reading": "<container>" } or { "temperature_rise": "<container>" }') }),
});

export const LessonFile = z.strictObject({
  $schema: z.string().max(LIMITS.maxStringLength).optional(),
  id: Id,
  version: num(1, 1, 'version').optional(),
  title: Localized(200),
  introduction: Localized(),
  /** "guided": do the steps in order; "explore": no steps, the bench is free */
  mode: z.enum(['guided', 'explore'], { error: typeError('expected "guided" or "explore"') }).optional(),
  /** whether the HUD shows the glasses' volumes (default: off when a question asks for a reading, on otherwise) */
  show_volume: z
    .boolean({ error: typeError('expected true or false') })
    .optional()
    .describe("whether the HUD shows the glasses' volumes; locks the learner's HUD readouts preference while the lesson runs (default: locked off when a question asks for a reading, else the learner's choice)"),
  apparatus: z.strictObject({
    containers: z.array(Container).min(1, 'expected at least one container').max(LIMITS.maxContainers),
    droppers: z.array(Dropper).max(LIMITS.maxDroppers).optional(),
    rods: z.array(Rod).max(LIMITS.maxRods).optional(),
    instruments: z.array(Instrument).max(16).optional(),
  }),
  /** the stockroom ids on the bench for free exploration (default: those the apparatus uses) */
  stockroom: z.array(ChemId('stockroom solution id')).max(64).optional(),
  unknowns: z.array(Unknown).max(8, 'expected at most 8 unknowns').optional(),
  steps: z.array(Step).max(50, 'expected at most 50 steps').optional(),
  questions: z.array(Question).max(50, 'expected at most 50 questions').optional(),
  score: Score,
  /** the experiment actions that complete the lesson, and the answers (headless play-through) */
  script: z.strictObject({
    actions: z.array(Action).min(1, 'expected at least one action').max(LIMITS.maxActions),
    answers: z.array(ScriptAnswer).max(50).optional(),
    /** how long to simulate, s (default: 2 s after the last action) */
    until_s: num(0, LIMITS.maxTime_s, 'seconds').optional(),
  }),
});

export type LessonFileData = z.infer<typeof LessonFile>;
export type StepData = z.infer<typeof Step>;
export type QuestionData = z.infer<typeof Question>;
export type UnknownData = z.infer<typeof Unknown>;
export type LocalizedText = { ja: string; en: string };
