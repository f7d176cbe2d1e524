// parseLesson: text → a validated Lesson. Stages, each reporting every problem with the file
// name and the JSON path (errors.ts):
//   1. the experiment guard: size, JSON syntax (line and column), depth, sizes, `__proto__`;
//   2. the zod schema (schema.ts);
//   3. the apparatus and script through the experiment loader (paths under `apparatus.` and
//      `script.`), so a lesson's bench is exactly an experiment's;
//   4. cross-references: unique step/question ids, checks naming containers and droppers that
//      exist, species and solids the chemistry knows, unknowns, answers and choices.

import { COMPONENT_IDS, SOLID_IDS, SPECIES_IDS, STOCK_IDS } from '../chem/index';
import { ExperimentError, type Experiment, type ExperimentIssue, formatPath, parseExperimentValue, quote, zodIssues } from '../experiment/index';
import { PRESETS, type PresetName } from '../liquid/geometry/shape';
import { LessonError } from './errors';
import { checkStructure, parseJsonText } from './experiment-parts';
import { type CheckData, LessonFile, type LessonFileData, type QuestionData, type StepData, type UnknownData } from './schema';

export interface Lesson {
  fileName: string;
  id: string;
  mode: 'guided' | 'explore';
  data: LessonFileData;
  steps: readonly StepData[];
  questions: readonly QuestionData[];
  unknowns: readonly UnknownData[];
  /** the HUD shows the glasses' volumes (the file's show_volume; default off when a question asks for a reading) */
  showVolume: boolean;
}

const SPECIES = new Set<string>([...SPECIES_IDS, ...COMPONENT_IDS]);
const SOLIDS = new Set<string>(SOLID_IDS);

export function parseLesson(text: string, fileName: string): Lesson {
  const parsed = parseJsonText(text);
  if ('issue' in parsed) throw new LessonError(fileName, [parsed.issue]);
  return parseLessonValue(parsed.value, fileName);
}

export function parseLessonValue(value: unknown, fileName: string): Lesson {
  const structural = checkStructure(value);
  if (structural) throw new LessonError(fileName, [structural]);
  const result = LessonFile.safeParse(value);
  if (!result.success) throw new LessonError(fileName, zodIssues(result.error, (path) => ({ path: formatPath(path.at(-1) === 'kind' ? path : [...path, 'kind']), message: 'expected "kind": "numeric" or "choice"' })));
  const d = result.data;
  const issues: ExperimentIssue[] = [];
  const add = (path: PropertyKey[], message: string) => issues.push({ path: formatPath(path), message });

  // 3. the bench, with the unknowns at their midpoints, and the script, through the experiment loader
  // null prototype: an id never reads an inherited property (ids are also restricted)
  const mid: Record<string, number> = Object.create(null);
  for (const u of d.unknowns ?? []) mid[u.id] = (u.min + u.max) / 2;
  try {
    parseExperimentValue(experimentValue(d, mid, true), fileName);
  } catch (e) {
    if (!(e instanceof ExperimentError)) throw e;
    for (const i of e.issues) issues.push({ path: remapPath(i.path), message: i.message });
  }

  // 4. cross-references
  const containers = new Set(d.apparatus.containers.map((c) => c.id));
  const droppers = new Set((d.apparatus.droppers ?? []).map((c) => c.id));
  const meters = new Set((d.apparatus.instruments ?? []).filter((x) => x.kind === 'ph-meter').map((x) => x.id));
  const thermometers = new Set((d.apparatus.instruments ?? []).filter((x) => x.kind === 'thermometer').map((x) => x.id));
  const strips = new Set((d.apparatus.instruments ?? []).filter((x) => x.kind === 'ph-strips').map((x) => x.id));
  const mode = d.mode ?? 'guided';
  const steps = d.steps ?? [];
  const questions = d.questions ?? [];
  if (mode === 'guided' && steps.length === 0) add(['steps'], 'a guided lesson needs at least one step (or "mode": "explore")');
  unique(steps.map((s) => s.id), (i, id) => add(['steps', i, 'id'], `duplicate step id ${quote(id)}`));
  unique(questions.map((q) => q.id), (i, id) => add(['questions', i, 'id'], `duplicate question id ${quote(id)}`));
  steps.forEach((s, i) => {
    checkRefs(s.check, ['steps', i, 'check'], containers, droppers, add, meters, thermometers, strips);
  });

  const unknownIds = new Set<string>();
  (d.unknowns ?? []).forEach((u, i) => {
    const p = ['unknowns', i];
    if (unknownIds.has(u.id)) add([...p, 'id'], `duplicate unknown id ${quote(u.id)}`);
    unknownIds.add(u.id);
    if (!(u.max > u.min)) add([...p, 'max'], `expected max greater than min (${u.min})`);
    if ('container' in u.sets) {
      const c = d.apparatus.containers.find((x) => x.id === (u.sets as { container: string }).container);
      if (!c) add([...p, 'sets', 'container'], `unknown container ${quote(u.sets.container)} (have ${[...containers].join(', ')})`);
      else if (c.contents?.solution === undefined) add([...p, 'sets', 'container'], `container ${quote(c.id)} needs contents with a "solution" for an unknown concentration`);
    } else if (!droppers.has(u.sets.dropper)) add([...p, 'sets', 'dropper'], `unknown dropper ${quote(u.sets.dropper)} (have ${[...droppers].join(', ') || 'none'})`);
  });

  questions.forEach((q, i) => {
    const p = ['questions', i];
    if (q.kind === 'numeric') {
      if (q.tolerance.abs === undefined && q.tolerance.rel === undefined) add([...p, 'tolerance'], 'expected "abs" or "rel"');
      if (typeof q.answer === 'object' && 'unknown' in q.answer && !unknownIds.has(q.answer.unknown)) add([...p, 'answer', 'unknown'], `unknown ${quote(q.answer.unknown)} is not in "unknowns"`);
      if (typeof q.answer === 'object' && 'reading' in q.answer) checkReading(q.answer, [...p, 'answer'], d, add);
      if (typeof q.answer === 'object' && 'temperature_rise' in q.answer && !containers.has(q.answer.temperature_rise)) add([...p, 'answer', 'temperature_rise'], `unknown container ${quote(q.answer.temperature_rise)} (have ${[...containers].join(', ')})`);
    } else {
      const ids = q.choices.map((c) => c.id);
      unique(ids, (j, id) => add([...p, 'choices', j, 'id'], `duplicate choice id ${quote(id)}`));
      if (!ids.includes(q.answer)) add([...p, 'answer'], `expected one of the choice ids ${ids.join(', ')}`);
    }
  });

  (d.stockroom ?? []).forEach((s, i) => {
    if (!STOCK_IDS.includes(s)) add(['stockroom', i], `unknown solution ${quote(s)} (the stockroom has ${STOCK_IDS.join(', ')})`);
  });

  (d.script.answers ?? []).forEach((a, i) => {
    const p = ['script', 'answers', i];
    const q = questions.find((x) => x.id === a.question);
    if (!q) add([...p, 'question'], `unknown question ${quote(a.question)}`);
    else if (q.kind === 'choice' && typeof a.value !== 'string') add([...p, 'value'], 'expected a choice id');
    else if (q.kind === 'numeric' && typeof a.value === 'string') add([...p, 'value'], 'expected a number or { "unknown": "<id>" }');
    if (typeof a.value === 'object' && 'unknown' in a.value && !unknownIds.has(a.value.unknown)) add([...p, 'value', 'unknown'], `unknown ${quote(a.value.unknown)} is not in "unknowns"`);
    if (typeof a.value === 'object' && 'reading' in a.value) checkReading(a.value, [...p, 'value'], d, add);
    if (typeof a.value === 'object' && 'temperature_rise' in a.value && !containers.has(a.value.temperature_rise)) add([...p, 'value', 'temperature_rise'], `unknown container ${quote(a.value.temperature_rise)} (have ${[...containers].join(', ')})`);
  });

  if (issues.length > 0) throw new LessonError(fileName, issues);
  const asksReading = questions.some((q) => q.kind === 'numeric' && typeof q.answer === 'object' && 'reading' in q.answer);
  return { fileName, id: d.id, mode, data: d, steps, questions, unknowns: d.unknowns ?? [], showVolume: d.show_volume ?? !asksReading };
}

/** A reading answer names a glass with a graduated scale and, with at_step, a step of the lesson. */
function checkReading(r: { reading: string; at_step?: string; at_start?: true }, p: PropertyKey[], d: LessonFileData, add: (path: PropertyKey[], message: string) => void): void {
  const c = d.apparatus.containers.find((x) => x.id === r.reading);
  if (!c) add([...p, 'reading'], `unknown container ${quote(r.reading)} (have ${d.apparatus.containers.map((x) => x.id).join(', ')})`);
  else {
    const scale = c.preset ? PRESETS[c.preset as PresetName]().scale : undefined;
    if (!scale || scale.direction === 'mark') add([...p, 'reading'], `${quote(r.reading)} has no graduated scale to read (a burette, a graduated pipette or a graduated cylinder has one)`);
  }
  if (r.at_step !== undefined && !(d.steps ?? []).some((s) => s.id === r.at_step)) add([...p, 'at_step'], `unknown step ${quote(r.at_step)}`);
  if (r.at_step !== undefined && r.at_start) add([...p, 'at_start'], 'give at_step or at_start, not both');
}

/** The experiment a learner works on: the bench with their unknowns set, and the script's actions when asked. */
export function lessonExperiment(lesson: Lesson, unknownValues: Readonly<Record<string, number>>, withScript: boolean): Experiment {
  return parseExperimentValue(experimentValue(lesson.data, unknownValues, withScript), lesson.fileName);
}

function experimentValue(d: LessonFileData, values: Readonly<Record<string, number>>, withScript: boolean) {
  const containers = d.apparatus.containers.map((c) => {
    const u = (d.unknowns ?? []).find((x) => 'container' in x.sets && x.sets.container === c.id);
    return u && c.contents && Object.hasOwn(values, u.id) ? { ...c, contents: { ...c.contents, conc_M: values[u.id] } } : c;
  });
  const droppers = d.apparatus.droppers?.map((dr) => {
    const u = (d.unknowns ?? []).find((x) => 'dropper' in x.sets && x.sets.dropper === dr.id);
    return u && Object.hasOwn(values, u.id) ? { ...dr, conc_M: values[u.id] } : dr;
  });
  return {
    title: d.title.en,
    ...(withScript && d.script.until_s !== undefined ? { until_s: d.script.until_s } : {}),
    containers,
    ...(droppers ? { droppers } : {}),
    ...(d.apparatus.rods ? { rods: d.apparatus.rods } : {}),
    ...(d.apparatus.instruments ? { instruments: d.apparatus.instruments } : {}),
    ...(withScript ? { actions: d.script.actions } : {}),
  };
}

/** `containers[0].x` → `apparatus.containers[0].x`; `actions[2]…` → `script.actions[2]…`. */
function remapPath(path: string): string {
  if (/^(containers|droppers|rods|instruments)\b/.test(path)) return `apparatus.${path}`;
  if (/^actions\b/.test(path)) return `script.${path}`;
  if (path === 'until_s') return 'script.until_s';
  return path;
}

function checkRefs(c: CheckData, p: PropertyKey[], containers: Set<string>, droppers: Set<string>, add: (p: PropertyKey[], m: string) => void, meters: Set<string> = new Set(), thermometers: Set<string> = new Set(), strips: Set<string> = new Set()): void {
  const [kind, body] = Object.entries(c)[0] as [string, Record<string, unknown> | CheckData[]];
  const bp = [...p, kind];
  if (kind === 'all' || kind === 'any') {
    (body as CheckData[]).forEach((x, i) => {
      checkRefs(x, [...bp, i], containers, droppers, add, meters, thermometers, strips);
    });
    return;
  }
  const b = body as Record<string, unknown>;
  if (typeof b.container === 'string' && !containers.has(b.container)) add([...bp, 'container'], `unknown container ${quote(b.container)} (have ${[...containers].join(', ')})`);
  if (typeof b.dropper === 'string' && !droppers.has(b.dropper)) add([...bp, 'dropper'], `unknown dropper ${quote(b.dropper)} (have ${[...droppers].join(', ') || 'none'})`);
  if (kind === 'meter' && !meters.has(b.meter as string)) add([...bp, 'meter'], `unknown pH meter ${quote(b.meter)} (have ${[...meters].join(', ') || 'none'}: apparatus.instruments)`);
  if (kind === 'dip' && !strips.has(b.strips as string)) add([...bp, 'strips'], `unknown pad of pH strips ${quote(b.strips)} (have ${[...strips].join(', ') || 'none'}: apparatus.instruments)`);
  if (kind === 'temperature' && typeof b.thermometer === 'string' && !thermometers.has(b.thermometer)) add([...bp, 'thermometer'], `unknown thermometer ${quote(b.thermometer)} (have ${[...thermometers].join(', ') || 'none'}: apparatus.instruments)`);
  if (kind === 'funnel' && typeof b.in === 'string' && !containers.has(b.in)) add([...bp, 'in'], `unknown container ${quote(b.in)} (have ${[...containers].join(', ')})`);
  if (kind === 'species' && !SPECIES.has(b.id as string)) add([...bp, 'id'], `unknown species ${quote(b.id)}`);
  if (kind === 'solid' && !SOLIDS.has(b.id as string)) add([...bp, 'id'], `unknown solid ${quote(b.id)} (the chemistry has ${[...SOLIDS].join(', ')})`);
  for (const [lo, hi] of [['min_mL', 'max_mL'], ['min_mol_L', 'max_mol_L'], ['min_mg', 'max_mg'], ['min', 'max'], ['min_C', 'max_C'], ['min_pH', 'max_pH']] as const) {
    if (typeof b[lo] === 'number' && typeof b[hi] === 'number' && (b[lo] as number) > (b[hi] as number)) add([...bp, hi], `expected ${hi} ≥ ${lo}`);
  }
  if (['volume', 'species', 'solid', 'pH', 'added', 'temperature'].includes(kind)) {
    const bounds = Object.keys(b).filter((k) => k.startsWith('min') || k.startsWith('max'));
    if (bounds.length === 0) add(bp, 'expected a minimum or a maximum');
  }
}

function unique(ids: readonly string[], dup: (index: number, id: string) => void): void {
  const seen = new Set<string>();
  ids.forEach((id, i) => {
    if (seen.has(id)) dup(i, id);
    seen.add(id);
  });
}

